# The suite `fhrc launch` starts (launch_scripts/run_suite; no ROS install needed). Run it inside
# launch_scripts/isolated unless you mean to reach a real robot's network.
restart: on-failure      # always | on-failure | never; a node may override it
max_restarts: 5          # per node within restart_window; then it is given up
restart_window: 60.0     # s
restart_delay: 1.0       # s before a restart
stop_timeout: 5.0        # s between SIGTERM and SIGKILL on Ctrl-C
nodes:
  - name: task_intake
  - name: stability_service
  - name: comfort_optimiser
  - name: regrasp_planner
  - name: operation_graph_planner
  - name: baxter_bridge  # enables the robot when a plan arrives (as baxter_tools' enable_robot.py -e)
    args: ["--set", "enable_robot=true"]
  - name: task_console   # the web page: http://127.0.0.1:8080 (port in config/task_console.yaml)
  - name: sim_baxter     # the simulated robot; leave it out (--without sim_baxter) on a real cell
