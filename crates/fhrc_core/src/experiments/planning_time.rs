//! The experiment of thesis §5.3.1, table 5.2, "Analysis of Planning Time": the whole of
//! Algorithm 1 on the three task families of chapter 5 (random puncturing, V-puncturing, drilling
//! & cutting), for a heavy and a light board (thesis Fig. 5.11), timed per layer:
//!
//! - **StabSeq**: the stable grasp sequence: the grasp candidates (§5.2.1), their stability table
//!   (Eq. 4.2), the operation graph and its searches (PlanStableSequence);
//! - **SampInt**: building and searching the grasp graph (Fig. 5.6) and SampleIntersection
//!   (§5.2.3), summed over the task's regrasps;
//! - **Connect**: the depth-first Connect through the manifold intersections with MotionPlan
//!   (§5.2.4), summed over the task's regrasps.
//!
//! Each transition of the min-regrasp sequence is planned by [`plan_regrasp`] inside
//! [`plan_with_transitions`] (a failing transition's links are removed and the graph searched
//! again, Algorithm 1 line 7). A task succeeds when every transition of a sequence is planned.
//! A light board (one gripper holds it anywhere) is regrasped by releasing directly; a heavy one is
//! first moved, by both arms, to a pose where the kept gripper holds it alone (thesis Fig. 5.11):
//! the planner needs no switch, SampleIntersection tries the board where it is first.
//!
//! Typical use: [`run`] with [`Settings::default`], then [`format_table`].

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::collision_filter::CollisionFilter;
use super::error::ExperimentError;
use super::regrasps::{Bench, FAMILIES, GraspTable, MeanStd};
use crate::graph::{
    ArmContact, Candidate, ContactKeys, GraphError, GraspCandidateSettings, LinkWeight,
    OperationGraph, TransitionLoopError, plan_with_transitions,
};
use crate::regrasp::{
    GravityHold, RegraspScene, RegraspSettings, RegraspState, RegraspTimes, concat, plan_regrasp,
};
use crate::stability::{CheckOptions, GripLimits};
use crate::task::patterns::TaskPattern;

/// The heavy board's mass, kg: one gripper cannot hold the level chapter-5 board by its short
/// edge (0.2 x 9.81 x 0.3 = 0.59 N m about the grasp, beyond the 0.5 N m grip limit), so it must be
/// turned before a gripper lets go (Fig. 5.11). At the default 0.5 kg the grip limits leave the
/// kept gripper only poses within about 20 deg of hanging the board straight below or above it, and
/// Baxter rarely reaches those with both grippers still on the board.
pub const HEAVY_MASS: f64 = 0.2;

/// The light board's mass, kg: one gripper holds it at any grasp.
pub const LIGHT_MASS: f64 = 0.05;

/// Operation-graph searches per task at most by default, as the plan service's `max_searches`: a
/// heavy random-puncturing task meets up to about 40 failed transitions (11 to 39 on the planned
/// tasks of 5) before a sequence whose every transition is planned.
pub const MAX_SEARCHES: usize = 50;

/// The default time budget of one regrasp, s: three times regrasp_planner's 10 s. A heavy regrasp
/// cut off at 10 s removes its links and the task searches on through other configurations, whose
/// regrasps fail as well: with 10 s and 120 s per task, 14 of 15 heavy tasks planned (5 per family,
/// seed 1) and the run took 7 min 16 s; with 30 s and 300 s, 15 of 15 in 7 min 20 s.
pub const REGRASP_BUDGET: f64 = 30.0;

/// The default time for all the regrasps of one task, s: the thesis spent 86 to 314 s per heavy
/// task (table 5.2's sums; 299 s in Connect on random puncturing). The plan service's default time
/// limit is 120 s.
pub const TASK_BUDGET: f64 = 300.0;

/// Table 5.2's numbers for one family and object weight, s: mean (standard deviation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ThesisTimes {
    /// StabSeq.
    pub stab_seq: MeanStd,
    /// SampInt (`None`: the thesis gives none, "\", for light objects).
    pub samp_int: Option<MeanStd>,
    /// Connect.
    pub connect: MeanStd,
}

/// Table 5.2 (thesis §5.3.1) for `family` (a name of [`FAMILIES`]) and a heavy or light
/// object, copied from the thesis; `None` for other patterns.
pub fn thesis_values(family: &str, heavy: bool) -> Option<ThesisTimes> {
    let m = |mean, std| MeanStd { mean, std };
    let t = |s, i, c| ThesisTimes {
        stab_seq: s,
        samp_int: i,
        connect: c,
    };
    let row = match (family, heavy) {
        ("random_puncturing", true) => t(m(1.8, 0.1), Some(m(12.6, 0.9)), m(299.1, 40.3)),
        ("v_puncturing", true) => t(m(5.1, 0.5), Some(m(3.3, 0.3)), m(77.2, 11.5)),
        ("drilling_and_cutting", true) => t(m(0.7, 0.1), Some(m(3.5, 0.2)), m(94.1, 16.2)),
        ("random_puncturing", false) => t(m(1.6, 0.2), None, m(107.5, 10.1)),
        ("v_puncturing", false) => t(m(4.9, 0.6), None, m(29.8, 5.6)),
        ("drilling_and_cutting", false) => t(m(0.8, 0.1), None, m(47.5, 7.8)),
        _ => return None,
    };
    Some(row)
}

/// An object weight of the experiment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Weight {
    /// `heavy` or `light` (which thesis row it is compared with).
    pub name: String,
    /// The board's mass, kg.
    pub mass: f64,
}

/// Settings of [`run`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Settings {
    /// Seed of every random choice (default 1); each task has its own seed derived from it.
    pub seed: u64,
    /// Random tasks per family and weight (default 2; the thesis: 100).
    pub tasks_per_family: usize,
    /// The families (default [`FAMILIES`]).
    pub families: Vec<String>,
    /// The weights, one row each per family (default heavy [`HEAVY_MASS`], light [`LIGHT_MASS`]).
    pub weights: Vec<Weight>,
    /// The grasp candidates per task (default 1200, the board turned to pi/2 and 0 about base z).
    pub candidates: GraspCandidateSettings,
    /// Operation-graph searches at most (Algorithm 1: each failed transition removes its links;
    /// default [`MAX_SEARCHES`]).
    pub max_searches: usize,
    /// PlanRegrasp for each transition (default: the core's, with a [`REGRASP_BUDGET`] budget).
    pub regrasp: RegraspSettings,
    /// Time for all the regrasps of one task, s (default [`TASK_BUDGET`]): when it runs out the
    /// task counts as not planned (each regrasp's budget is cut to what is left).
    pub task_budget: f64,
    /// The grip wrench limits (default: the thesis' Baxter limits).
    pub limits: GripLimits,
    /// Check options (default: the conic model, gravity included).
    pub options: CheckOptions,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            seed: 1,
            tasks_per_family: 2,
            families: FAMILIES.iter().map(|f| (*f).to_owned()).collect(),
            weights: vec![
                Weight {
                    name: "heavy".into(),
                    mass: HEAVY_MASS,
                },
                Weight {
                    name: "light".into(),
                    mass: LIGHT_MASS,
                },
            ],
            candidates: GraspCandidateSettings {
                count: 1200,
                object_yaws: vec![std::f64::consts::FRAC_PI_2, 0.0],
                ..GraspCandidateSettings::default()
            },
            max_searches: MAX_SEARCHES,
            regrasp: RegraspSettings {
                time_budget: REGRASP_BUDGET,
                ..RegraspSettings::default()
            },
            task_budget: TASK_BUDGET,
            limits: GripLimits::thesis(),
            options: CheckOptions::default(),
        }
    }
}

impl Settings {
    /// Checks the counts (tasks 1..=1000, candidates 1..=100 000, searches at least 1), the
    /// families (task patterns, at least one; a fixed pattern's tasks differ only in their grasp
    /// candidates and the planners' draws), the weights (at least one, masses finite and
    /// positive), the regrasp settings, the grip limits and the check options.
    pub fn validate(&self) -> Result<(), ExperimentError> {
        let bad = |field: &str, reason: &str| ExperimentError::bad_setting(field, reason);
        if !(1..=1000).contains(&self.tasks_per_family) {
            return Err(bad("tasks_per_family", "must be in 1..=1000"));
        }
        if !(1..=100_000).contains(&self.candidates.count) {
            return Err(bad("candidates.count", "must be in 1..=100000"));
        }
        if !(self.task_budget.is_finite() && self.task_budget > 0.0) {
            return Err(bad("task_budget", "must be finite and > 0 s"));
        }
        if self.max_searches == 0 {
            return Err(bad("max_searches", "must be at least 1"));
        }
        if self.families.is_empty() {
            return Err(bad("families", "must name at least one task pattern"));
        }
        for family in &self.families {
            if TaskPattern::from_name(family).is_none() {
                return Err(bad(
                    "families",
                    &format!("{family:?} is not a task pattern"),
                ));
            }
        }
        if self.weights.is_empty() {
            return Err(bad("weights", "must have at least one"));
        }
        if self
            .weights
            .iter()
            .any(|w| !(w.mass.is_finite() && w.mass > 0.0))
        {
            return Err(bad("weights", "masses must be finite and > 0 kg"));
        }
        self.regrasp
            .validate()
            .map_err(|e| bad("regrasp", &e.to_string()))?;
        self.candidates.sampling.validate()?;
        self.limits.validate()?;
        self.options.validate()?;
        Ok(())
    }
}

/// One task's outcome and times, s.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TaskTimes {
    /// Whether every transition of a stable sequence was planned.
    pub planned: bool,
    /// Whether a stable sequence existed at all (every operation had a stable candidate).
    pub covered: bool,
    /// Regrasps (transitions between consecutive configurations) planned.
    pub regrasps_planned: usize,
    /// Regrasps that failed (their links were removed).
    pub regrasps_failed: usize,
    /// StabSeq: candidates, stability table, operation graph and its searches.
    pub stab_seq: f64,
    /// SampInt: grasp graph and SampleIntersection, over the planned regrasps.
    pub samp_int: f64,
    /// Connect: MotionPlan within Connect, over the planned regrasps.
    pub connect: f64,
    /// Wall time of the regrasps that failed (PlanRegrasp reports no split for them).
    pub failed_regrasps: f64,
    /// Why each failed regrasp failed (PlanRegrasp's error).
    pub failures: Vec<String>,
}

/// One row of table 5.2: a family and a weight.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// The task pattern.
    pub family: String,
    /// `heavy` or `light`.
    pub weight: String,
    /// The board's mass, kg.
    pub mass: f64,
    /// Tasks generated.
    pub tasks: usize,
    /// Tasks fully planned (every regrasp of a stable sequence).
    pub planned: usize,
    /// Regrasps planned, over all tasks.
    pub regrasps_planned: usize,
    /// Regrasps that failed, over all tasks.
    pub regrasps_failed: usize,
    /// StabSeq over the planned tasks.
    pub stab_seq: MeanStd,
    /// SampInt over the planned tasks.
    pub samp_int: MeanStd,
    /// Connect over the planned tasks.
    pub connect: MeanStd,
    /// Mean wall time of failed regrasps per task, over all tasks.
    pub failed_regrasps: f64,
    /// Table 5.2's values.
    pub thesis: Option<ThesisTimes>,
    /// Tasks without a stable sequence (an operation with no stable candidate).
    pub uncovered: usize,
    /// Why regrasps failed: the kind of error (`failure_kind`: its numbers as `N`, without the
    /// tally of the poses tried) and how often.
    pub failures: BTreeMap<String, usize>,
    /// Every task.
    pub per_task: Vec<TaskTimes>,
}

impl Row {
    /// Planned tasks / tasks.
    pub fn success_rate(&self) -> f64 {
        self.planned as f64 / self.tasks.max(1) as f64
    }
}

/// The seed of task `t` of family `f` (the same tasks for every weight).
fn task_seed(seed: u64, f: usize, t: usize) -> u64 {
    seed.wrapping_mul(1_000_003)
        .wrapping_add((f as u64) << 32)
        .wrapping_add(t as u64)
}

/// Runs table 5.2 (thesis §5.3.1): for each family and weight, `tasks_per_family` tasks planned
/// by Algorithm 1 (min-regrasp operation graph, then PlanRegrasp for every transition), timed per
/// layer. The tasks are the same for every weight.
///
/// # Complexity
/// Per task: the table-5.1 cost (`count` candidate samples, `count x operations x nF` grasp LPs,
/// the operation graph), then at most `max_searches x regrasps` PlanRegrasps, each bounded by
/// `regrasp.time_budget`.
pub fn run(settings: &Settings) -> Result<Vec<Row>, GraphError> {
    settings.validate()?;
    let bench = Bench::baxter()?;
    let mut rows = Vec::new();
    for (f, family) in settings.families.iter().enumerate() {
        let pattern = TaskPattern::from_name(family).expect("validated");
        for weight in &settings.weights {
            let mut per_task = Vec::new();
            for t in 0..settings.tasks_per_family {
                let seed = task_seed(settings.seed, f, t);
                per_task.push(run_task(&bench, settings, &pattern, weight.mass, seed)?);
            }
            rows.push(row(family, weight, per_task));
        }
    }
    Ok(rows)
}

/// The task's regrasp budget ran out.
#[derive(Debug, Clone, Copy)]
struct TaskOutOfTime;

/// The regrasp state of a bimanual grasp candidate (`None` for another kind).
fn state_of(candidate: &Candidate) -> Option<RegraspState> {
    let arm = |a: &crate::graph::ArmState| match (a.contact, a.joints) {
        (ArmContact::Grasp(g), Some(q)) => Some((g, q)),
        _ => None,
    };
    let ((lg, lq), (rg, rq)) = (arm(&candidate.left)?, arm(&candidate.right)?);
    Some(RegraspState {
        object_pose: candidate.object_pose,
        joints: concat(&lq, &rq),
        left: Some(lg),
        right: Some(rg),
    })
}

/// One task of `pattern` with the board of `mass`, planned and timed.
fn run_task(
    bench: &Bench,
    settings: &Settings,
    pattern: &TaskPattern,
    mass: f64,
    seed: u64,
) -> Result<TaskTimes, GraphError> {
    let started = Instant::now();
    let mut task = pattern.generate(seed).map_err(ExperimentError::from)?;
    task.object.mass = mass;
    let GraspTable {
        operations: _,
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
    let environment = CollisionFilter::empty_environment();
    let mut times = TaskTimes::default();
    if table.first_uncovered().is_some() {
        times.stab_seq = started.elapsed().as_secs_f64();
        return Ok(times);
    }
    times.covered = true;
    let keys = ContactKeys::new(&candidates, None);
    let mut graph = OperationGraph::build(&table, &keys, LinkWeight::GripperMoves, None)?;
    let scene = RegraspScene::new(
        &bench.model,
        &bench.allowed,
        &environment,
        GravityHold::thesis(task.object.clone()),
        0.01,
    )
    .map_err(|e| ExperimentError::bad_setting("regrasp scene", e.to_string()))?;
    let mut regrasp_wall = 0.0;
    let mut out_of_time = false;
    let planned = plan_with_transitions(
        &mut graph,
        &keys,
        settings.max_searches,
        |from, to| -> Result<Option<RegraspTimes>, TaskOutOfTime> {
            let (Some(start), Some(goal)) =
                (state_of(&candidates[from]), state_of(&candidates[to]))
            else {
                return Ok(None);
            };
            let left = settings.task_budget - regrasp_wall;
            if left <= 0.0 {
                return Err(TaskOutOfTime);
            }
            let regrasp = RegraspSettings {
                time_budget: settings.regrasp.time_budget.min(left),
                ..settings.regrasp
            };
            let called = Instant::now();
            let result = plan_regrasp(&scene, &start, &goal, &regrasp, &mut rng);
            let wall = called.elapsed().as_secs_f64();
            regrasp_wall += wall;
            match result {
                Ok(plan) => Ok(Some(plan.times)),
                Err(e) => {
                    times.failures.push(e.to_string());
                    times.regrasps_failed += 1;
                    times.failed_regrasps += wall;
                    Ok(None)
                }
            }
        },
    );
    match planned {
        Ok(planned) => {
            times.planned = true;
            times.regrasps_planned = planned.transitions.len();
            for t in &planned.transitions {
                times.samp_int += t.graph + t.sampling;
                times.connect += t.motion;
            }
        }
        Err(TransitionLoopError::Graph(_)) => {}
        Err(TransitionLoopError::Transition(TaskOutOfTime)) => out_of_time = true,
    }
    if out_of_time {
        times.failures.push(format!(
            "the task's regrasp budget of {} s ran out",
            settings.task_budget
        ));
    }
    times.stab_seq = started.elapsed().as_secs_f64() - regrasp_wall;
    Ok(times)
}

/// A regrasp error without its numbers (each run of digits, with a decimal point, is `N`) and
/// without SampleIntersection's tally in brackets, at most 100 characters: its kind.
fn failure_kind(reason: &str) -> String {
    let mut kind = String::new();
    let mut in_number = false;
    for c in reason.chars() {
        let digit = c.is_ascii_digit() || (in_number && c == '.');
        if digit && !in_number {
            kind.push('N');
        } else if !digit {
            kind.push(c);
        }
        in_number = digit;
    }
    let kind = kind.split(" (N object poses").next().unwrap_or(&kind);
    kind.chars().take(100).collect()
}

fn row(family: &str, weight: &Weight, per_task: Vec<TaskTimes>) -> Row {
    let planned: Vec<&TaskTimes> = per_task.iter().filter(|t| t.planned).collect();
    let stats =
        |f: fn(&TaskTimes) -> f64| MeanStd::of(&planned.iter().map(|t| f(t)).collect::<Vec<_>>());
    let tasks = per_task.len();
    let mut failures = BTreeMap::new();
    for reason in per_task.iter().flat_map(|t| &t.failures) {
        *failures.entry(failure_kind(reason)).or_default() += 1;
    }
    Row {
        uncovered: per_task.iter().filter(|t| !t.covered).count(),
        failures,
        family: family.to_owned(),
        weight: weight.name.clone(),
        mass: weight.mass,
        tasks,
        planned: planned.len(),
        regrasps_planned: per_task.iter().map(|t| t.regrasps_planned).sum(),
        regrasps_failed: per_task.iter().map(|t| t.regrasps_failed).sum(),
        stab_seq: stats(|t| t.stab_seq),
        samp_int: stats(|t| t.samp_int),
        connect: stats(|t| t.connect),
        failed_regrasps: per_task.iter().map(|t| t.failed_regrasps).sum::<f64>()
            / tasks.max(1) as f64,
        thesis: thesis_values(family, weight.name == "heavy"),
        per_task,
    }
}

/// The rows as a markdown table, ours beside the thesis' (table 5.2): a line per family and
/// weight, StabSeq, SampInt and Connect as mean(std) in s, and the success rate.
pub fn format_table(rows: &[Row]) -> String {
    let show = |m: MeanStd| {
        if m.mean < 0.1 {
            format!("{:.3}({:.3})", m.mean, m.std)
        } else {
            format!("{:.2}({:.2})", m.mean, m.std)
        }
    };
    let thesis = |m: MeanStd| format!("{:.1}({:.1})", m.mean, m.std);
    let mut table = String::from(
        "| family | object | StabSeq ours | thesis | SampInt ours | thesis | Connect ours | thesis | tasks planned | regrasps planned / failed |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for row in rows {
        let (ts, ti, tc) = row
            .thesis
            .map_or(("-".into(), "-".into(), "-".into()), |t| {
                (
                    thesis(t.stab_seq),
                    t.samp_int.map_or("\\".into(), thesis),
                    thesis(t.connect),
                )
            });
        let ours = |m: MeanStd| {
            if row.planned == 0 {
                "-".to_owned()
            } else {
                show(m)
            }
        };
        let _ = writeln!(
            table,
            "| {} | {} ({} kg) | {} | {ts} | {} | {ti} | {} | {tc} | {}/{} ({:.0}%) | {} / {} |",
            row.family,
            row.weight,
            row.mass,
            ours(row.stab_seq),
            ours(row.samp_int),
            ours(row.connect),
            row.planned,
            row.tasks,
            100.0 * row.success_rate(),
            row.regrasps_planned,
            row.regrasps_failed,
        );
    }
    let _ = writeln!(
        table,
        "\nTimes in s per task, mean(std) over the planned tasks; the thesis' over 100 tasks (table 5.2)."
    );
    for row in rows {
        if row.uncovered > 0 {
            let _ = writeln!(
                table,
                "{} {}: {} of {} tasks without a stable sequence (an operation with no stable candidate)",
                row.family, row.weight, row.uncovered, row.tasks
            );
        }
        if row.failed_regrasps > 0.0 {
            let _ = writeln!(
                table,
                "{} {}: {:.2} s per task spent on regrasps that failed (not in the columns): {:?}",
                row.family, row.weight, row.failed_regrasps, row.failures
            );
        }
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn failure_kinds_drop_the_numbers_and_the_tally() {
        let a = "no regrasp in 1 attempts: object waypoint 10: joint 12 jumps by 3.245 rad (at most 0.200 rad)";
        let b = "no regrasp in 2 attempts: object waypoint 3: joint 4 jumps by 0.5 rad (at most 0.2 rad)";
        assert_eq!(failure_kind(a), failure_kind(b));
        assert_eq!(
            failure_kind(a),
            "no regrasp in N attempts: object waypoint N: joint N jumps by N rad (at most N rad)"
        );
        let tallied = "no regrasp in 1 attempts: no stable intersection of the two manifolds (1001 object poses tried: 700 out of the grippers' reach)";
        assert_eq!(
            failure_kind(tallied),
            "no regrasp in N attempts: no stable intersection of the two manifolds"
        );
    }

    fn small_settings() -> Settings {
        let mut settings = Settings {
            tasks_per_family: 1,
            families: vec!["random_puncturing".into()],
            ..Settings::default()
        };
        settings.candidates.count = 80;
        settings.regrasp.time_budget = 3.0;
        settings.task_budget = 10.0;
        settings.max_searches = 10;
        settings
    }

    #[test]
    fn one_task_per_weight_gives_consistent_rows_with_positive_times() {
        let rows = run(&small_settings()).unwrap();
        assert_eq!(rows.len(), 2);
        for row in &rows {
            assert_eq!(row.tasks, 1);
            assert_eq!(row.per_task.len(), 1);
            let task = &row.per_task[0];
            assert_eq!(row.planned, usize::from(task.planned));
            assert_eq!(row.regrasps_planned, task.regrasps_planned);
            assert_eq!(row.regrasps_failed, task.regrasps_failed);
            assert!(task.stab_seq > 0.0, "{row:?}");
            assert!(!task.planned || task.covered);
            if task.planned && task.regrasps_planned > 0 {
                assert!(task.samp_int > 0.0 && task.connect >= 0.0, "{row:?}");
                assert_eq!(row.stab_seq.mean, task.stab_seq);
            }
            assert!(row.thesis.is_some());
        }
        assert_eq!(rows[0].weight, "heavy");
        assert_eq!(rows[1].weight, "light");
    }

    #[test]
    fn the_table_shows_the_thesis_numbers() {
        let mut rows = Vec::new();
        for family in FAMILIES {
            for (name, mass) in [("heavy", HEAVY_MASS), ("light", LIGHT_MASS)] {
                let weight = Weight {
                    name: name.into(),
                    mass,
                };
                rows.push(row(family, &weight, vec![TaskTimes::default()]));
            }
        }
        let table = format_table(&rows);
        for text in [
            "1.8(0.1)",
            "12.6(0.9)",
            "299.1(40.3)",
            "5.1(0.5)",
            "3.3(0.3)",
            "77.2(11.5)",
            "0.7(0.1)",
            "3.5(0.2)",
            "94.1(16.2)",
            "1.6(0.2)",
            "107.5(10.1)",
            "4.9(0.6)",
            "29.8(5.6)",
            "0.8(0.1)",
            "47.5(7.8)",
            "0/1 (0%)",
        ] {
            assert!(table.contains(text), "{text} missing:\n{table}");
        }
    }

    #[test]
    fn bad_settings_name_the_field() {
        let settings = Settings {
            weights: Vec::new(),
            ..Settings::default()
        };
        assert!(
            settings
                .validate()
                .unwrap_err()
                .to_string()
                .contains("weights")
        );
        let settings = Settings {
            families: vec!["no_such_pattern".into()],
            ..Settings::default()
        };
        assert!(
            settings
                .validate()
                .unwrap_err()
                .to_string()
                .contains("families")
        );
        let fixed = Settings {
            families: vec!["rectangular_cut".into()],
            ..Settings::default()
        };
        assert!(fixed.validate().is_ok(), "a fixed pattern is a family too");
        assert!(serde_norway::from_str::<Settings>("seed: 1\ntask_per_family: 3\n").is_err());
    }
}
