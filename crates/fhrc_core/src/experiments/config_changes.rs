//! The experiment of thesis §6.4.1, table 6.1, "Analysis of Minimizing Configuration Changes": the
//! four chapter-6 tasks in their environments (Task 1 rectangular cut on a flat table, Task 2 stool
//! fabrication at an L-shaped structure, Task 3 chair assembly on a flat table, Task 4 wave cut on a
//! T-shaped support), candidate sets `Qs` of 144, 560 and 1172 chapter-6 contact candidates, their
//! stability table by the contact check (Eq. 4.3), and the configuration changes of the baseline
//! (for each operation the first stable candidate) and of the proposed planner (Dijkstra on the
//! operation graph with contact-change weights, Algorithm 2 without the motion planning).
//!
//! Typical use: [`run`] with [`Settings::default`], then [`format_table`]. [`Chapter6Task`] and
//! [`candidate_set`] are shared with [`super::containment_timing`].

use std::fmt::Write as _;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::error::ExperimentError;
use crate::graph::contact_candidates::{ContactCandidateSettings, contact_candidates};
use crate::graph::{
    ArmChains, Candidate, ContactKeys, GraphError, LinkWeight, StableTable, TableChecks,
    first_stable_plan, min_changes_plan, stability_table,
};
use crate::robot::RobotModel;
use crate::robot::collision::Environment;
use crate::stability::{CheckOptions, ContainmentTolerance, FindStrategy, GripLimits};
use crate::task::patterns::TaskPattern;
use crate::task::{ModelledOperation, ObjectDescription, OperationLibrary, model_task};

/// The set sizes `|Qs|` of tables 6.1-6.3.
pub const SET_SIZES: [usize; 3] = [144, 560, 1172];

/// One of the four tasks of §6.4.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Chapter6Task {
    /// Its number in the thesis (1-4).
    pub number: usize,
    /// The task pattern.
    pub pattern: &'static str,
    /// The environment's name (`config/environments/<name>.yaml`).
    pub environment: &'static str,
    environment_yaml: &'static str,
}

/// Tasks 1-4 of §6.4.1 in order.
pub const TASKS: [Chapter6Task; 4] = [
    Chapter6Task {
        number: 1,
        pattern: "rectangular_cut",
        environment: "flat_table",
        environment_yaml: include_str!("../../../../config/environments/flat_table.yaml"),
    },
    Chapter6Task {
        number: 2,
        pattern: "stool_fabrication",
        environment: "l_shape",
        environment_yaml: include_str!("../../../../config/environments/l_shape.yaml"),
    },
    Chapter6Task {
        number: 3,
        pattern: "chair_assembly",
        environment: "flat_table",
        environment_yaml: include_str!("../../../../config/environments/flat_table.yaml"),
    },
    Chapter6Task {
        number: 4,
        pattern: "wave_cut",
        environment: "t_shape",
        environment_yaml: include_str!("../../../../config/environments/t_shape.yaml"),
    },
];

/// A task ready to plan: its board, modelled operations and environment.
#[derive(Debug, Clone)]
pub struct PreparedTask {
    /// The task.
    pub task: Chapter6Task,
    /// The board.
    pub object: ObjectDescription,
    /// The operations, modelled with the thesis' library.
    pub operations: Vec<ModelledOperation>,
    /// The environment.
    pub environment: Environment,
}

impl Chapter6Task {
    /// Task `number` (1-4), or an error naming `field`.
    pub fn by_number(number: usize, field: &str) -> Result<Self, ExperimentError> {
        TASKS
            .iter()
            .find(|t| t.number == number)
            .copied()
            .ok_or_else(|| ExperimentError::bad_setting(field, format!("task {number} is not 1-4")))
    }

    /// The task generated from its pattern (deterministic patterns; seed 0), modelled with
    /// [`OperationLibrary::thesis`], and its environment.
    pub fn prepare(&self) -> Result<PreparedTask, ExperimentError> {
        let pattern = TaskPattern::from_name(self.pattern)
            .ok_or_else(|| ExperimentError::bad_setting("pattern", self.pattern))?;
        let task = pattern.generate(0)?;
        let operations = model_task(&task, &OperationLibrary::thesis())?.operations;
        Ok(PreparedTask {
            task: *self,
            object: task.object,
            operations,
            environment: Environment::from_yaml_str(self.environment_yaml)?,
        })
    }
}

/// The seed of the candidate set of size `size` for task `number`: the same for every experiment,
/// so tables 6.1-6.3 see the same sets.
pub fn set_seed(seed: u64, number: usize, size: usize) -> u64 {
    seed.wrapping_mul(1_000_003)
        .wrapping_add((number as u64) << 32)
        .wrapping_add(size as u64)
}

/// The chapter-6 candidate set `Qs` of `size` for `prepared` (thesis §6.4, "Generating a Set of
/// Candidate Configurations"), from [`set_seed`].
pub fn candidate_set(
    prepared: &PreparedTask,
    size: usize,
    seed: u64,
    settings: &ContactCandidateSettings,
) -> Result<Vec<Candidate>, ExperimentError> {
    let settings = ContactCandidateSettings {
        count: size,
        ..settings.clone()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(set_seed(seed, prepared.task.number, size));
    contact_candidates(&prepared.environment, &prepared.object, &settings, &mut rng)
}

/// Checks shared by [`Settings`] here and in [`super::containment_timing`]: tasks 1-4, set sizes in
/// 1..=20 000, at least one of each.
pub fn validate_tasks_and_sizes(tasks: &[usize], sizes: &[usize]) -> Result<(), ExperimentError> {
    if tasks.is_empty() {
        return Err(ExperimentError::bad_setting(
            "tasks",
            "must name at least one of 1-4",
        ));
    }
    for &t in tasks {
        Chapter6Task::by_number(t, "tasks")?;
    }
    if sizes.is_empty() {
        return Err(ExperimentError::bad_setting(
            "sizes",
            "must give at least one set size",
        ));
    }
    if let Some(s) = sizes.iter().find(|s| !(1..=20_000).contains(*s)) {
        return Err(ExperimentError::bad_setting(
            "sizes",
            format!("{s} is not in 1..=20000"),
        ));
    }
    Ok(())
}

/// The thesis' configuration changes (table 6.1): `(baseline, proposed)` for task `number` with
/// `|Qs| = size`; the baseline only at 144.
pub fn thesis_values(number: usize, size: usize) -> (Option<u32>, Option<u32>) {
    let column = number.checked_sub(1).filter(|&k| k < 4);
    let row = |values: [u32; 4]| column.map(|k| values[k]);
    match size {
        144 => (row([23, 19, 20, 27]), row([4, 10, 7, 9])),
        560 => (None, row([3, 4, 3, 3])),
        1172 => (None, row([3, 1, 1, 2])),
        _ => (None, None),
    }
}

/// Settings of [`run`]. Serde type with defaults (the thesis' set-up); unknown keys are errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Settings {
    /// Seed of every random choice (default 1).
    pub seed: u64,
    /// The set sizes `|Qs|` (default 144, 560, 1172).
    pub sizes: Vec<usize>,
    /// The tasks, by number (default 1-4).
    pub tasks: Vec<usize>,
    /// The candidate sampling (its `count` is replaced by each size).
    pub candidates: ContactCandidateSettings,
    /// The grip wrench limits (default: the thesis' Baxter limits).
    pub limits: GripLimits,
    /// Check options (default: the conic model).
    pub options: CheckOptions,
    /// Containment tolerance of the stability table (Algorithm 4; the same table as naive).
    pub tolerance: ContainmentTolerance,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            seed: 1,
            sizes: SET_SIZES.to_vec(),
            tasks: vec![1, 2, 3, 4],
            candidates: ContactCandidateSettings::default(),
            limits: GripLimits::thesis(),
            options: CheckOptions::default(),
            tolerance: ContainmentTolerance::default(),
        }
    }
}

impl Settings {
    /// Checks the tasks and sizes ([`validate_tasks_and_sizes`]), the candidate settings, the grip
    /// limits and the check options.
    pub fn validate(&self) -> Result<(), ExperimentError> {
        validate_tasks_and_sizes(&self.tasks, &self.sizes)?;
        self.candidates.validate()?;
        self.limits.validate()?;
        self.options.validate()?;
        Ok(())
    }
}

/// One row of table 6.1: one task with one set size.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// Task number (1-4).
    pub task: usize,
    /// Its pattern.
    pub pattern: String,
    /// Its environment.
    pub environment: String,
    /// Forceful operations.
    pub operations: usize,
    /// `|Qs|`.
    pub set_size: usize,
    /// The first operation no candidate is stable against (then no plan), if any.
    pub uncovered_operation: Option<usize>,
    /// Baseline (first stable candidate per operation): configuration changes.
    pub baseline_changes: Option<u32>,
    /// Proposed planner: configuration changes.
    pub proposed_changes: Option<u32>,
    /// Proposed planner: configurations in the plan.
    pub proposed_steps: Option<usize>,
    /// Proposed planner: gripper moves (regrasps) among its changes.
    pub proposed_regrasps: Option<u32>,
    /// Mean fraction of candidates stable against an operation.
    pub stable_fraction: f64,
    /// Table 6.1's baseline (144 only).
    pub thesis_baseline: Option<u32>,
    /// Table 6.1's proposed planner.
    pub thesis_proposed: Option<u32>,
}

/// The stability table of `candidates` by the contact check with containment.
pub fn contact_table(
    prepared: &PreparedTask,
    candidates: &[Candidate],
    chains: &ArmChains,
    limits: &GripLimits,
    options: &CheckOptions,
    strategy: FindStrategy,
    seed: u64,
) -> Result<(StableTable, crate::graph::TableCounts), GraphError> {
    let checks = TableChecks {
        chains,
        limits,
        options,
        strategy,
    };
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    stability_table(
        candidates,
        &prepared.object,
        &prepared.operations,
        &checks,
        &mut rng,
    )
}

/// Runs table 6.1 (thesis §6.4.1): for each task and size, [`candidate_set`], the contact-check
/// table, [`first_stable_plan`] (baseline) and [`min_changes_plan`] with
/// [`LinkWeight::ContactChanges`] (proposed). Deterministic from the settings.
///
/// # Complexity
/// Per task and size: the candidate sampling, the table (Algorithm 4), and Dijkstra on an operation
/// graph of `size x operations` nodes.
pub fn run(settings: &Settings) -> Result<Vec<Row>, GraphError> {
    settings.validate()?;
    let chains = ArmChains::new(&RobotModel::baxter().map_err(ExperimentError::from)?)?;
    let mut rows = Vec::new();
    for &number in &settings.tasks {
        let prepared = Chapter6Task::by_number(number, "tasks")?.prepare()?;
        for &size in &settings.sizes {
            let candidates = candidate_set(&prepared, size, settings.seed, &settings.candidates)?;
            let strategy = FindStrategy::Containment(settings.tolerance);
            let seed = set_seed(settings.seed, number, size);
            let (table, _) = contact_table(
                &prepared,
                &candidates,
                &chains,
                &settings.limits,
                &settings.options,
                strategy,
                seed,
            )?;
            rows.push(plan_row(&prepared, &candidates, &table)?);
        }
    }
    Ok(rows)
}

fn plan_row(
    prepared: &PreparedTask,
    candidates: &[Candidate],
    table: &StableTable,
) -> Result<Row, GraphError> {
    let (thesis_baseline, thesis_proposed) = thesis_values(prepared.task.number, candidates.len());
    let stable = table.stable.iter().filter(|s| **s).count();
    let mut row = Row {
        task: prepared.task.number,
        pattern: prepared.task.pattern.to_owned(),
        environment: prepared.task.environment.to_owned(),
        operations: prepared.operations.len(),
        set_size: candidates.len(),
        uncovered_operation: table.first_uncovered(),
        baseline_changes: None,
        proposed_changes: None,
        proposed_steps: None,
        proposed_regrasps: None,
        stable_fraction: stable as f64 / table.stable.len().max(1) as f64,
        thesis_baseline,
        thesis_proposed,
    };
    if row.uncovered_operation.is_none() {
        let keys = ContactKeys::new(candidates, None);
        let baseline = first_stable_plan(table, &keys, None)?;
        let proposed = min_changes_plan(table, &keys, LinkWeight::ContactChanges, None)?;
        row.baseline_changes = Some(baseline.configuration_changes);
        row.proposed_changes = Some(proposed.configuration_changes);
        row.proposed_steps = Some(proposed.steps.len());
        row.proposed_regrasps = Some(proposed.regrasps);
    }
    Ok(row)
}

/// The rows as a markdown table, ours beside the thesis' in parentheses (table 6.1): a line per
/// method and set size, a column per task.
pub fn format_table(rows: &[Row]) -> String {
    let mut tasks: Vec<usize> = rows.iter().map(|r| r.task).collect();
    tasks.dedup();
    let mut sizes: Vec<usize> = rows.iter().map(|r| r.set_size).collect();
    sizes.sort_unstable();
    sizes.dedup();
    let mut table = String::from("| method | set size Qs |");
    for t in &tasks {
        let _ = write!(table, " Task {t}: ours (thesis) |");
    }
    let _ = writeln!(table, "\n|---|---:|{}", "---:|".repeat(tasks.len()));
    let cell = |v: Option<u32>, uncovered: Option<usize>, thesis: Option<u32>| {
        let ours = match (v, uncovered) {
            (Some(v), _) => v.to_string(),
            (None, Some(o)) => format!("none (op {o} uncovered)"),
            (None, None) => "-".to_owned(),
        };
        let thesis = thesis.map_or("-".to_owned(), |t| t.to_string());
        format!(" {ours} ({thesis}) |")
    };
    for (method, baseline) in [("Baseline", true), ("Proposed", false)] {
        for &size in &sizes {
            let _ = write!(table, "| {method} | {size} |");
            for &t in &tasks {
                let row = rows.iter().find(|r| r.task == t && r.set_size == size);
                let text = row.map_or(" - |".to_owned(), |r| match baseline {
                    true => cell(r.baseline_changes, r.uncovered_operation, r.thesis_baseline),
                    false => cell(r.proposed_changes, r.uncovered_operation, r.thesis_proposed),
                });
                table.push_str(&text);
            }
            table.push('\n');
        }
    }
    for row in rows {
        let _ = writeln!(
            table,
            "\nTask {} ({} on {}, {} operations), |Qs| = {}: proposed plan {} configurations, {} regrasps; {:.1}% of candidate-operation pairs stable",
            row.task,
            row.pattern,
            row.environment,
            row.operations,
            row.set_size,
            row.proposed_steps.map_or("-".into(), |s| s.to_string()),
            row.proposed_regrasps.map_or("-".into(), |s| s.to_string()),
            100.0 * row.stable_fraction
        );
    }
    table
}

#[cfg(test)]
mod tests {
    use std::sync::OnceLock;

    use super::*;

    fn small_settings() -> Settings {
        Settings {
            sizes: vec![48, 96],
            tasks: vec![1, 3],
            ..Settings::default()
        }
    }

    fn small_run() -> &'static [Row] {
        static ROWS: OnceLock<Vec<Row>> = OnceLock::new();
        ROWS.get_or_init(|| run(&small_settings()).unwrap())
    }

    #[test]
    fn the_proposed_planner_never_needs_more_changes_than_the_baseline() {
        assert_eq!(small_run().len(), 4);
        for row in small_run() {
            if let (Some(p), Some(b)) = (row.proposed_changes, row.baseline_changes) {
                assert!(p <= b, "{row:?}");
            }
        }
    }

    #[test]
    fn the_four_tasks_have_the_thesis_operation_counts() {
        let counts: Vec<usize> = TASKS
            .iter()
            .map(|t| t.prepare().unwrap().operations.len())
            .collect();
        assert_eq!(counts, vec![20, 28, 20, 20]);
    }

    #[test]
    fn the_table_shows_the_thesis_numbers() {
        let rows: Vec<Row> = [144, 560, 1172]
            .iter()
            .flat_map(|&size| {
                TASKS.iter().map(move |t| {
                    let (b, p) = thesis_values(t.number, size);
                    Row {
                        task: t.number,
                        pattern: t.pattern.into(),
                        environment: t.environment.into(),
                        operations: 20,
                        set_size: size,
                        uncovered_operation: None,
                        baseline_changes: Some(0),
                        proposed_changes: Some(0),
                        proposed_steps: Some(1),
                        proposed_regrasps: Some(0),
                        stable_fraction: 0.5,
                        thesis_baseline: b,
                        thesis_proposed: p,
                    }
                })
            })
            .collect();
        let table = format_table(&rows);
        for text in [
            "0 (23)",
            "0 (27)",
            "0 (10)",
            "0 (9)",
            "| Proposed | 1172 | 0 (3) | 0 (1) | 0 (1) | 0 (2) |",
        ] {
            assert!(table.contains(text), "{text} missing:\n{table}");
        }
    }

    #[test]
    fn bad_settings_name_the_field() {
        let settings = Settings {
            tasks: vec![5],
            ..Settings::default()
        };
        assert!(
            settings
                .validate()
                .unwrap_err()
                .to_string()
                .contains("tasks")
        );
        let settings = Settings {
            sizes: vec![0],
            ..Settings::default()
        };
        assert!(
            settings
                .validate()
                .unwrap_err()
                .to_string()
                .contains("sizes")
        );
        assert!(serde_norway::from_str::<Settings>("size: [1]\n").is_err());
    }
}
