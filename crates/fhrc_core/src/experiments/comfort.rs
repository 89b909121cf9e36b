//! The experiments of thesis §7.4: table 7.1 ("Average results of four planners on 16 cutting and 9
//! drilling operations", normalised by the random planner) and figure 7.5 (muscular comfort along
//! the circle of cuts at the best and the worst posture).
//!
//! The robot's configuration of Eq. 7.1 includes its grasps. For every operation the planners
//! choose among a few bimanual grasps: the chapter-5 grasp candidates of the board (§5.2.1) stable
//! for that operation at their sampling pose, each configuration also a first start. Two sets are
//! sampled: the board turned by odd multiples of 45 degrees 0.72 m out, held at two adjacent edges
//! (sampled first, so its grasps come first among an operation's options), and the board
//! lengthwise, crosswise or at 45 degrees in front of Baxter (at 45 degrees no grasp pair is
//! reachable there, so all its candidates hold two opposite edges). The
//! grip limits (13 N across a gripper's fingers' plane, 13 N pulling, 100 N pushing) let two
//! opposite-edge grasps resist the 45 N cut only along the line between them, so seven of the
//! sixteen cuts of the circle had no stable opposite-edge grasp; adjacent-edge grasps push along
//! both of the board's in-plane axes. Typical use: [`run`] with
//! [`Settings::default`], then [`format_table`]; [`comfort_curve`] and [`curve_svg`] for the figure.

use std::fmt::Write as _;
use std::time::Instant;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::collision_filter::CollisionFilter;
use super::error::ExperimentError;
use crate::comfort::{
    BodyPose, CeilingSettings, ComfortError, ComfortPlan, ComfortPlannerKind, ComfortQuery,
    ComfortScene, ComfortSettings, ComfortWeights, HeldGrasps, HumanArm, HumanModelSettings,
    HumanStrength, Person, ToolLoad, hand_wrench, human_ik_settings, muscular_ceiling,
    muscular_comfort, start_of,
};
use crate::graph::{ArmChains, Candidate, GraspCandidateSettings, grasp_candidates};
use crate::robot::collision::AllowedCollisions;
use crate::robot::{IkSettings, IkSolver, RobotModel};
use crate::stability::{CheckOptions, GripLimits, check_grasp};
use crate::task::patterns::{CircularCut, DrillingGrid};
use crate::task::{ModelledOperation, ObjectDescription, OperationLibrary, model_task};

/// Baxter's allowed self-collision pairs (compiled in, like the URDF).
const BAXTER_ALLOWED: &str =
    include_str!("../../../../config/robot/baxter_allowed_collisions.yaml");

/// The operation families of table 7.1.
pub const FAMILIES: [&str; 2] = ["cutting", "drilling"];

/// Table 7.1, normalised muscular and peripersonal comfort per family and planner (comfort,
/// peripersonal, muscular; the random planner is 1).
pub fn thesis_values(family: &str, planner: ComfortPlannerKind) -> Option<(f64, f64)> {
    let value = match (family, planner) {
        (_, ComfortPlannerKind::Random) => (1.0, 1.0),
        ("cutting", ComfortPlannerKind::Comfort) => (11.19, 2.08),
        ("cutting", ComfortPlannerKind::Peripersonal) => (0.34, 2.09),
        ("cutting", ComfortPlannerKind::Muscular) => (15.66, 1.02),
        ("drilling", ComfortPlannerKind::Comfort) => (19.24, 2.55),
        ("drilling", ComfortPlannerKind::Peripersonal) => (5.78, 2.51),
        ("drilling", ComfortPlannerKind::Muscular) => (22.45, 0.94),
        _ => return None,
    };
    Some(value)
}

/// Experiment settings. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Settings {
    /// Seed of everything random.
    pub seed: u64,
    /// Cutting operations on the circle (thesis: 16).
    pub cuts: usize,
    /// Radius of the circle, m.
    pub radius: f64,
    /// Drilling grid rows and columns (thesis: 3 x 3).
    pub grid: [usize; 2],
    /// Operations used per family (0: all); for quick runs.
    pub operations: usize,
    /// The person.
    pub person: PersonSettings,
    /// Comfort weights (thesis: equal).
    pub weights: ComfortWeights,
    /// The planners' search settings.
    pub search: ComfortSettings,
    /// Grasp candidates to choose each operation's grasps from: opposite edges.
    pub candidates: GraspCandidateSettings,
    /// More grasp candidates: the board turned diagonally further out, adjacent edges.
    pub corner_candidates: GraspCandidateSettings,
    /// Stable grasps per operation the planners choose from (default 2, at least 1).
    pub grasp_options: usize,
    /// The search for each operation's muscular ceiling ([`muscular_ceiling`]).
    pub ceiling: CeilingSettings,
    /// Runs of the random planner on each operation, each from its own seed (default 5, at
    /// least 1). Their mean is the baseline every planner is normalised by: one random draw per
    /// operation moves table 7.1's normalised values by 15 % and more from seed to seed.
    pub random_runs: usize,
}

/// The person of the experiment (serde form of [`Person`], right-handed).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PersonSettings {
    /// Height, m.
    pub height: f64,
    /// Mass, kg.
    pub mass: f64,
}

impl Default for PersonSettings {
    fn default() -> Self {
        let average = Person::average();
        Self {
            height: average.height,
            mass: average.mass,
        }
    }
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            seed: 7,
            cuts: 16,
            radius: 0.12,
            grid: [3, 3],
            operations: 0,
            person: PersonSettings::default(),
            weights: ComfortWeights::default(),
            search: ComfortSettings::default(),
            candidates: GraspCandidateSettings {
                count: 400,
                object_yaws: vec![
                    std::f64::consts::FRAC_PI_2,
                    0.0,
                    std::f64::consts::FRAC_PI_4,
                    -std::f64::consts::FRAC_PI_4,
                ],
                ..GraspCandidateSettings::default()
            },
            corner_candidates: corner_candidates(),
            grasp_options: 2,
            random_runs: 5,
            ceiling: CeilingSettings::default(),
        }
    }
}

/// The board turned by +-45 and +-135 degrees about `base` z, 0.72 m in front of Baxter, where
/// both grippers reach two adjacent edges.
fn corner_candidates() -> GraspCandidateSettings {
    let quarter = std::f64::consts::FRAC_PI_4;
    let mut settings = GraspCandidateSettings {
        count: 200,
        object_yaws: vec![quarter, -quarter, 3.0 * quarter, -3.0 * quarter],
        ..GraspCandidateSettings::default()
    };
    settings.sampling.object_position = [0.72, 0.0, 0.15];
    settings
}

/// One planner on one family.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// `cutting` or `drilling`.
    pub family: String,
    /// Planner name.
    pub planner: String,
    /// Operations planned.
    pub operations: usize,
    /// Mean muscular comfort.
    pub muscular: f64,
    /// Mean peripersonal-space comfort, m.
    pub peripersonal: f64,
    /// Mean muscular comfort over the random planner's (ratio of means; the random planner's
    /// comfort on an operation is the mean of its `random_runs` runs, and so are its own row's
    /// values and counts).
    pub muscular_normalised: f64,
    /// Mean peripersonal comfort over the random planner's (ratio of means).
    pub peripersonal_normalised: f64,
    /// Mean over operations of the per-operation ratio to the random planner, muscular.
    pub muscular_mean_ratio: f64,
    /// The same for the peripersonal comfort.
    pub peripersonal_mean_ratio: f64,
    /// Mean muscular ceiling of the same operations ([`muscular_ceiling`]: the most any
    /// posture in the arm's range of motion gives), `None` where no posture was found.
    pub muscular_ceiling: Option<f64>,
    /// That over the random planner's mean muscular comfort: the most `muscular_normalised` any
    /// planner can reach with this arm and strength data.
    pub muscular_ceiling_normalised: Option<f64>,
    /// Thesis values (normalised muscular, peripersonal).
    pub thesis: Option<(f64, f64)>,
    /// Mean planning time per operation (per run of the random planner), ms.
    pub ms_per_operation: f64,
    /// Operations whose answers the stability re-check found stable.
    pub stable: usize,
    /// Candidates evaluated per operation (the optimisers: postures; the random planner: the
    /// postures at the object poses the robot could hold).
    pub evaluations_per_operation: f64,
    /// Candidates per operation dropped because an arm of the robot could not reach its grasp
    /// (the random planner: object poses drawn that the robot could not hold).
    pub robot_unreachable_per_operation: f64,
}

/// The operations of one family, with the board.
pub fn family_operations(
    settings: &Settings,
    family: &str,
) -> Result<(ObjectDescription, Vec<ModelledOperation>), ExperimentError> {
    let board = settings.candidates.sampling.board;
    let task = match family {
        "cutting" => CircularCut {
            board,
            centre: [0.0, 0.0],
            radius: settings.radius,
            count: settings.cuts,
        }
        .generate()?,
        "drilling" => DrillingGrid {
            board,
            rows: settings.grid[0],
            columns: settings.grid[1],
            ..DrillingGrid::default()
        }
        .generate()?,
        other => {
            return Err(ExperimentError::BadSetting {
                field: "family".into(),
                reason: format!("unknown family {other:?} (cutting, drilling)"),
            });
        }
    };
    let mut operations = model_task(&task, &OperationLibrary::thesis())?.operations;
    if settings.operations > 0 {
        operations.truncate(settings.operations);
    }
    Ok((task.object, operations))
}

/// The shared robot and person.
pub struct Bench {
    model: RobotModel,
    allowed: AllowedCollisions,
    human: HumanArm,
}

impl std::fmt::Debug for Bench {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Bench").finish_non_exhaustive()
    }
}

impl Bench {
    /// Baxter, its allowed collisions and the person of `settings`.
    pub fn new(settings: &Settings) -> Result<Self, ExperimentError> {
        let person = Person {
            height: settings.person.height,
            mass: settings.person.mass,
            ..Person::average()
        };
        let human = bundled_arm(&person)?;
        Ok(Self {
            model: RobotModel::baxter()?,
            allowed: AllowedCollisions::from_yaml_str(BAXTER_ALLOWED)?,
            human,
        })
    }

    /// The comfort scene of `object`.
    pub fn scene(&self, object: &ObjectDescription) -> Result<ComfortScene, ExperimentError> {
        self.scene_with(self.human.clone(), object)
    }

    /// The comfort scene of `object` for another person than the bench's.
    pub fn scene_for(
        &self,
        person: &Person,
        object: &ObjectDescription,
    ) -> Result<ComfortScene, ExperimentError> {
        self.scene_with(bundled_arm(person)?, object)
    }

    fn scene_with(
        &self,
        human: HumanArm,
        object: &ObjectDescription,
    ) -> Result<ComfortScene, ExperimentError> {
        ComfortScene::new(
            &self.model,
            &self.allowed,
            human,
            object,
            GripLimits::thesis(),
            CheckOptions::default(),
        )
        .map_err(comfort_error)
    }

    /// For each operation, the first grasp candidate stable for it at its sampling pose.
    pub fn grasps_for(
        &self,
        settings: &Settings,
        object: &ObjectDescription,
        operations: &[ModelledOperation],
    ) -> Result<Vec<Option<Candidate>>, ExperimentError> {
        let options = self.grasp_options_for(settings, object, operations)?;
        Ok(options.into_iter().map(|o| o.into_iter().next()).collect())
    }

    /// For each operation, up to `settings.grasp_options` grasp candidates stable for it: the
    /// first of each sampling pose (board turn) in turn, then the next ones.
    pub fn grasp_options_for(
        &self,
        settings: &Settings,
        object: &ObjectDescription,
        operations: &[ModelledOperation],
    ) -> Result<Vec<Vec<Candidate>>, ExperimentError> {
        let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
        let mut candidates = Vec::new();
        for (set, sampling) in [&settings.corner_candidates, &settings.candidates]
            .into_iter()
            .enumerate()
        {
            let found = self.candidates(sampling, &mut rng)?;
            candidates.extend(found.into_iter().map(|mut c| {
                c.id = format!("s{set}-{}", c.id);
                c
            }));
        }
        let chains = ArmChains::new(&self.model)?;
        let wanted = settings.grasp_options.max(1);
        operations
            .iter()
            .map(|op| stable_options(&chains, &candidates, object, op, wanted))
            .collect()
    }

    fn candidates(
        &self,
        sampling: &GraspCandidateSettings,
        rng: &mut ChaCha8Rng,
    ) -> Result<Vec<Candidate>, ExperimentError> {
        let environment = CollisionFilter::empty_environment();
        grasp_candidates(&self.model, &self.allowed, &environment, sampling, rng).map_err(|e| {
            ExperimentError::BadSetting {
                field: "candidates".into(),
                reason: e.to_string(),
            }
        })
    }
}

/// The arm of `person` with the repository's body model and strength data.
fn bundled_arm(person: &Person) -> Result<HumanArm, ExperimentError> {
    HumanArm::new(
        person,
        &HumanModelSettings::bundled().map_err(comfort_error)?,
        &HumanStrength::bundled().map_err(comfort_error)?,
    )
    .map_err(comfort_error)
}

fn comfort_error(e: ComfortError) -> ExperimentError {
    ExperimentError::BadSetting {
        field: "comfort".into(),
        reason: e.to_string(),
    }
}

/// Up to `wanted` candidates stable for `op`: spread over the sampling poses (the part of the id
/// before the last two fields), the first of each pose first.
fn stable_options(
    chains: &ArmChains,
    candidates: &[Candidate],
    object: &ObjectDescription,
    op: &ModelledOperation,
    wanted: usize,
) -> Result<Vec<Candidate>, ExperimentError> {
    let mut stable = Vec::new();
    for candidate in candidates {
        if is_stable_for(chains, candidate, object, op)? {
            stable.push(candidate.clone());
        }
    }
    let pose_of = |c: &Candidate| c.id.rsplitn(3, '-').nth(2).unwrap_or_default().to_owned();
    let mut seen = std::collections::HashSet::new();
    let (mut first, rest): (Vec<Candidate>, Vec<Candidate>) =
        stable.into_iter().partition(|c| seen.insert(pose_of(c)));
    first.extend(rest);
    first.truncate(wanted);
    Ok(first)
}

fn is_stable_for(
    chains: &ArmChains,
    candidate: &Candidate,
    object: &ObjectDescription,
    op: &ModelledOperation,
) -> Result<bool, ExperimentError> {
    let bad = |e: String| ExperimentError::BadSetting {
        field: "candidates".into(),
        reason: e,
    };
    let config = chains
        .grasp_configuration(candidate)
        .map_err(|e| bad(e.to_string()))?;
    let options = CheckOptions::default();
    let verdict = check_grasp(&config, object, op, &GripLimits::thesis(), &options)
        .map_err(|e| bad(e.to_string()))?;
    Ok(verdict.is_stable())
}

/// The query of one operation with its grasp candidate (whose grasps and pose are the start).
pub fn query<'a>(
    op: &'a ModelledOperation,
    candidate: &Candidate,
    weights: ComfortWeights,
    planner: ComfortPlannerKind,
) -> Result<ComfortQuery<'a>, ComfortError> {
    Ok(ComfortQuery {
        operation: op,
        also_stable: &[],
        grasps: HeldGrasps::of_candidate(candidate)?,
        start: Some(start_of(candidate)),
        weights,
        planner,
    })
}

/// Runs table 7.1: both families, the four planners, every operation with a stable grasp.
pub fn run(settings: &Settings) -> Result<Vec<Row>, ExperimentError> {
    let bench = Bench::new(settings)?;
    let mut rows = Vec::new();
    for family in FAMILIES {
        let (object, operations) = family_operations(settings, family)?;
        let scene = bench.scene(&object)?;
        let grasps = bench.grasp_options_for(settings, &object, &operations)?;
        let plans = plan_family(settings, &scene, &operations, &grasps)?;
        let ceilings = family_ceilings(settings, &bench.human, &operations)?;
        rows.extend(family_rows(family, &plans, &ceilings));
    }
    Ok(rows)
}

/// Each operation's muscular ceiling ([`muscular_ceiling`]). The ceiling depends on the tool and
/// its load only, not on where the operation lies on the object, so it is searched once per
/// distinct tool and load (every cut of the circle shares one), from a generator seeded by the
/// first operation with it.
pub fn family_ceilings(
    settings: &Settings,
    human: &HumanArm,
    operations: &[ModelledOperation],
) -> Result<Vec<Option<f64>>, ExperimentError> {
    let mut searched: Vec<(&str, ToolLoad, Option<f64>)> = Vec::new();
    let mut ceilings = Vec::with_capacity(operations.len());
    for (i, op) in operations.iter().enumerate() {
        let tool = human.settings().tools.for_kind(op.operation.kind);
        let load = ToolLoad::of(&op.model, tool).map_err(comfort_error)?;
        let known = searched
            .iter()
            .find(|(name, l, _)| *name == tool.name && *l == load);
        let ceiling = match known {
            Some((_, _, ceiling)) => *ceiling,
            None => {
                let in_grip = tool.in_grip().map_err(comfort_error)?;
                let mut rng = ChaCha8Rng::seed_from_u64(settings.seed ^ (0xce11 << 32) ^ i as u64);
                let found = muscular_ceiling(human, &in_grip, &load, &settings.ceiling, &mut rng)
                    .map_err(comfort_error)?
                    .map(|c| c.comfort);
                searched.push((&tool.name, load, found));
                found
            }
        };
        ceilings.push(ceiling);
    }
    Ok(ceilings)
}

/// Each planner's answers per operation (empty: no answer; the random planner's
/// `random_runs` runs), and its time per run of one operation.
type FamilyPlans = Vec<(ComfortPlannerKind, Vec<Vec<ComfortPlan>>, f64)>;

fn plan_family(
    settings: &Settings,
    scene: &ComfortScene,
    operations: &[ModelledOperation],
    grasps: &[Vec<Candidate>],
) -> Result<FamilyPlans, ExperimentError> {
    let mut plans = Vec::new();
    for (k, planner) in ComfortPlannerKind::ALL.into_iter().enumerate() {
        let runs = match planner {
            ComfortPlannerKind::Random => settings.random_runs.max(1),
            _ => 1,
        };
        let started = Instant::now();
        let mut answers = Vec::new();
        for (i, (op, options)) in operations.iter().zip(grasps).enumerate() {
            let mut found = Vec::new();
            for run in 0..runs {
                let seed = settings.seed ^ ((k as u64) << 32) ^ i as u64 ^ ((run as u64) << 48);
                let mut rng = ChaCha8Rng::seed_from_u64(seed);
                let plan = plan_operation(scene, op, options, settings, planner, &mut rng)
                    .map_err(comfort_error)?;
                found.extend(plan);
            }
            answers.push(found);
        }
        let runs_done = (operations.len() * runs).max(1) as f64;
        let ms = started.elapsed().as_secs_f64() * 1e3 / runs_done;
        plans.push((planner, answers, ms));
    }
    Ok(plans)
}

/// One planner on one operation whose robot may hold the object with any of `options` (the
/// robot's configuration of Eq. 7.1 includes its grasps). The optimising planners share their
/// multi-start budget (`search.starts`, rounded up per option) among the options and keep the best
/// answer by their own weights; they first draw no more random-planner starts than
/// `search.attempts` per option, and only when no option answers so, as many as the random
/// planner. The random planner (§7.4.2:
/// the first feasible robot configuration at a random object pose) takes the options in a random
/// order and keeps the first that answers. `None` when no option answers; `Err` only for a bad
/// request.
pub fn plan_operation(
    scene: &ComfortScene,
    op: &ModelledOperation,
    options: &[Candidate],
    settings: &Settings,
    planner: ComfortPlannerKind,
    rng: &mut ChaCha8Rng,
) -> Result<Option<ComfortPlan>, ComfortError> {
    let mut order: Vec<&Candidate> = options.iter().collect();
    if planner == ComfortPlannerKind::Random {
        for i in (1..order.len()).rev() {
            order.swap(i, rng.random_range(0..=i));
        }
        return best_over(scene, op, &order, settings, planner, &settings.search, rng);
    }
    let full = ComfortSettings {
        starts: settings.search.starts.div_ceil(options.len().max(1)),
        ..settings.search.clone()
    };
    let quick = ComfortSettings {
        random_attempts: full.attempts,
        ..full.clone()
    };
    match best_over(scene, op, &order, settings, planner, &quick, rng)? {
        Some(plan) => Ok(Some(plan)),
        None => best_over(scene, op, &order, settings, planner, &full, rng),
    }
}

/// The best answer of `planner` over `options` with `search` (the random planner: the first).
fn best_over(
    scene: &ComfortScene,
    op: &ModelledOperation,
    options: &[&Candidate],
    settings: &Settings,
    planner: ComfortPlannerKind,
    search: &ComfortSettings,
    rng: &mut ChaCha8Rng,
) -> Result<Option<ComfortPlan>, ComfortError> {
    let weights = settings.weights.for_planner(planner);
    let score =
        |p: &ComfortPlan| weights.muscular * p.muscular + weights.peripersonal * p.peripersonal;
    let mut best: Option<ComfortPlan> = None;
    for candidate in options {
        let q = query(op, candidate, settings.weights, planner)?;
        let plan = match crate::comfort::plan_comfort(scene, &q, search, rng) {
            Ok(plan) => plan,
            Err(ComfortError::Infeasible(_)) => continue,
            Err(e) => return Err(e),
        };
        if planner == ComfortPlannerKind::Random {
            return Ok(Some(plan));
        }
        if best.as_ref().is_none_or(|b| score(&plan) > score(b)) {
            best = Some(plan);
        }
    }
    Ok(best)
}

fn family_rows(family: &str, plans: &FamilyPlans, ceilings: &[Option<f64>]) -> Vec<Row> {
    let random = &plans
        .iter()
        .find(|(p, _, _)| *p == ComfortPlannerKind::Random)
        .expect("the random planner runs")
        .1;
    let baseline: Vec<Option<RunMeans>> = random.iter().map(|runs| RunMeans::of(runs)).collect();
    plans
        .iter()
        .map(|(planner, answers, ms)| row(family, *planner, answers, &baseline, ceilings, *ms))
        .collect()
}

/// The means over one operation's answers (one per run).
#[derive(Debug, Clone, Copy)]
struct RunMeans {
    muscular: f64,
    peripersonal: f64,
    evaluations: f64,
    robot_unreachable: f64,
    stable: bool,
}

impl RunMeans {
    /// `None` without any answer.
    fn of(runs: &[ComfortPlan]) -> Option<Self> {
        let n = runs.len();
        let mean = |f: &dyn Fn(&ComfortPlan) -> f64| runs.iter().map(f).sum::<f64>() / n as f64;
        (n > 0).then(|| Self {
            muscular: mean(&|p| p.muscular),
            peripersonal: mean(&|p| p.peripersonal),
            evaluations: mean(&|p| p.evaluations as f64),
            robot_unreachable: mean(&|p| p.dropped.robot_ik as f64),
            stable: runs.iter().all(|p| p.verdict.is_stable()),
        })
    }
}

fn row(
    family: &str,
    planner: ComfortPlannerKind,
    answers: &[Vec<ComfortPlan>],
    baseline: &[Option<RunMeans>],
    ceilings: &[Option<f64>],
    ms: f64,
) -> Row {
    let answered: Vec<(RunMeans, RunMeans, Option<f64>)> = answers
        .iter()
        .zip(baseline)
        .zip(ceilings)
        .filter_map(|((a, r), c)| Some((RunMeans::of(a)?, (*r)?, *c)))
        .collect();
    let ceilings: Option<Vec<f64>> = answered.iter().map(|(_, _, c)| *c).collect();
    let mean = |f: &dyn Fn(&RunMeans, &RunMeans) -> f64| {
        answered.iter().map(|(a, r, _)| f(a, r)).sum::<f64>() / answered.len().max(1) as f64
    };
    let (m, p) = (mean(&|a, _| a.muscular), mean(&|a, _| a.peripersonal));
    let (rm, rp) = (mean(&|_, r| r.muscular), mean(&|_, r| r.peripersonal));
    let ceiling = ceilings
        .filter(|c| !c.is_empty())
        .map(|c| c.iter().sum::<f64>() / c.len() as f64);
    Row {
        family: family.to_owned(),
        planner: planner.name().to_owned(),
        operations: answered.len(),
        muscular: m,
        peripersonal: p,
        muscular_normalised: m / rm,
        peripersonal_normalised: p / rp,
        muscular_mean_ratio: mean(&|a, r| a.muscular / r.muscular),
        peripersonal_mean_ratio: mean(&|a, r| a.peripersonal / r.peripersonal),
        muscular_ceiling: ceiling,
        muscular_ceiling_normalised: ceiling.map(|c| c / rm),
        thesis: thesis_values(family, planner),
        ms_per_operation: ms,
        stable: answered.iter().filter(|(a, _, _)| a.stable).count(),
        evaluations_per_operation: mean(&|a, _| a.evaluations),
        robot_unreachable_per_operation: mean(&|a, _| a.robot_unreachable),
    }
}

/// Table 7.1 beside the thesis' values.
pub fn format_table(rows: &[Row]) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Table 7.1: comfort normalised by the random planner (ratio of means; mean of per-operation ratios in brackets)"
    );
    let _ = writeln!(
        out,
        "{:<9} {:<13} {:>4} {:>8} {:>8} {:>18} {:>18} {:>16} {:>9} {:>7} {:>15} {:>14}",
        "family",
        "planner",
        "ops",
        "musc",
        "perip m",
        "musc norm",
        "perip norm",
        "thesis m/p",
        "ms/op",
        "stable",
        "unreach / eval",
        "musc ceiling"
    );
    for r in rows {
        let thesis = r
            .thesis
            .map_or("-".to_owned(), |(m, p)| format!("{m:.2}/{p:.2}"));
        let ceiling = match (r.muscular_ceiling, r.muscular_ceiling_normalised) {
            (Some(c), Some(n)) => format!("{c:.2} ({n:.2})"),
            _ => "-".to_owned(),
        };
        let _ = writeln!(
            out,
            "{:<9} {:<13} {:>4} {:>8.2} {:>8.2} {:>8.2} ({:>7.2}) {:>8.2} ({:>7.2}) {:>16} {:>9.1} {:>7} {:>15} {:>14}",
            r.family,
            r.planner,
            r.operations,
            r.muscular,
            r.peripersonal,
            r.muscular_normalised,
            r.muscular_mean_ratio,
            r.peripersonal_normalised,
            r.peripersonal_mean_ratio,
            thesis,
            r.ms_per_operation,
            r.stable,
            format!(
                "{:.0} / {:.0}",
                r.robot_unreachable_per_operation, r.evaluations_per_operation
            ),
            ceiling,
        );
    }
    let _ = writeln!(
        out,
        "unreach / eval: candidates per operation dropped because the robot could not reach its \
         grasps, and candidates evaluated\nmusc ceiling: the most muscular comfort any posture in \
         the arm's range of motion gives (robot and board left out), normalised in brackets: no \
         planner's musc norm can exceed it"
    );
    out
}

/// Figure 7.5: for each cut of the circle, the muscular comfort of the best and the worst of the
/// person's arm postures (inverse kinematics solutions) with the robot and the board fixed where
/// the comfort planner put them for the first cut and the person fixed where they reach the most
/// cuts (`bodies_around` that place); every cut of the circle, whatever `settings.operations`.
/// `None` where no posture reaches.
pub fn comfort_curve(settings: &Settings) -> Result<Vec<Option<(f64, f64)>>, ExperimentError> {
    let settings = &Settings {
        operations: 0,
        ..settings.clone()
    };
    let bench = Bench::new(settings)?;
    let (object, operations) = family_operations(settings, "cutting")?;
    let scene = bench.scene(&object)?;
    let grasps = bench.grasps_for(settings, &object, &operations)?;
    let (Some(op), Some(Some(candidate))) = (operations.first(), grasps.first()) else {
        return Err(ExperimentError::BadSetting {
            field: "cuts".into(),
            reason: "no stable grasp for the first cut".into(),
        });
    };
    let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
    let q = query(op, candidate, settings.weights, ComfortPlannerKind::Comfort)
        .map_err(comfort_error)?;
    let plan = crate::comfort::plan_comfort(&scene, &q, &settings.search, &mut rng)
        .map_err(comfort_error)?;
    let centre = plan.object_pose * op.operation.pose.translation.vector;
    let mut best = (0, plan.body);
    for body in bodies_around(&bench.human, &plan.body, &centre.into()) {
        let reached = operations
            .iter()
            .map(|op| curve_point(&bench.human, &plan.object_pose, &body, op, 8, &mut rng))
            .collect::<Result<Vec<_>, _>>()?
            .iter()
            .flatten()
            .count();
        if reached > best.0 {
            best = (reached, body);
        }
    }
    operations
        .iter()
        .map(|op| curve_point(&bench.human, &plan.object_pose, &best.1, op, 60, &mut rng))
        .collect()
}

/// Where the person may stand for the whole circle: the comfort planner's place for the first cut
/// turned about the vertical through that cut by multiples of 30 degrees, at 0.9, 1 and 1.1 times
/// its distance, facing the same way relative to the circle, inside the standing area.
fn bodies_around(
    human: &HumanArm,
    body: &BodyPose,
    pivot: &nalgebra::Point3<f64>,
) -> Vec<BodyPose> {
    let person = human.person();
    let (dx, dy) = (body.x - pivot.x, body.y - pivot.y);
    let mut bodies = Vec::new();
    for k in 0..12 {
        let turn = f64::from(k) * std::f64::consts::PI / 6.0;
        for scale in [0.9, 1.0, 1.1] {
            let (sin, cos) = turn.sin_cos();
            let candidate = BodyPose {
                x: pivot.x + scale * (cos * dx - sin * dy),
                y: pivot.y + scale * (sin * dx + cos * dy),
                yaw: body.yaw + turn,
            };
            let inside = (person.area_min.x..=person.area_max.x).contains(&candidate.x)
                && (person.area_min.y..=person.area_max.y).contains(&candidate.y);
            if inside {
                bodies.push(candidate);
            }
        }
    }
    bodies
}

fn curve_point(
    human: &HumanArm,
    object_pose: &nalgebra::Isometry3<f64>,
    body: &BodyPose,
    op: &ModelledOperation,
    postures: usize,
    rng: &mut ChaCha8Rng,
) -> Result<Option<(f64, f64)>, ExperimentError> {
    let tool_spec = human.settings().tools.for_kind(op.operation.kind);
    let tool = object_pose * op.operation.pose;
    let grip = tool * tool_spec.in_grip().map_err(comfort_error)?.inverse();
    let frame = body.isometry(human.person().floor());
    let target = frame.inverse() * grip;
    let load = ToolLoad::of(&op.model, tool_spec).map_err(comfort_error)?;
    let hand = hand_wrench(&grip, &tool, &load);
    let solver = IkSolver::new(
        human.chain().clone(),
        IkSettings {
            max_attempts: 400,
            ..human_ik_settings()
        },
    );
    let Ok(solutions) = solver.solve_many(&target, postures, rng) else {
        return Ok(None);
    };
    let comforts: Vec<f64> = solutions
        .iter()
        .filter_map(|s| muscular_comfort(human, &frame, &s.q, &hand).ok())
        .filter(|m| m.is_feasible())
        .map(|m| m.comfort)
        .collect();
    let best = comforts.iter().copied().fold(f64::NAN, f64::max);
    let worst = comforts.iter().copied().fold(f64::NAN, f64::min);
    Ok((!comforts.is_empty()).then_some((best, worst)))
}

/// An SVG line plot of figure 7.5: best and worst muscular comfort per cut.
pub fn curve_svg(curve: &[Option<(f64, f64)>]) -> String {
    let (width, height, margin) = (640.0, 360.0, 50.0);
    let top = curve
        .iter()
        .flatten()
        .map(|(b, _)| *b)
        .fold(1.0_f64, f64::max);
    let n = curve.len().max(2) as f64 - 1.0;
    let x = |i: usize| margin + (width - 2.0 * margin) * i as f64 / n;
    let y = |v: f64| height - margin - (height - 2.0 * margin) * v / top;
    let line = |pick: fn(&(f64, f64)) -> f64| {
        curve
            .iter()
            .enumerate()
            .filter_map(|(i, p)| p.as_ref().map(|p| format!("{:.1},{:.1}", x(i), y(pick(p)))))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" font-family=\"sans-serif\" font-size=\"12\">"
    );
    let _ = writeln!(svg, "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>");
    let _ = writeln!(
        svg,
        "<text x=\"{margin}\" y=\"24\" font-size=\"14\">Muscular comfort along the circular cut (thesis Fig. 7.5)</text>"
    );
    let (x0, y0, x1) = (margin, height - margin, width - margin);
    let _ = writeln!(
        svg,
        "<line x1=\"{x0}\" y1=\"{y0}\" x2=\"{x1}\" y2=\"{y0}\" stroke=\"black\"/>"
    );
    let _ = writeln!(
        svg,
        "<line x1=\"{x0}\" y1=\"{y0}\" x2=\"{x0}\" y2=\"{margin}\" stroke=\"black\"/>"
    );
    for (i, _) in curve.iter().enumerate() {
        let _ = writeln!(
            svg,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">f{}</text>",
            x(i),
            y0 + 16.0,
            i + 1
        );
    }
    let _ = writeln!(
        svg,
        "<text x=\"8\" y=\"{:.1}\">{top:.1}</text>",
        y(top) + 4.0
    );
    let _ = writeln!(svg, "<text x=\"8\" y=\"{:.1}\">0</text>", y0 + 4.0);
    let _ = writeln!(
        svg,
        "<polyline fill=\"none\" stroke=\"#d95f02\" stroke-width=\"2.5\" points=\"{}\"/>",
        line(|p| p.0)
    );
    let _ = writeln!(
        svg,
        "<polyline fill=\"none\" stroke=\"#fdb863\" stroke-width=\"2\" points=\"{}\"/>",
        line(|p| p.1)
    );
    let _ = writeln!(
        svg,
        "<text x=\"{:.1}\" y=\"40\" fill=\"#d95f02\">best posture</text>",
        x1 - 120.0
    );
    let _ = writeln!(
        svg,
        "<text x=\"{:.1}\" y=\"56\" fill=\"#fdb863\">worst posture</text>",
        x1 - 120.0
    );
    svg.push_str("</svg>\n");
    svg
}

#[cfg(test)]
mod tests {
    use nalgebra::{UnitQuaternion, Vector3};

    use super::*;
    use crate::comfort::{ComfortError, minimum_distance, plan_comfort};
    use crate::stability::{GraspConfiguration, GripperState, Side};

    fn small() -> Settings {
        Settings {
            operations: 3,
            ..Settings::default()
        }
    }

    /// The first operation of `family` with its scene and grasp options, on default settings.
    fn first_operation(
        family: &str,
    ) -> (
        Settings,
        Bench,
        ComfortScene,
        Vec<ModelledOperation>,
        Vec<Vec<Candidate>>,
    ) {
        let settings = Settings {
            operations: 1,
            ..Settings::default()
        };
        let bench = Bench::new(&settings).unwrap();
        let (object, operations) = family_operations(&settings, family).unwrap();
        let scene = bench.scene(&object).unwrap();
        let options = bench
            .grasp_options_for(&settings, &object, &operations)
            .unwrap();
        (settings, bench, scene, operations, options)
    }

    /// Re-checks an answer without the planner's code: both ends of the kinematic chain meet at
    /// the tool, every joint is within its range, the person stands in the area, nothing
    /// collides, the person keeps clear of the robot, the force can be applied, and a fresh grasp
    /// check finds the object stable.
    fn assert_feasible(scene: &ComfortScene, q: &ComfortQuery<'_>, plan: &ComfortPlan) {
        let human = scene.human();
        let person = human.person();
        let tool_spec = human.settings().tools.for_kind(q.operation.operation.kind);
        let body = plan.body.isometry(person.floor());
        let grip = body * human.chain().pose(&plan.human_joints).unwrap();
        let roll = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), plan.tool_roll);
        let tool = grip * tool_spec.in_grip().unwrap() * roll;
        let wanted = plan.object_pose * q.operation.operation.pose;
        // Within the arm's inverse kinematics tolerances (0.1 mm and 1 mrad at the grip).
        assert!((tool.translation.vector - wanted.translation.vector).norm() < 5e-4);
        assert!(tool.rotation.angle_to(&wanted.rotation) < 1.01e-3);
        human
            .chain()
            .chain()
            .check_limits(&plan.human_joints)
            .unwrap();
        assert!((person.area_min.x..=person.area_max.x).contains(&plan.body.x));
        assert!((person.area_min.y..=person.area_max.y).contains(&plan.body.y));
        let mut grippers = Vec::new();
        for (side, joints) in &plan.joints {
            let chain = &scene.arm(*side).chain;
            let grasp = match side {
                Side::Left => q.grasps.left.unwrap(),
                Side::Right => q.grasps.right.unwrap(),
            };
            let reached = chain.pose(joints).unwrap();
            let target = plan.object_pose * grasp;
            assert!((reached.translation.vector - target.translation.vector).norm() < 1e-4);
            grippers.push(GripperState::from_arm(chain, *side, joints).unwrap());
        }
        let config = GraspConfiguration {
            object_pose: plan.object_pose,
            grippers,
        };
        let verdict = check_grasp(
            &config,
            scene.object(),
            q.operation,
            &GripLimits::thesis(),
            &CheckOptions::default(),
        );
        assert!(verdict.unwrap().is_stable());
        let robot_q = scene.robot_configuration(&plan.joints).unwrap();
        let sides: Vec<Side> = plan.joints.iter().map(|(s, _)| *s).collect();
        let free = scene
            .checker(&sides)
            .is_collision_free(&robot_q, Some(&plan.object_pose));
        assert!(free.unwrap());
        let poses = scene.robot.link_poses(&robot_q).unwrap();
        let (points, _) = scene.person_points(&plan.body, &plan.human_joints).unwrap();
        let clearance = minimum_distance(&points, &scene.robot_points(&poses));
        assert!(clearance >= human.settings().min_clearance);
        let load = ToolLoad::of(&q.operation.model, tool_spec).unwrap();
        let muscular = muscular_comfort(
            human,
            &body,
            &plan.human_joints,
            &hand_wrench(&grip, &tool, &load),
        );
        let muscular = muscular.unwrap();
        assert!(muscular.is_feasible());
        assert!((muscular.comfort - plan.muscular).abs() < 1e-9);
    }

    /// On every test operation the comfort and the random planner answer with at least one of the
    /// stable grasp options, every answer re-checks feasible and stable, and the comfort planner's
    /// best answer beats the random planner's best.
    #[test]
    fn comfort_planner_is_feasible_stable_and_beats_random_on_every_operation() {
        let settings = small();
        let bench = Bench::new(&settings).unwrap();
        for family in FAMILIES {
            let (object, operations) = family_operations(&settings, family).unwrap();
            let scene = bench.scene(&object).unwrap();
            let options = bench
                .grasp_options_for(&settings, &object, &operations)
                .unwrap();
            for (i, (op, options)) in operations.iter().zip(&options).enumerate() {
                assert!(!options.is_empty(), "{family} {i}: no stable grasp");
                let best = |planner| {
                    let mut best = f64::NEG_INFINITY;
                    for candidate in options {
                        let q = query(op, candidate, settings.weights, planner).unwrap();
                        let mut rng = ChaCha8Rng::seed_from_u64(i as u64);
                        if let Ok(plan) = plan_comfort(&scene, &q, &settings.search, &mut rng) {
                            assert_feasible(&scene, &q, &plan);
                            best = best.max(plan.comfort);
                        }
                    }
                    best
                };
                let (comfort, random) = (
                    best(ComfortPlannerKind::Comfort),
                    best(ComfortPlannerKind::Random),
                );
                assert!(random.is_finite(), "{family} {i}: no random answer");
                assert!(
                    comfort > random,
                    "{family} {i}: comfort {comfort} <= random {random}"
                );
            }
        }
    }

    /// The baseline is the mean of the random planner's runs on each operation; an operation
    /// the random planner never answers is left out of every row.
    #[test]
    fn rows_normalise_by_the_mean_of_the_random_runs() {
        let (settings, _, scene, operations, options) = first_operation("drilling");
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let plan = plan_operation(
            &scene,
            &operations[0],
            &options[0],
            &settings,
            ComfortPlannerKind::Comfort,
            &mut rng,
        )
        .unwrap()
        .expect("an answer");
        let with = |muscular: f64, peripersonal: f64| ComfortPlan {
            muscular,
            peripersonal,
            ..plan.clone()
        };
        let plans: FamilyPlans = vec![
            (
                ComfortPlannerKind::Comfort,
                vec![vec![with(8.0, 0.9)], vec![with(100.0, 5.0)]],
                1.0,
            ),
            (
                ComfortPlannerKind::Random,
                vec![vec![with(1.0, 0.2), with(3.0, 0.4)], vec![]],
                2.0,
            ),
        ];
        let rows = family_rows("drilling", &plans, &[Some(40.0), Some(50.0)]);
        let (comfort, random) = (&rows[0], &rows[1]);
        assert_eq!((comfort.operations, random.operations), (1, 1));
        assert!((comfort.muscular_normalised - 4.0).abs() < 1e-12);
        assert!((comfort.peripersonal_normalised - 3.0).abs() < 1e-12);
        assert!((random.muscular - 2.0).abs() < 1e-12);
        assert!((random.muscular_normalised - 1.0).abs() < 1e-12);
        assert_eq!(comfort.muscular_ceiling, Some(40.0));
        assert!((comfort.muscular_ceiling_normalised.unwrap() - 20.0).abs() < 1e-12);
    }

    /// The starts are searched and climbed in parallel rounds, each attempt with its own generator
    /// drawn in order: one thread and three give the same answer.
    #[test]
    fn the_comfort_plan_does_not_depend_on_the_number_of_threads() {
        let (settings, _, scene, operations, options) = first_operation("cutting");
        let q = query(
            &operations[0],
            &options[0][0],
            settings.weights,
            ComfortPlannerKind::Comfort,
        )
        .unwrap();
        let plan_on = |threads| {
            crate::test_support::on_threads(threads, || {
                let mut rng = ChaCha8Rng::seed_from_u64(5);
                plan_comfort(&scene, &q, &settings.search, &mut rng).unwrap()
            })
        };
        let one = plan_on(1);
        let three = plan_on(3);
        assert_eq!(one.object_pose, three.object_pose);
        assert_eq!(one.human_joints, three.human_joints);
        assert_eq!(one.comfort, three.comfort);
        assert_eq!(one.evaluations, three.evaluations);
        assert_eq!(one.dropped, three.dropped);
    }

    /// Every cut of the circle and every drilling of the grid has a stable grasp option (seven of
    /// the sixteen cuts had none among opposite-edge grasps alone).
    #[test]
    fn every_operation_of_both_families_has_a_stable_grasp_option() {
        let settings = Settings::default();
        let bench = Bench::new(&settings).unwrap();
        for family in FAMILIES {
            let (object, operations) = family_operations(&settings, family).unwrap();
            let options = bench
                .grasp_options_for(&settings, &object, &operations)
                .unwrap();
            let missing: Vec<usize> = (0..options.len())
                .filter(|&i| options[i].is_empty())
                .collect();
            assert!(
                missing.is_empty(),
                "{family}: no stable grasp for {missing:?}"
            );
        }
    }

    #[test]
    fn a_left_handed_person_gets_a_feasible_answer() {
        let settings = small();
        let bench = Bench::new(&settings).unwrap();
        let (object, operations) = family_operations(&settings, "drilling").unwrap();
        let grasps = bench.grasps_for(&settings, &object, &operations).unwrap();
        let left = Person {
            hand: crate::comfort::Hand::Left,
            ..Person::average()
        };
        let scene = bench.scene_for(&left, &object).unwrap();
        let candidate = grasps[0].as_ref().unwrap();
        let q = query(
            &operations[0],
            candidate,
            settings.weights,
            ComfortPlannerKind::Comfort,
        )
        .unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let plan = plan_comfort(&scene, &q, &settings.search, &mut rng).unwrap();
        assert_feasible(&scene, &q, &plan);
    }

    #[test]
    fn single_term_planners_win_their_own_term() {
        let settings = small();
        let bench = Bench::new(&settings).unwrap();
        let (object, operations) = family_operations(&settings, "drilling").unwrap();
        let scene = bench.scene(&object).unwrap();
        let grasps = bench.grasps_for(&settings, &object, &operations).unwrap();
        let (op, candidate) = (&operations[0], grasps[0].as_ref().unwrap());
        let run = |planner| {
            let q = query(op, candidate, settings.weights, planner).unwrap();
            let mut rng = ChaCha8Rng::seed_from_u64(3);
            plan_comfort(&scene, &q, &settings.search, &mut rng).unwrap()
        };
        let (muscular, peripersonal) = (
            run(ComfortPlannerKind::Muscular),
            run(ComfortPlannerKind::Peripersonal),
        );
        assert!(muscular.muscular > peripersonal.muscular);
        assert!(peripersonal.peripersonal > muscular.peripersonal);
    }

    /// The ceiling bounds what the planners give: the muscular planner, which seeks nothing else,
    /// stays at or below it on a cut and a drilling.
    #[test]
    fn no_planner_exceeds_the_muscular_ceiling() {
        for family in FAMILIES {
            let (settings, bench, scene, operations, options) = first_operation(family);
            let ceiling = family_ceilings(&settings, &bench.human, &operations).unwrap()[0];
            let ceiling = ceiling.expect("some posture applies the operation");
            let mut rng = ChaCha8Rng::seed_from_u64(5);
            let planner = ComfortPlannerKind::Muscular;
            let plan = plan_operation(
                &scene,
                &operations[0],
                &options[0],
                &settings,
                planner,
                &mut rng,
            )
            .unwrap()
            .unwrap();
            assert!(
                plan.muscular <= ceiling,
                "{family}: {} > {ceiling}",
                plan.muscular
            );
        }
    }

    #[test]
    fn bad_requests_get_clear_errors() {
        let settings = Settings {
            operations: 1,
            ..Settings::default()
        };
        let bench = Bench::new(&settings).unwrap();
        let (object, operations) = family_operations(&settings, "drilling").unwrap();
        let grasps = bench.grasps_for(&settings, &object, &operations).unwrap();
        let candidate = grasps[0].as_ref().unwrap();
        let scene = bench.scene(&object).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let nan = ComfortWeights {
            muscular: f64::NAN,
            peripersonal: 1.0,
        };
        let q = query(&operations[0], candidate, nan, ComfortPlannerKind::Comfort).unwrap();
        let error = plan_comfort(&scene, &q, &settings.search, &mut rng).unwrap_err();
        assert!(matches!(error, ComfortError::Invalid { .. }), "{error}");
        // A 1.2 m person who must stay 1.6-2.0 m in front of Baxter cannot reach the board.
        let far = Person {
            height: 1.2,
            mass: 30.0,
            area_min: nalgebra::Point3::new(1.6, -0.5, -0.92),
            area_max: nalgebra::Point3::new(2.0, 0.5, -0.92),
            ..Person::average()
        };
        let scene = bench.scene_for(&far, &object).unwrap();
        let quick = ComfortSettings {
            attempts: 50,
            random_attempts: 50,
            ..ComfortSettings::default()
        };
        let q = query(
            &operations[0],
            candidate,
            settings.weights,
            ComfortPlannerKind::Comfort,
        )
        .unwrap();
        let error = plan_comfort(&scene, &q, &quick, &mut rng).unwrap_err();
        assert!(matches!(error, ComfortError::Infeasible(_)), "{error}");
        assert!(error.to_string().contains("1.20 m"));
        assert!(error.to_string().contains("person cannot reach"), "{error}");
    }

    #[test]
    fn curve_svg_draws_both_lines_and_skips_gaps() {
        let svg = curve_svg(&[Some((10.0, 2.0)), None, Some((20.0, 5.0))]);
        assert_eq!(svg.matches("<polyline").count(), 2);
        assert!(svg.contains("f3"));
    }

    #[test]
    fn only_grasps_held_in_the_air_can_be_moved_for_comfort() {
        use crate::graph::{ArmContact, ArmState};
        let grasp = ArmState {
            contact: ArmContact::Grasp(nalgebra::Isometry3::identity()),
            joints: Some([0.0; 7]),
        };
        let held = Candidate {
            id: "held".into(),
            object_pose: nalgebra::Isometry3::identity(),
            left: grasp,
            right: ArmState::FREE,
            environment: Vec::new(),
        };
        assert!(HeldGrasps::of_candidate(&held).unwrap().right.is_none());
        let pressed = Candidate {
            right: ArmState {
                contact: ArmContact::Press(nalgebra::Isometry3::identity()),
                ..grasp
            },
            ..held.clone()
        };
        let free = Candidate {
            left: ArmState::FREE,
            ..held.clone()
        };
        for bad in [pressed, free] {
            let error = HeldGrasps::of_candidate(&bad).unwrap_err();
            assert!(matches!(error, ComfortError::Invalid { .. }), "{error}");
        }
    }

    #[test]
    fn unknown_family_is_refused() {
        assert!(family_operations(&Settings::default(), "sawing").is_err());
    }
}
