//! `fhrc_msgs/srv`: mirrors of `msgs/srv/*.srv`, a `<Name>Request` and `<Name>Response` each.
use crate::geometry_msgs::Pose;
use crate::msg::{
    Configuration, ForcefulTask, GripperEvent, ManipulationPlan, ModelledOperation, ModelledTask,
    ObjectDescription, Person,
};
use crate::ros_interface;
use crate::trajectory_msgs::JointTrajectory;

ros_interface! {
    /// `/fhrc/get_task` request.
    #[derive(Default)]
    pub struct GetTaskRequest("fhrc_msgs", "srv", "GetTask_Request") {
        pub task_id: String,
    }
}

ros_interface! {
    /// `/fhrc/get_task` response.
    #[derive(Default)]
    pub struct GetTaskResponse("fhrc_msgs", "srv", "GetTask_Response") {
        pub error_code: u16,
        pub message: String,
        pub found: bool,
        pub task: ModelledTask,
        pub task_ids: Vec<String>,
    }
    consts {
        ERROR_NONE: u16 = 0,
        ERROR_NOT_FOUND: u16 = 1,
        ERROR_BAD_REQUEST: u16 = 2,
    }
}

ros_interface! {
    /// `/fhrc/check_stability` request (batch).
    #[derive(Default)]
    pub struct CheckStabilityRequest("fhrc_msgs", "srv", "CheckStability_Request") {
        pub object: ObjectDescription,
        pub configurations: Vec<Configuration>,
        pub operations: Vec<ModelledOperation>,
        pub force_model: u8,
        pub friction_model: u8,
        pub pyramid_sides: u32,
        pub ignore_gravity: bool,
        pub arm_gravity: bool,
        pub use_containment: bool,
    }
    consts {
        MODEL_CONIC: u8 = 0,
        MODEL_IDEALIZED: u8 = 1,
        FRICTION_CONE: u8 = 0,
        FRICTION_PYRAMID: u8 = 1,
    }
}

ros_interface! {
    /// `/fhrc/check_stability` response.
    #[derive(Default)]
    pub struct CheckStabilityResponse("fhrc_msgs", "srv", "CheckStability_Response") {
        pub error_code: u16,
        pub message: String,
        pub num_configurations: u32,
        pub num_operations: u32,
        pub stable: Vec<bool>,
        pub margin: Vec<f64>,
        pub failing_primitive: Vec<i32>,
        pub problems_solved: u32,
        pub activated: u32,
        pub blocked: u32,
        pub solve_time: f64,
    }
    consts {
        ERROR_NONE: u16 = 0,
        ERROR_BAD_REQUEST: u16 = 1,
        ERROR_UNKNOWN_FRAME: u16 = 2,
        ERROR_TOO_LARGE: u16 = 3,
        ERROR_INTERNAL: u16 = 99,
    }
}

ros_interface! {
    /// `/fhrc/plan` request.
    #[derive(Default)]
    pub struct PlanTaskRequest("fhrc_msgs", "srv", "PlanTask_Request") {
        pub task_id: String,
        pub use_inline_task: bool,
        pub task: ForcefulTask,
        pub has_start: bool,
        pub start: Configuration,
        pub planner: u8,
        pub contact_mode: u8,
        pub environment: String,
        pub sample_count: u32,
        pub seed: u64,
        pub plan_motions: bool,
        pub optimise_comfort: bool,
        pub person: Person,
        pub timeout: f64,
    }
    consts {
        PLANNER_MIN_CHANGES: u8 = 0,
        PLANNER_GREEDY: u8 = 1,
        PLANNER_RANDOM: u8 = 2,
        PLANNER_FIRST_STABLE: u8 = 3,
        CONTACTS_GRASPS: u8 = 0,
        CONTACTS_ENVIRONMENT: u8 = 1,
    }
}

ros_interface! {
    /// `/fhrc/plan` response.
    #[derive(Default)]
    pub struct PlanTaskResponse("fhrc_msgs", "srv", "PlanTask_Response") {
        pub error_code: u16,
        pub message: String,
        pub plan: ManipulationPlan,
    }
    consts {
        ERROR_NONE: u16 = 0,
        ERROR_UNKNOWN_TASK: u16 = 1,
        ERROR_BAD_REQUEST: u16 = 2,
        ERROR_NO_STABLE_CONFIGURATION: u16 = 3,
        ERROR_NO_TRANSITION: u16 = 4,
        ERROR_TIMEOUT: u16 = 5,
        ERROR_SERVICE_UNAVAILABLE: u16 = 6,
        ERROR_INTERNAL: u16 = 99,
    }
}

ros_interface! {
    /// `/fhrc/plan_regrasp` request.
    #[derive(Default)]
    pub struct PlanRegraspRequest("fhrc_msgs", "srv", "PlanRegrasp_Request") {
        pub object: ObjectDescription,
        pub start: Configuration,
        pub goal: Configuration,
        pub environment: String,
        pub max_attempts: u32,
        pub intersection_samples: u32,
        pub seed: u64,
        pub timeout: f64,
    }
}

ros_interface! {
    /// `/fhrc/plan_regrasp` response.
    #[derive(Default)]
    pub struct PlanRegraspResponse("fhrc_msgs", "srv", "PlanRegrasp_Response") {
        pub error_code: u16,
        pub message: String,
        pub trajectory: JointTrajectory,
        pub gripper_events: Vec<GripperEvent>,
        pub waypoints: Vec<Configuration>,
        pub planning_time: f64,
    }
    consts {
        ERROR_NONE: u16 = 0,
        ERROR_BAD_REQUEST: u16 = 1,
        ERROR_NO_GRASP_SEQUENCE: u16 = 2,
        ERROR_NO_INTERSECTION: u16 = 3,
        ERROR_MOTION_FAILED: u16 = 4,
        ERROR_TIMEOUT: u16 = 5,
        ERROR_START_INVALID: u16 = 6,
        ERROR_GOAL_INVALID: u16 = 7,
        ERROR_UNKNOWN_GRASP: u16 = 8,
        ERROR_UNREACHABLE: u16 = 9,
        ERROR_INTERNAL: u16 = 99,
    }
}

ros_interface! {
    /// `/fhrc/optimise_comfort` request.
    #[derive(Default)]
    pub struct OptimiseComfortRequest("fhrc_msgs", "srv", "OptimiseComfort_Request") {
        pub object: ObjectDescription,
        pub operation: ModelledOperation,
        pub also_stable_for: Vec<ModelledOperation>,
        pub configuration: Configuration,
        pub person: Person,
        pub muscular_weight: f64,
        pub peripersonal_weight: f64,
        pub planner: u8,
        pub starts: u32,
        pub seed: u64,
    }
    consts {
        PLANNER_COMFORT: u8 = 0,
        PLANNER_MUSCULAR: u8 = 1,
        PLANNER_PERIPERSONAL: u8 = 2,
        PLANNER_RANDOM: u8 = 3,
    }
}

ros_interface! {
    /// `/fhrc/optimise_comfort` response.
    #[derive(Default)]
    pub struct OptimiseComfortResponse("fhrc_msgs", "srv", "OptimiseComfort_Response") {
        pub error_code: u16,
        pub message: String,
        pub object_pose: Pose,
        pub configuration: Configuration,
        pub human_body_pose: Pose,
        pub human_joint_names: Vec<String>,
        pub human_joint_positions: Vec<f64>,
        pub tool_roll: f64,
        pub muscular_comfort: f64,
        pub peripersonal_comfort: f64,
        pub comfort: f64,
        pub stable: bool,
        pub stability_margin: f64,
        pub evaluations: u32,
        pub planning_time: f64,
    }
    consts {
        ERROR_NONE: u16 = 0,
        ERROR_BAD_REQUEST: u16 = 1,
        ERROR_INFEASIBLE: u16 = 2,
        ERROR_INTERNAL: u16 = 99,
    }
}
