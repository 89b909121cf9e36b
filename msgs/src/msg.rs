//! `fhrc_msgs/msg`: mirrors of `msgs/msg/*.msg`.
use crate::builtin_interfaces::Duration;
use crate::geometry_msgs::{Point, Pose, Vector3, Wrench};
use crate::ros_interface;
use crate::std_msgs::Header;
use crate::trajectory_msgs::JointTrajectory;

ros_interface! {
    /// Conic model of a forceful operation (thesis 4.1.2).
    #[derive(Default, Copy)]
    pub struct OperationModel("fhrc_msgs", "msg", "OperationModel") {
        pub fz: f64,
        pub fx: f64,
        pub fy: f64,
        pub tz: f64,
        pub n_primitives: u32,
    }
}

ros_interface! {
    /// One forceful operation F = (f, p) (thesis Eq. 3.1).
    #[derive(Default)]
    pub struct ForcefulOperation("fhrc_msgs", "msg", "ForcefulOperation") {
        pub r#type: u8,
        pub name: String,
        pub pose: Pose,
        pub use_default_model: bool,
        pub model: OperationModel,
    }
    consts {
        TYPE_CUTTING: u8 = 0,
        TYPE_DRILLING: u8 = 1,
        TYPE_PUNCTURING: u8 = 2,
        TYPE_INSERTING: u8 = 3,
        TYPE_CUSTOM: u8 = 4,
    }
}

ros_interface! {
    /// The object the robot holds.
    #[derive(Default)]
    pub struct ObjectDescription("fhrc_msgs", "msg", "ObjectDescription") {
        pub name: String,
        pub shape: u8,
        pub dimensions: Vec<f64>,
        pub vertices: Vec<Point>,
        pub mass: f64,
        pub centre_of_mass: Point,
        pub friction: f64,
    }
    consts {
        SHAPE_BOX: u8 = 0,
        SHAPE_CYLINDER: u8 = 1,
        SHAPE_CONVEX: u8 = 2,
    }
}

ros_interface! {
    /// A forceful task (thesis Eq. 3.2), published on `/fhrc/task`.
    #[derive(Default)]
    pub struct ForcefulTask("fhrc_msgs", "msg", "ForcefulTask") {
        pub header: Header,
        pub id: String,
        pub description: String,
        pub object: ObjectDescription,
        pub operations: Vec<ForcefulOperation>,
    }
}

ros_interface! {
    /// An operation with its primitive wrenches.
    #[derive(Default)]
    pub struct ModelledOperation("fhrc_msgs", "msg", "ModelledOperation") {
        pub index: u32,
        pub operation: ForcefulOperation,
        pub primitives_tool: Vec<Wrench>,
        pub primitives_object: Vec<Wrench>,
    }
}

ros_interface! {
    /// An accepted, modelled task, on `/fhrc/tasks`.
    #[derive(Default)]
    pub struct ModelledTask("fhrc_msgs", "msg", "ModelledTask") {
        pub header: Header,
        pub id: String,
        pub description: String,
        pub object: ObjectDescription,
        pub operations: Vec<ModelledOperation>,
    }
}

ros_interface! {
    /// A task's state, on `/fhrc/task_status`.
    #[derive(Default)]
    pub struct TaskStatus("fhrc_msgs", "msg", "TaskStatus") {
        pub header: Header,
        pub task_id: String,
        pub state: u8,
        pub error_code: u16,
        pub field: String,
        pub message: String,
    }
    consts {
        STATE_ACCEPTED: u8 = 1,
        STATE_REJECTED: u8 = 2,
        STATE_PLANNING: u8 = 3,
        STATE_PLANNED: u8 = 4,
        STATE_EXECUTING: u8 = 5,
        STATE_DONE: u8 = 6,
        STATE_FAILED: u8 = 7,
        STATE_ABORTED: u8 = 8,
        ERROR_NONE: u16 = 0,
        ERROR_NON_FINITE: u16 = 1,
        ERROR_BAD_QUATERNION: u16 = 2,
        ERROR_OFF_SURFACE: u16 = 3,
        ERROR_UNKNOWN_OPERATION_TYPE: u16 = 4,
        ERROR_NO_OPERATIONS: u16 = 5,
        ERROR_TOO_MANY_OPERATIONS: u16 = 6,
        ERROR_BAD_OBJECT: u16 = 7,
        ERROR_BAD_MODEL: u16 = 8,
        ERROR_BAD_ID: u16 = 9,
        ERROR_INTERNAL: u16 = 99,
    }
}

ros_interface! {
    /// An environment contact or robot press, discretised to points.
    #[derive(Default)]
    pub struct ContactRegion("fhrc_msgs", "msg", "ContactRegion") {
        pub surface: String,
        pub points: Vec<Point>,
        pub normal: Vector3,
        pub friction: f64,
    }
}

ros_interface! {
    /// A composite configuration q = (q_l, q_r, p_o) with its contacts.
    #[derive(Default)]
    pub struct Configuration("fhrc_msgs", "msg", "Configuration") {
        pub id: String,
        pub object_pose: Pose,
        pub joint_names: Vec<String>,
        pub joint_positions: Vec<f64>,
        pub left_mode: u8,
        pub right_mode: u8,
        pub left_grasp: Pose,
        pub right_grasp: Pose,
        pub environment_contacts: Vec<ContactRegion>,
    }
    consts {
        ARM_FREE: u8 = 0,
        ARM_GRASP: u8 = 1,
        ARM_PRESS: u8 = 2,
    }
}

ros_interface! {
    /// A gripper opening or closing along a transition.
    #[derive(Default)]
    pub struct GripperEvent("fhrc_msgs", "msg", "GripperEvent") {
        pub side: u8,
        pub action: u8,
        pub time_from_start: Duration,
        pub position: f64,
    }
    consts {
        SIDE_LEFT: u8 = 0,
        SIDE_RIGHT: u8 = 1,
        ACTION_OPEN: u8 = 0,
        ACTION_CLOSE: u8 = 1,
    }
}

ros_interface! {
    /// One configuration of a plan and the operations applied there.
    #[derive(Default)]
    pub struct PlanStep("fhrc_msgs", "msg", "PlanStep") {
        pub configuration_index: u32,
        pub operation_indices: Vec<u32>,
        pub instruction: String,
        pub comfort_optimised: bool,
        pub muscular_comfort: f64,
        pub peripersonal_comfort: f64,
        pub human_body_pose: Pose,
        pub human_joint_positions: Vec<f64>,
    }
}

ros_interface! {
    /// The motion between two plan steps.
    #[derive(Default)]
    pub struct Transition("fhrc_msgs", "msg", "Transition") {
        pub from_step: u32,
        pub to_step: u32,
        pub from_start: bool,
        pub gripper_moves: u32,
        pub contact_changes: u32,
        pub trajectory: JointTrajectory,
        pub gripper_events: Vec<GripperEvent>,
    }
}

ros_interface! {
    /// A minimal sequence of stable configurations covering a task.
    #[derive(Default)]
    pub struct ManipulationPlan("fhrc_msgs", "msg", "ManipulationPlan") {
        pub header: Header,
        pub task_id: String,
        pub configurations: Vec<Configuration>,
        pub steps: Vec<PlanStep>,
        pub transitions: Vec<Transition>,
        pub regrasp_count: u32,
        pub configuration_changes: u32,
        pub layer_names: Vec<String>,
        pub layer_times: Vec<f64>,
    }
}

ros_interface! {
    /// Progress of a plan request, on `/fhrc/plan_progress`.
    #[derive(Default)]
    pub struct PlanProgress("fhrc_msgs", "msg", "PlanProgress") {
        pub header: Header,
        pub task_id: String,
        pub layer: String,
        pub fraction: f32,
        pub message: String,
    }
}

ros_interface! {
    /// The person applying the operations (thesis chapter 7).
    #[derive(Default)]
    pub struct Person("fhrc_msgs", "msg", "Person") {
        pub height: f64,
        pub mass: f64,
        pub handedness: u8,
        pub standing_area_min: Point,
        pub standing_area_max: Point,
    }
    consts {
        HAND_RIGHT: u8 = 0,
        HAND_LEFT: u8 = 1,
    }
}

ros_interface! {
    /// The person's button press, on `/fhrc/operator`.
    #[derive(Default)]
    pub struct OperatorCommand("fhrc_msgs", "msg", "OperatorCommand") {
        pub header: Header,
        pub task_id: String,
        pub command: u8,
    }
    consts {
        NEXT: u8 = 0,
        REGRASP: u8 = 1,
        ABORT: u8 = 2,
    }
}

ros_interface! {
    /// What the person is asked to do now, on `/fhrc/operator_prompt`.
    #[derive(Default)]
    pub struct OperatorPrompt("fhrc_msgs", "msg", "OperatorPrompt") {
        pub header: Header,
        pub task_id: String,
        pub step: u32,
        pub total_steps: u32,
        pub operation_indices: Vec<u32>,
        pub text: String,
    }
}

/// The ROS package name of fhrc's own interfaces.
pub const PACKAGE: &str = "fhrc_msgs";

ros_interface! {
    /// A fault injected into sim_baxter, on `/fhrc/sim/fault`.
    #[derive(Default)]
    pub struct SimFault("fhrc_msgs", "msg", "SimFault") {
        pub fault: u8,
        pub joint: String,
        pub value: f64,
    }
    consts {
        FAULT_CLEAR: u8 = 0,
        FAULT_DROP_FEEDBACK: u8 = 1,
        FAULT_FREEZE_JOINT: u8 = 2,
        FAULT_TRACKING_OFFSET: u8 = 3,
    }
}
