//! Thinning a timed trajectory for a reply: the planners time their motions for a 100 Hz follower
//! (thesis §5.2.4), but a ROS service reply carrying every point would be needlessly large
//! (before the rustdds fix in vendor/, replies beyond about 64 KB never arrived), so replies carry a point every
//! `period` and the follower interpolates between them.

use super::time_parameterisation::{JointTrajectory, TrajectoryPoint};

/// Largest distance, in any joint, between a point of the planned trajectory and the follower's
/// cubic Hermite interpolation of the kept points at its time, rad. The planned path is the one
/// collision-checked (with the held object stable) at a fine resolution; thinning must not let
/// the robot leave it: spread over a 1 m arm, 2 mrad per joint is a few millimetres.
pub const MAX_FOLLOW_DEVIATION: f64 = 0.002;

/// The indices of the points of `trajectory` kept for a reply: the first, the last, those at the
/// `event_times` (exactly equal times), others at least `period` apart (the period grown to
/// `duration / (max_points - events - 2)` when that is longer, so that about `max_points` remain),
/// and then every point needed for the follower's interpolation of the kept points (cubic Hermite
/// on positions and velocities, [`hermite`], as baxter_bridge follows them) to stay within
/// [`MAX_FOLLOW_DEVIATION`] of every point dropped: those may exceed `max_points`.
///
/// # Complexity
/// O(points x events) for the period, O(points^2) at worst for the deviation (each kept stretch
/// is split at its worst point until it fits).
pub fn thin_indices<const N: usize>(
    trajectory: &JointTrajectory<N>,
    event_times: &[f64],
    period: f64,
    max_points: usize,
) -> Vec<usize> {
    let points = &trajectory.points;
    let budget = max_points.saturating_sub(event_times.len() + 2).max(1);
    let period = period.max(trajectory.duration() / budget as f64);
    let mut kept = Vec::new();
    let mut next = 0.0;
    for (i, p) in points.iter().enumerate() {
        let at_event = event_times.contains(&p.time_from_start);
        if i == 0 || i + 1 == points.len() || at_event || p.time_from_start >= next {
            kept.push(i);
            next = p.time_from_start + period;
        }
    }
    within_follow_deviation(points, &kept)
}

/// `kept` with the points added that keep the follower within [`MAX_FOLLOW_DEVIATION`].
fn within_follow_deviation<const N: usize>(
    points: &[TrajectoryPoint<N>],
    kept: &[usize],
) -> Vec<usize> {
    let mut refined = Vec::with_capacity(kept.len());
    for pair in kept.windows(2) {
        refined.push(pair[0]);
        split_until_followed(points, pair[0], pair[1], &mut refined);
    }
    refined.extend(kept.last());
    refined
}

/// Pushes, in order, the points strictly between `a` and `b` needed so that each stretch's
/// interpolation stays within [`MAX_FOLLOW_DEVIATION`] of the points it skips.
fn split_until_followed<const N: usize>(
    points: &[TrajectoryPoint<N>],
    a: usize,
    b: usize,
    out: &mut Vec<usize>,
) {
    let worst = (a + 1..b)
        .map(|i| (i, deviation(&points[a], &points[b], &points[i])))
        .max_by(|x, y| x.1.total_cmp(&y.1));
    if let Some((i, d)) = worst
        && d > MAX_FOLLOW_DEVIATION
    {
        split_until_followed(points, a, i, out);
        out.push(i);
        split_until_followed(points, i, b, out);
    }
}

fn deviation<const N: usize>(
    a: &TrajectoryPoint<N>,
    b: &TrajectoryPoint<N>,
    p: &TrajectoryPoint<N>,
) -> f64 {
    let followed = hermite(a, b, p.time_from_start);
    let gaps = followed
        .iter()
        .zip(&p.positions)
        .map(|(f, q)| (f - q).abs());
    gaps.fold(0.0, f64::max)
}

/// The follower's positions at `t` between points `a` and `b`: the cubic Hermite spline through
/// their positions with their velocities (baxter_bridge's `TimedPath::sample`).
pub fn hermite<const N: usize>(a: &TrajectoryPoint<N>, b: &TrajectoryPoint<N>, t: f64) -> [f64; N] {
    let h = b.time_from_start - a.time_from_start;
    if h <= 0.0 {
        return a.positions;
    }
    let s = ((t - a.time_from_start) / h).clamp(0.0, 1.0);
    let (s2, s3) = (s * s, s * s * s);
    let (h00, h10) = (2.0 * s3 - 3.0 * s2 + 1.0, s3 - 2.0 * s2 + s);
    let (h01, h11) = (-2.0 * s3 + 3.0 * s2, s3 - s2);
    std::array::from_fn(|j| {
        h00 * a.positions[j]
            + h10 * h * a.velocities[j]
            + h01 * b.positions[j]
            + h11 * h * b.velocities[j]
    })
}

/// The points of [`thin_indices`].
pub fn thin_trajectory<'t, const N: usize>(
    trajectory: &'t JointTrajectory<N>,
    event_times: &[f64],
    period: f64,
    max_points: usize,
) -> Vec<&'t TrajectoryPoint<N>> {
    thin_indices(trajectory, event_times, period, max_points)
        .into_iter()
        .map(|i| &trajectory.points[i])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(n: usize, dt: f64) -> JointTrajectory<1> {
        JointTrajectory {
            points: (0..n)
                .map(|i| TrajectoryPoint {
                    positions: [i as f64],
                    velocities: [1.0 / dt],
                    accelerations: [0.0],
                    time_from_start: i as f64 * dt,
                })
                .collect(),
        }
    }

    #[test]
    fn thinning_keeps_the_ends_the_events_and_a_point_every_period() {
        let trajectory = line(101, 0.01);
        let kept = thin_indices(&trajectory, &[0.37], 0.1, 1000);
        assert_eq!(kept.first(), Some(&0));
        assert_eq!(kept.last(), Some(&100));
        assert!(kept.contains(&37));
        assert!(kept.len() <= 13, "{kept:?}");
        for w in kept.windows(2) {
            assert!(w[1] > w[0]);
        }
    }

    /// A joint swinging on a sine: its Hermite interpolation over long stretches leaves the path.
    fn swing(n: usize, dt: f64) -> JointTrajectory<1> {
        JointTrajectory {
            points: (0..n)
                .map(|i| {
                    let t = i as f64 * dt;
                    TrajectoryPoint {
                        positions: [(3.0 * t).sin()],
                        velocities: [3.0 * (3.0 * t).cos()],
                        accelerations: [0.0],
                        time_from_start: t,
                    }
                })
                .collect(),
        }
    }

    #[test]
    fn the_follower_stays_on_the_planned_path_between_kept_points() {
        let trajectory = swing(1001, 0.01);
        let kept = thin_indices(&trajectory, &[], 0.1, 5);
        assert!(
            kept.len() > 7,
            "the budget of 5 would leave the path: {kept:?}"
        );
        for pair in kept.windows(2) {
            let (a, b) = (&trajectory.points[pair[0]], &trajectory.points[pair[1]]);
            for p in &trajectory.points[pair[0]..=pair[1]] {
                let followed = hermite(a, b, p.time_from_start)[0];
                assert!((followed - p.positions[0]).abs() <= MAX_FOLLOW_DEVIATION);
            }
        }
    }

    #[test]
    fn hermite_meets_its_ends_with_their_velocities() {
        let t = swing(2, 0.3);
        let (a, b) = (&t.points[0], &t.points[1]);
        assert_eq!(hermite(a, b, 0.0), a.positions);
        assert!((hermite(a, b, 0.3)[0] - b.positions[0]).abs() < 1e-12);
        let slope = (hermite(a, b, 1e-6)[0] - a.positions[0]) / 1e-6;
        assert!((slope - a.velocities[0]).abs() < 1e-4);
    }

    #[test]
    fn a_long_trajectory_is_thinned_to_the_point_budget() {
        let trajectory = line(10_001, 0.01);
        let kept = thin_indices(&trajectory, &[], 0.1, 50);
        assert!(kept.len() <= 51, "{}", kept.len());
    }
}
