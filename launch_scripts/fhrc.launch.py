"""ROS 2 launch file for hosts with a ROS 2 install (Jazzy):

    ros2 launch launch_scripts/fhrc.launch.py            # the fhrc nodes built in target/release
    ros2 launch launch_scripts/fhrc.launch.py domain_id:=7 service_mapping:=cyclone
    ros2 launch launch_scripts/fhrc.launch.py sim:=false # a real Baxter through ros1_bridge
    ros2 launch launch_scripts/fhrc.launch.py rviz:=true # and RViz with launch_scripts/fhrc.rviz

The nodes and their restart policy come from config/launch.yaml, the file `fhrc launch` reads.
They are plain executables (ros2-client, no rclcpp), so they are started as processes.
robot_state_publisher (package robot_state_publisher) turns Baxter's /robot/joint_states into /tf
with the URDF urdf/baxter.urdf; rviz:=true starts rviz2 showing the robot, the frames and the plan
(/fhrc/markers), see the README section "Seeing the plan in RViz".
"""
import os

import yaml
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, ExecuteProcess, SetEnvironmentVariable
from launch.conditions import IfCondition
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
BIN = os.path.join(ROOT, "target", "release")
URDF = os.path.join(ROOT, "urdf", "baxter.urdf")
RVIZ_CONFIG = os.path.join(ROOT, "launch_scripts", "fhrc.rviz")


def load_nodes():
    with open(os.path.join(ROOT, "config", "launch.yaml")) as f:
        launch = yaml.safe_load(f)
    default = launch.get("restart", "on-failure")
    return [(n["name"], n.get("binary", n["name"]), n.get("args", []), n.get("restart", default),
             float(launch.get("restart_delay", 1.0))) for n in launch["nodes"]]


def robot_state_publisher():
    """Baxter's link frames on /tf from its joint states (the URDF is also published, latched, on
    /robot_description; baxter_bridge publishes the same text there)."""
    with open(URDF) as f:
        description = f.read()
    return Node(package="robot_state_publisher", executable="robot_state_publisher",
                name="robot_state_publisher", output="screen",
                parameters=[{"robot_description": description}],
                remappings=[("joint_states", "/robot/joint_states")])


def rviz():
    return Node(package="rviz2", executable="rviz2", name="rviz2", output="screen",
                arguments=["-d", RVIZ_CONFIG], condition=IfCondition(LaunchConfiguration("rviz")))


def generate_launch_description():
    domain = LaunchConfiguration("domain_id")
    mapping = LaunchConfiguration("service_mapping")
    actions = [
        DeclareLaunchArgument("domain_id", default_value=os.environ.get("ROS_DOMAIN_ID", "0")),
        DeclareLaunchArgument("service_mapping", default_value="enhanced",
                              description="enhanced (rmw_fastrtps peers) or cyclone (rmw_cyclonedds peers)"),
        DeclareLaunchArgument("sim", default_value="true",
                              description="start sim_baxter (false on a real robot)"),
        DeclareLaunchArgument("rviz", default_value="false",
                              description="start rviz2 with launch_scripts/fhrc.rviz"),
        SetEnvironmentVariable("FHRC_CONFIG_DIR", os.path.join(ROOT, "config")),
        # robot_state_publisher and rviz2 take their domain from the environment.
        SetEnvironmentVariable("ROS_DOMAIN_ID", domain),
        robot_state_publisher(),
        rviz(),
    ]
    for name, binary, args, restart, delay in load_nodes():
        actions.append(ExecuteProcess(
            cmd=[os.path.join(BIN, binary), *args, "--domain-id", domain, "--service-mapping", mapping],
            name=name, output="screen", respawn=restart != "never", respawn_delay=delay,
            condition=IfCondition(LaunchConfiguration("sim")) if name == "sim_baxter" else None))
    return LaunchDescription(actions)
