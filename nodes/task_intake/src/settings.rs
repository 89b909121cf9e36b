//! The node's settings (`config/task_intake.yaml`).
use std::path::PathBuf;

use fhrc_core::task::TaskLimits;
use serde::Deserialize;

/// Settings of task_intake.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settings {
    /// Bounds on incoming tasks.
    pub limits: TaskLimits,
    /// How many accepted tasks are kept (in memory and on disk); the oldest go first.
    pub history: usize,
    /// Where accepted tasks are persisted; empty: `$FHRC_STATE_DIR/tasks`, else `.fhrc/tasks`.
    pub store_dir: PathBuf,
    /// The operation library; empty: `config/operations.yaml`, else the thesis' built-in models.
    pub operations_file: PathBuf,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            limits: TaskLimits::default(),
            history: 1000,
            store_dir: PathBuf::new(),
            operations_file: PathBuf::new(),
        }
    }
}

impl Settings {
    /// The persistence directory with the defaults applied.
    pub fn resolved_store_dir(&self) -> PathBuf {
        if !self.store_dir.as_os_str().is_empty() {
            return self.store_dir.clone();
        }
        std::env::var_os("FHRC_STATE_DIR")
            .map_or_else(|| PathBuf::from(".fhrc"), PathBuf::from)
            .join("tasks")
    }
}
