"""ROS 2 launch file for hosts with a ROS 2 install (Jazzy):

    ros2 launch launch_scripts/fhrc.launch.py            # the fhrc nodes built in target/release
    ros2 launch launch_scripts/fhrc.launch.py domain_id:=7 service_mapping:=cyclone

The nodes are plain executables (ros2-client, no rclcpp), so they are started as processes.
"""
import os

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, ExecuteProcess, SetEnvironmentVariable
from launch.substitutions import LaunchConfiguration

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
BIN = os.path.join(ROOT, "target", "release")
NODES = ["task_intake", "stability_service", "comfort_optimiser", "regrasp_planner", "operation_graph_planner", "sim_baxter"]


def generate_launch_description():
    domain = LaunchConfiguration("domain_id")
    mapping = LaunchConfiguration("service_mapping")
    actions = [
        DeclareLaunchArgument("domain_id", default_value=os.environ.get("ROS_DOMAIN_ID", "0")),
        DeclareLaunchArgument("service_mapping", default_value="enhanced",
                              description="enhanced (rmw_fastrtps peers) or cyclone (rmw_cyclonedds peers)"),
        SetEnvironmentVariable("FHRC_CONFIG_DIR", os.path.join(ROOT, "config")),
    ]
    for node in NODES:
        actions.append(ExecuteProcess(
            cmd=[os.path.join(BIN, node), "--domain-id", domain, "--service-mapping", mapping],
            name=node, output="screen"))
    return LaunchDescription(actions)
