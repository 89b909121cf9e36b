//! Thinning a timed trajectory for a reply: the planners time their motions for a 100 Hz follower
//! (thesis §5.2.4), but a ROS service reply carrying every point would be needlessly large
//! (before the rustdds fix in vendor/, replies beyond about 64 KB never arrived), so replies carry a point every
//! `period` and the follower interpolates between them.

use super::time_parameterisation::{JointTrajectory, TrajectoryPoint};

/// The indices of the points of `trajectory` kept for a reply: the first, the last, those at the
/// `event_times` (exactly equal times), and others at least `period` apart, the period grown to
/// `duration / (max_points - events - 2)` when that is longer so that at most about `max_points`
/// remain.
///
/// # Complexity
/// O(points x events).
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
    kept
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
                    velocities: [0.0],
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

    #[test]
    fn a_long_trajectory_is_thinned_to_the_point_budget() {
        let trajectory = line(10_001, 0.01);
        let kept = thin_indices(&trajectory, &[], 0.1, 50);
        assert!(kept.len() <= 51, "{}", kept.len());
    }
}
