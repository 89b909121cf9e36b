//! The command path's safety filter, the same for the simulated and the real robot: every
//! position the bridge sends lies within the joint's URDF position limits less a margin, and is
//! reachable from the previous command within a fraction of the joint's velocity limit.
use fhrc_core::robot::{JointLimits, RobotModel};

/// Baxter's arm joints in the bridge's order: left s0..w2, then right s0..w2.
pub const ARM_JOINTS: [&str; 14] = [
    "left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2", "right_s0",
    "right_s1", "right_e0", "right_e1", "right_w0", "right_w1", "right_w2",
];

/// Joints per arm.
pub const ARM_DOF: usize = 7;

/// The 14 arm joints with their URDF limits.
#[derive(Debug, Clone)]
pub struct ArmJoints {
    limits: Vec<JointLimits>,
}

impl ArmJoints {
    /// The arm joints of `model`; an error names a missing joint.
    pub fn from_model(model: &RobotModel) -> Result<Self, String> {
        let limits = ARM_JOINTS
            .iter()
            .map(|name| {
                model
                    .joint(name)
                    .map(|joint| joint.limits)
                    .ok_or_else(|| format!("the robot model has no joint {name}"))
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self { limits })
    }

    /// Limits of joint `index` (in [`ARM_JOINTS`] order).
    pub fn limits(&self, index: usize) -> &JointLimits {
        &self.limits[index]
    }

    /// The index of joint `name` in [`ARM_JOINTS`].
    pub fn index_of(name: &str) -> Option<usize> {
        ARM_JOINTS.iter().position(|joint| *joint == name)
    }
}

/// Clamps each command into the limits and bounds its change per period.
#[derive(Debug, Clone)]
pub struct CommandLimiter {
    lower: Vec<f64>,
    upper: Vec<f64>,
    max_step: Vec<f64>,
    last: Vec<f64>,
}

impl CommandLimiter {
    /// A limiter whose first command starts from `start` (the measured positions), with
    /// `margin` rad inside each position limit and at most `speed_fraction` of each velocity
    /// limit over one `period` s.
    pub fn new(
        joints: &ArmJoints,
        start: &[f64],
        margin: f64,
        speed_fraction: f64,
        period: f64,
    ) -> Self {
        let (lower, upper): (Vec<f64>, Vec<f64>) =
            joints.limits.iter().map(|l| inner_range(l, margin)).unzip();
        let max_step = joints
            .limits
            .iter()
            .map(|l| l.velocity * speed_fraction * period)
            .collect();
        let last = start
            .iter()
            .zip(lower.iter().zip(&upper))
            .map(|(q, (lo, hi))| {
                if q.is_finite() {
                    q.clamp(*lo, *hi)
                } else {
                    0.5 * (lo + hi)
                }
            })
            .collect();
        Self {
            lower,
            upper,
            max_step,
            last,
        }
    }

    /// The next command towards `desired`: each joint moves by at most its step and stays in its
    /// range; a non-finite desired value holds that joint.
    pub fn limit(&mut self, desired: &[f64]) -> &[f64] {
        for (i, target) in desired.iter().enumerate().take(self.last.len()) {
            let target = if target.is_finite() {
                *target
            } else {
                self.last[i]
            };
            let step = (target - self.last[i]).clamp(-self.max_step[i], self.max_step[i]);
            self.last[i] = (self.last[i] + step).clamp(self.lower[i], self.upper[i]);
        }
        &self.last
    }

    /// The last command (what a hold sends).
    pub fn last(&self) -> &[f64] {
        &self.last
    }

    /// `target` as this limiter can command it: clamped into each joint's range (a NaN, a free
    /// joint, stays NaN).
    pub fn reachable(&self, target: &[f64]) -> Vec<f64> {
        target
            .iter()
            .zip(self.lower.iter().zip(&self.upper))
            .map(|(q, (lo, hi))| if q.is_nan() { *q } else { q.clamp(*lo, *hi) })
            .collect()
    }

    /// The largest distance, rad, from the last command to `target` over all joints.
    pub fn distance_to(&self, target: &[f64]) -> f64 {
        self.last
            .iter()
            .zip(target)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    }
}

fn inner_range(limits: &JointLimits, margin: f64) -> (f64, f64) {
    let (lo, hi) = (limits.lower + margin, limits.upper - margin);
    if lo <= hi {
        (lo, hi)
    } else {
        let middle = limits.middle();
        (middle, middle)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fhrc_core::robot::BAXTER_URDF;
    use proptest::prelude::*;

    fn joints() -> ArmJoints {
        ArmJoints::from_model(&RobotModel::from_urdf_str(BAXTER_URDF).unwrap()).unwrap()
    }

    #[test]
    fn knows_every_arm_joint_of_the_model() {
        let joints = joints();
        assert_eq!(joints.limits(3).lower, -0.05);
        assert_eq!(ArmJoints::index_of("right_w2"), Some(13));
        assert_eq!(ArmJoints::index_of("head_pan"), None);
    }

    #[test]
    fn a_far_target_is_approached_at_the_velocity_limit() {
        let joints = joints();
        let mut limiter = CommandLimiter::new(&joints, &[0.0; 14], 0.01, 0.5, 0.01);
        let command = limiter.limit(&[1.0; 14]).to_vec();
        assert!((command[0] - 1.5 * 0.5 * 0.01).abs() < 1e-12);
        assert!((command[4] - 4.0 * 0.5 * 0.01).abs() < 1e-12);
    }

    #[test]
    fn nan_holds_the_joint() {
        let joints = joints();
        let mut limiter = CommandLimiter::new(&joints, &[0.2; 14], 0.01, 1.0, 0.01);
        let mut desired = [0.3; 14];
        desired[2] = f64::NAN;
        let command = limiter.limit(&desired).to_vec();
        assert_eq!(command[2], 0.2);
        assert!(command[1] > 0.2);
    }

    fn desired_values() -> impl Strategy<Value = f64> {
        prop_oneof![
            8 => -4.0..4.0f64,
            1 => Just(f64::NAN),
            1 => Just(f64::INFINITY),
            1 => -1e9..1e9f64,
        ]
    }

    proptest! {
        /// Issue 8: over random command sequences the bridge never publishes a position outside
        /// the limits or a change faster than the velocity limit allows.
        #[test]
        fn commands_stay_within_position_and_velocity_limits(
            start in proptest::collection::vec(-3.5..3.5f64, 14),
            desired in proptest::collection::vec(proptest::collection::vec(desired_values(), 14), 1..60),
            speed_fraction in 0.05..1.0f64,
        ) {
            let joints = joints();
            let period = 0.01;
            let margin = 0.01;
            let mut limiter = CommandLimiter::new(&joints, &start, margin, speed_fraction, period);
            let mut previous = limiter.last().to_vec();
            for target in &desired {
                let command = limiter.limit(target).to_vec();
                for (i, q) in command.iter().enumerate() {
                    let l = joints.limits(i);
                    prop_assert!(q.is_finite());
                    prop_assert!(*q >= l.lower + margin - 1e-12 && *q <= l.upper - margin + 1e-12);
                    prop_assert!((q - previous[i]).abs() <= l.velocity * speed_fraction * period + 1e-12);
                }
                previous = command;
            }
        }
    }
}
