//! task_console's settings (`config/task_console.yaml`).
use std::path::PathBuf;

use serde::Deserialize;

/// Settings of the console.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settings {
    /// Address the web server listens on; keep it on loopback unless the cell's network is trusted.
    pub bind_address: String,
    /// Port of the web page; 0 picks a free one (printed at start).
    pub port: u16,
    /// The operation library the page starts from; empty: `config/operations.yaml`.
    pub operations_file: PathBuf,
    /// Where expert mode saves edited operation models; empty: `config/operations.expert.yaml`.
    /// The console loads it over `operations_file` at start when it exists.
    pub expert_models_file: PathBuf,
    /// Most operations one drawn task may have (the thesis' largest task has 40).
    pub max_operations: usize,
    /// Arc length between cutting operations of a cut drawn without a count, m.
    pub cut_spacing: f64,
    /// How long to wait for task_intake's verdict on a published task, s.
    pub status_timeout: f64,
    /// How long a service or action may take to appear, s.
    pub discovery_timeout: f64,
    /// How long `/fhrc/plan` may take, s.
    pub plan_timeout: f64,
    /// How long an execution may take, the person's work included, s.
    pub execute_timeout: f64,
    /// How often the page's view of which nodes run is refreshed, s.
    pub availability_period: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            bind_address: "127.0.0.1".into(),
            port: 8080,
            operations_file: PathBuf::new(),
            expert_models_file: PathBuf::new(),
            max_operations: 200,
            cut_spacing: 0.04,
            status_timeout: 5.0,
            discovery_timeout: 5.0,
            plan_timeout: 300.0,
            execute_timeout: 3600.0,
            availability_period: 1.0,
        }
    }
}

impl Settings {
    /// The file expert mode saves to, with the default applied.
    pub fn resolved_expert_file(&self) -> PathBuf {
        if self.expert_models_file.as_os_str().is_empty() {
            fhrc_ros::config::config_dir().join("operations.expert.yaml")
        } else {
            self.expert_models_file.clone()
        }
    }
}
