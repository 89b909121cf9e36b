//! `metadata.yaml` (rosbag2 `bagfile_information`, version 9 as Jazzy writes it) and the QoS
//! profiles a bag stores per topic.
use std::collections::BTreeMap;

use serde::{Deserialize, Deserializer, Serialize};

/// The metadata version this crate writes (ROS 2 Jazzy). Reading accepts 4..=9.
pub const METADATA_VERSION: u32 = 9;

/// The whole `metadata.yaml` file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MetadataFile {
    /// The only top-level key.
    pub rosbag2_bagfile_information: BagInfo,
}

/// rosbag2's `BagMetadata`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BagInfo {
    /// Metadata format version.
    pub version: u32,
    /// `mcap` or `sqlite3`.
    pub storage_identifier: String,
    /// Last message time minus first message time.
    pub duration: Nanoseconds,
    /// Time of the first message.
    pub starting_time: NanosecondsSinceEpoch,
    /// Messages in the bag.
    pub message_count: u64,
    /// Each topic with its message count.
    #[serde(default)]
    pub topics_with_message_count: Vec<TopicWithCount>,
    /// `""` or `zstd`.
    #[serde(default)]
    pub compression_format: String,
    /// `""`, `FILE` or `MESSAGE`.
    #[serde(default)]
    pub compression_mode: String,
    /// The storage files, relative to the bag directory.
    #[serde(default)]
    pub relative_file_paths: Vec<String>,
    /// Per-file statistics (version 5+).
    #[serde(default)]
    pub files: Vec<FileInfo>,
    /// Free key/value pairs (version 6+).
    #[serde(default)]
    pub custom_data: Option<BTreeMap<String, String>>,
    /// The ROS distribution that wrote the bag (version 8+).
    #[serde(default)]
    pub ros_distro: String,
}

/// A duration in nanoseconds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Nanoseconds {
    /// Nanoseconds.
    pub nanoseconds: u64,
}

/// A time in nanoseconds since the epoch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct NanosecondsSinceEpoch {
    /// Nanoseconds since the epoch.
    pub nanoseconds_since_epoch: u64,
}

/// One entry of `topics_with_message_count`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TopicWithCount {
    /// The topic.
    pub topic_metadata: TopicMetadata,
    /// Its messages.
    pub message_count: u64,
}

/// rosbag2's `TopicMetadata`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TopicMetadata {
    /// Topic name, e.g. `/fhrc/task`.
    pub name: String,
    /// Type, `pkg/msg/Name`.
    #[serde(rename = "type")]
    pub type_name: String,
    /// Always `cdr` here.
    pub serialization_format: String,
    /// The publishers' QoS: a YAML list (version 9) or a YAML string holding it (versions 4..8).
    #[serde(default, deserialize_with = "qos_list_or_string")]
    pub offered_qos_profiles: Vec<QosProfile>,
    /// `RIHS01_<sha256>` (version 7+); empty when unknown.
    #[serde(default)]
    pub type_description_hash: String,
}

/// One storage file's statistics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FileInfo {
    /// Relative path.
    pub path: String,
    /// First message time.
    pub starting_time: NanosecondsSinceEpoch,
    /// Duration of its messages.
    pub duration: Nanoseconds,
    /// Its messages.
    pub message_count: u64,
}

/// A QoS profile as rosbag2 stores it (version 9 string enums; older integer enums are read too).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct QosProfile {
    /// `keep_last`, `keep_all`, `system_default` or `unknown`.
    #[serde(deserialize_with = "history_name")]
    pub history: String,
    /// History depth.
    pub depth: u64,
    /// `reliable`, `best_effort`, ...
    #[serde(deserialize_with = "reliability_name")]
    pub reliability: String,
    /// `volatile`, `transient_local`, ...
    #[serde(deserialize_with = "durability_name")]
    pub durability: String,
    /// Deadline period.
    pub deadline: RosDuration,
    /// Sample lifespan.
    pub lifespan: RosDuration,
    /// `automatic`, `manual_by_topic`, ...
    #[serde(deserialize_with = "liveliness_name")]
    pub liveliness: String,
    /// Liveliness lease.
    pub liveliness_lease_duration: RosDuration,
    /// Whether the name skips the `rt/` prefix.
    pub avoid_ros_namespace_conventions: bool,
}

/// A QoS duration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct RosDuration {
    /// Seconds.
    pub sec: i64,
    /// Nanoseconds.
    pub nsec: u64,
}

impl RosDuration {
    /// rosbag2's "infinite" (`RMW_DURATION_INFINITE`).
    pub const INFINITE: Self = Self {
        sec: 9_223_372_036,
        nsec: 854_775_807,
    };
}

impl QosProfile {
    /// A reliable keep-last publisher profile, `transient_local` when `latched`, else volatile.
    pub fn reliable(depth: u64, latched: bool) -> Self {
        Self {
            history: "keep_last".into(),
            depth,
            reliability: "reliable".into(),
            durability: if latched {
                "transient_local"
            } else {
                "volatile"
            }
            .into(),
            deadline: RosDuration::INFINITE,
            lifespan: RosDuration::INFINITE,
            liveliness: "automatic".into(),
            liveliness_lease_duration: RosDuration::INFINITE,
            avoid_ros_namespace_conventions: false,
        }
    }

    /// Whether the profile is reliable.
    pub fn is_reliable(&self) -> bool {
        self.reliability == "reliable"
    }

    /// Whether the profile is transient-local (latched).
    pub fn is_transient_local(&self) -> bool {
        self.durability == "transient_local"
    }
}

/// The profiles as the YAML text that MCAP channel metadata `offered_qos_profiles` holds.
pub fn qos_profiles_yaml(profiles: &[QosProfile]) -> String {
    serde_norway::to_string(profiles).unwrap_or_default()
}

/// Parses `offered_qos_profiles` YAML text (channel metadata, or a version 4..8 metadata.yaml).
pub fn parse_qos_profiles(text: &str) -> Result<Vec<QosProfile>, serde_norway::Error> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    serde_norway::from_str::<Option<Vec<QosProfile>>>(text).map(Option::unwrap_or_default)
}

fn qos_list_or_string<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<QosProfile>, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum ListOrString {
        List(Vec<QosProfile>),
        Text(String),
    }
    match Option::<ListOrString>::deserialize(d)? {
        None => Ok(Vec::new()),
        Some(ListOrString::List(list)) => Ok(list),
        Some(ListOrString::Text(text)) => {
            parse_qos_profiles(&text).map_err(serde::de::Error::custom)
        }
    }
}

/// Reads an enum written as a name (version 9) or as rmw's integer (versions 4..8).
fn enum_name<'de, D: Deserializer<'de>>(d: D, names: &[&str]) -> Result<String, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum NameOrNumber {
        Name(String),
        Number(u64),
    }
    Ok(match NameOrNumber::deserialize(d)? {
        NameOrNumber::Name(name) => name,
        NameOrNumber::Number(n) => names
            .get(n as usize)
            .copied()
            .unwrap_or("unknown")
            .to_string(),
    })
}

fn history_name<'de, D: Deserializer<'de>>(d: D) -> Result<String, D::Error> {
    enum_name(d, &["system_default", "keep_last", "keep_all", "unknown"])
}

fn reliability_name<'de, D: Deserializer<'de>>(d: D) -> Result<String, D::Error> {
    enum_name(
        d,
        &[
            "system_default",
            "reliable",
            "best_effort",
            "unknown",
            "best_available",
        ],
    )
}

fn durability_name<'de, D: Deserializer<'de>>(d: D) -> Result<String, D::Error> {
    enum_name(
        d,
        &[
            "system_default",
            "transient_local",
            "volatile",
            "unknown",
            "best_available",
        ],
    )
}

fn liveliness_name<'de, D: Deserializer<'de>>(d: D) -> Result<String, D::Error> {
    enum_name(
        d,
        &[
            "system_default",
            "automatic",
            "manual_by_node",
            "manual_by_topic",
            "unknown",
            "best_available",
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn qos_profiles_round_trip_through_yaml() {
        let profiles = vec![QosProfile::reliable(10, true)];
        let text = qos_profiles_yaml(&profiles);
        assert!(text.contains("durability: transient_local"), "{text}");
        assert_eq!(parse_qos_profiles(&text).unwrap(), profiles);
    }

    #[test]
    fn version_8_integer_enums_are_read_as_names() {
        let text = "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n  deadline:\n    sec: 9223372036\n    nsec: 854775807\n  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n  liveliness: 1\n  liveliness_lease_duration:\n    sec: 9223372036\n    nsec: 854775807\n  avoid_ros_namespace_conventions: false\n";
        let profiles = parse_qos_profiles(text).unwrap();
        assert_eq!(profiles[0].history, "unknown");
        assert!(profiles[0].is_reliable());
        assert_eq!(profiles[0].durability, "volatile");
        assert_eq!(profiles[0].liveliness, "automatic");
    }
}
