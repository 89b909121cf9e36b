//! `sensor_msgs` (ROS 2 Jazzy): the types fhrc uses.
use crate::ros_interface;
use crate::std_msgs::Header;

ros_interface! {
    /// The state of a set of joints (Baxter publishes it on `/robot/joint_states`).
    #[derive(Default)]
    pub struct JointState("sensor_msgs", "msg", "JointState") {
        pub header: Header,
        pub name: Vec<String>,
        pub position: Vec<f64>,
        pub velocity: Vec<f64>,
        pub effort: Vec<f64>,
    }
}

ros_interface! {
    /// An uncompressed image (Baxter's head screen takes 1024x600 `bgr8` on `/robot/xdisplay`).
    #[derive(Default)]
    pub struct Image("sensor_msgs", "msg", "Image") {
        pub header: Header,
        pub height: u32,
        pub width: u32,
        pub encoding: String,
        pub is_bigendian: u8,
        pub step: u32,
        pub data: Vec<u8>,
    }
}

ros_interface! {
    /// A compressed image (used inside `visualization_msgs/Marker`).
    #[derive(Default)]
    pub struct CompressedImage("sensor_msgs", "msg", "CompressedImage") {
        pub header: Header,
        pub format: String,
        pub data: Vec<u8>,
    }
}
