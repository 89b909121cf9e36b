//! baxter_bridge's settings (`config/baxter_bridge.yaml`).
use std::path::PathBuf;

use serde::Deserialize;

/// Settings of the bridge.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settings {
    /// Joint command rate, Hz (the robot expects 100 Hz and drops commands older than 0.2 s).
    pub rate_hz: f64,
    /// Playback speed of a goal whose `speed_scale` is 0, as a fraction of the planned timing.
    pub default_speed_scale: f64,
    /// Most of each URDF velocity limit a command may use.
    pub velocity_fraction: f64,
    /// Distance kept from each URDF position limit, rad.
    pub position_margin: f64,
    /// Largest allowed distance between a command and the measured position, rad; beyond it the
    /// bridge holds and aborts.
    pub max_tracking_error: f64,
    /// Joint states older than this stop the execution, s.
    pub state_timeout: f64,
    /// How far the robot may be from the start of the plan's first motion, rad.
    pub start_tolerance: f64,
    /// How close to the end of a motion the robot must come before the next stage, rad.
    pub settle_tolerance: f64,
    /// How long a motion's end may take to reach, s.
    pub settle_timeout: f64,
    /// Publish `true` on `/robot/set_super_enable` when a goal arrives and the robot is disabled.
    pub enable_robot: bool,
    /// How long to wait for the robot's state topics when a goal arrives, s.
    pub robot_timeout: f64,
    /// Gripper moving and holding forces, percent of the maximum.
    pub gripper_moving_force: f64,
    /// See `gripper_moving_force`.
    pub gripper_holding_force: f64,
    /// How long a gripper may take to calibrate or to move, s.
    pub gripper_timeout: f64,
    /// How close to the commanded opening a gripper must come, percent.
    pub gripper_tolerance: f64,
    /// Print what would be sent and publish nothing to the robot.
    pub dry_run: bool,
    /// Draw the operations to apply on Baxter's head screen (`/robot/xdisplay`).
    pub head_display: bool,
    /// The robot model; empty: `urdf/baxter.urdf` next to `config/`.
    pub urdf: PathBuf,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            rate_hz: 100.0,
            default_speed_scale: 0.5,
            velocity_fraction: 0.8,
            position_margin: 0.01,
            max_tracking_error: 0.25,
            state_timeout: 0.25,
            start_tolerance: 0.05,
            settle_tolerance: 0.02,
            settle_timeout: 3.0,
            enable_robot: false,
            robot_timeout: 5.0,
            gripper_moving_force: 40.0,
            gripper_holding_force: 30.0,
            gripper_timeout: 5.0,
            gripper_tolerance: 5.0,
            dry_run: false,
            head_display: true,
            urdf: PathBuf::new(),
        }
    }
}

impl Settings {
    /// The URDF path with the default applied.
    pub fn urdf_path(&self) -> PathBuf {
        fhrc_ros::config::robot_urdf_path(&self.urdf)
    }

    /// The command period, s.
    pub fn period(&self) -> f64 {
        1.0 / self.rate_hz
    }

    /// Checks the numbers.
    pub fn validate(&self) -> Result<(), String> {
        let checks = [
            (
                "rate_hz",
                self.rate_hz,
                self.rate_hz >= 10.0 && self.rate_hz <= 1000.0,
            ),
            (
                "default_speed_scale",
                self.default_speed_scale,
                in_unit(self.default_speed_scale),
            ),
            (
                "velocity_fraction",
                self.velocity_fraction,
                in_unit(self.velocity_fraction),
            ),
            (
                "position_margin",
                self.position_margin,
                (0.0..0.2).contains(&self.position_margin),
            ),
            (
                "max_tracking_error",
                self.max_tracking_error,
                self.max_tracking_error > 0.0,
            ),
            (
                "state_timeout",
                self.state_timeout,
                self.state_timeout > 0.0,
            ),
            (
                "start_tolerance",
                self.start_tolerance,
                self.start_tolerance > 0.0,
            ),
            (
                "settle_tolerance",
                self.settle_tolerance,
                self.settle_tolerance > 0.0,
            ),
            (
                "settle_timeout",
                self.settle_timeout,
                self.settle_timeout > 0.0,
            ),
            (
                "robot_timeout",
                self.robot_timeout,
                self.robot_timeout > 0.0,
            ),
            (
                "gripper_moving_force",
                self.gripper_moving_force,
                percent(self.gripper_moving_force),
            ),
            (
                "gripper_holding_force",
                self.gripper_holding_force,
                percent(self.gripper_holding_force),
            ),
            (
                "gripper_timeout",
                self.gripper_timeout,
                self.gripper_timeout > 0.0,
            ),
            (
                "gripper_tolerance",
                self.gripper_tolerance,
                percent(self.gripper_tolerance),
            ),
        ];
        match checks
            .iter()
            .find(|(_, value, ok)| !ok || !value.is_finite())
        {
            Some((name, value, _)) => Err(format!("{name} is out of range: {value}")),
            None => Ok(()),
        }
    }
}

fn in_unit(value: f64) -> bool {
    value > 0.0 && value <= 1.0
}

fn percent(value: f64) -> bool {
    (0.0..=100.0).contains(&value)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_bad_numbers_are_named() {
        assert!(Settings::default().validate().is_ok());
        let settings = Settings {
            velocity_fraction: 1.5,
            ..Settings::default()
        };
        assert!(
            settings
                .validate()
                .unwrap_err()
                .contains("velocity_fraction")
        );
        let settings = Settings {
            state_timeout: f64::NAN,
            ..Settings::default()
        };
        assert!(settings.validate().unwrap_err().contains("state_timeout"));
    }
}
