//! Single-arm MotionPlan queries (thesis Algorithm 1, MotionPlan, §5.2.4) for a comparison with a
//! peer planner (OMPL's RRTConnect): Baxter's left arm in a scene of a table and an upright board,
//! the right arm still at Baxter's neutral pose; start and goal configurations drawn uniformly in
//! the joint limits, collision-free, with the straight motion between them in collision (so that
//! every query needs a search). [`PeerScene::is_valid`] is the one validity check both planners
//! use; [`run_ours`] plans the queries with [`rrt_connect`] and times them.
//!
//! The peer side (a Python script with the PyPI `ompl` package) reads the queries from
//! [`Export`] (JSON) and calls [`PeerScene::is_valid`] through a C shim, so that both planners
//! search the same space with the same collision checker.

use std::cell::Cell;
use std::fmt::Write as _;
use std::time::Instant;

use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::error::ExperimentError;
use crate::regrasp::{
    BaxterScene, JointBounds, ObjectPlacement, RrtSettings, motion_is_valid, rrt_connect,
};
use crate::robot::collision::{
    AllowedCollisions, CollisionChecker, Environment, EnvironmentBox, Placement,
};
use crate::robot::{ARM_DOF, Arm, RobotModel};

/// Baxter's allowed self-collision pairs (compiled in, like the URDF).
const BAXTER_ALLOWED: &str =
    include_str!("../../../../config/robot/baxter_allowed_collisions.yaml");
/// The flat table of chapter 6.
const FLAT_TABLE: &str = include_str!("../../../../config/environments/flat_table.yaml");

/// Baxter's neutral arm pose (`baxter_interface` `move_to_neutral`), where the still right arm is.
pub const NEUTRAL: [f64; ARM_DOF] = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];

/// The planned arm.
pub const ARM: Arm = Arm::Left;

/// Baxter, the flat table and an upright board on it (0.02 x 0.40 x 0.30 m, standing at
/// x = 0.75, y = 0.30 m, in front of the left arm), the right arm at [`NEUTRAL`], and the left
/// arm's joint limits. No padding: the exact checker is the search's.
#[derive(Debug, Clone)]
pub struct PeerScene {
    scene: BaxterScene,
    bounds: JointBounds<ARM_DOF>,
}

impl PeerScene {
    /// Builds the scene.
    ///
    /// Errors: the compiled-in robot, collision pairs or table failed to load (a bug).
    pub fn new() -> Result<Self, ExperimentError> {
        let model = RobotModel::baxter()?;
        let allowed = AllowedCollisions::from_yaml_str(BAXTER_ALLOWED)?;
        let mut environment = Environment::from_yaml_str(FLAT_TABLE)?;
        environment.boxes.push(EnvironmentBox {
            name: "board".into(),
            pose: Placement {
                translation: [0.75, 0.30, -0.05],
                ..Placement::default()
            },
            size: Vector3::new(0.02, 0.40, 0.30),
            surfaces: Vec::new(),
        });
        let checker = CollisionChecker::new(&model, &allowed, &environment)?;
        let mut configuration = model.zero_configuration();
        let right = Arm::Right.chain(&model)?;
        for (&i, &v) in right.chain().configuration_indices().iter().zip(&NEUTRAL) {
            configuration[i] = v;
        }
        let scene = BaxterScene::new(checker, configuration)
            .map_err(|e| ExperimentError::bad_setting("scene", e.to_string()))?;
        let bounds = scene.bounds(ARM);
        Ok(Self { scene, bounds })
    }

    /// Whether the left arm at `q` is within its limits and collision-free against the table, the
    /// board, the right arm and itself (the exact checker).
    pub fn is_valid(&self, q: &[f64; ARM_DOF]) -> bool {
        self.scene
            .arm_is_valid_exact(ARM, q, &ObjectPlacement::None, None)
    }

    /// The left arm's joint limits.
    pub fn bounds(&self) -> JointBounds<ARM_DOF> {
        self.bounds
    }
}

/// Settings of the comparison. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Settings {
    /// Seed of the queries and of our planner (default 1).
    pub seed: u64,
    /// Queries (default 50).
    pub queries: usize,
    /// Both planners' search: the extension step (OMPL's `range`), the edge resolution, the time
    /// budget per query (default: the core's, with 5 s and 100 000 iterations).
    pub rrt: RrtSettings,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            seed: 1,
            queries: 50,
            rrt: RrtSettings {
                time_budget: 5.0,
                max_iterations: 100_000,
                ..RrtSettings::default()
            },
        }
    }
}

/// One query: start and goal of the left arm (s0, s1, e0, e1, w0, w1, w2), rad.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Query {
    /// Start.
    pub start: [f64; ARM_DOF],
    /// Goal.
    pub goal: [f64; ARM_DOF],
}

/// `count` queries from `seed`: both ends valid, the straight motion between them not (checked
/// at `resolution`).
///
/// # Complexity
/// Rejection sampling: a few hundred validity checks per query in this scene.
pub fn queries(scene: &PeerScene, count: usize, resolution: f64, seed: u64) -> Vec<Query> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let bounds = scene.bounds();
    let valid_sample = |rng: &mut ChaCha8Rng| loop {
        let q = bounds.sample(rng);
        if scene.is_valid(&q) {
            return q;
        }
    };
    let mut found = Vec::with_capacity(count);
    while found.len() < count {
        let start = valid_sample(&mut rng);
        let goal = valid_sample(&mut rng);
        if !motion_is_valid(&start, &goal, resolution, &mut |q| scene.is_valid(q)) {
            found.push(Query { start, goal });
        }
    }
    found
}

/// Our planner's result on one query.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Solved {
    /// Whether a path was found within the budget.
    pub success: bool,
    /// Wall time of the search, s.
    pub time: f64,
    /// Validity checks made.
    pub checks: usize,
    /// Waypoints of the raw path (0 on failure).
    pub waypoints: usize,
}

/// Plans `query` with [`rrt_connect`] (raw path, no shortcutting: like OMPL's `solve`) and
/// [`PeerScene::is_valid`], timed and its validity checks counted.
pub fn plan_one(
    scene: &PeerScene,
    query: &Query,
    rrt: &RrtSettings,
    rng: &mut ChaCha8Rng,
) -> Solved {
    let checks = Cell::new(0usize);
    let is_valid = |q: &[f64; ARM_DOF]| {
        checks.set(checks.get() + 1);
        scene.is_valid(q)
    };
    let started = Instant::now();
    let result = rrt_connect(
        &query.start,
        &query.goal,
        &scene.bounds(),
        rrt,
        is_valid,
        rng,
    );
    let time = started.elapsed().as_secs_f64();
    Solved {
        success: result.is_ok(),
        time,
        checks: checks.get(),
        waypoints: result.map_or(0, |p| p.path.len()),
    }
}

/// Plans every query with [`plan_one`], seeded from `settings.seed`.
pub fn run_ours(scene: &PeerScene, queries: &[Query], settings: &Settings) -> Vec<Solved> {
    let mut rng = ChaCha8Rng::seed_from_u64(settings.seed.wrapping_add(1));
    queries
        .iter()
        .map(|query| plan_one(scene, query, &settings.rrt, &mut rng))
        .collect()
}

/// What the peer needs, and our results: written as JSON by `fhrc experiment motion-peer --export`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Export {
    /// The settings used.
    pub settings: Settings,
    /// The left arm's joint names, in query order.
    pub joints: Vec<String>,
    /// The left arm's lower joint limits, rad.
    pub lower: [f64; ARM_DOF],
    /// Upper limits.
    pub upper: [f64; ARM_DOF],
    /// The queries.
    pub queries: Vec<Query>,
    /// Our results, one per query.
    pub ours: Vec<Solved>,
    /// Mean time of one [`PeerScene::is_valid`] in this process on states drawn uniformly in the
    /// limits, s (what a validity check costs without any call overhead).
    pub check_time: f64,
}

/// Mean seconds per [`PeerScene::is_valid`] over `n` states drawn uniformly in the limits.
pub fn check_time(scene: &PeerScene, n: usize, seed: u64) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let states: Vec<[f64; ARM_DOF]> = (0..200).map(|_| scene.bounds().sample(&mut rng)).collect();
    let started = Instant::now();
    let mut valid = 0usize;
    for k in 0..n {
        valid += usize::from(scene.is_valid(&states[k % states.len()]));
    }
    std::hint::black_box(valid);
    started.elapsed().as_secs_f64() / n.max(1) as f64
}

/// Builds the scene, draws the queries and plans them with ours.
pub fn run(settings: &Settings) -> Result<Export, ExperimentError> {
    settings
        .rrt
        .validate()
        .map_err(|e| ExperimentError::bad_setting("rrt", e.to_string()))?;
    if !(1..=10_000).contains(&settings.queries) {
        return Err(ExperimentError::bad_setting(
            "queries",
            "must be in 1..=10000",
        ));
    }
    let scene = PeerScene::new()?;
    let queries = queries(
        &scene,
        settings.queries,
        settings.rrt.resolution,
        settings.seed,
    );
    let ours = run_ours(&scene, &queries, settings);
    let bounds = scene.bounds();
    let suffixes = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];
    Ok(Export {
        settings: *settings,
        joints: suffixes
            .iter()
            .map(|s| format!("{}_{s}", ARM.name()))
            .collect(),
        lower: bounds.lower,
        upper: bounds.upper,
        queries,
        ours,
        check_time: check_time(&scene, 20_000, settings.seed),
    })
}

/// The median of `values` (0 when empty).
pub fn median(values: &[f64]) -> f64 {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Our results as a short summary (success rate, median time and checks).
pub fn format_ours(export: &Export) -> String {
    let ok = export.ours.iter().filter(|s| s.success).count();
    let times: Vec<f64> = export.ours.iter().map(|s| s.time).collect();
    let checks: Vec<f64> = export.ours.iter().map(|s| s.checks as f64).collect();
    let mut text = String::new();
    let _ = writeln!(
        text,
        "ours (fhrc_core rrt_connect): {ok}/{} solved, median {:.4} s, median {:.0} validity checks per query; {:.2} us per validity check",
        export.ours.len(),
        median(&times),
        median(&checks),
        export.check_time * 1e6
    );
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn queries_have_valid_ends_and_a_blocked_straight_motion() {
        let scene = PeerScene::new().unwrap();
        let found = queries(&scene, 3, 0.02, 5);
        assert_eq!(found.len(), 3);
        for q in &found {
            assert!(scene.is_valid(&q.start) && scene.is_valid(&q.goal));
            assert!(!motion_is_valid(&q.start, &q.goal, 0.02, &mut |x| scene.is_valid(x)));
        }
        assert_eq!(found, queries(&scene, 3, 0.02, 5));
    }

    #[test]
    fn the_neutral_pose_is_valid_and_a_nan_is_not() {
        let scene = PeerScene::new().unwrap();
        assert!(scene.is_valid(&NEUTRAL));
        assert!(!scene.is_valid(&[f64::NAN; ARM_DOF]));
    }

    #[test]
    fn the_median_of_an_even_count_is_the_mean_of_the_middle_two() {
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), 2.5);
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[]), 0.0);
    }
}
