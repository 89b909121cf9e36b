"""ROS 2 launch file for hosts with a ROS 2 install (Jazzy):

    ros2 launch launch_scripts/fhrc.launch.py            # the fhrc nodes built in target/release
    ros2 launch launch_scripts/fhrc.launch.py domain_id:=7 service_mapping:=cyclone
    ros2 launch launch_scripts/fhrc.launch.py sim:=false # a real Baxter through ros1_bridge

The nodes and their restart policy come from config/launch.yaml, the file `fhrc launch` reads.
They are plain executables (ros2-client, no rclcpp), so they are started as processes.
"""
import os

import yaml
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, ExecuteProcess, SetEnvironmentVariable
from launch.conditions import IfCondition
from launch.substitutions import LaunchConfiguration

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
BIN = os.path.join(ROOT, "target", "release")


def load_nodes():
    with open(os.path.join(ROOT, "config", "launch.yaml")) as f:
        launch = yaml.safe_load(f)
    default = launch.get("restart", "on-failure")
    return [(n["name"], n.get("binary", n["name"]), n.get("args", []), n.get("restart", default),
             float(launch.get("restart_delay", 1.0))) for n in launch["nodes"]]


def generate_launch_description():
    domain = LaunchConfiguration("domain_id")
    mapping = LaunchConfiguration("service_mapping")
    actions = [
        DeclareLaunchArgument("domain_id", default_value=os.environ.get("ROS_DOMAIN_ID", "0")),
        DeclareLaunchArgument("service_mapping", default_value="enhanced",
                              description="enhanced (rmw_fastrtps peers) or cyclone (rmw_cyclonedds peers)"),
        DeclareLaunchArgument("sim", default_value="true",
                              description="start sim_baxter (false on a real robot)"),
        SetEnvironmentVariable("FHRC_CONFIG_DIR", os.path.join(ROOT, "config")),
    ]
    for name, binary, args, restart, delay in load_nodes():
        actions.append(ExecuteProcess(
            cmd=[os.path.join(BIN, binary), *args, "--domain-id", domain, "--service-mapping", mapping],
            name=name, output="screen", respawn=restart != "never", respawn_delay=delay,
            condition=IfCondition(LaunchConfiguration("sim")) if name == "sim_baxter" else None))
    return LaunchDescription(actions)
