//! Time parameterisation of a joint path within joint velocity and acceleration limits
//! (issue 6, MotionPlan's output for the robot's 100 Hz joint command stream, thesis §5.2.4).

use serde::{Deserialize, Serialize};

use super::error::{RegraspError, require_setting};
use super::joint_path::max_joint_step;

/// Default acceleration limit of every Baxter joint, rad/s^2. Neither the URDF nor Rethink's
/// documentation gives one; 1.5 rad/s^2 brings the shoulder and elbow joints (1.5 rad/s) to full
/// speed in 1 s, gentle for an arm holding an object next to a person.
pub const DEFAULT_ACCELERATION_LIMIT: f64 = 1.5;

/// Settings of [`time_parameterise`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TimingSettings {
    /// Fraction of the URDF velocity limits used, in (0, 1] (default 1).
    pub velocity_scale: f64,
    /// Acceleration limit of every joint, rad/s^2 (default [`DEFAULT_ACCELERATION_LIMIT`]).
    pub acceleration_limit: f64,
    /// Largest time between two waypoints of the trajectory, s (default 0.01: 100 Hz, Baxter's
    /// joint command rate).
    pub sample_period: f64,
}

impl Default for TimingSettings {
    fn default() -> Self {
        Self {
            velocity_scale: 1.0,
            acceleration_limit: DEFAULT_ACCELERATION_LIMIT,
            sample_period: 0.01,
        }
    }
}

impl TimingSettings {
    /// Checks the scale (in (0, 1]), the acceleration and the period (finite, > 0).
    pub fn validate(&self) -> Result<(), RegraspError> {
        let scale = self.velocity_scale;
        require_setting(
            scale > 0.0 && scale <= 1.0,
            "velocity_scale",
            scale,
            "in (0, 1]",
        )?;
        let positive = |v: f64| v.is_finite() && v > 0.0;
        require_setting(
            positive(self.acceleration_limit),
            "acceleration_limit",
            self.acceleration_limit,
            "> 0 rad/s^2",
        )?;
        require_setting(
            positive(self.sample_period),
            "sample_period",
            self.sample_period,
            "> 0 s",
        )
    }
}

/// One waypoint of a [`JointTrajectory`] (a `trajectory_msgs/JointTrajectoryPoint`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrajectoryPoint<const N: usize> {
    /// Joint positions, rad.
    pub positions: [f64; N],
    /// Joint velocities, rad/s.
    pub velocities: [f64; N],
    /// Joint accelerations, rad/s^2 (of the profile segment starting here).
    pub accelerations: [f64; N],
    /// Time from the start of the trajectory, s.
    pub time_from_start: f64,
}

/// A timed joint trajectory: waypoints in increasing time, the first at time 0.
#[derive(Debug, Clone, PartialEq)]
pub struct JointTrajectory<const N: usize> {
    /// The waypoints.
    pub points: Vec<TrajectoryPoint<N>>,
}

impl<const N: usize> JointTrajectory<N> {
    /// Its duration, s (0 for an empty trajectory).
    pub fn duration(&self) -> f64 {
        self.points.last().map_or(0.0, |p| p.time_from_start)
    }
}

/// A trapezoidal (or triangular) profile `s(t)` from 0 to 1 with speed at most `speed` and
/// acceleration at most `acceleration` (both in 1/s, 1/s^2 of the path parameter).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Profile {
    /// Peak speed reached.
    peak: f64,
    acceleration: f64,
    /// Duration of the acceleration phase (and of the deceleration phase).
    ramp: f64,
    /// Total duration.
    pub(crate) duration: f64,
}

impl Profile {
    pub(crate) fn new(speed: f64, acceleration: f64) -> Self {
        if speed * speed / acceleration >= 1.0 {
            let ramp = (1.0 / acceleration).sqrt();
            let peak = acceleration * ramp;
            return Self {
                peak,
                acceleration,
                ramp,
                duration: 2.0 * ramp,
            };
        }
        let ramp = speed / acceleration;
        Self {
            peak: speed,
            acceleration,
            ramp,
            duration: 1.0 / speed + ramp,
        }
    }

    /// `(s, s', s'')` at time `t` in `[0, duration]`.
    pub(crate) fn at(&self, t: f64) -> (f64, f64, f64) {
        let (a, ramp, end) = (self.acceleration, self.ramp, self.duration);
        if t < ramp {
            (0.5 * a * t * t, a * t, a)
        } else if t <= end - ramp {
            (
                0.5 * a * ramp * ramp + self.peak * (t - ramp),
                self.peak,
                0.0,
            )
        } else {
            let left = (end - t).max(0.0);
            (1.0 - 0.5 * a * left * left, a * left, -a)
        }
    }
}

/// The profile of the motion from `a` to `b`: every joint follows the straight line with the same
/// `s(t)`, scaled so that the most limiting joint meets its velocity or acceleration limit.
fn segment_profile<const N: usize>(
    a: &[f64; N],
    b: &[f64; N],
    velocity: &[f64; N],
    acceleration: &[f64; N],
) -> Profile {
    let (mut speed, mut accel) = (f64::INFINITY, f64::INFINITY);
    for i in 0..N {
        let d = (b[i] - a[i]).abs();
        if d > 0.0 {
            speed = speed.min(velocity[i] / d);
            accel = accel.min(acceleration[i] / d);
        }
    }
    Profile::new(speed, accel)
}

/// Times `path` for a follower at `settings.sample_period` (thesis Algorithm 1's MotionPlan
/// output): the robot stops at every waypoint and moves between two waypoints along the straight
/// line with a trapezoidal profile synchronised across the joints, so no joint exceeds
/// `velocity_scale x velocity_limits` nor `acceleration_limit`, and the motion stays on the
/// checked straight segments. Shortcut and simplify the path first: each waypoint is a stop.
///
/// Waypoints are sampled at most `sample_period` apart, each segment's ends included; repeated
/// waypoints are skipped. A path of one waypoint gives one point at time 0.
///
/// Errors: an empty path, bad settings, velocity limits that are not finite and positive.
///
/// # Complexity
/// O(N x (waypoints + duration / sample_period)).
pub fn time_parameterise<const N: usize>(
    path: &[[f64; N]],
    velocity_limits: &[f64; N],
    settings: &TimingSettings,
) -> Result<JointTrajectory<N>, RegraspError> {
    settings.validate()?;
    check_path_and_limits(path, velocity_limits)?;
    let velocity = velocity_limits.map(|v| v * settings.velocity_scale);
    let acceleration = [settings.acceleration_limit; N];
    let mut points = vec![rest(path[0], 0.0)];
    for w in path.windows(2) {
        if max_joint_step(&w[0], &w[1]) == 0.0 {
            continue;
        }
        let profile = segment_profile(&w[0], &w[1], &velocity, &acceleration);
        let start = points.last().map_or(0.0, |p| p.time_from_start);
        sample_segment(
            &w[0],
            &w[1],
            &profile,
            start,
            settings.sample_period,
            &mut points,
        );
    }
    Ok(JointTrajectory { points })
}

pub(crate) fn check_path_and_limits<const N: usize>(
    path: &[[f64; N]],
    velocity_limits: &[f64; N],
) -> Result<(), RegraspError> {
    let bad = |what: &str, reason: &str| RegraspError::BadInput {
        what: what.into(),
        reason: reason.into(),
    };
    if path.is_empty() {
        return Err(bad("path", "no waypoints"));
    }
    if path.iter().flatten().any(|v| !v.is_finite()) {
        return Err(bad("path", "not finite"));
    }
    if velocity_limits.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
        return Err(bad("velocity_limits", "need finite values > 0"));
    }
    Ok(())
}

fn rest<const N: usize>(positions: [f64; N], time: f64) -> TrajectoryPoint<N> {
    TrajectoryPoint {
        positions,
        velocities: [0.0; N],
        accelerations: [0.0; N],
        time_from_start: time,
    }
}

/// Appends the samples of one segment after its start (already in `points`), its end last.
fn sample_segment<const N: usize>(
    a: &[f64; N],
    b: &[f64; N],
    profile: &Profile,
    start: f64,
    period: f64,
    points: &mut Vec<TrajectoryPoint<N>>,
) {
    let steps = (profile.duration / period).ceil().max(1.0) as usize;
    let delta: [f64; N] = std::array::from_fn(|i| b[i] - a[i]);
    if let Some(first) = points.last_mut() {
        let (_, _, acceleration) = profile.at(0.0);
        first.accelerations = delta.map(|d| d * acceleration);
    }
    for k in 1..=steps {
        let t = profile.duration * k as f64 / steps as f64;
        let (s, speed, acceleration) = profile.at(t);
        let point = if k == steps {
            rest(*b, start + profile.duration)
        } else {
            TrajectoryPoint {
                positions: std::array::from_fn(|i| a[i] + s * delta[i]),
                velocities: delta.map(|d| d * speed),
                accelerations: delta.map(|d| d * acceleration),
                time_from_start: start + t,
            }
        };
        points.push(point);
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;

    const LIMITS: [f64; 3] = [1.5, 1.5, 4.0];

    #[test]
    fn long_motion_cruises_at_the_velocity_limit() {
        let path = [[0.0; 3], [3.0, 0.0, 0.0]];
        let trajectory = time_parameterise(&path, &LIMITS, &TimingSettings::default()).unwrap();
        let top = trajectory
            .points
            .iter()
            .map(|p| p.velocities[0])
            .fold(0.0, f64::max);
        assert!((top - 1.5).abs() < 1e-9, "{top}");
        // 3 rad at 1.5 rad/s plus one ramp of 1 s: 3 s.
        assert!((trajectory.duration() - 3.0).abs() < 1e-9);
    }

    #[test]
    fn short_motion_is_triangular_within_the_acceleration_limit() {
        let path = [[0.0; 3], [0.0, 0.0, 0.1]];
        let trajectory = time_parameterise(&path, &LIMITS, &TimingSettings::default()).unwrap();
        let expected = 2.0 * (0.1f64 / 1.5).sqrt();
        assert!((trajectory.duration() - expected).abs() < 1e-9);
    }

    #[test]
    fn single_waypoint_is_one_point_at_rest() {
        let trajectory = time_parameterise(&[[0.3; 3]], &LIMITS, &TimingSettings::default());
        let points = trajectory.unwrap().points;
        assert_eq!(points.len(), 1);
        assert_eq!(points[0].velocities, [0.0; 3]);
    }

    #[test]
    fn bad_input_is_an_error() {
        let s = TimingSettings::default();
        assert!(time_parameterise::<3>(&[], &LIMITS, &s).is_err());
        assert!(time_parameterise(&[[0.0; 3]], &[1.0, 0.0, 1.0], &s).is_err());
        let slow = TimingSettings {
            velocity_scale: 1.5,
            ..s
        };
        assert!(time_parameterise(&[[0.0; 3]], &LIMITS, &slow).is_err());
    }

    proptest! {
        #[test]
        fn timed_paths_keep_limits_and_follow_the_waypoints(
            path in prop::collection::vec(prop::array::uniform3(-2.0..2.0f64), 1..5),
            scale in 0.1..1.0f64,
            acceleration in 0.5..5.0f64,
        ) {
            let settings = TimingSettings {
                velocity_scale: scale,
                acceleration_limit: acceleration,
                sample_period: 0.01,
            };
            let t = time_parameterise(&path, &LIMITS, &settings).unwrap();
            prop_assert_eq!(t.points[0].positions, path[0]);
            prop_assert_eq!(t.points.last().unwrap().positions, *path.last().unwrap());
            for w in t.points.windows(2) {
                let dt = w[1].time_from_start - w[0].time_from_start;
                prop_assert!(dt > 0.0 && dt <= 0.01 + 1e-12);
                for (j, limit) in LIMITS.iter().enumerate() {
                    prop_assert!(w[1].velocities[j].abs() <= limit * scale * (1.0 + 1e-9));
                    let dv = (w[1].velocities[j] - w[0].velocities[j]).abs();
                    prop_assert!(dv <= acceleration * dt * (1.0 + 1e-9) + 1e-12);
                    // Positions agree with the mean of the velocities (exact for these profiles
                    // away from phase switches, within a dt^2 term at them).
                    let dq = w[1].positions[j] - w[0].positions[j];
                    let mean = 0.5 * (w[0].velocities[j] + w[1].velocities[j]) * dt;
                    prop_assert!((dq - mean).abs() <= acceleration * dt * dt + 1e-9);
                }
            }
            for q in &path {
                prop_assert!(t.points.iter().any(|p| p.positions == *q));
            }
        }
    }
}
