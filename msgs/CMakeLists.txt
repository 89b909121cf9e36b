cmake_minimum_required(VERSION 3.8)
project(fhrc_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(sensor_msgs REQUIRED)
find_package(trajectory_msgs REQUIRED)
find_package(action_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/OperationModel.msg"
  "msg/ForcefulOperation.msg"
  "msg/ObjectDescription.msg"
  "msg/ForcefulTask.msg"
  "msg/ModelledOperation.msg"
  "msg/ModelledTask.msg"
  "msg/TaskStatus.msg"
  "msg/ContactRegion.msg"
  "msg/Configuration.msg"
  "msg/GripperEvent.msg"
  "msg/PlanStep.msg"
  "msg/Transition.msg"
  "msg/ManipulationPlan.msg"
  "msg/PlanProgress.msg"
  "msg/Person.msg"
  "msg/OperatorCommand.msg"
  "msg/OperatorPrompt.msg"
  "msg/SimFault.msg"
  "srv/GetTask.srv"
  "srv/CheckStability.srv"
  "srv/PlanTask.srv"
  "srv/PlanRegrasp.srv"
  "srv/OptimiseComfort.srv"
  "action/ExecutePlan.action"
  DEPENDENCIES builtin_interfaces std_msgs geometry_msgs sensor_msgs trajectory_msgs action_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
