//! The experiment of thesis §5.3.1, table 5.1, "Analysis of Number of Regrasps": for each category
//! of forceful task (random-puncturing, 10 punctures; V-puncturing, 40 punctures along two segments;
//! drilling & cutting, 4 drillings and a sequence of cuts), random tasks, one set of chapter-5 grasp
//! candidates per task (§5.2.1), their stability table by the grasp check (Eq. 4.2), then the
//! regrasps of the random, greedy and min-regrasp planners (Algorithm 1's PlanStableSequence without
//! the motion planning), and the random planner's samples per sampled operation (thesis: 41.1).
//!
//! A regrasp is one gripper moving (a bimanual regrasp counts two, so 10 operations give at most 20,
//! as in the thesis). Typical use: [`run`] with [`Settings::default`], then [`format_table`].

use std::fmt::Write as _;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::collision_filter::CollisionFilter;
use super::error::ExperimentError;
use super::planning_time::HEAVY_MASS;
use crate::graph::picture::PictureStyle;
use crate::graph::{
    ArmChains, Candidate, ContactKeys, GraphError, GraspCandidateSettings, LinkWeight,
    StableSequence, StableTable, TableChecks, grasp_candidates, greedy_plan, min_changes_plan,
    plan_picture, random_plan, stability_table,
};
use crate::robot::RobotModel;
use crate::robot::collision::AllowedCollisions;
use crate::stability::{CheckOptions, FindStrategy, GripLimits};
use crate::task::patterns::TaskPattern;
use crate::task::{ForcefulTask, ModelledOperation, OperationLibrary, model_task};

/// Baxter's allowed self-collision pairs (compiled in, like the URDF).
const BAXTER_ALLOWED: &str =
    include_str!("../../../../config/robot/baxter_allowed_collisions.yaml");

/// The task families of table 5.1, in column order (task pattern names).
pub const FAMILIES: [&str; 3] = ["random_puncturing", "v_puncturing", "drilling_and_cutting"];

/// The random planner's mean samples per sampled operation over all tasks (thesis §5.3.1).
pub const THESIS_RANDOM_SAMPLES_PER_OPERATION: f64 = 41.1;

/// A mean and a standard deviation.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct MeanStd {
    /// Mean.
    pub mean: f64,
    /// Population standard deviation.
    pub std: f64,
}

impl MeanStd {
    /// Of `values` (zeros when empty).
    pub fn of(values: &[f64]) -> Self {
        if values.is_empty() {
            return Self::default();
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
        Self {
            mean,
            std: var.sqrt(),
        }
    }
}

/// The thesis' regrasps of one family (table 5.1): mean (standard deviation) per planner.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ThesisRegrasps {
    /// Random planner.
    pub random: MeanStd,
    /// Greedy planner.
    pub greedy: MeanStd,
    /// Min-regrasp planner.
    pub min_regrasp: MeanStd,
}

/// Table 5.1 for `family` (a name of [`FAMILIES`]), `None` for other patterns.
pub fn thesis_values(family: &str) -> Option<ThesisRegrasps> {
    let m = |mean, std| MeanStd { mean, std };
    let row = |r: MeanStd, g: MeanStd, min: MeanStd| ThesisRegrasps {
        random: r,
        greedy: g,
        min_regrasp: min,
    };
    match family {
        "random_puncturing" => Some(row(m(19.7, 0.7), m(8.2, 2.1), m(5.4, 1.3))),
        "v_puncturing" => Some(row(m(52.9, 10.1), m(5.3, 1.9), m(1.6, 0.6))),
        "drilling_and_cutting" => Some(row(m(5.8, 2.1), m(3.1, 0.8), m(2.0, 0.5))),
        _ => None,
    }
}

/// Settings of [`run`]. Serde type with defaults (the thesis' set-up); unknown keys are errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Settings {
    /// Seed of every random choice (default 1); each task has its own seed derived from it.
    pub seed: u64,
    /// Random tasks per family (default 100, the thesis').
    pub tasks_per_family: usize,
    /// The families, one row each (default [`FAMILIES`]; any random task pattern name).
    pub families: Vec<String>,
    /// The grasp candidates sampled per task (default 4000 with the board turned to pi/2 and 0 about base z, the board of [`BOARD_MASS`]; the board and its pose, IK, attempts). The tasks' board takes this board's mass.
    pub candidates: GraspCandidateSettings,
    /// Cap on the random planner's draws for one operation (default 100 000).
    pub random_max_samples: usize,
    /// The grip wrench limits (default: the thesis' Baxter limits).
    pub limits: GripLimits,
    /// Check options (default: the conic model).
    pub options: CheckOptions,
    /// Draw the first planned task's min-regrasp plan of each family as SVG (default false).
    pub pictures: bool,
}

/// The board's mass by default, kg: table 5.2's heavy board ([`HEAVY_MASS`]), so that chapter 5's
/// two experiments plan for one board. The thesis gives no mass. Every configuration must also
/// hold the board under its weight alone (the force cone's apex), within about 0.3 N m about the
/// line between the grippers: a 0.2 kg board's grasp line must pass within 15 cm of its centre, a
/// 0.5 kg board's (the patterns' default, 104 kg/m^3) within 6 cm, which costs regrasps (README).
pub const BOARD_MASS: f64 = HEAVY_MASS;

impl Default for Settings {
    fn default() -> Self {
        let mut candidates = GraspCandidateSettings {
            count: 4000,
            object_yaws: vec![std::f64::consts::FRAC_PI_2, 0.0],
            ..GraspCandidateSettings::default()
        };
        candidates.sampling.board.mass = BOARD_MASS;
        Self {
            seed: 1,
            tasks_per_family: 100,
            families: FAMILIES.iter().map(|f| (*f).to_owned()).collect(),
            candidates,
            random_max_samples: 100_000,
            limits: GripLimits::thesis(),
            options: CheckOptions::default(),
            pictures: false,
        }
    }
}

impl Settings {
    /// Checks the counts (tasks 1..=10 000, candidates 1..=100 000, random samples at least 1), the
    /// families (known, random task patterns, at least one), the sampling settings, the grip limits
    /// and the check options.
    pub fn validate(&self) -> Result<(), ExperimentError> {
        let bad = |field: &str, reason: &str| ExperimentError::bad_setting(field, reason);
        if !(1..=10_000).contains(&self.tasks_per_family) {
            return Err(bad("tasks_per_family", "must be in 1..=10000"));
        }
        if !(1..=100_000).contains(&self.candidates.count) {
            return Err(bad("candidates.count", "must be in 1..=100000"));
        }
        if self.candidates.attempts_per_candidate == 0 {
            return Err(bad(
                "candidates.attempts_per_candidate",
                "must be at least 1",
            ));
        }
        if self.random_max_samples == 0 {
            return Err(bad("random_max_samples", "must be at least 1"));
        }
        if self.families.is_empty() {
            return Err(bad("families", "must name at least one task pattern"));
        }
        for family in &self.families {
            let known = TaskPattern::names().join(", ");
            match TaskPattern::from_name(family) {
                None => {
                    return Err(bad(
                        "families",
                        &format!("{family:?} is not one of {known}"),
                    ));
                }
                Some(p) if !p.is_random() => {
                    return Err(bad(
                        "families",
                        &format!("{family:?} is not a random pattern"),
                    ));
                }
                Some(_) => {}
            }
        }
        self.candidates.sampling.validate()?;
        self.limits.validate()?;
        self.options.validate()?;
        Ok(())
    }
}

/// One row of table 5.1: one family.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// The task pattern.
    pub family: String,
    /// Tasks generated.
    pub tasks: usize,
    /// Tasks left out because an operation had no stable candidate (the planners need every
    /// operation covered).
    pub uncovered_tasks: usize,
    /// Mean operations per planned task.
    pub mean_operations: f64,
    /// Grasp candidates per task.
    pub candidates: usize,
    /// Random planner's regrasps.
    pub random: MeanStd,
    /// Greedy planner's regrasps.
    pub greedy: MeanStd,
    /// Min-regrasp planner's regrasps.
    pub min_regrasp: MeanStd,
    /// The random planner's draws per sampled operation, mean over the planned tasks.
    pub random_samples_per_operation: f64,
    /// Mean fraction of candidates stable against an operation.
    pub mean_stable_fraction: f64,
    /// Table 5.1's values.
    pub thesis: Option<ThesisRegrasps>,
    /// Per planned task: random, greedy, min-regrasp regrasps.
    pub per_task: Vec<[u32; 3]>,
}

/// A plan drawn as SVG.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Picture {
    /// A name for a file, e.g. `v_puncturing-task0-min_regrasp`.
    pub name: String,
    /// The SVG text.
    pub svg: String,
}

/// What [`run`] gives: the rows and, when asked for, the pictures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    /// One row per family.
    pub rows: Vec<Row>,
    /// The first planned task's min-regrasp plan per family, when `settings.pictures`.
    pub pictures: Vec<Picture>,
}

/// The seed of task `t` of family `f`.
fn task_seed(seed: u64, f: usize, t: usize) -> u64 {
    seed.wrapping_mul(1_000_003)
        .wrapping_add((f as u64) << 32)
        .wrapping_add(t as u64)
}

/// One task's planner results.
struct TaskResult {
    regrasps: [u32; 3],
    samples_per_operation: f64,
    stable_fraction: f64,
    operations: usize,
    picture: Option<Picture>,
}

/// What the tasks share: the robot, its collision model and the checks.
pub(super) struct Bench {
    pub(super) model: RobotModel,
    pub(super) allowed: AllowedCollisions,
    pub(super) chains: ArmChains,
}

/// A chapter-5 task's modelled operations, grasp candidates for the board in the air (§5.2.1)
/// and their naive grasp-check table (Eq. 4.2), with the task's RNG after sampling.
pub(super) struct GraspTable {
    pub(super) operations: Vec<ModelledOperation>,
    pub(super) candidates: Vec<Candidate>,
    pub(super) table: StableTable,
    pub(super) rng: ChaCha8Rng,
}

impl Bench {
    /// Baxter with its allowed collisions and arm chains.
    pub(super) fn baxter() -> Result<Self, GraphError> {
        let model = RobotModel::baxter().map_err(ExperimentError::from)?;
        let allowed =
            AllowedCollisions::from_yaml_str(BAXTER_ALLOWED).map_err(ExperimentError::from)?;
        let chains = ArmChains::new(&model)?;
        Ok(Self {
            model,
            allowed,
            chains,
        })
    }

    /// The grasp table of `task`, everything drawn from `seed`.
    pub(super) fn grasp_table(
        &self,
        task: &ForcefulTask,
        candidates: &GraspCandidateSettings,
        limits: &GripLimits,
        options: &CheckOptions,
        seed: u64,
    ) -> Result<GraspTable, GraphError> {
        let operations = model_task(task, &OperationLibrary::thesis())
            .map_err(ExperimentError::from)?
            .operations;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let environment = CollisionFilter::empty_environment();
        let candidates = grasp_candidates(
            &self.model,
            &self.allowed,
            &environment,
            candidates,
            &mut rng,
        )?;
        let checks = TableChecks {
            chains: &self.chains,
            limits,
            options,
            strategy: FindStrategy::Naive,
        };
        let (table, _) =
            stability_table(&candidates, &task.object, &operations, &checks, &mut rng)?;
        Ok(GraspTable {
            operations,
            candidates,
            table,
            rng,
        })
    }
}

/// Runs table 5.1 (thesis §5.3.1): for each family, `tasks_per_family` tasks from the pattern with
/// seeds derived from `settings.seed`, [`grasp_candidates`] for the board in the air, the grasp
/// check table, then [`random_plan`], [`greedy_plan`] and [`min_changes_plan`] with
/// [`LinkWeight::GripperMoves`]. Deterministic from the settings.
///
/// # Complexity
/// Per task: `count` candidate samples (IK and a collision query each), `count x operations x nF`
/// grasp LPs, and Dijkstra on an operation graph of `count x operations` nodes.
pub fn run(settings: &Settings) -> Result<Outcome, GraphError> {
    settings.validate()?;
    let bench = Bench::baxter()?;
    let mut outcome = Outcome {
        rows: Vec::new(),
        pictures: Vec::new(),
    };
    for (f, family) in settings.families.iter().enumerate() {
        let pattern = TaskPattern::from_name(family).expect("validated");
        let mut results = Vec::new();
        for t in 0..settings.tasks_per_family {
            let want_picture = settings.pictures && results.is_empty();
            let seed = task_seed(settings.seed, f, t);
            let result = run_task(&bench, settings, &pattern, seed, want_picture)?;
            if let Some(r) = result {
                if let Some(p) = &r.picture {
                    outcome.pictures.push(Picture {
                        name: format!("{family}-task{t}-min_regrasp"),
                        svg: p.svg.clone(),
                    });
                }
                results.push(r);
            }
        }
        outcome.rows.push(row(settings, family, &results));
    }
    Ok(outcome)
}

/// One task: `None` when an operation has no stable candidate.
fn run_task(
    bench: &Bench,
    settings: &Settings,
    pattern: &TaskPattern,
    seed: u64,
    want_picture: bool,
) -> Result<Option<TaskResult>, GraphError> {
    let mut task = pattern.generate(seed).map_err(ExperimentError::from)?;
    task.object.mass = settings.candidates.sampling.board.mass;
    if task.object != settings.candidates.sampling.board.object() {
        return Err(GraphError::BadSetting {
            field: "candidates.sampling.board".into(),
            reason: format!("is not the board of the {} tasks", pattern.name()),
        });
    }
    let GraspTable {
        operations,
        candidates,
        table,
        mut rng,
    } = bench.grasp_table(
        &task,
        &settings.candidates,
        &settings.limits,
        &settings.options,
        seed,
    )?;
    if table.first_uncovered().is_some() {
        return Ok(None);
    }
    let keys = ContactKeys::new(&candidates, None);
    let random = random_plan(&table, &keys, None, settings.random_max_samples, &mut rng)?;
    let greedy = greedy_plan(&table, &keys, LinkWeight::GripperMoves, None)?;
    let best = min_changes_plan(&table, &keys, LinkWeight::GripperMoves, None)?;
    let picture = want_picture
        .then(|| {
            draw(
                pattern.name(),
                &task.object,
                &operations,
                &candidates,
                &best,
            )
        })
        .transpose()?;
    let stable = table.stable.iter().filter(|s| **s).count();
    Ok(Some(TaskResult {
        regrasps: [random.sequence.regrasps, greedy.regrasps, best.regrasps],
        samples_per_operation: random.samples_per_sampled_operation,
        stable_fraction: stable as f64 / table.stable.len().max(1) as f64,
        operations: operations.len(),
        picture,
    }))
}

fn draw(
    title: &str,
    object: &crate::task::ObjectDescription,
    operations: &[ModelledOperation],
    candidates: &[Candidate],
    sequence: &StableSequence,
) -> Result<Picture, GraphError> {
    let picture = plan_picture(title, object, operations, candidates, sequence);
    let svg = picture
        .to_svg(&PictureStyle::default())
        .map_err(|e| GraphError::BadSetting {
            field: "picture".into(),
            reason: e.to_string(),
        })?;
    Ok(Picture {
        name: title.to_owned(),
        svg,
    })
}

fn row(settings: &Settings, family: &str, results: &[TaskResult]) -> Row {
    let stats = |k: usize| {
        let values: Vec<f64> = results.iter().map(|r| f64::from(r.regrasps[k])).collect();
        MeanStd::of(&values)
    };
    let mean =
        |f: fn(&TaskResult) -> f64| MeanStd::of(&results.iter().map(f).collect::<Vec<_>>()).mean;
    Row {
        family: family.to_owned(),
        tasks: settings.tasks_per_family,
        uncovered_tasks: settings.tasks_per_family - results.len(),
        mean_operations: mean(|r| r.operations as f64),
        candidates: settings.candidates.count,
        random: stats(0),
        greedy: stats(1),
        min_regrasp: stats(2),
        random_samples_per_operation: mean(|r| r.samples_per_operation),
        mean_stable_fraction: mean(|r| r.stable_fraction),
        thesis: thesis_values(family),
        per_task: results.iter().map(|r| r.regrasps).collect(),
    }
}

/// One planner's regrasps in a row, and in the thesis' row.
type OursOf = fn(&Row) -> MeanStd;
type TheirsOf = fn(&ThesisRegrasps) -> MeanStd;

/// The rows as a markdown table, ours beside the thesis' (table 5.1): a line per planner, a column
/// pair per family, and the random planner's samples per operation.
pub fn format_table(rows: &[Row]) -> String {
    let mut table = String::from("| planner |");
    let mut rule = String::from("|---|");
    for row in rows {
        let _ = write!(table, " {}: ours | thesis |", row.family);
        rule.push_str("---:|---:|");
    }
    let _ = writeln!(table, "\n{rule}");
    let pick: [(&str, OursOf, TheirsOf); 3] = [
        ("random", |r| r.random, |t| t.random),
        ("greedy", |r| r.greedy, |t| t.greedy),
        ("min-regrasp", |r| r.min_regrasp, |t| t.min_regrasp),
    ];
    let show = |m: MeanStd| format!("{:.1}({:.1})", m.mean, m.std);
    for (name, ours, theirs) in pick {
        table.push_str(&format!("| {name} |"));
        for row in rows {
            let thesis = row
                .thesis
                .as_ref()
                .map_or("-".to_owned(), |t| show(theirs(t)));
            let _ = write!(table, " {} | {thesis} |", show(ours(row)));
        }
        table.push('\n');
    }
    table.push_str("| random: samples per operation |");
    for row in rows {
        let _ = write!(
            table,
            " {:.1} | {THESIS_RANDOM_SAMPLES_PER_OPERATION} (all) |",
            row.random_samples_per_operation
        );
    }
    table.push('\n');
    for row in rows {
        let _ = writeln!(
            table,
            "\n{}: {} tasks ({} left out: an operation without a stable candidate), {:.1} operations, {} grasp candidates per task, {:.1}% of candidate-operation pairs stable",
            row.family,
            row.tasks,
            row.uncovered_tasks,
            row.mean_operations,
            row.candidates,
            100.0 * row.mean_stable_fraction
        );
    }
    table
}

#[cfg(test)]
mod tests {
    use std::sync::OnceLock;

    use super::*;

    fn small_settings() -> Settings {
        let mut settings = Settings {
            tasks_per_family: 2,
            pictures: true,
            ..Settings::default()
        };
        settings.candidates.count = 60;
        settings
    }

    fn small_run() -> &'static Outcome {
        static OUTCOME: OnceLock<Outcome> = OnceLock::new();
        OUTCOME.get_or_init(|| run(&small_settings()).unwrap())
    }

    #[test]
    fn min_regrasp_never_needs_more_than_greedy_or_random() {
        for row in &small_run().rows {
            for [random, greedy, best] in &row.per_task {
                assert!(best <= greedy && best <= random, "{}: {row:?}", row.family);
            }
            assert_eq!(row.per_task.len() + row.uncovered_tasks, row.tasks);
        }
    }

    #[test]
    fn one_picture_per_family_with_a_planned_task() {
        let outcome = small_run();
        let planned = outcome
            .rows
            .iter()
            .filter(|r| !r.per_task.is_empty())
            .count();
        assert_eq!(outcome.pictures.len(), planned);
        assert!(outcome.pictures.iter().all(|p| p.svg.contains("<svg")));
    }

    #[test]
    fn the_run_is_reproducible_from_its_seed() {
        let mut settings = small_settings();
        settings.families = vec!["random_puncturing".into()];
        settings.tasks_per_family = 1;
        settings.pictures = false;
        assert_eq!(run(&settings).unwrap(), run(&settings).unwrap());
    }

    #[test]
    fn the_table_shows_the_thesis_numbers() {
        let table = format_table(&small_run().rows);
        for text in [
            "19.7(0.7)",
            "52.9(10.1)",
            "5.8(2.1)",
            "8.2(2.1)",
            "1.6(0.6)",
            "2.0(0.5)",
            "41.1",
        ] {
            assert!(table.contains(text), "{text} missing:\n{table}");
        }
    }

    #[test]
    fn bad_settings_name_the_field() {
        let mut settings = Settings {
            families: vec!["spiral_cut".into()],
            ..Settings::default()
        };
        let error = settings.validate().unwrap_err();
        assert!(error.to_string().contains("families"), "{error}");
        settings.families = vec!["rectangular_cut".into()];
        assert!(
            settings
                .validate()
                .unwrap_err()
                .to_string()
                .contains("not a random")
        );
        settings = Settings {
            tasks_per_family: 0,
            ..Settings::default()
        };
        assert!(
            settings
                .validate()
                .unwrap_err()
                .to_string()
                .contains("tasks_per_family")
        );
        assert!(serde_norway::from_str::<Settings>("seed: 1\ntask_per_family: 3\n").is_err());
    }
}
