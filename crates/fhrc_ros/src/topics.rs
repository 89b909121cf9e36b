//! Publishers and subscriptions on absolute topic names, typed by the `fhrc_msgs` mirrors, with
//! the QoS set explicitly (see [`crate::qos`]).
use fhrc_msgs::RosInterface;
use ros2_client::{Message, Node, Publisher, QosProfile, Subscription};
use serde::Serialize;
use serde::de::DeserializeOwned;

use crate::startup::{StartError, entity_error, ros_name};

/// A subscription of `name` (e.g. `/robot/joint_states`) with `qos`.
pub fn subscribe_with<T>(
    node: &mut Node,
    name: &str,
    qos: QosProfile,
) -> Result<Subscription<T>, StartError>
where
    T: RosInterface + Message + DeserializeOwned + 'static,
{
    let topic = node
        .create_topic(&ros_name(name)?, fhrc_msgs::message_type_name::<T>(), &qos)
        .map_err(|e| entity_error(name, e))?;
    node.create_subscription(&topic, None)
        .map_err(|e| entity_error(name, e))
}

/// A publisher on `name` with `qos`.
pub fn advertise_with<T>(
    node: &mut Node,
    name: &str,
    qos: QosProfile,
) -> Result<Publisher<T>, StartError>
where
    T: RosInterface + Message + Serialize,
{
    let topic = node
        .create_topic(&ros_name(name)?, fhrc_msgs::message_type_name::<T>(), &qos)
        .map_err(|e| entity_error(name, e))?;
    node.create_publisher(&topic, None)
        .map_err(|e| entity_error(name, e))
}

/// A subscription with the default topic profile (reliable, volatile, keep-last 10).
pub fn subscribe<T>(node: &mut Node, name: &str) -> Result<Subscription<T>, StartError>
where
    T: RosInterface + Message + DeserializeOwned + 'static,
{
    subscribe_with(node, name, crate::qos::topic())
}

/// A publisher with the default topic profile (reliable, volatile, keep-last 10).
pub fn advertise<T>(node: &mut Node, name: &str) -> Result<Publisher<T>, StartError>
where
    T: RosInterface + Message + Serialize,
{
    advertise_with(node, name, crate::qos::topic())
}
