//! [`BagWriter`]: writes a rosbag2 bag directory (`metadata.yaml` + `<dir>_0.mcap`) the way
//! `ros2 bag record` (Jazzy, MCAP storage, default preset) does: chunked, uncompressed, profile
//! `ros2`, a `rosbag2` metadata record holding the serialized metadata.
use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use crate::error::BagError;
use crate::metadata::{
    BagInfo, FileInfo, METADATA_VERSION, MetadataFile, Nanoseconds, NanosecondsSinceEpoch,
    QosProfile, TopicMetadata, TopicWithCount, qos_profiles_yaml,
};
use crate::schema::message_definition;

/// The ROS distribution written into `metadata.yaml` (the message definitions are Jazzy's).
pub const ROS_DISTRO: &str = "jazzy";

/// Writes one bag. Call [`BagWriter::finish`] to complete it: a bag that is not finished has
/// no summary section and no `metadata.yaml`.
pub struct BagWriter {
    dir: PathBuf,
    file_name: String,
    mcap: mcap::Writer<BufWriter<File>>,
    topics: BTreeMap<String, TopicState>,
    first_time: Option<u64>,
    last_time: u64,
    message_count: u64,
}

impl std::fmt::Debug for BagWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BagWriter")
            .field("dir", &self.dir)
            .field("message_count", &self.message_count)
            .finish_non_exhaustive()
    }
}

#[derive(Debug)]
struct TopicState {
    channel_id: u16,
    type_name: String,
    offered_qos_profiles: Vec<QosProfile>,
    message_count: u64,
}

/// What [`BagWriter::finish`] wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct BagSummary {
    /// The bag directory.
    pub dir: PathBuf,
    /// The storage file.
    pub storage_file: PathBuf,
    /// The metadata that was written.
    pub info: BagInfo,
}

impl BagWriter {
    /// Creates the bag directory `dir` (it must not exist) and its storage file.
    pub fn create(dir: &Path) -> Result<Self, BagError> {
        if dir.exists() {
            return Err(BagError::Exists(dir.to_path_buf()));
        }
        std::fs::create_dir_all(dir).map_err(|source| io(dir, source))?;
        let stem = dir
            .file_name()
            .map_or_else(|| "bag".to_string(), |n| n.to_string_lossy().into_owned());
        let file_name = format!("{stem}_0.mcap");
        let path = dir.join(&file_name);
        let file = File::create(&path).map_err(|source| io(&path, source))?;
        let mcap = mcap::WriteOptions::new()
            .profile("ros2")
            .library(concat!(
                "fhrc_bag-",
                env!("CARGO_PKG_VERSION"),
                " (mcap-rs)"
            ))
            .compression(None)
            .create(BufWriter::new(file))
            .map_err(|source| mcap_error(&path, source))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            file_name,
            mcap,
            topics: BTreeMap::new(),
            first_time: None,
            last_time: 0,
            message_count: 0,
        })
    }

    /// Adds `topic` of type `type_name` (`pkg/msg/Name`) with the publishers' QoS. The schema is
    /// the type's `ros2msg` definition when `fhrc_msgs` mirrors it, else encoding `unknown` with
    /// no text (as rosbag2 does for types it cannot find). Adding a topic again is a no-op.
    pub fn add_topic(
        &mut self,
        topic: &str,
        type_name: &str,
        offered_qos_profiles: &[QosProfile],
    ) -> Result<(), BagError> {
        if let Some(existing) = self.topics.get(topic) {
            if existing.type_name == type_name {
                return Ok(());
            }
            return Err(BagError::TypeConflict {
                topic: topic.to_string(),
                existing: existing.type_name.clone(),
                requested: type_name.to_string(),
            });
        }
        let path = self.storage_path();
        let schema_id = match message_definition(type_name) {
            Some(text) => self.mcap.add_schema(type_name, "ros2msg", text.as_bytes()),
            None => self.mcap.add_schema(type_name, "unknown", &[]),
        }
        .map_err(|source| mcap_error(&path, source))?;
        let metadata = BTreeMap::from([(
            "offered_qos_profiles".to_string(),
            qos_profiles_yaml(offered_qos_profiles),
        )]);
        let channel_id = self
            .mcap
            .add_channel(schema_id, topic, "cdr", &metadata)
            .map_err(|source| mcap_error(&path, source))?;
        self.topics.insert(
            topic.to_string(),
            TopicState {
                channel_id,
                type_name: type_name.to_string(),
                offered_qos_profiles: offered_qos_profiles.to_vec(),
                message_count: 0,
            },
        );
        Ok(())
    }

    /// Writes one message: `data` is the serialized message as on the wire (4-byte encapsulation
    /// header + CDR), `log_time` the receive time and `publish_time` the send time (ns since the
    /// epoch).
    pub fn write(
        &mut self,
        topic: &str,
        log_time: u64,
        publish_time: u64,
        data: &[u8],
    ) -> Result<(), BagError> {
        let path = self.storage_path();
        let state = self
            .topics
            .get_mut(topic)
            .ok_or_else(|| BagError::UnknownTopic(topic.to_string()))?;
        let header = mcap::records::MessageHeader {
            channel_id: state.channel_id,
            sequence: 0,
            log_time,
            publish_time,
        };
        self.mcap
            .write_to_known_channel(&header, data)
            .map_err(|source| mcap_error(&path, source))?;
        state.message_count += 1;
        self.message_count += 1;
        self.first_time = Some(self.first_time.map_or(log_time, |t| t.min(log_time)));
        self.last_time = self.last_time.max(log_time);
        Ok(())
    }

    /// Messages written so far.
    pub fn message_count(&self) -> u64 {
        self.message_count
    }

    /// Writes the `rosbag2` metadata record, the MCAP summary and `metadata.yaml`.
    pub fn finish(mut self) -> Result<BagSummary, BagError> {
        let info = self.info();
        let path = self.storage_path();
        let file = MetadataFile {
            rosbag2_bagfile_information: info.clone(),
        };
        let yaml = serde_norway::to_string(&file).map_err(|e| BagError::Metadata {
            path: self.dir.join("metadata.yaml"),
            reason: e.to_string(),
        })?;
        let inner = serde_norway::to_string(&info).unwrap_or_default();
        let record = mcap::records::Metadata {
            name: "rosbag2".into(),
            metadata: BTreeMap::from([("serialized_metadata".to_string(), inner)]),
        };
        self.mcap
            .write_metadata(&record)
            .map_err(|source| mcap_error(&path, source))?;
        self.mcap
            .finish()
            .map_err(|source| mcap_error(&path, source))?;
        let metadata_path = self.dir.join("metadata.yaml");
        std::fs::write(&metadata_path, yaml).map_err(|source| io(&metadata_path, source))?;
        Ok(BagSummary {
            dir: self.dir.clone(),
            storage_file: path,
            info,
        })
    }

    fn storage_path(&self) -> PathBuf {
        self.dir.join(&self.file_name)
    }

    fn info(&self) -> BagInfo {
        let start = self.first_time.unwrap_or(0);
        let duration = self.last_time.saturating_sub(start);
        let topics = self
            .topics
            .iter()
            .map(|(name, state)| TopicWithCount {
                topic_metadata: TopicMetadata {
                    name: name.clone(),
                    type_name: state.type_name.clone(),
                    serialization_format: "cdr".into(),
                    offered_qos_profiles: state.offered_qos_profiles.clone(),
                    type_description_hash: String::new(),
                },
                message_count: state.message_count,
            })
            .collect();
        BagInfo {
            version: METADATA_VERSION,
            storage_identifier: "mcap".into(),
            duration: Nanoseconds {
                nanoseconds: duration,
            },
            starting_time: NanosecondsSinceEpoch {
                nanoseconds_since_epoch: start,
            },
            message_count: self.message_count,
            topics_with_message_count: topics,
            compression_format: String::new(),
            compression_mode: String::new(),
            relative_file_paths: vec![self.file_name.clone()],
            files: vec![FileInfo {
                path: self.file_name.clone(),
                starting_time: NanosecondsSinceEpoch {
                    nanoseconds_since_epoch: start,
                },
                duration: Nanoseconds {
                    nanoseconds: duration,
                },
                message_count: self.message_count,
            }],
            custom_data: None,
            ros_distro: ROS_DISTRO.into(),
        }
    }
}

pub(crate) fn io(path: &Path, source: std::io::Error) -> BagError {
    BagError::Io {
        path: path.to_path_buf(),
        source,
    }
}

pub(crate) fn mcap_error(path: &Path, source: mcap::McapError) -> BagError {
    BagError::Mcap {
        path: path.to_path_buf(),
        source,
    }
}
