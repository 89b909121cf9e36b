//! `trajectory_msgs` (ROS 2 Jazzy).
use crate::builtin_interfaces::Duration;
use crate::ros_interface;
use crate::std_msgs::Header;

ros_interface! {
    /// One point of a joint trajectory.
    #[derive(Default)]
    pub struct JointTrajectoryPoint("trajectory_msgs", "msg", "JointTrajectoryPoint") {
        pub positions: Vec<f64>,
        pub velocities: Vec<f64>,
        pub accelerations: Vec<f64>,
        pub effort: Vec<f64>,
        pub time_from_start: Duration,
    }
}

ros_interface! {
    /// A joint trajectory.
    #[derive(Default)]
    pub struct JointTrajectory("trajectory_msgs", "msg", "JointTrajectory") {
        pub header: Header,
        pub joint_names: Vec<String>,
        pub points: Vec<JointTrajectoryPoint>,
    }
}
