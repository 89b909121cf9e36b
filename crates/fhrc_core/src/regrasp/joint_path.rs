//! Straight joint-space motions and piecewise-linear paths, validated at a fine resolution by edge
//! subdivision (thesis §5.2.4: MotionPlan must return collision-free motions, not only
//! collision-free waypoints).

/// A piecewise-linear path in the joint space of `N` joints: its waypoints, first to last.
pub type JointPath<const N: usize> = Vec<[f64; N]>;

/// Euclidean distance between two configurations (the RRT metric), rad.
pub fn distance<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// The largest single-joint difference `max_j |a_j - b_j|`, rad.
pub fn max_joint_step<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0, |m, (x, y)| f64::max(m, (x - y).abs()))
}

/// The point `a + t (b - a)` of the straight motion from `a` to `b`.
pub fn interpolate<const N: usize>(a: &[f64; N], b: &[f64; N], t: f64) -> [f64; N] {
    std::array::from_fn(|i| a[i] + t * (b[i] - a[i]))
}

/// Number of equal sub-steps that keep every joint's step at most `resolution`: at least 1.
pub fn subdivisions<const N: usize>(a: &[f64; N], b: &[f64; N], resolution: f64) -> usize {
    let steps = (max_joint_step(a, b) / resolution).ceil();
    if steps.is_finite() && steps >= 1.0 {
        steps as usize
    } else {
        1
    }
}

/// Whether the straight motion from `a` to `b` is valid: `is_valid` holds at `b` and at every
/// interior point of a subdivision in which no joint moves more than `resolution` between two
/// consecutive points. `a` itself is not checked (it is the end of the previous motion).
///
/// # Complexity
/// `ceil(max_j |b_j - a_j| / resolution)` calls of `is_valid`.
pub fn motion_is_valid<const N: usize>(
    a: &[f64; N],
    b: &[f64; N],
    resolution: f64,
    is_valid: &mut impl FnMut(&[f64; N]) -> bool,
) -> bool {
    let n = subdivisions(a, b, resolution);
    // Check the far end first: a blocked motion usually fails there or near it.
    if !is_valid(b) {
        return false;
    }
    (1..n).all(|i| is_valid(&interpolate(a, b, i as f64 / n as f64)))
}

/// Whether every waypoint of `path` and every motion between two consecutive waypoints is valid
/// ([`motion_is_valid`] at `resolution`). An empty path is invalid.
pub fn path_is_valid<const N: usize>(
    path: &[[f64; N]],
    resolution: f64,
    is_valid: &mut impl FnMut(&[f64; N]) -> bool,
) -> bool {
    let Some(first) = path.first() else {
        return false;
    };
    is_valid(first)
        && path
            .windows(2)
            .all(|w| motion_is_valid(&w[0], &w[1], resolution, is_valid))
}

/// Length of `path` in the [`distance`] metric.
pub fn path_length<const N: usize>(path: &[[f64; N]]) -> f64 {
    path.windows(2).map(|w| distance(&w[0], &w[1])).sum()
}

/// `path` with every motion subdivided so that no joint moves more than `resolution` between
/// consecutive waypoints (the original waypoints are kept).
pub fn densify<const N: usize>(path: &[[f64; N]], resolution: f64) -> JointPath<N> {
    let mut dense = Vec::with_capacity(path.len());
    dense.extend(path.first().copied());
    for w in path.windows(2) {
        let n = subdivisions(&w[0], &w[1], resolution);
        dense.extend((1..n).map(|i| interpolate(&w[0], &w[1], i as f64 / n as f64)));
        dense.push(w[1]);
    }
    dense
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;

    #[test]
    fn motion_through_a_thin_wall_is_invalid_at_a_fine_resolution() {
        let wall = |q: &[f64; 2]| !(0.49..=0.51).contains(&q[0]);
        let (a, b) = ([0.0, 0.0], [1.0, 0.0]);
        assert!(!motion_is_valid(&a, &b, 0.01, &mut { wall }));
        // Too coarse a resolution steps over the wall: the resolution matters.
        assert!(motion_is_valid(&a, &b, 1.0, &mut { wall }));
    }

    #[test]
    fn empty_path_is_invalid() {
        assert!(!path_is_valid::<3>(&[], 0.1, &mut |_| true));
    }

    proptest! {
        #[test]
        fn densify_keeps_steps_within_resolution_and_length(
            points in prop::collection::vec(prop::array::uniform3(-3.0..3.0f64), 1..6),
            resolution in 0.01..0.5f64,
        ) {
            let dense = densify(&points, resolution);
            prop_assert_eq!(dense.first(), points.first());
            prop_assert_eq!(dense.last(), points.last());
            for w in dense.windows(2) {
                prop_assert!(max_joint_step(&w[0], &w[1]) <= resolution * (1.0 + 1e-9));
            }
            prop_assert!((path_length(&dense) - path_length(&points)).abs() < 1e-9);
        }

        #[test]
        fn motion_checks_every_sub_step(
            a in prop::array::uniform4(-2.0..2.0f64),
            b in prop::array::uniform4(-2.0..2.0f64),
            resolution in 0.01..0.3f64,
        ) {
            let mut checked: Vec<[f64; 4]> = Vec::new();
            motion_is_valid(&a, &b, resolution, &mut |q| { checked.push(*q); true });
            checked.push(a);
            checked.sort_by(|x, y| distance(x, &a).total_cmp(&distance(y, &a)));
            for w in checked.windows(2) {
                prop_assert!(max_joint_step(&w[0], &w[1]) <= resolution * (1.0 + 1e-9));
            }
        }
    }
}
