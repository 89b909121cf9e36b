//! The errors of bag reading and writing.
use std::path::PathBuf;

/// Why a bag could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum BagError {
    /// A file could not be read, written or created.
    #[error("{path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The output directory exists already (`ros2 bag record` refuses too).
    #[error("{0} exists already: choose a new bag directory")]
    Exists(PathBuf),
    /// The MCAP layer failed.
    #[error("{path}: MCAP: {source}")]
    Mcap {
        /// The storage file.
        path: PathBuf,
        /// The MCAP error.
        source: mcap::McapError,
    },
    /// `metadata.yaml` is malformed.
    #[error("{path}: bad metadata.yaml: {reason}")]
    Metadata {
        /// The metadata file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// The bag uses a storage this crate does not read.
    #[error("storage {0:?} is not supported (only mcap)")]
    UnsupportedStorage(String),
    /// A message was written to a topic that was not added.
    #[error("topic {0} was not added to the bag")]
    UnknownTopic(String),
    /// A topic was added twice with different types.
    #[error("topic {topic} is already recorded as {existing}, not {requested}")]
    TypeConflict {
        /// The topic.
        topic: String,
        /// Its recorded type.
        existing: String,
        /// The type asked for now.
        requested: String,
    },
}
