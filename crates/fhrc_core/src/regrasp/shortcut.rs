//! Path post-processing for MotionPlan (thesis Algorithm 1, §5.2.4): random shortcuts between
//! points anywhere on the path, then greedy removal of the waypoints a straight motion can skip.
//! Both keep the path valid at the given resolution and never lengthen it.

use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use super::joint_path::{JointPath, distance, interpolate, motion_is_valid};

/// Settings of [`shortcut`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ShortcutSettings {
    /// Random shortcut attempts (default 200).
    pub attempts: usize,
}

impl Default for ShortcutSettings {
    fn default() -> Self {
        Self { attempts: 200 }
    }
}

/// A point on `path` at arc length `s`: the index of its segment and the configuration.
fn point_at<const N: usize>(path: &[[f64; N]], mut s: f64) -> (usize, [f64; N]) {
    for (i, w) in path.windows(2).enumerate() {
        let length = distance(&w[0], &w[1]);
        if s <= length && length > 0.0 {
            return (i, interpolate(&w[0], &w[1], s / length));
        }
        s -= length;
    }
    let last = path.len().saturating_sub(2);
    (last, path[path.len() - 1])
}

/// Random shortcutting (Geraerts & Overmars 2007): `settings.attempts` times, two points are drawn
/// uniformly by arc length on the path; when the straight motion between them is valid
/// ([`motion_is_valid`] at `resolution`), the part of the path between them is replaced by it. Endpoints are kept,
/// the length never grows (triangle inequality), and the path stays valid.
///
/// # Complexity
/// `attempts` x (O(waypoints) + one motion check).
pub fn shortcut<const N: usize>(
    path: &[[f64; N]],
    settings: &ShortcutSettings,
    resolution: f64,
    mut is_valid: impl FnMut(&[f64; N]) -> bool,
    rng: &mut impl Rng,
) -> JointPath<N> {
    let mut path = path.to_vec();
    for _ in 0..settings.attempts {
        let length: f64 = path.windows(2).map(|w| distance(&w[0], &w[1])).sum();
        if path.len() < 3 || length <= 0.0 {
            break;
        }
        let (s1, s2) = (rng.random_range(0.0..length), rng.random_range(0.0..length));
        let ((i, a), (j, b)) = (point_at(&path, s1.min(s2)), point_at(&path, s1.max(s2)));
        if j <= i || !motion_is_valid(&a, &b, resolution, &mut is_valid) {
            continue;
        }
        let mut shorter = path[..=i].to_vec();
        shorter.extend([a, b]);
        shorter.extend_from_slice(&path[j + 1..]);
        path = shorter;
    }
    path
}

/// Smoothing by vertex reduction: from each kept waypoint, skips to the farthest later waypoint
/// the straight motion reaches validly, so collinear and needless corners disappear (each corner is
/// a stop of the time parameterisation). Deterministic; keeps the endpoints; never lengthens.
///
/// # Complexity
/// O(waypoints^2) motion checks in the worst case, O(waypoints) when few can be skipped.
pub fn simplify<const N: usize>(
    path: &[[f64; N]],
    resolution: f64,
    mut is_valid: impl FnMut(&[f64; N]) -> bool,
) -> JointPath<N> {
    let Some(&first) = path.first() else {
        return Vec::new();
    };
    let mut kept = vec![first];
    let mut from = 0;
    while from + 1 < path.len() {
        let reach = (from + 2..path.len())
            .rev()
            .find(|&to| motion_is_valid(&path[from], &path[to], resolution, &mut is_valid))
            .unwrap_or(from + 1);
        kept.push(path[reach]);
        from = reach;
    }
    kept
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::regrasp::joint_path::{path_is_valid, path_length};

    /// Outside a square obstacle at [-0.3, 0.3]^2.
    fn free(q: &[f64; 2]) -> bool {
        q[0].abs() > 0.3 || q[1].abs() > 0.3
    }

    /// [`free`] with the obstacle padded by 0.02, more than a step of the 0.01 resolution can
    /// cut into a corner between two checked points: what the planner checks.
    fn padded(q: &[f64; 2]) -> bool {
        q[0].abs() > 0.32 || q[1].abs() > 0.32
    }

    /// A valid zig-zag detour around the obstacle.
    fn detour() -> JointPath<2> {
        vec![
            [-1.0, 0.0],
            [-0.9, 0.5],
            [-0.6, 0.9],
            [-0.3, 0.5],
            [0.0, 0.9],
            [0.4, 0.6],
            [0.5, 0.95],
            [1.0, 0.0],
        ]
    }

    #[test]
    fn shortcut_shortens_a_detour() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let path = detour();
        assert!(path_is_valid(&path, 0.01, &mut free));
        let short = shortcut(&path, &ShortcutSettings::default(), 0.01, padded, &mut rng);
        assert!(path_length(&short) < 0.9 * path_length(&path));
        assert!(path_is_valid(&short, 0.002, &mut free));
    }

    #[test]
    fn simplify_drops_collinear_waypoints() {
        let path = vec![[0.0, 0.0], [0.5, 0.5], [1.0, 1.0], [1.0, 2.0]];
        let kept = simplify(&path, 0.01, |_: &[f64; 2]| true);
        assert_eq!(kept, vec![[0.0, 0.0], [1.0, 2.0]]);
    }

    #[test]
    fn simplify_keeps_a_needed_corner() {
        let path = vec![[-1.0, 0.0], [-1.0, 1.0], [1.0, 1.0], [1.0, 0.0]];
        let kept = simplify(&path, 0.01, padded);
        assert!(kept.len() >= 3, "{kept:?}");
        assert!(path_is_valid(&kept, 0.01, &mut free));
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(32))]
        #[test]
        fn shortcut_and_simplify_keep_ends_validity_and_never_lengthen(
            seed in 0u64..10_000,
            attempts in 0usize..100,
        ) {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let path = detour();
            let settings = ShortcutSettings { attempts };
            let short = shortcut(&path, &settings, 0.01, padded, &mut rng);
            let simple = simplify(&short, 0.01, padded);
            for p in [&short, &simple] {
                prop_assert_eq!(p.first(), path.first());
                prop_assert_eq!(p.last(), path.last());
                prop_assert!(path_is_valid(p, 0.002, &mut free));
            }
            prop_assert!(path_length(&short) <= path_length(&path) + 1e-9);
            prop_assert!(path_length(&simple) <= path_length(&short) + 1e-9);
        }
    }
}
