//! [`BagReader`]: reads a rosbag2 MCAP bag, a directory with `metadata.yaml` (file names from
//! `relative_file_paths`, never guessed: rosbags names its file `<dir>.mcap`, rosbag2
//! `<dir>_0.mcap`) or a bare `.mcap` file. Messages come in log-time order (stable for equal
//! times), as `ros2 bag play` plays them.
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::error::BagError;
use crate::metadata::{BagInfo, MetadataFile, QosProfile, parse_qos_profiles};
use crate::writer::{io, mcap_error};

/// One stored message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BagMessage {
    /// Topic name.
    pub topic: String,
    /// Type, `pkg/msg/Name`.
    pub type_name: String,
    /// Receive time (MCAP log time), ns since the epoch.
    pub log_time: u64,
    /// Send time (MCAP publish time), ns since the epoch.
    pub publish_time: u64,
    /// The serialized message: 4-byte encapsulation header + CDR.
    pub data: Vec<u8>,
}

/// One topic of the bag.
#[derive(Debug, Clone, PartialEq)]
pub struct TopicInfo {
    /// Topic name.
    pub name: String,
    /// Type, `pkg/msg/Name`.
    pub type_name: String,
    /// The recorded publishers' QoS.
    pub offered_qos_profiles: Vec<QosProfile>,
    /// The schema text (`ros2msg`), if the bag carries one.
    pub definition: Option<String>,
    /// Its messages.
    pub message_count: u64,
}

/// An opened bag.
#[derive(Debug, Clone)]
pub struct BagReader {
    /// `metadata.yaml`, when the bag is a directory.
    pub info: Option<BagInfo>,
    files: Vec<PathBuf>,
}

impl BagReader {
    /// Opens a bag directory (with `metadata.yaml`) or a bare `.mcap` file.
    pub fn open(path: &Path) -> Result<Self, BagError> {
        if path.is_file() {
            return Ok(Self {
                info: None,
                files: vec![path.to_path_buf()],
            });
        }
        let metadata_path = path.join("metadata.yaml");
        let text =
            std::fs::read_to_string(&metadata_path).map_err(|source| io(&metadata_path, source))?;
        let file: MetadataFile = serde_norway::from_str(&text).map_err(|e| BagError::Metadata {
            path: metadata_path.clone(),
            reason: e.to_string(),
        })?;
        let info = file.rosbag2_bagfile_information;
        if info.storage_identifier != "mcap" {
            return Err(BagError::UnsupportedStorage(info.storage_identifier));
        }
        let files = info
            .relative_file_paths
            .iter()
            .map(|relative| path.join(relative))
            .collect();
        Ok(Self {
            info: Some(info),
            files,
        })
    }

    /// The storage files.
    pub fn files(&self) -> &[PathBuf] {
        &self.files
    }

    /// Every message of every file, in log-time order (stable).
    pub fn messages(&self) -> Result<Vec<BagMessage>, BagError> {
        let mut messages = Vec::new();
        for path in &self.files {
            let bytes = std::fs::read(path).map_err(|source| io(path, source))?;
            let stream = mcap::MessageStream::new(&bytes).map_err(|e| mcap_error(path, e))?;
            for message in stream {
                let message = message.map_err(|e| mcap_error(path, e))?;
                messages.push(BagMessage {
                    topic: message.channel.topic.clone(),
                    type_name: message
                        .channel
                        .schema
                        .as_ref()
                        .map(|s| s.name.clone())
                        .unwrap_or_default(),
                    log_time: message.log_time,
                    publish_time: message.publish_time,
                    data: message.data.into_owned(),
                });
            }
        }
        messages.sort_by_key(|m| m.log_time);
        Ok(messages)
    }

    /// The topics: from `metadata.yaml` when present, completed with the channels and schemas of
    /// the storage files.
    pub fn topics(&self) -> Result<Vec<TopicInfo>, BagError> {
        let mut topics: BTreeMap<String, TopicInfo> = BTreeMap::new();
        for path in &self.files {
            let bytes = std::fs::read(path).map_err(|source| io(path, source))?;
            for channel in channels(&bytes).map_err(|e| mcap_error(path, e))? {
                let entry = topics
                    .entry(channel.topic.clone())
                    .or_insert_with(|| TopicInfo {
                        name: channel.topic.clone(),
                        type_name: String::new(),
                        offered_qos_profiles: Vec::new(),
                        definition: None,
                        message_count: 0,
                    });
                if let Some(schema) = &channel.schema {
                    entry.type_name.clone_from(&schema.name);
                    if schema.encoding == "ros2msg" {
                        entry.definition = Some(String::from_utf8_lossy(&schema.data).into());
                    }
                }
                if let Some(qos) = channel.metadata.get("offered_qos_profiles") {
                    entry.offered_qos_profiles = parse_qos_profiles(qos).unwrap_or_default();
                }
            }
        }
        if let Some(info) = &self.info {
            for topic in &info.topics_with_message_count {
                let meta = &topic.topic_metadata;
                let entry = topics
                    .entry(meta.name.clone())
                    .or_insert_with(|| TopicInfo {
                        name: meta.name.clone(),
                        type_name: meta.type_name.clone(),
                        offered_qos_profiles: Vec::new(),
                        definition: None,
                        message_count: 0,
                    });
                entry.type_name.clone_from(&meta.type_name);
                entry.message_count = topic.message_count;
                if !meta.offered_qos_profiles.is_empty() {
                    entry
                        .offered_qos_profiles
                        .clone_from(&meta.offered_qos_profiles);
                }
            }
        } else {
            for message in self.messages()? {
                if let Some(entry) = topics.get_mut(&message.topic) {
                    entry.message_count += 1;
                }
            }
        }
        Ok(topics.into_values().collect())
    }
}

/// The channels of one MCAP file: from its summary, else from a pass over its records.
fn channels(bytes: &[u8]) -> Result<Vec<std::sync::Arc<mcap::Channel<'static>>>, mcap::McapError> {
    if let Some(summary) = mcap::Summary::read(bytes)?
        && !summary.channels.is_empty()
    {
        return Ok(summary.channels.into_values().collect());
    }
    let mut seen = BTreeMap::new();
    for message in mcap::MessageStream::new(bytes)? {
        let message = message?;
        seen.entry(message.channel.id)
            .or_insert_with(|| message.channel.clone());
    }
    Ok(seen.into_values().collect())
}
