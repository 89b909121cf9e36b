//! A search for closed-chain motions of an object held by both grippers (thesis §5.2.4: "project
//! onto the constraint"), for when the straight object path of [`follow_object_path`] cannot be
//! followed: RRT-Connect in the 14-joint space of both arms, every new configuration projected
//! onto the closed chain (the left arm places the object, the right arm's IK, seeded where the
//! step put it, closes the chain), in the manner of CBiRRT (Berenson, Srinivasa, Ferguson and
//! Kuffner 2009). The straight path fails where the interpolated object poses make an arm change
//! IK branch (a wrist joint at its limit) or hit something; the search goes around both, and it
//! can end at a given IK solution of the goal pose, not only at the one the straight path reaches.
//!
//! [`follow_object_path`]: super::follow_object_path

use std::time::{Duration, Instant};

use nalgebra::Isometry3;
use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use super::baxter_scene::{BimanualConfiguration, concat, split};
use super::error::{RegraspError, require_setting};
use super::joint_path::{JointPath, distance, max_joint_step};
use super::rrt_connect::{JointBounds, Tree};
use crate::robot::{ARM_DOF, BimanualGrasp, BimanualIk, IkSettings, IkSolver};

/// Settings of [`search_closed_chain`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ClosedChainSearchSettings {
    /// Whether a closed-chain motion whose straight object path fails is searched for (default
    /// true).
    pub enabled: bool,
    /// Largest extension of a tree towards a sample, rad (Euclidean over the 14 joints, default
    /// 0.5).
    pub step_size: f64,
    /// Largest step of any joint towards a target before the step is projected onto the chain,
    /// rad (default 0.05). The projection may move a right-arm joint by at most twice this from
    /// the previous configuration (a larger move is another IK branch), so that the straight
    /// joint motion between consecutive configurations leaves the closed chain by well under a
    /// millimetre.
    pub resolution: f64,
    /// Samples drawn before giving up (default 5000; the time budget usually ends it first).
    pub max_iterations: usize,
    /// Wall-clock budget of one search, s (default 0.05: on Baxter holding a board the searches
    /// that succeed take a few milliseconds, and the ones that fail use their whole budget, which
    /// a regrasp's many candidates share).
    pub time_budget: f64,
    /// Probability of steering towards the other tree's root instead of a uniform sample (default
    /// 0.2).
    pub goal_bias: f64,
    /// Shortcut attempts on the path found (default 30).
    pub shortcuts: usize,
}

impl Default for ClosedChainSearchSettings {
    fn default() -> Self {
        Self {
            enabled: true,
            step_size: 0.5,
            resolution: 0.05,
            max_iterations: 5000,
            time_budget: 0.05,
            goal_bias: 0.2,
            shortcuts: 30,
        }
    }
}

impl ClosedChainSearchSettings {
    /// Checks that the steps and the budget are finite and positive and the bias a probability.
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
        )?;
        require_setting(
            (0.0..=1.0).contains(&self.goal_bias),
            "goal_bias",
            self.goal_bias,
            "in [0, 1]",
        )
    }
}

/// The closed-chain constraint of one bimanual grasp: where the left arm puts the object, and the
/// right arm's IK that closes the chain there.
struct Projection<'a> {
    ik: &'a BimanualIk<ARM_DOF>,
    /// The right arm's solver with a single attempt from the seed: a random restart would land on
    /// another IK branch, which is a jump, not a projection.
    right: IkSolver<ARM_DOF>,
    grasp: BimanualGrasp,
    left_inverse: Isometry3<f64>,
    max_jump: f64,
}

impl<'a> Projection<'a> {
    fn new(ik: &'a BimanualIk<ARM_DOF>, grasp: &BimanualGrasp, resolution: f64) -> Self {
        let settings = IkSettings {
            max_attempts: 1,
            ..*ik.right().settings()
        };
        Self {
            ik,
            right: IkSolver::new(ik.right().chain().clone(), settings),
            grasp: *grasp,
            left_inverse: grasp.left.inverse(),
            max_jump: 2.0 * resolution,
        }
    }

    /// The object's pose where the left gripper of `q` holds it.
    fn object_pose(&self, q: &BimanualConfiguration) -> Isometry3<f64> {
        let (left, _) = split(q);
        self.ik.left().chain().pose_unchecked(&left) * self.left_inverse
    }

    /// `seed`'s left arm, and the right arm's IK from `seed`'s right arm to its grasp on the object
    /// the left arm places; `None` when it does not converge or some joint lands more than the
    /// jump limit away from `previous`.
    fn project(
        &self,
        seed: &BimanualConfiguration,
        previous: &BimanualConfiguration,
        rng: &mut impl Rng,
    ) -> Option<(BimanualConfiguration, Isometry3<f64>)> {
        let (left, right) = split(seed);
        let pose = self.object_pose(seed);
        let solution = self
            .right
            .solve(&(pose * self.grasp.right), Some(&right), rng);
        let q = concat(&left, &solution.ok()?.q);
        (max_joint_step(&q, previous) <= self.max_jump).then_some((q, pose))
    }
}

/// What a steer did.
struct Steered {
    /// The configurations reached, in order, `from` excluded.
    chain: Vec<BimanualConfiguration>,
    /// Whether the last one is within one resolution step of the target.
    reached: bool,
}

/// The search's fixed parts: the constraint, the caller's check and the settings.
struct Search<'a, C> {
    projection: Projection<'a>,
    check: C,
    settings: ClosedChainSearchSettings,
}

impl<C: FnMut(&BimanualConfiguration, &Isometry3<f64>) -> bool> Search<'_, C> {
    /// From `from` (on the chain) towards `target` in steps of at most `resolution` per joint,
    /// each projected onto the chain and checked, until `target` is within one step (reached),
    /// `limit` (Euclidean) has been travelled, or a step fails or stops approaching the target.
    fn steer(
        &mut self,
        from: &BimanualConfiguration,
        target: &BimanualConfiguration,
        limit: f64,
        rng: &mut impl Rng,
    ) -> Steered {
        let resolution = self.settings.resolution;
        let (mut chain, mut now, mut travelled) = (Vec::new(), *from, 0.0);
        loop {
            let gap = max_joint_step(&now, target);
            if gap <= resolution {
                return Steered {
                    chain,
                    reached: true,
                };
            }
            if travelled >= limit {
                break;
            }
            let t = resolution / gap;
            let seed = std::array::from_fn(|i| now[i] + t * (target[i] - now[i]));
            let Some((q, pose)) = self.projection.project(&seed, &now, rng) else {
                break;
            };
            let approaches = distance(&q, target) < distance(&now, target) - 1e-9;
            if !approaches || !(self.check)(&q, &pose) {
                break;
            }
            travelled += distance(&now, &q);
            chain.push(q);
            now = q;
        }
        Steered {
            chain,
            reached: false,
        }
    }

    /// `path` with shortcuts: random pairs of its waypoints joined by a steer where that reaches.
    fn shortcut(
        &mut self,
        mut path: JointPath<{ 2 * ARM_DOF }>,
        deadline: Instant,
        rng: &mut impl Rng,
    ) -> JointPath<{ 2 * ARM_DOF }> {
        for _ in 0..self.settings.shortcuts {
            if path.len() < 3 || Instant::now() >= deadline {
                break;
            }
            let i = rng.random_range(0..path.len() - 2);
            let j = rng.random_range(i + 2..path.len());
            let steered = self.steer(&path[i], &path[j], f64::INFINITY, rng);
            let old = path_length(&path[i..=j]);
            let mut new = vec![path[i]];
            new.extend(&steered.chain);
            new.push(path[j]);
            if steered.reached && path_length(&new) < old {
                path.splice(i..=j, new);
            }
        }
        path
    }
}

/// Appends `chain` to `tree`, each node the child of the one before it, the first a child of
/// `parent`; the index of the last node (`parent` when `chain` is empty).
fn append(
    tree: &mut Tree<{ 2 * ARM_DOF }>,
    parent: usize,
    chain: &[BimanualConfiguration],
) -> usize {
    chain.iter().fold(parent, |last, q| tree.add(*q, last))
}

fn path_length(path: &[BimanualConfiguration]) -> f64 {
    path.windows(2).map(|w| distance(&w[0], &w[1])).sum()
}

/// The joint bounds of both arms, left then right.
fn bimanual_bounds(ik: &BimanualIk<ARM_DOF>) -> JointBounds<{ 2 * ARM_DOF }> {
    let (left, right) = (ik.left().chain().limits(), ik.right().chain().limits());
    let range = |i: usize| {
        if i < ARM_DOF {
            left[i].sampling_range()
        } else {
            right[i - ARM_DOF].sampling_range()
        }
    };
    JointBounds {
        lower: std::array::from_fn(|i| range(i).0),
        upper: std::array::from_fn(|i| range(i).1),
    }
}

/// A closed-chain motion of an object held by both grippers with `grasp`, from `start` to `goal`
/// (both holding it; RRT-Connect with every configuration projected onto the closed chain, see
/// the module doc). Consecutive configurations differ by at most twice `settings.resolution` in
/// any joint and every one passes `check(q, object_pose)` (collision-free, the object stable
/// under gravity). The path found is shortcut.
///
/// Errors: [`RegraspError::StartInvalid`] / [`GoalInvalid`](RegraspError::GoalInvalid) when
/// `check` rejects an end; [`IterationsExhausted`](RegraspError::IterationsExhausted) and
/// [`TimeExhausted`](RegraspError::TimeExhausted); bad settings.
///
/// # Complexity
/// Per iteration one nearest-node scan of each tree and one single-attempt right-arm IK and one
/// check per resolution step steered.
pub fn search_closed_chain(
    ik: &BimanualIk<ARM_DOF>,
    grasp: &BimanualGrasp,
    start: &BimanualConfiguration,
    goal: &BimanualConfiguration,
    settings: &ClosedChainSearchSettings,
    check: impl FnMut(&BimanualConfiguration, &Isometry3<f64>) -> bool,
    rng: &mut impl Rng,
) -> Result<JointPath<{ 2 * ARM_DOF }>, RegraspError> {
    settings.validate()?;
    let mut search = Search {
        projection: Projection::new(ik, grasp, settings.resolution),
        check,
        settings: *settings,
    };
    for (q, error) in [
        (start, RegraspError::StartInvalid),
        (goal, RegraspError::GoalInvalid),
    ] {
        let pose = search.projection.object_pose(q);
        if !(search.check)(q, &pose) {
            return Err(error);
        }
    }
    let started = Instant::now();
    let deadline = started + Duration::from_secs_f64(settings.time_budget);
    let path = grow_trees(&mut search, start, goal, deadline, rng)?;
    Ok(search.shortcut(path, deadline, rng))
}

/// The RRT-Connect loop of [`search_closed_chain`]: a path from `start` to `goal`.
fn grow_trees<C: FnMut(&BimanualConfiguration, &Isometry3<f64>) -> bool>(
    search: &mut Search<'_, C>,
    start: &BimanualConfiguration,
    goal: &BimanualConfiguration,
    deadline: Instant,
    rng: &mut impl Rng,
) -> Result<JointPath<{ 2 * ARM_DOF }>, RegraspError> {
    let bounds = bimanual_bounds(search.projection.ik);
    let (mut a, mut b) = (Tree::new(*start), Tree::new(*goal));
    let mut a_is_start = true;
    let settings = search.settings;
    for iteration in 0..settings.max_iterations {
        if Instant::now() >= deadline {
            return Err(RegraspError::TimeExhausted {
                budget: Duration::from_secs_f64(settings.time_budget),
                iterations: iteration,
                nodes: a.nodes.len() + b.nodes.len(),
            });
        }
        let sample = if rng.random_bool(settings.goal_bias) {
            b.nodes[0]
        } else {
            bounds.sample(rng)
        };
        let near = a.nearest(&sample);
        let from = a.nodes[near];
        let extended = search.steer(&from, &sample, settings.step_size, rng);
        if !extended.chain.is_empty() {
            let new = append(&mut a, near, &extended.chain);
            let target = a.nodes[new];
            let b_near = b.nearest(&target);
            let b_from = b.nodes[b_near];
            let connected = search.steer(&b_from, &target, f64::INFINITY, rng);
            let b_new = append(&mut b, b_near, &connected.chain);
            if connected.reached {
                let mut path = a.to_root(new);
                path.reverse();
                path.extend(b.to_root(b_new));
                if !a_is_start {
                    path.reverse();
                }
                return Ok(path);
            }
        }
        std::mem::swap(&mut a, &mut b);
        a_is_start = !a_is_start;
    }
    Err(RegraspError::IterationsExhausted {
        iterations: settings.max_iterations,
        nodes: a.nodes.len() + b.nodes.len(),
    })
}
