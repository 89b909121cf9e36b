//! `baxter_core_msgs`: the robot's own messages, as relayed to ROS 2 by `ros1_bridge` with the
//! ROS 2 port of the package (definitions BSD-licensed by Rethink Robotics).
use crate::builtin_interfaces::Time;
use crate::geometry_msgs::{Pose, Twist, Wrench};
use crate::ros_interface;
use crate::std_msgs::Header;

ros_interface! {
    /// A command for one limb, on `/robot/limb/<side>/joint_command`.
    #[derive(Default)]
    pub struct JointCommand("baxter_core_msgs", "msg", "JointCommand") {
        pub mode: i32,
        pub command: Vec<f64>,
        pub names: Vec<String>,
    }
    consts {
        POSITION_MODE: i32 = 1,
        VELOCITY_MODE: i32 = 2,
        TORQUE_MODE: i32 = 3,
        RAW_POSITION_MODE: i32 = 4,
    }
}

ros_interface! {
    /// A gripper command, on `/robot/end_effector/<side>_gripper/command`.
    #[derive(Default)]
    pub struct EndEffectorCommand("baxter_core_msgs", "msg", "EndEffectorCommand") {
        pub id: u32,
        pub command: String,
        pub args: String,
        pub sender: String,
        pub sequence: u32,
    }
    consts {
        CMD_NO_OP: &'static str = "no_op",
        CMD_SET: &'static str = "set",
        CMD_CONFIGURE: &'static str = "configure",
        CMD_REBOOT: &'static str = "reboot",
        CMD_RESET: &'static str = "reset",
        CMD_CALIBRATE: &'static str = "calibrate",
        CMD_CLEAR_CALIBRATION: &'static str = "clear_calibration",
        CMD_PREPARE_TO_GRIP: &'static str = "prepare_to_grip",
        CMD_GRIP: &'static str = "grip",
        CMD_RELEASE: &'static str = "release",
        CMD_GO: &'static str = "go",
        CMD_STOP: &'static str = "stop",
    }
}

ros_interface! {
    /// A gripper's state, on `/robot/end_effector/<side>_gripper/state`.
    #[derive(Default)]
    pub struct EndEffectorState("baxter_core_msgs", "msg", "EndEffectorState") {
        pub timestamp: Time,
        pub id: u32,
        pub enabled: u8,
        pub calibrated: u8,
        pub ready: u8,
        pub moving: u8,
        pub gripping: u8,
        pub missed: u8,
        pub error: u8,
        pub reverse: u8,
        pub position: f32,
        pub force: f32,
        pub state: String,
        pub command: String,
        pub command_sender: String,
        pub command_sequence: u32,
    }
    consts {
        STATE_FALSE: u8 = 0,
        STATE_TRUE: u8 = 1,
        STATE_UNKNOWN: u8 = 2,
        POSITION_CLOSED: f32 = 0.0,
        POSITION_OPEN: f32 = 100.0,
        FORCE_MIN: f32 = 0.0,
        FORCE_MAX: f32 = 100.0,
    }
}

ros_interface! {
    /// The pose, twist and wrench of an end point, on `/robot/limb/<side>/endpoint_state`.
    #[derive(Default)]
    pub struct EndpointState("baxter_core_msgs", "msg", "EndpointState") {
        pub header: Header,
        pub pose: Pose,
        pub twist: Twist,
        pub wrench: Wrench,
    }
}

ros_interface! {
    /// The robot's enable and e-stop state, on `/robot/state`.
    #[derive(Default)]
    pub struct AssemblyState("baxter_core_msgs", "msg", "AssemblyState") {
        pub ready: bool,
        pub enabled: bool,
        pub stopped: bool,
        pub error: bool,
        pub estop_button: u8,
        pub estop_source: u8,
    }
    consts {
        ESTOP_BUTTON_UNPRESSED: u8 = 0,
        ESTOP_BUTTON_PRESSED: u8 = 1,
        ESTOP_BUTTON_UNKNOWN: u8 = 2,
        ESTOP_BUTTON_RELEASED: u8 = 3,
        ESTOP_SOURCE_NONE: u8 = 0,
        ESTOP_SOURCE_USER: u8 = 1,
        ESTOP_SOURCE_UNKNOWN: u8 = 2,
        ESTOP_SOURCE_FAULT: u8 = 3,
        ESTOP_SOURCE_BRAIN: u8 = 4,
    }
}
