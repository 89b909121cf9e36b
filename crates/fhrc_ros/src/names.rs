//! Names of the ROS graph (ARCHITECTURE.md §2). Everything of fhrc lives under `/fhrc`.

/// ForcefulTask in: people and the console publish tasks here.
pub const TASK: &str = "/fhrc/task";
/// TaskStatus out: ACCEPTED / REJECTED and later states.
pub const TASK_STATUS: &str = "/fhrc/task_status";
/// ModelledTask out, transient-local.
pub const TASKS: &str = "/fhrc/tasks";
/// GetTask service.
pub const GET_TASK: &str = "/fhrc/get_task";
/// CheckStability service.
pub const CHECK_STABILITY: &str = "/fhrc/check_stability";
/// PlanTask service.
pub const PLAN: &str = "/fhrc/plan";
/// PlanRegrasp service.
pub const PLAN_REGRASP: &str = "/fhrc/plan_regrasp";
/// OptimiseComfort service.
pub const OPTIMISE_COMFORT: &str = "/fhrc/optimise_comfort";
/// RViz markers (visualization_msgs/MarkerArray).
pub const MARKERS: &str = "/fhrc/markers";
/// PlanProgress topic.
pub const PLAN_PROGRESS: &str = "/fhrc/plan_progress";
/// OperatorCommand topic.
pub const OPERATOR: &str = "/fhrc/operator";
/// ExecutePlan action (baxter_bridge).
pub const EXECUTE_PLAN: &str = "/fhrc/execute_plan";
/// OperatorPrompt topic, transient-local: what the person is asked to do now.
pub const OPERATOR_PROMPT: &str = "/fhrc/operator_prompt";
/// std_msgs/Bool: `true` stops any execution at once, the robot holding where it is.
pub const STOP: &str = "/fhrc/stop";
/// tf2_msgs/TFMessage: dynamic transforms (baxter_bridge: `base -> fhrc_object -> fhrc_grasp_<side>`
/// while a plan runs). tf2 frame names carry no leading slash.
pub const TF: &str = "/tf";
/// tf2_msgs/TFMessage, transient-local keep-last 1 (tf2's static profile): the planner's frames of
/// the latest plan, `base -> fhrc_step<k>_object -> fhrc_step<k>_grasp_<side>`.
pub const TF_STATIC: &str = "/tf_static";
/// std_msgs/String, transient-local keep-last 1: the robot's URDF, as robot_state_publisher
/// publishes it (baxter_bridge publishes `urdf/baxter.urdf` here).
pub const ROBOT_DESCRIPTION: &str = "/robot_description";
