//! `fhrc_msgs/action`: mirrors of `msgs/action/*.action` (goal, result, feedback each).
use crate::msg::ManipulationPlan;
use crate::ros_interface;

ros_interface! {
    /// `/fhrc/execute_plan` goal.
    #[derive(Default)]
    pub struct ExecutePlanGoal("fhrc_msgs", "action", "ExecutePlan_Goal") {
        pub plan: ManipulationPlan,
        pub skip_operator_prompts: bool,
        pub speed_scale: f64,
    }
}

ros_interface! {
    /// `/fhrc/execute_plan` result.
    #[derive(Default)]
    pub struct ExecutePlanResult("fhrc_msgs", "action", "ExecutePlan_Result") {
        pub error_code: u16,
        pub message: String,
        pub steps_completed: u32,
    }
    consts {
        ERROR_NONE: u16 = 0,
        ERROR_BAD_PLAN: u16 = 1,
        ERROR_ROBOT_NOT_ENABLED: u16 = 2,
        ERROR_TRACKING: u16 = 3,
        ERROR_STALE_STATE: u16 = 4,
        ERROR_ABORTED: u16 = 5,
        ERROR_STOPPED: u16 = 6,
        ERROR_GRIPPER: u16 = 7,
        ERROR_INTERNAL: u16 = 99,
    }
}

ros_interface! {
    /// `/fhrc/execute_plan` feedback.
    #[derive(Default)]
    pub struct ExecutePlanFeedback("fhrc_msgs", "action", "ExecutePlan_Feedback") {
        pub step: u32,
        pub total_steps: u32,
        pub operation_indices: Vec<u32>,
        pub phase: String,
        pub progress: f32,
    }
}
