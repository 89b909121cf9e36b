//! sim_baxter's settings (`config/sim_baxter.yaml`).
use std::path::PathBuf;

use serde::Deserialize;

/// Settings of the simulated robot.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settings {
    /// Control and state rate, Hz (the real robot: 100).
    pub rate_hz: f64,
    /// A limb holds its position when no command arrived for this long, s (the real robot: 0.2).
    pub command_timeout: f64,
    /// First-order lag of the joint servo, s; 0: move at the velocity limit straight to the target.
    pub time_constant: f64,
    /// Whether the robot starts enabled (the real one starts disabled: enable it with
    /// `/robot/set_super_enable`).
    pub start_enabled: bool,
    /// The robot model; empty: `urdf/baxter.urdf` next to `config/`.
    pub urdf: PathBuf,
    /// Initial arm angles [s0, s1, e0, e1, w0, w1, w2] for both arms, mirrored for the right
    /// (Baxter's neutral pose by default).
    pub initial_arm: [f64; 7],
    /// Gripper hardware ids (left, right), echoed on the state topics.
    pub gripper_ids: [u32; 2],
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            rate_hz: 100.0,
            command_timeout: 0.2,
            time_constant: 0.0,
            start_enabled: false,
            urdf: PathBuf::new(),
            initial_arm: [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0],
            gripper_ids: [65538, 131074],
        }
    }
}

impl Settings {
    /// The URDF path with the default applied.
    pub fn urdf_path(&self) -> PathBuf {
        fhrc_ros::config::robot_urdf_path(&self.urdf)
    }

    /// Checks the numbers.
    pub fn validate(&self) -> Result<(), String> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("{name} must be > 0, got {v}"))
            }
        };
        positive("rate_hz", self.rate_hz)?;
        positive("command_timeout", self.command_timeout)?;
        if !(self.time_constant.is_finite() && self.time_constant >= 0.0) {
            return Err(format!(
                "time_constant must be >= 0, got {}",
                self.time_constant
            ));
        }
        Ok(())
    }
}
