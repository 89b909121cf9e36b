//! Recording and playing rosbag2 bags (storage in `fhrc_bag`) over ROS, with the messages'
//! serialized bytes untouched, as `ros2 bag record` / `ros2 bag play` do with their generic
//! subscriptions and publishers.
//!
//! ros2-client has no generic (type-erased) endpoints, but its serde/CDR path can carry raw
//! bytes: [`RawCdr`] serializes its body as a fixed-length tuple of `u8` (no length prefix, no
//! padding), and [`RawCdrSeed`] reads every remaining byte of a sample. Only the DDS type name
//! must be right, and that comes from the bag (play) or from the topic table (record).
use std::future::Future;
use std::path::Path;
use std::time::Duration;

use fhrc_bag::{BagError, BagReader, BagSummary, BagWriter, schedule, schema};
use futures::StreamExt;
use ros2_client::qos::{Durability, History, WhenFull};
use ros2_client::{MessageTypeName, Node, Publisher, QosProfile, Subscription};
use serde::de::{DeserializeSeed, SeqAccess, Visitor};
use serde::ser::SerializeTuple;
use serde::{Deserializer, Serialize, Serializer};

use crate::startup::{StartError, entity_error, ros_name};
use crate::{RosNode, names};

/// CDR encapsulation header, little-endian (`CDR_LE`, options 0).
const CDR_LE: [u8; 4] = [0x00, 0x01, 0x00, 0x00];
/// CDR encapsulation header, big-endian (`CDR_BE`).
const CDR_BE: [u8; 4] = [0x00, 0x00, 0x00, 0x00];

/// A serialized message as on the wire: 4-byte encapsulation header + CDR body.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RawCdr(pub Vec<u8>);

impl RawCdr {
    /// Whether the payload is little-endian CDR, the only encoding ros2-client publishes
    /// (it writes its own `CDR_LE` header before the body).
    pub fn is_little_endian(&self) -> bool {
        self.0.len() >= 4 && self.0[..2] == CDR_LE[..2]
    }
}

impl Serialize for RawCdr {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let body = self.0.get(4..).unwrap_or_default();
        let mut tuple = serializer.serialize_tuple(body.len())?;
        for byte in body {
            tuple.serialize_element(byte)?;
        }
        tuple.end()
    }
}

/// Reads a whole sample as [`RawCdr`] (see the module doc).
#[derive(Debug, Clone, Copy)]
pub struct RawCdrSeed;

impl<'de> DeserializeSeed<'de> for RawCdrSeed {
    type Value = RawCdr;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<RawCdr, D::Error> {
        // RustDDS picks the CDR deserializer by the sample's encapsulation; its byte order is
        // only visible in the deserializer's type.
        let header = if std::any::type_name::<D>().contains("BigEndian") {
            CDR_BE
        } else {
            CDR_LE
        };
        deserializer.deserialize_tuple(usize::MAX, RawVisitor(header))
    }
}

struct RawVisitor([u8; 4]);

impl<'de> Visitor<'de> for RawVisitor {
    type Value = RawCdr;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a serialized message")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<RawCdr, A::Error> {
        let mut data = self.0.to_vec();
        // The end of the sample ends the tuple: the error of reading past it is expected.
        while let Ok(Some(byte)) = seq.next_element::<u8>() {
            data.push(byte);
        }
        Ok(RawCdr(data))
    }
}

/// Why recording or playing failed.
#[derive(Debug, thiserror::Error)]
pub enum BagToolError {
    /// The bag could not be read or written.
    #[error(transparent)]
    Bag(#[from] BagError),
    /// A ROS entity could not be created.
    #[error(transparent)]
    Start(#[from] StartError),
    /// The topic's type is not known: give it as `topic:pkg/msg/Type`.
    #[error("the type of {0} is not known: give it as {0}:pkg/msg/Type")]
    UnknownType(String),
    /// A type name is not `pkg/msg/Name`.
    #[error("{0:?} is not a message type name (pkg/msg/Name)")]
    BadTypeName(String),
    /// The playback rate is not positive and finite.
    #[error("the rate must be positive and finite, not {0}")]
    BadRate(f64),
}

/// The topics of the ROS graph (ARCHITECTURE.md §2) and of the robot, with their message types.
pub const KNOWN_TOPICS: &[(&str, &str)] = &[
    (names::TASK, "fhrc_msgs/msg/ForcefulTask"),
    (names::TASK_STATUS, "fhrc_msgs/msg/TaskStatus"),
    (names::TASKS, "fhrc_msgs/msg/ModelledTask"),
    (names::MARKERS, "visualization_msgs/msg/MarkerArray"),
    (names::TF, "tf2_msgs/msg/TFMessage"),
    (names::TF_STATIC, "tf2_msgs/msg/TFMessage"),
    (names::ROBOT_DESCRIPTION, "std_msgs/msg/String"),
    (names::PLAN_PROGRESS, "fhrc_msgs/msg/PlanProgress"),
    (names::OPERATOR, "fhrc_msgs/msg/OperatorCommand"),
    ("/fhrc/operator_prompt", "fhrc_msgs/msg/OperatorPrompt"),
    ("/fhrc/stop", "std_msgs/msg/Bool"),
    ("/fhrc/sim/fault", "fhrc_msgs/msg/SimFault"),
    ("/robot/joint_states", "sensor_msgs/msg/JointState"),
    ("/robot/state", "baxter_core_msgs/msg/AssemblyState"),
    ("/robot/set_super_enable", "std_msgs/msg/Bool"),
    ("/robot/xdisplay", "sensor_msgs/msg/Image"),
    (
        "/robot/limb/left/joint_command",
        "baxter_core_msgs/msg/JointCommand",
    ),
    (
        "/robot/limb/right/joint_command",
        "baxter_core_msgs/msg/JointCommand",
    ),
    (
        "/robot/limb/left/endpoint_state",
        "baxter_core_msgs/msg/EndpointState",
    ),
    (
        "/robot/limb/right/endpoint_state",
        "baxter_core_msgs/msg/EndpointState",
    ),
    (
        "/robot/end_effector/left_gripper/command",
        "baxter_core_msgs/msg/EndEffectorCommand",
    ),
    (
        "/robot/end_effector/right_gripper/command",
        "baxter_core_msgs/msg/EndEffectorCommand",
    ),
    (
        "/robot/end_effector/left_gripper/state",
        "baxter_core_msgs/msg/EndEffectorState",
    ),
    (
        "/robot/end_effector/right_gripper/state",
        "baxter_core_msgs/msg/EndEffectorState",
    ),
];

/// The message type of a topic of [`KNOWN_TOPICS`].
pub fn known_topic_type(topic: &str) -> Option<&'static str> {
    KNOWN_TOPICS
        .iter()
        .find(|(name, _)| *name == topic)
        .map(|(_, type_name)| *type_name)
}

/// A topic to record: `topic` or `topic:pkg/msg/Type`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TopicSpec {
    /// The absolute topic name.
    pub name: String,
    /// Its type, `pkg/msg/Name`.
    pub type_name: String,
}

impl TopicSpec {
    /// Parses `topic` (type from [`known_topic_type`]) or `topic:pkg/msg/Type`.
    pub fn parse(text: &str) -> Result<Self, BagToolError> {
        let (name, type_name) = match text.split_once(':') {
            Some((name, type_name)) => (name, type_name.to_string()),
            None => (
                text,
                known_topic_type(text)
                    .ok_or_else(|| BagToolError::UnknownType(text.to_string()))?
                    .to_string(),
            ),
        };
        message_type_name(&type_name)?;
        Ok(Self {
            name: name.to_string(),
            type_name,
        })
    }
}

/// `pkg/msg/Name` -> ros2-client's type name (DDS `pkg::msg::dds_::Name_`).
pub fn message_type_name(type_name: &str) -> Result<MessageTypeName, BagToolError> {
    match type_name.split('/').collect::<Vec<_>>().as_slice() {
        [package, "msg", name] if !package.is_empty() && !name.is_empty() => {
            Ok(MessageTypeName::new(package, name))
        }
        _ => Err(BagToolError::BadTypeName(type_name.to_string())),
    }
}

/// The QoS fhrc's publishers offer on `topic` (what a bag records as `offered_qos_profiles`).
pub fn offered_qos(topic: &str) -> fhrc_bag::QosProfile {
    match topic {
        names::TF_STATIC | names::ROBOT_DESCRIPTION => fhrc_bag::QosProfile::reliable(1, true),
        _ => fhrc_bag::QosProfile::reliable(10, topic == names::TASKS),
    }
}

/// The playback profile of a topic, rosbag2's rule: the recorded profile when every recorded
/// publisher offered the same reliability and durability (history reset to keep-last 10), else
/// (or with none recorded) reliable, volatile, keep-last 10.
pub fn playback_qos(recorded: &[fhrc_bag::QosProfile]) -> QosProfile {
    let reliable = recorded.iter().all(fhrc_bag::QosProfile::is_reliable);
    let latched = !recorded.is_empty()
        && recorded
            .iter()
            .all(fhrc_bag::QosProfile::is_transient_local);
    let durability = if latched {
        Durability::TransientLocal
    } else {
        Durability::Volatile
    };
    let profile = QosProfile::publisher_default()
        .durability(durability)
        .history(History::KeepLast { depth: 10 });
    if reliable {
        profile.reliability_reliable(WhenFull::Wait(Duration::from_millis(100)))
    } else {
        profile.reliability_best_effort()
    }
}

/// The recorder's subscription profile: reliable (matches reliable publishers), volatile
/// (matches volatile and transient-local ones), a deep history so bursts are not dropped.
fn record_qos() -> QosProfile {
    QosProfile::publisher_default()
        .reliability_reliable(WhenFull::Wait(Duration::from_millis(100)))
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 1000 })
}

fn raw_subscription(
    node: &mut Node,
    spec: &TopicSpec,
) -> Result<Subscription<RawCdr>, BagToolError> {
    let qos = record_qos();
    let topic = node
        .create_topic(
            &ros_name(&spec.name)?,
            message_type_name(&spec.type_name)?,
            &qos,
        )
        .map_err(|e| entity_error(&spec.name, e))?;
    Ok(node
        .create_subscription(&topic, None)
        .map_err(|e| entity_error(&spec.name, e))?)
}

fn raw_publisher(
    node: &mut Node,
    name: &str,
    type_name: &str,
    qos: &QosProfile,
) -> Result<Publisher<RawCdr>, BagToolError> {
    let topic = node
        .create_topic(&ros_name(name)?, message_type_name(type_name)?, qos)
        .map_err(|e| entity_error(name, e))?;
    Ok(node
        .create_publisher(&topic, None)
        .map_err(|e| entity_error(name, e))?)
}

fn now_nanos() -> u64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap_or_default()
        .as_nanos() as u64
}

/// Records `topics` into the new bag `dir` until `stop` resolves or `duration` has passed. Each
/// message is stored with its receive time as log time and its source time as publish time.
pub async fn record(
    ros: &mut RosNode,
    topics: &[TopicSpec],
    dir: &Path,
    duration: Option<Duration>,
    stop: impl Future<Output = ()>,
) -> Result<BagSummary, BagToolError> {
    let mut writer = BagWriter::create(dir)?;
    let mut subscriptions = Vec::new();
    for spec in topics {
        if !schema::is_known_message(&spec.type_name) {
            tracing::warn!(
                "{}: {} is not mirrored by fhrc_msgs: its schema is stored as unknown",
                spec.name,
                spec.type_name
            );
        }
        writer.add_topic(&spec.name, &spec.type_name, &[offered_qos(&spec.name)])?;
        subscriptions.push(raw_subscription(&mut ros.node, spec)?);
    }
    let streams = subscriptions
        .iter()
        .zip(topics)
        .map(|(subscription, spec)| {
            subscription
                .async_stream_seed(RawCdrSeed)
                .map(move |sample| (spec.name.as_str(), sample))
                .boxed()
        });
    let mut merged = futures::stream::select_all(streams);
    let deadline = async {
        match duration {
            Some(duration) => tokio::time::sleep(duration).await,
            None => std::future::pending().await,
        }
    };
    tokio::pin!(stop, deadline);
    loop {
        tokio::select! {
            () = &mut stop => break,
            () = &mut deadline => break,
            Some((topic, sample)) = merged.next() => match sample {
                Ok((raw, info)) => {
                    let log_time = info
                        .received_timestamp()
                        .map_or_else(now_nanos, |t| t.to_nanos().max(0) as u64);
                    let publish_time = info
                        .source_timestamp()
                        .map_or(log_time, |t| t.to_nanos().max(0) as u64);
                    writer.write(topic, log_time, publish_time, &raw.0)?;
                }
                Err(e) => tracing::warn!("{topic}: unreadable sample skipped: {e:?}"),
            },
        }
    }
    drop(merged);
    drop(subscriptions);
    Ok(writer.finish()?)
}

/// How to play a bag.
#[derive(Debug, Clone)]
pub struct PlayOptions {
    /// Playback rate (`ros2 bag play -r`).
    pub rate: f64,
    /// Play again from the start when done.
    pub loop_playback: bool,
    /// Before the first message, wait up to this long for every topic to have a subscriber
    /// (then a short grace, so the first sample is not lost to a half-done match).
    pub wait_for_subscribers: Duration,
    /// After the last message, keep the publishers this long so reliable samples are delivered.
    pub linger: Duration,
}

impl Default for PlayOptions {
    fn default() -> Self {
        Self {
            rate: 1.0,
            loop_playback: false,
            wait_for_subscribers: Duration::ZERO,
            linger: Duration::from_millis(500),
        }
    }
}

/// Grace after the match before the first sample (see notes/ros2-client.md, first-sample loss).
const MATCH_GRACE: Duration = Duration::from_millis(300);

/// Plays the bag at `path` with `ros2 bag play` timing: each message `(log_time - first) / rate`
/// after the start, in log-time order, on a publisher with the recorded QoS. Returns the number
/// of messages published; stops early when `stop` resolves.
pub async fn play(
    ros: &mut RosNode,
    path: &Path,
    options: &PlayOptions,
    stop: impl Future<Output = ()>,
) -> Result<u64, BagToolError> {
    if !schedule::valid_rate(options.rate) {
        return Err(BagToolError::BadRate(options.rate));
    }
    let reader = BagReader::open(path)?;
    let messages = reader.messages()?;
    let mut publishers = std::collections::BTreeMap::new();
    for topic in reader.topics()? {
        let qos = playback_qos(&topic.offered_qos_profiles);
        let publisher = raw_publisher(&mut ros.node, &topic.name, &topic.type_name, &qos)?;
        publishers.insert(topic.name.clone(), publisher);
    }
    tokio::pin!(stop);
    wait_for_subscribers(ros, &publishers, options.wait_for_subscribers).await;
    let log_times: Vec<u64> = messages.iter().map(|m| m.log_time).collect();
    let offsets = schedule::publish_offsets(&log_times, options.rate);
    let mut published = 0;
    let mut stopped = false;
    'playback: loop {
        let start = tokio::time::Instant::now();
        for (message, offset) in messages.iter().zip(&offsets) {
            tokio::select! {
                () = &mut stop => {
                    stopped = true;
                    break 'playback;
                }
                () = tokio::time::sleep_until(start + *offset) => {}
            }
            let raw = RawCdr(message.data.clone());
            if !raw.is_little_endian() {
                tracing::warn!(
                    "{}: a big-endian sample cannot be replayed: skipped",
                    message.topic
                );
                continue;
            }
            if let Some(publisher) = publishers.get(&message.topic) {
                match publisher.async_publish(raw).await {
                    Ok(()) => published += 1,
                    Err(e) => tracing::warn!("{}: publish failed: {e:?}", message.topic),
                }
            }
        }
        if !options.loop_playback || messages.is_empty() {
            break;
        }
    }
    if !stopped {
        tokio::select! {
            () = &mut stop => {}
            () = tokio::time::sleep(options.linger) => {}
        }
    }
    drop(publishers);
    Ok(published)
}

async fn wait_for_subscribers(
    ros: &RosNode,
    publishers: &std::collections::BTreeMap<String, Publisher<RawCdr>>,
    limit: Duration,
) {
    if limit.is_zero() {
        return;
    }
    let all = async {
        for publisher in publishers.values() {
            crate::topics::wait_for_subscription(&ros.node, publisher).await;
        }
    };
    match tokio::time::timeout(limit, all).await {
        Ok(()) => tokio::time::sleep(MATCH_GRACE).await,
        Err(_) => {
            tracing::warn!("not every topic has a subscriber after {limit:?}: playing anyway")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use byteorder::LittleEndian;

    #[test]
    fn raw_bytes_pass_through_the_cdr_serializer_untouched() {
        let raw = RawCdr(vec![0, 1, 0, 0, 7, 0, 0, 0, 3, 0, 0, 0, b'a', b'b', 0]);
        let body = cdr_encoding::to_vec::<RawCdr, LittleEndian>(&raw).unwrap();
        assert_eq!(body, raw.0[4..]);
    }

    #[test]
    fn raw_seed_reads_every_byte_of_a_sample() {
        let body = [5u8, 0, 0, 0, 1, 2, 3, 4, 9];
        let mut deserializer = cdr_encoding::CdrDeserializer::<LittleEndian>::new(&body);
        let raw = RawCdrSeed.deserialize(&mut deserializer).unwrap();
        assert_eq!(raw.0[..4], CDR_LE);
        assert_eq!(raw.0[4..], body);
    }

    #[test]
    fn topics_take_known_types_or_explicit_ones() {
        let known = TopicSpec::parse("/fhrc/task").unwrap();
        assert_eq!(known.type_name, "fhrc_msgs/msg/ForcefulTask");
        let explicit = TopicSpec::parse("/chatter:std_msgs/msg/Bool").unwrap();
        assert_eq!(explicit.name, "/chatter");
        assert!(matches!(
            TopicSpec::parse("/unknown"),
            Err(BagToolError::UnknownType(_))
        ));
        assert!(matches!(
            TopicSpec::parse("/x:not-a-type"),
            Err(BagToolError::BadTypeName(_))
        ));
    }

    #[test]
    fn playback_reoffers_transient_local_only_when_every_publisher_offered_it() {
        let latched = fhrc_bag::QosProfile::reliable(1, true);
        let volatile = fhrc_bag::QosProfile::reliable(1, false);
        let both_latched = playback_qos(&[latched.clone(), latched.clone()]);
        assert_eq!(both_latched.durability, Durability::TransientLocal);
        assert_eq!(both_latched.history, History::KeepLast { depth: 10 });
        let mixed = playback_qos(&[latched, volatile]);
        assert_eq!(mixed.durability, Durability::Volatile);
        let none = playback_qos(&[]);
        assert_eq!(none.durability, Durability::Volatile);
        assert!(matches!(
            none.reliability,
            ros2_client::qos::Reliability::Reliable { .. }
        ));
    }

    #[test]
    fn every_known_topic_type_has_a_definition() {
        for topic in [
            names::TASK,
            names::TASKS,
            names::OPERATOR,
            names::TF,
            names::TF_STATIC,
            names::ROBOT_DESCRIPTION,
            "/robot/joint_states",
        ] {
            let type_name = known_topic_type(topic).unwrap();
            assert!(schema::is_known_message(type_name), "{type_name}");
        }
    }
}
