//! The ROS 2 glue shared by every fhrc node (ros2-client over RustDDS).
//!
//! - [`bag`]: recording and playing rosbag2 (MCAP) bags with the messages' bytes untouched;
//! - [`startup`]: command-line arguments, one Context per node, discovery range, clean shutdown;
//! - [`qos`]: the QoS profiles, set explicitly on both ends;
//! - [`service`]: service servers and clients with timeouts and retries;
//! - [`stability_client`]: `/fhrc/check_stability` for batches of any size;
//! - [`config`]: YAML configuration with `--set key=value` overrides;
//! - [`topics`]: typed publishers and subscriptions on absolute names;
//! - [`execute_client`]: the action `/fhrc/execute_plan`, with feedback;
//! - [`plan_picture`]: a plan drawn on its board (SVG);
//! - [`names`]: the topic, service and action names of the ROS graph;
//! - [`tf`]: the tf2 frames of a plan (`/tf_static`, `/tf`);
//! - [`convert`]: `fhrc_msgs` <-> `fhrc_core` conversions, with errors that name the field.

pub mod bag;
pub mod config;
pub mod convert;
pub mod execute_client;
pub mod names;
pub mod plan_picture;
pub mod qos;
pub mod service;
pub mod stability_client;
pub mod startup;
pub mod tf;
pub mod topics;

pub use startup::{NodeArgs, RosNode, StartError};
