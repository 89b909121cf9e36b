# baxter_bridge settings. Every key is optional; override one with --set key=value.
rate_hz: 100.0               # joint commands per second (the robot drops commands older than 0.2 s)
default_speed_scale: 0.5     # playback speed of a goal with speed_scale 0, fraction of the planned timing
velocity_fraction: 0.8       # most of each URDF velocity limit a command may use
position_margin: 0.01        # rad kept from each URDF position limit
max_tracking_error: 0.25     # rad between command and /robot/joint_states before holding and aborting
state_timeout: 0.25          # s: older joint states stop the execution
start_tolerance: 0.05        # rad between the robot and the start of the plan's first motion
settle_tolerance: 0.02       # rad to the end of a motion before the next stage
settle_timeout: 3.0          # s to reach the end of a motion
enable_robot: false          # true: publish set_super_enable true when a goal finds the robot disabled
robot_timeout: 5.0           # s to wait for /robot/state and /robot/joint_states when a goal arrives
gripper_moving_force: 40.0   # percent
gripper_holding_force: 30.0  # percent
gripper_timeout: 5.0         # s to calibrate or move a gripper
gripper_tolerance: 5.0       # percent of the stroke
dry_run: false               # true: publish nothing to the robot, print what would be sent
head_display: true           # draw the operations to apply on /robot/xdisplay
urdf: ""                     # empty: urdf/baxter.urdf
