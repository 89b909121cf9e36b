//! RRT-Connect (Kuffner & LaValle 2000, the BiRRT the thesis uses for MotionPlan in Algorithm 1,
//! §5.2.4) in the joint space of one arm (7 joints) or both (14), generic over the validity check.

use std::time::{Duration, Instant};

use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use super::error::{RegraspError, require_setting};
use super::joint_path::{JointPath, distance, interpolate, motion_is_valid};

/// Settings of [`rrt_connect`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RrtSettings {
    /// Largest extension of a tree towards a sample, rad (Euclidean in joint space; default 0.5).
    pub step_size: f64,
    /// Largest single-joint step between two configurations checked along a motion, rad (default
    /// 0.02, about 2 cm at the gripper with the arm stretched out).
    pub resolution: f64,
    /// Iterations (samples drawn) before giving up (default 20 000).
    pub max_iterations: usize,
    /// Wall-clock budget, s (default 2).
    pub time_budget: f64,
}

impl Default for RrtSettings {
    fn default() -> Self {
        Self {
            step_size: 0.5,
            resolution: 0.02,
            max_iterations: 20_000,
            time_budget: 2.0,
        }
    }
}

impl RrtSettings {
    /// Checks that the step, the resolution and the time budget are finite and positive.
    pub fn validate(&self) -> Result<(), RegraspError> {
        let positive = |v: f64| v.is_finite() && v > 0.0;
        require_setting(positive(self.step_size), "step_size", self.step_size, "> 0")?;
        require_setting(
            positive(self.resolution),
            "resolution",
            self.resolution,
            "> 0",
        )?;
        require_setting(
            positive(self.time_budget),
            "time_budget",
            self.time_budget,
            "> 0 s",
        )
    }
}

/// The box of joint space that samples are drawn from (the joints' position limits).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointBounds<const N: usize> {
    /// Lower limits.
    pub lower: [f64; N],
    /// Upper limits (each `>= lower`).
    pub upper: [f64; N],
}

impl<const N: usize> JointBounds<N> {
    /// Whether every joint of `q` lies within its bounds.
    pub fn contains(&self, q: &[f64; N]) -> bool {
        (0..N).all(|i| (self.lower[i]..=self.upper[i]).contains(&q[i]))
    }

    /// A configuration drawn uniformly from the box.
    pub fn sample(&self, rng: &mut impl Rng) -> [f64; N] {
        std::array::from_fn(|i| {
            if self.upper[i] > self.lower[i] {
                rng.random_range(self.lower[i]..=self.upper[i])
            } else {
                self.lower[i]
            }
        })
    }

    fn validate(&self) -> Result<(), RegraspError> {
        let ok = (0..N).all(|i| {
            self.lower[i].is_finite() && self.upper[i].is_finite() && self.lower[i] <= self.upper[i]
        });
        if ok {
            Ok(())
        } else {
            Err(RegraspError::BadInput {
                what: "bounds".into(),
                reason: "need finite lower <= upper for every joint".into(),
            })
        }
    }
}

/// A path found by [`rrt_connect`], with what it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct RrtPath<const N: usize> {
    /// Waypoints from the start to the goal (both included); every motion between consecutive
    /// waypoints was checked at the settings' resolution.
    pub path: JointPath<N>,
    /// Iterations spent (0: the straight motion was valid).
    pub iterations: usize,
    /// Nodes in both trees.
    pub nodes: usize,
}

/// A tree of configurations rooted at the start or the goal (also the closed-chain search's).
#[derive(Debug, Clone)]
pub(crate) struct Tree<const N: usize> {
    pub(crate) nodes: Vec<[f64; N]>,
    parents: Vec<usize>,
}

/// The outcome of one extension step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Extension {
    /// The new node (index) is the target.
    Reached(usize),
    /// A new node (index) one step towards the target.
    Advanced(usize),
    /// The step towards the target is blocked.
    Trapped,
}

impl<const N: usize> Tree<N> {
    pub(crate) fn new(root: [f64; N]) -> Self {
        Self {
            nodes: vec![root],
            parents: vec![0],
        }
    }

    /// The node closest to `q` (linear scan: O(nodes x N), fast enough for the few thousand
    /// nodes a query grows).
    pub(crate) fn nearest(&self, q: &[f64; N]) -> usize {
        let squared = |n: &[f64; N]| (0..N).map(|i| (n[i] - q[i]) * (n[i] - q[i])).sum::<f64>();
        let mut best = (0, f64::INFINITY);
        for (index, node) in self.nodes.iter().enumerate() {
            let d = squared(node);
            if d < best.1 {
                best = (index, d);
            }
        }
        best.0
    }

    pub(crate) fn add(&mut self, q: [f64; N], parent: usize) -> usize {
        self.nodes.push(q);
        self.parents.push(parent);
        self.nodes.len() - 1
    }

    /// The configurations from node `index` back to the root.
    pub(crate) fn to_root(&self, mut index: usize) -> JointPath<N> {
        let mut path = vec![self.nodes[index]];
        while index != 0 {
            index = self.parents[index];
            path.push(self.nodes[index]);
        }
        path
    }

    /// One step of at most `step` from the nearest node towards `target` (RRT EXTEND).
    fn extend(
        &mut self,
        target: &[f64; N],
        settings: &RrtSettings,
        is_valid: &mut impl FnMut(&[f64; N]) -> bool,
    ) -> Extension {
        let near = self.nearest(target);
        let from = self.nodes[near];
        let gap = distance(&from, target);
        let (to, reached) = if gap <= settings.step_size {
            (*target, true)
        } else {
            (interpolate(&from, target, settings.step_size / gap), false)
        };
        if !motion_is_valid(&from, &to, settings.resolution, is_valid) {
            return Extension::Trapped;
        }
        let index = self.add(to, near);
        if reached {
            Extension::Reached(index)
        } else {
            Extension::Advanced(index)
        }
    }

    /// Extends towards `target` until it is reached or the way is blocked (RRT-Connect CONNECT).
    fn connect(
        &mut self,
        target: &[f64; N],
        settings: &RrtSettings,
        is_valid: &mut impl FnMut(&[f64; N]) -> bool,
    ) -> Extension {
        loop {
            match self.extend(target, settings, is_valid) {
                Extension::Advanced(_) => continue,
                other => return other,
            }
        }
    }
}

/// RRT-Connect (Kuffner & LaValle 2000; thesis Algorithm 1, MotionPlan, §5.2.4): a path from
/// `start` to `goal` in joint space through configurations where `is_valid` holds, every motion
/// checked at `settings.resolution` ([`motion_is_valid`]).
///
/// The straight motion is tried first. Then two trees grow from the start and the goal: each
/// iteration draws a uniform sample in `bounds`, extends one tree one step towards it, and
/// connects the other tree greedily to the new node; the trees swap roles every iteration.
/// The path is raw: shorten it with [`shortcut`](super::shortcut) before timing it.
///
/// Errors: [`RegraspError::StartInvalid`] / [`GoalInvalid`](RegraspError::GoalInvalid) (outside
/// `bounds` or failing `is_valid`), [`IterationsExhausted`](RegraspError::IterationsExhausted),
/// [`TimeExhausted`](RegraspError::TimeExhausted) (checked every iteration, so a search never runs
/// much longer than `settings.time_budget`), bad settings or non-finite input.
///
/// # Complexity
/// O(iterations x nodes x N) for the nearest-neighbour scans plus the validity checks, at most
/// `step_size / resolution` per extension.
pub fn rrt_connect<const N: usize>(
    start: &[f64; N],
    goal: &[f64; N],
    bounds: &JointBounds<N>,
    settings: &RrtSettings,
    mut is_valid: impl FnMut(&[f64; N]) -> bool,
    rng: &mut impl Rng,
) -> Result<RrtPath<N>, RegraspError> {
    settings.validate()?;
    bounds.validate()?;
    check_endpoints(start, goal, bounds, &mut is_valid)?;
    if motion_is_valid(start, goal, settings.resolution, &mut is_valid) {
        return Ok(RrtPath {
            path: vec![*start, *goal],
            iterations: 0,
            nodes: 2,
        });
    }
    grow_trees(start, goal, bounds, settings, &mut is_valid, rng)
}

fn check_endpoints<const N: usize>(
    start: &[f64; N],
    goal: &[f64; N],
    bounds: &JointBounds<N>,
    is_valid: &mut impl FnMut(&[f64; N]) -> bool,
) -> Result<(), RegraspError> {
    for (q, name) in [(start, "start"), (goal, "goal")] {
        if q.iter().any(|v| !v.is_finite()) {
            return Err(RegraspError::BadInput {
                what: name.into(),
                reason: "not finite".into(),
            });
        }
    }
    if !(bounds.contains(start) && is_valid(start)) {
        return Err(RegraspError::StartInvalid);
    }
    if !(bounds.contains(goal) && is_valid(goal)) {
        return Err(RegraspError::GoalInvalid);
    }
    Ok(())
}

fn grow_trees<const N: usize>(
    start: &[f64; N],
    goal: &[f64; N],
    bounds: &JointBounds<N>,
    settings: &RrtSettings,
    is_valid: &mut impl FnMut(&[f64; N]) -> bool,
    rng: &mut impl Rng,
) -> Result<RrtPath<N>, RegraspError> {
    let began = Instant::now();
    let budget = Duration::from_secs_f64(settings.time_budget);
    let mut trees = [Tree::new(*start), Tree::new(*goal)];
    for iteration in 0..settings.max_iterations {
        let nodes = trees[0].nodes.len() + trees[1].nodes.len();
        if began.elapsed() >= budget {
            return Err(RegraspError::TimeExhausted {
                budget,
                iterations: iteration,
                nodes,
            });
        }
        let grown = iteration % 2;
        let [a, b] = &mut trees;
        let (tree, other) = if grown == 0 { (a, b) } else { (b, a) };
        let sample = bounds.sample(rng);
        let new = match tree.extend(&sample, settings, is_valid) {
            Extension::Reached(i) | Extension::Advanced(i) => i,
            Extension::Trapped => continue,
        };
        let target = tree.nodes[new];
        if let Extension::Reached(met) = other.connect(&target, settings, is_valid) {
            let (from_start, from_goal) = if grown == 0 { (new, met) } else { (met, new) };
            return Ok(RrtPath {
                path: joined(&trees, from_start, from_goal),
                iterations: iteration + 1,
                nodes: trees[0].nodes.len() + trees[1].nodes.len(),
            });
        }
    }
    Err(RegraspError::IterationsExhausted {
        iterations: settings.max_iterations,
        nodes: trees[0].nodes.len() + trees[1].nodes.len(),
    })
}

/// The start tree's branch to `from_start` followed by the goal tree's branch from `from_goal`
/// (the same configuration, kept once).
fn joined<const N: usize>(
    trees: &[Tree<N>; 2],
    from_start: usize,
    from_goal: usize,
) -> JointPath<N> {
    let mut path = trees[0].to_root(from_start);
    path.reverse();
    path.extend(trees[1].to_root(from_goal).into_iter().skip(1));
    path
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::regrasp::joint_path::path_is_valid;

    const BOX: JointBounds<2> = JointBounds {
        lower: [-1.0, -1.0],
        upper: [1.0, 1.0],
    };

    /// Outside a wall at x in [-0.1, 0.1] with a gap at y in [0.7, 0.9].
    fn wall(q: &[f64; 2]) -> bool {
        q[0].abs() > 0.1 || (0.7..=0.9).contains(&q[1])
    }

    /// [`wall`] padded by 0.02 (more than a 0.01 step cuts into a corner): what the planner
    /// checks, so that a finer check of its path against [`wall`] must pass.
    fn padded(q: &[f64; 2]) -> bool {
        q[0].abs() > 0.12 || (0.72..=0.88).contains(&q[1])
    }

    fn settings() -> RrtSettings {
        RrtSettings {
            step_size: 0.2,
            resolution: 0.01,
            max_iterations: 5000,
            time_budget: 5.0,
        }
    }

    #[test]
    fn straight_motion_is_returned_without_search() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let found = rrt_connect(&[0.5, 0.0], &[0.9, 0.3], &BOX, &settings(), wall, &mut rng);
        let found = found.unwrap();
        assert_eq!((found.path.len(), found.iterations), (2, 0));
    }

    #[test]
    fn path_through_the_gap_of_a_wall_is_valid() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let (start, goal) = ([-0.8, -0.8], [0.8, -0.8]);
        let found = rrt_connect(&start, &goal, &BOX, &settings(), padded, &mut rng).unwrap();
        assert_eq!(found.path.first(), Some(&start));
        assert_eq!(found.path.last(), Some(&goal));
        assert!(found.iterations > 0);
        assert!(path_is_valid(&found.path, 0.002, &mut wall));
        assert!(found.path.iter().any(|q| q[1] > 0.6), "must pass the gap");
    }

    #[test]
    fn colliding_start_and_goal_are_refused() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let s = settings();
        let start = rrt_connect(&[0.0, 0.0], &[0.8, 0.0], &BOX, &s, wall, &mut rng);
        assert_eq!(start, Err(RegraspError::StartInvalid));
        let goal = rrt_connect(&[0.8, 0.0], &[0.0, 0.0], &BOX, &s, wall, &mut rng);
        assert_eq!(goal, Err(RegraspError::GoalInvalid));
        let outside = rrt_connect(&[0.8, 0.0], &[1.5, 0.0], &BOX, &s, wall, &mut rng);
        assert_eq!(outside, Err(RegraspError::GoalInvalid));
    }

    #[test]
    fn closed_wall_exhausts_the_iterations() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let s = RrtSettings {
            max_iterations: 300,
            ..settings()
        };
        let closed = |q: &[f64; 2]| q[0].abs() > 0.1;
        let found = rrt_connect(&[-0.8, 0.0], &[0.8, 0.0], &BOX, &s, closed, &mut rng);
        assert!(matches!(
            found,
            Err(RegraspError::IterationsExhausted {
                iterations: 300,
                ..
            })
        ));
    }

    #[test]
    fn closed_wall_stops_at_the_time_budget() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let s = RrtSettings {
            max_iterations: usize::MAX,
            time_budget: 0.05,
            ..settings()
        };
        let closed = |q: &[f64; 2]| q[0].abs() > 0.1;
        let began = Instant::now();
        let found = rrt_connect(&[-0.8, 0.0], &[0.8, 0.0], &BOX, &s, closed, &mut rng);
        assert!(matches!(found, Err(RegraspError::TimeExhausted { .. })));
        assert!(began.elapsed() < Duration::from_secs(2));
    }

    #[test]
    fn bad_settings_are_errors() {
        let mut rng = ChaCha8Rng::seed_from_u64(6);
        for s in [
            RrtSettings {
                step_size: 0.0,
                ..settings()
            },
            RrtSettings {
                resolution: f64::NAN,
                ..settings()
            },
            RrtSettings {
                time_budget: -1.0,
                ..settings()
            },
        ] {
            let found = rrt_connect(&[0.5, 0.0], &[0.9, 0.3], &BOX, &s, wall, &mut rng);
            assert!(matches!(found, Err(RegraspError::BadSetting { .. })));
        }
    }

    #[test]
    fn fourteen_joints_plan_around_a_slab() {
        let bounds = JointBounds {
            lower: [-1.0; 14],
            upper: [1.0; 14],
        };
        // Joints 0 and 7 may not both be near zero: a slab crossed only away from the origin.
        let valid = |q: &[f64; 14]| q[0].abs() > 0.22 || q[7].abs() > 0.32;
        let exact = |q: &[f64; 14]| q[0].abs() > 0.2 || q[7].abs() > 0.3;
        let (mut start, mut goal) = ([0.0; 14], [0.0; 14]);
        (start[0], goal[0]) = (-0.8, 0.8);
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let found = rrt_connect(&start, &goal, &bounds, &settings(), valid, &mut rng).unwrap();
        assert!(path_is_valid(&found.path, 0.002, &mut { exact }));
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]
        #[test]
        fn found_paths_are_valid_and_end_where_asked(
            seed in 0u64..1000,
            start_y in -0.9..0.9f64,
            goal_y in -0.9..0.9f64,
        ) {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let (start, goal) = ([-0.7, start_y], [0.7, goal_y]);
            let found = rrt_connect(&start, &goal, &BOX, &settings(), padded, &mut rng).unwrap();
            prop_assert_eq!(found.path.first(), Some(&start));
            prop_assert_eq!(found.path.last(), Some(&goal));
            prop_assert!(found.path.iter().all(|q| BOX.contains(q)));
            prop_assert!(path_is_valid(&found.path, 0.002, &mut wall));
        }
    }
}
