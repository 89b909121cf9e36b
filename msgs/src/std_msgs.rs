//! `std_msgs` (ROS 2 Jazzy): the types fhrc uses.
use crate::builtin_interfaces::Time;
use crate::ros_interface;

ros_interface! {
    /// Standard metadata: a time stamp and a frame.
    #[derive(Default)]
    pub struct Header("std_msgs", "msg", "Header") {
        pub stamp: Time,
        pub frame_id: String,
    }
}

ros_interface! {
    /// A colour with alpha, each in 0..1.
    #[derive(Default, Copy)]
    pub struct ColorRGBA("std_msgs", "msg", "ColorRGBA") {
        pub r: f32,
        pub g: f32,
        pub b: f32,
        pub a: f32,
    }
}

impl Header {
    /// A header stamped now in `frame_id`.
    pub fn now(frame_id: &str) -> Self {
        Self {
            stamp: Time::now(),
            frame_id: frame_id.to_string(),
        }
    }
}

ros_interface! {
    /// A boolean (Baxter's `/robot/set_super_enable`).
    #[derive(Default, Copy)]
    pub struct Bool("std_msgs", "msg", "Bool") {
        pub data: bool,
    }
}

ros_interface! {
    /// A string: `std_msgs/msg/String` (`/robot_description`, the URDF text that
    /// robot_state_publisher publishes). Named `StringMsg` so that it does not shadow Rust's
    /// `String`.
    #[derive(Default)]
    pub struct StringMsg("std_msgs", "msg", "String") {
        pub data: String,
    }
}
