//! `tf2_msgs` (ROS 2 Jazzy): the `/tf` message.
use crate::geometry_msgs::TransformStamped;
use crate::ros_interface;

ros_interface! {
    /// A batch of transforms, on `/tf` and `/tf_static`.
    #[derive(Default)]
    pub struct TFMessage("tf2_msgs", "msg", "TFMessage") {
        pub transforms: Vec<TransformStamped>,
    }
}
