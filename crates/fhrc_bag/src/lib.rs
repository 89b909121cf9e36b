//! rosbag2 bags in MCAP, compatible with `ros2 bag` (Jazzy): a bag is a directory with
//! `metadata.yaml` (version 9) and one `.mcap` file with profile `ros2`, one `ros2msg` schema per
//! type (the definition with its dependencies, built from the `fhrc_msgs` reflection), one `cdr`
//! channel per topic carrying `offered_qos_profiles`, and the messages' raw CDR with log time =
//! receive time and publish time = send time, in nanoseconds.
//!
//! - [`writer`]: [`BagWriter`], creates a bag;
//! - [`reader`]: [`BagReader`], reads rosbag2 MCAP bags (ours, rosbag2's, rosbags');
//! - [`metadata`]: `metadata.yaml` and QoS profiles;
//! - [`schema`]: `ros2msg` definitions of the mirrored types;
//! - [`schedule`]: the timing of `ros2 bag play`.
//!
//! No DDS here: recording and playing over ROS live in `fhrc_ros::bag`.

pub mod error;
pub mod metadata;
pub mod reader;
pub mod schedule;
pub mod schema;
pub mod writer;

pub use error::BagError;
pub use metadata::QosProfile;
pub use reader::{BagMessage, BagReader, TopicInfo};
pub use writer::{BagSummary, BagWriter};
