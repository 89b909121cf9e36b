# sim_baxter settings. Every key is optional; override one with --set key=value.
rate_hz: 100.0            # control and state rate (the real robot: 100 Hz)
command_timeout: 0.2      # s without a command before a limb holds still (the real robot: 0.2 s)
time_constant: 0.0        # s, first-order servo lag; 0 = move at the velocity limit
start_enabled: false      # the real robot starts disabled; enable with /robot/set_super_enable
urdf: ""                  # empty: urdf/baxter.urdf
initial_arm: [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]   # Baxter's neutral pose, mirrored for the right arm
gripper_ids: [65538, 131074]
