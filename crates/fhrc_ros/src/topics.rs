//! Publishers and subscriptions on absolute topic names, typed by the `fhrc_msgs` mirrors, with
//! the QoS set explicitly (see [`crate::qos`]), and waits for their matches that do not miss one
//! (see [`until_matched`]).
use std::future::Future;
use std::time::Duration;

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

/// How often [`until_matched`] reads the match state again.
pub const MATCH_RECHECK: Duration = Duration::from_millis(50);

/// Waits for a match with ros2-client's `wait` (`wait_for_subscription`, `wait_for_publisher`,
/// `wait_for_service`), started again every [`MATCH_RECHECK`] until it resolves.
///
/// ros2-client 0.12.1's waits read the node's match table once, then read it again only when a
/// match event of their kind reaches their own event channel. That channel holds 8 events and
/// the Spinner drops the events that do not fit (`Node::status_receiver`,
/// `Spinner::send_status_event`). When many endpoints match at once, as when an action client
/// and a few subscriptions are created together in a graph of ten participants, the channel
/// fills before the waiting task runs, the event the wait needs is dropped and the wait never
/// resolves, although the endpoint is matched. A wait started anew reads the table first, so
/// this one resolves at most [`MATCH_RECHECK`] after the match. Put a timeout around it.
pub async fn until_matched<F, Fut>(mut wait: F)
where
    F: FnMut() -> Fut,
    Fut: Future<Output = ()>,
{
    while tokio::time::timeout(MATCH_RECHECK, wait()).await.is_err() {}
}

/// Waits until `publisher` has matched a subscription (see [`until_matched`]).
pub async fn wait_for_subscription<T: Serialize>(node: &Node, publisher: &Publisher<T>) {
    until_matched(|| publisher.wait_for_subscription(node)).await;
}

/// Waits until `subscription` has matched a publisher (see [`until_matched`]).
pub async fn wait_for_publisher<T: 'static>(node: &Node, subscription: &Subscription<T>) {
    until_matched(|| subscription.wait_for_publisher(node)).await;
}
