//! `geometry_msgs` (ROS 2 Jazzy): the types fhrc uses.
use crate::ros_interface;
use crate::std_msgs::Header;

ros_interface! {
    /// A position, m.
    #[derive(Default, Copy)]
    pub struct Point("geometry_msgs", "msg", "Point") {
        pub x: f64,
        pub y: f64,
        pub z: f64,
    }
}

ros_interface! {
    /// An orientation as a quaternion (x, y, z, w); the default is the identity, as in ROS 2.
    #[derive(Copy)]
    pub struct Quaternion("geometry_msgs", "msg", "Quaternion") {
        pub x: f64,
        pub y: f64,
        pub z: f64,
        pub w: f64,
    }
}

impl Default for Quaternion {
    fn default() -> Self {
        Self {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        }
    }
}

ros_interface! {
    /// A free vector.
    #[derive(Default, Copy)]
    pub struct Vector3("geometry_msgs", "msg", "Vector3") {
        pub x: f64,
        pub y: f64,
        pub z: f64,
    }
}

ros_interface! {
    /// A pose: position and orientation.
    #[derive(Default, Copy)]
    pub struct Pose("geometry_msgs", "msg", "Pose") {
        pub position: Point,
        pub orientation: Quaternion,
    }
}

ros_interface! {
    /// A force (N) and a torque (N m).
    #[derive(Default, Copy)]
    pub struct Wrench("geometry_msgs", "msg", "Wrench") {
        pub force: Vector3,
        pub torque: Vector3,
    }
}

ros_interface! {
    /// Linear (m/s) and angular (rad/s) velocity.
    #[derive(Default, Copy)]
    pub struct Twist("geometry_msgs", "msg", "Twist") {
        pub linear: Vector3,
        pub angular: Vector3,
    }
}

ros_interface! {
    /// A rigid transform.
    #[derive(Default, Copy)]
    pub struct Transform("geometry_msgs", "msg", "Transform") {
        pub translation: Vector3,
        pub rotation: Quaternion,
    }
}

ros_interface! {
    /// The transform of `child_frame_id` in `header.frame_id`.
    #[derive(Default)]
    pub struct TransformStamped("geometry_msgs", "msg", "TransformStamped") {
        pub header: Header,
        pub child_frame_id: String,
        pub transform: Transform,
    }
}
