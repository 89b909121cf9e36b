//! The node's settings (`config/stability_service.yaml`).
use fhrc_ros::config::GripLimitsSetting;
use serde::Deserialize;

/// Settings of stability_service.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settings {
    /// Most configurations in one request.
    pub max_configurations: usize,
    /// Most operations in one request.
    pub max_operations: usize,
    /// Most configuration x operation entries in one request. The default keeps the reply under
    /// 60 KB, one loopback datagram (unpatched rustdds 0.15.1 lost fragmented replies; the
    /// vendored one delivers them). Split larger batches.
    pub max_entries: usize,
    /// Grip wrench limits in the gripper frame (thesis 5.3: Baxter's grippers on foam boards).
    pub grip_limits: GripLimitsSetting,
    /// Worker threads of one request, each taking a share of the operations (default: the
    /// machine's cores).
    pub threads: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            max_configurations: 20_000,
            max_operations: 2_000,
            max_entries: 4_096,
            threads: std::thread::available_parallelism().map_or(1, usize::from),
            grip_limits: GripLimitsSetting::default(),
        }
    }
}
