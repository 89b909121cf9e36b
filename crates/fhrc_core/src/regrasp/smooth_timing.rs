//! Time parameterisation of a dense path sampled from a smooth curve (a closed-chain path followed
//! by IK, thesis §5.2.4) without stopping at its waypoints: a C1 cubic (Catmull-Rom) curve through
//! the waypoints, timed by one trapezoidal profile of its parameter.

use super::error::RegraspError;
use super::time_parameterisation::{
    JointTrajectory, Profile, TimingSettings, TrajectoryPoint, check_path_and_limits,
};

/// One cubic Hermite segment per joint: `q(u) = p0 + c u + b/2 u^2 + ...` written through its
/// derivatives, `q'(u) = a u^2 + b u + c` and `q''(u) = 2 a u + b`, `u` in [0, 1].
#[derive(Debug, Clone, Copy)]
struct Segment<const N: usize> {
    p0: [f64; N],
    p1: [f64; N],
    m0: [f64; N],
    m1: [f64; N],
}

impl<const N: usize> Segment<N> {
    fn position(&self, u: f64) -> [f64; N] {
        let (u2, u3) = (u * u, u * u * u);
        let (h00, h10) = (2.0 * u3 - 3.0 * u2 + 1.0, u3 - 2.0 * u2 + u);
        let (h01, h11) = (-2.0 * u3 + 3.0 * u2, u3 - u2);
        std::array::from_fn(|j| {
            h00 * self.p0[j] + h10 * self.m0[j] + h01 * self.p1[j] + h11 * self.m1[j]
        })
    }

    /// `(a, b, c)` of `q'(u) = a u^2 + b u + c` for joint `j`.
    fn derivative(&self, j: usize) -> (f64, f64, f64) {
        let (p0, p1, m0, m1) = (self.p0[j], self.p1[j], self.m0[j], self.m1[j]);
        (
            6.0 * p0 + 3.0 * m0 - 6.0 * p1 + 3.0 * m1,
            -6.0 * p0 - 4.0 * m0 + 6.0 * p1 - 2.0 * m1,
            m0,
        )
    }

    /// `(q'(u), q''(u))` of every joint.
    fn derivatives(&self, u: f64) -> ([f64; N], [f64; N]) {
        let coefficients: [(f64, f64, f64); N] = std::array::from_fn(|j| self.derivative(j));
        (
            coefficients.map(|(a, b, c)| (a * u + b) * u + c),
            coefficients.map(|(a, b, _)| 2.0 * a * u + b),
        )
    }

    /// The largest `|q'|` and `|q''|` of joint `j` over the segment (exact: `q'` is quadratic, `q''`
    /// linear).
    fn bounds(&self, j: usize) -> (f64, f64) {
        let (a, b, c) = self.derivative(j);
        let at = |u: f64| ((a * u + b) * u + c).abs();
        let mut first = at(0.0).max(at(1.0));
        if a != 0.0 {
            let vertex = -b / (2.0 * a);
            if (0.0..=1.0).contains(&vertex) {
                first = first.max(at(vertex));
            }
        }
        (first, b.abs().max((2.0 * a + b).abs()))
    }
}

/// The Catmull-Rom segments through `path` (tangents `(p[k+1] - p[k-1]) / 2`, one-sided at the
/// ends).
fn segments<const N: usize>(path: &[[f64; N]]) -> Vec<Segment<N>> {
    let n = path.len();
    let tangent = |k: usize| -> [f64; N] {
        let (before, after) = (k.saturating_sub(1), (k + 1).min(n - 1));
        let scale = 1.0 / (after - before) as f64;
        std::array::from_fn(|j| (path[after][j] - path[before][j]) * scale)
    };
    (0..n - 1)
        .map(|k| Segment {
            p0: path[k],
            p1: path[k + 1],
            m0: tangent(k),
            m1: tangent(k + 1),
        })
        .collect()
}

/// The largest parameter speed and acceleration that keep every joint within its limits: with
/// `|q'| <= M1` and `|q''| <= M2`, `q_dot = q' s_dot` and `q_ddot = q' s_ddot + q'' s_dot^2` stay
/// within `v` and `a` for `s_dot <= min(v / M1, sqrt(a / (2 M2)))` and `|s_ddot| <= a / (2 M1)`.
fn parameter_limits<const N: usize>(
    segments: &[Segment<N>],
    velocity: &[f64; N],
    acceleration: f64,
) -> (f64, f64) {
    let (mut speed, mut accel) = (f64::INFINITY, f64::INFINITY);
    for (j, limit) in velocity.iter().enumerate() {
        let (m1, m2) = segments
            .iter()
            .map(|s| s.bounds(j))
            .fold((0.0, 0.0), |m, b| (f64::max(m.0, b.0), f64::max(m.1, b.1)));
        if m1 > 0.0 {
            speed = speed.min(limit / m1);
            accel = accel.min(0.5 * acceleration / m1);
        }
        if m2 > 0.0 {
            speed = speed.min((0.5 * acceleration / m2).sqrt());
        }
    }
    (speed, accel)
}

/// Times a dense `path` whose waypoints lie on a smooth curve (thesis §5.2.4, the closed-chain
/// motion followed by IK) without stopping at each waypoint: the C1 Catmull-Rom cubic through the
/// waypoints, its parameter (one unit per segment) driven by one trapezoidal profile whose speed
/// and acceleration bounds keep every joint within `velocity_scale x velocity_limits` and
/// `acceleration_limit` (exactly: the curve's first and second derivatives are bounded in closed
/// form). The trajectory starts and ends at rest and passes through every waypoint; between
/// waypoints it leaves the straight segments by O(step^2 x curvature), so check it, not the
/// path ([`plan_object_motion`](super::plan_object_motion) does). For paths with sharp corners
/// use [`time_parameterise`](super::time_parameterise), which stops at each waypoint.
///
/// Errors as for [`time_parameterise`](super::time_parameterise).
///
/// # Complexity
/// O(N x (waypoints + duration / sample_period)).
pub fn time_parameterise_smooth<const N: usize>(
    path: &[[f64; N]],
    velocity_limits: &[f64; N],
    settings: &TimingSettings,
) -> Result<JointTrajectory<N>, RegraspError> {
    settings.validate()?;
    check_path_and_limits(path, velocity_limits)?;
    let at_rest = |positions| TrajectoryPoint {
        positions,
        velocities: [0.0; N],
        accelerations: [0.0; N],
        time_from_start: 0.0,
    };
    let segments = segments(path);
    let velocity = velocity_limits.map(|v| v * settings.velocity_scale);
    let (speed, accel) = parameter_limits(&segments, &velocity, settings.acceleration_limit);
    if segments.is_empty() || !speed.is_finite() {
        return Ok(JointTrajectory {
            points: vec![at_rest(path[0])],
        });
    }
    let length = segments.len() as f64;
    let profile = Profile::new(speed / length, accel / length);
    let steps = (profile.duration / settings.sample_period).ceil().max(1.0) as usize;
    let mut points = vec![at_rest(path[0])];
    for k in 1..steps {
        let t = profile.duration * k as f64 / steps as f64;
        points.push(sample(&segments, &profile, t));
    }
    let mut last = at_rest(path[path.len() - 1]);
    last.time_from_start = profile.duration;
    points.push(last);
    Ok(JointTrajectory { points })
}

/// The point of the curve at time `t` of `profile` (the parameter's fraction of the length).
fn sample<const N: usize>(
    segments: &[Segment<N>],
    profile: &Profile,
    t: f64,
) -> TrajectoryPoint<N> {
    let length = segments.len() as f64;
    let (fraction, fraction_speed, fraction_accel) = profile.at(t);
    let s = (fraction * length).clamp(0.0, length);
    let index = (s.floor() as usize).min(segments.len() - 1);
    let (segment, u) = (&segments[index], s - index as f64);
    let (first, second) = segment.derivatives(u);
    let (s_dot, s_ddot) = (fraction_speed * length, fraction_accel * length);
    TrajectoryPoint {
        positions: segment.position(u),
        velocities: first.map(|d| d * s_dot),
        accelerations: std::array::from_fn(|j| first[j] * s_ddot + second[j] * s_dot * s_dot),
        time_from_start: t,
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;
    use crate::regrasp::time_parameterise;

    const LIMITS: [f64; 2] = [1.5, 4.0];

    /// `n + 1` waypoints on a smooth curve.
    fn arc(n: usize, radius: f64) -> Vec<[f64; 2]> {
        (0..=n)
            .map(|k| {
                let angle = k as f64 / n as f64 * 1.5;
                [radius * angle.cos(), radius * angle.sin()]
            })
            .collect()
    }

    #[test]
    fn dense_arc_is_faster_than_stopping_at_every_waypoint() {
        let path = arc(40, 1.0);
        let settings = TimingSettings::default();
        let smooth = time_parameterise_smooth(&path, &LIMITS, &settings).unwrap();
        let stopping = time_parameterise(&path, &LIMITS, &settings).unwrap();
        assert!(smooth.duration() < 0.5 * stopping.duration());
    }

    #[test]
    fn the_curve_passes_through_the_waypoints() {
        let path = arc(10, 1.0);
        let segments = segments(&path);
        for (k, segment) in segments.iter().enumerate() {
            assert_eq!(segment.position(0.0), path[k]);
            let end = segment.position(1.0);
            assert!((end[0] - path[k + 1][0]).abs() + (end[1] - path[k + 1][1]).abs() < 1e-12);
        }
    }

    #[test]
    fn single_waypoint_is_one_point() {
        let settings = TimingSettings::default();
        let t = time_parameterise_smooth(&[[0.2, 0.1]], &LIMITS, &settings).unwrap();
        assert_eq!(t.points.len(), 1);
    }

    proptest! {
        #[test]
        fn smooth_timing_keeps_the_limits(
            n in 1usize..30,
            radius in 0.05..2.0f64,
            acceleration in 0.5..4.0f64,
            wobble in 0.0..0.05f64,
        ) {
            let mut path = arc(n, radius);
            for (k, p) in path.iter_mut().enumerate() {
                p[1] += wobble * (k as f64 * 1.7).sin();
            }
            let settings = TimingSettings { acceleration_limit: acceleration, ..TimingSettings::default() };
            let t = time_parameterise_smooth(&path, &LIMITS, &settings).unwrap();
            prop_assert_eq!(t.points[0].positions, path[0]);
            prop_assert_eq!(t.points.last().unwrap().positions, *path.last().unwrap());
            for p in &t.points {
                for (j, limit) in LIMITS.iter().enumerate() {
                    prop_assert!(p.velocities[j].abs() <= limit * (1.0 + 1e-9));
                    prop_assert!(p.accelerations[j].abs() <= acceleration * (1.0 + 1e-9));
                }
            }
            for w in t.points.windows(2) {
                let dt = w[1].time_from_start - w[0].time_from_start;
                prop_assert!(dt > 0.0 && dt <= 0.01 + 1e-12);
                for j in 0..2 {
                    let dv = (w[1].velocities[j] - w[0].velocities[j]).abs();
                    prop_assert!(dv <= acceleration * dt * (1.0 + 1e-6) + 1e-12);
                }
            }
        }
    }
}
