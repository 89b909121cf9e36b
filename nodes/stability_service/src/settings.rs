//! The node's settings (`config/stability_service.yaml`).
use fhrc_core::stability::GripLimits;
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
    /// 60 KB: with ros2-client 0.12 / RustDDS 0.15 a service reply that must be fragmented (over
    /// about 64 KB) never reaches the client, while large requests do. Split larger batches.
    pub max_entries: usize,
    /// Grip wrench limits in the gripper frame (thesis 5.3: Baxter's grippers on foam boards).
    pub grip_limits: GripLimitsSetting,
    /// Worker threads of one request, each taking a share of the operations (default: the
    /// machine's cores).
    pub threads: usize,
}

/// Grip limits as they appear in YAML.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GripLimitsSetting {
    /// `f+` = [Px, Py, Pz, Rx, Ry, Rz], N and N m.
    pub upper: [f64; 6],
    /// `f-`.
    pub lower: [f64; 6],
}

impl Default for Settings {
    fn default() -> Self {
        let thesis = GripLimits::thesis();
        Self {
            max_configurations: 20_000,
            max_operations: 2_000,
            max_entries: 4_096,
            threads: std::thread::available_parallelism().map_or(1, usize::from),
            grip_limits: GripLimitsSetting {
                upper: std::array::from_fn(|i| thesis.upper[i]),
                lower: std::array::from_fn(|i| thesis.lower[i]),
            },
        }
    }
}

impl GripLimitsSetting {
    /// As the library's type.
    pub fn limits(&self) -> GripLimits {
        GripLimits {
            upper: self.upper.into(),
            lower: self.lower.into(),
        }
    }
}
