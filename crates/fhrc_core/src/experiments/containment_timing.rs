//! The experiment of thesis §6.4.2, tables 6.2 and 6.3, "Analysis of Planning Efficiency": for the
//! four chapter-6 tasks and set sizes of [`super::config_changes`], the time to find the stable
//! configurations of every operation naively (Algorithm 3, Plan-N) and with the containment-based
//! strategy (Algorithm 4, Plan-Cont), which must give the same table; the problems (QPs) each
//! solves; the time to build the containment graph (§6.3.2, table 6.3); and the time to build the
//! operation graph and search it (Dijkstra).
//!
//! Times are wall-clock (`std::time::Instant`) on this machine, in seconds, averaged over
//! `repeats` runs; the thesis averaged 50 runs with Python and SciPy, so compare ratios, not
//! seconds. Typical use: [`run`] with [`Settings::default`], then [`format_table`].

use std::fmt::Write as _;
use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::config_changes::{
    Chapter6Task, Settings as SetSettings, candidate_set, contact_table, set_seed,
};
use super::error::ExperimentError;
use crate::graph::{ArmChains, ContactKeys, GraphError, LinkWeight, OperationGraph};
use crate::robot::RobotModel;
use crate::stability::{ContainmentGraph, FindStrategy, fewest_containment_solves};

/// Table 6.2: `(Plan-N, Plan-Cont)` operation-graph build time, s, for task `number` and `|Qs|`.
pub fn thesis_operation_graph_s(number: usize, size: usize) -> Option<(f64, f64)> {
    let k = number.checked_sub(1).filter(|&k| k < 4)?;
    let row: [(f64, f64); 4] = match size {
        144 => [(198.5, 20.1), (280.1, 31.0), (211.8, 22.9), (201.3, 22.2)],
        560 => [(773.2, 69.7), (1100.6, 77.8), (821.5, 72.4), (799.1, 70.8)],
        1172 => [
            (1551.2, 98.3),
            (2087.8, 135.8),
            (1611.7, 112.0),
            (1605.4, 109.9),
        ],
        _ => return None,
    };
    Some(row[k])
}

/// Table 6.3: containment-graph build time, s, for task `number` and `|Qs|` (the thesis' first
/// row reads 124, taken here as 144).
pub fn thesis_containment_graph_s(number: usize, size: usize) -> Option<f64> {
    let k = number.checked_sub(1).filter(|&k| k < 4)?;
    let row = match size {
        144 => [0.04, 0.06, 0.04, 0.07],
        560 => [0.26, 0.40, 0.31, 0.59],
        1172 => [0.97, 1.25, 1.05, 1.52],
        _ => return None,
    };
    Some(row[k])
}

/// Settings of [`run`]: the sets and checks of table 6.1 and the repeats. Serde type with
/// defaults; unknown keys are errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Settings {
    /// The tasks, set sizes, seed, candidate sampling and checks (the same sets as table 6.1 with
    /// the same seed).
    pub sets: SetSettings,
    /// Timed runs averaged per task and size (default 1; the thesis: 50).
    pub repeats: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            sets: SetSettings::default(),
            repeats: 1,
        }
    }
}

impl Settings {
    /// Checks the sets ([`SetSettings::validate`]) and the repeats (1..=1000).
    pub fn validate(&self) -> Result<(), ExperimentError> {
        self.sets.validate()?;
        if !(1..=1000).contains(&self.repeats) {
            return Err(ExperimentError::bad_setting(
                "repeats",
                "must be in 1..=1000",
            ));
        }
        Ok(())
    }
}

/// One row of tables 6.2 and 6.3: one task with one set size.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// Task number (1-4).
    pub task: usize,
    /// Forceful operations.
    pub operations: usize,
    /// `|Qs|`.
    pub set_size: usize,
    /// Plan-N: stability table by Algorithm 3 on every core, s.
    pub naive_table_s: f64,
    /// Plan-Cont: stability table by Algorithm 4 (containment graph included) on every core, s.
    pub containment_table_s: f64,
    /// `naive_table_s / containment_table_s`.
    pub speed_up: f64,
    /// `naive / containment` with both tables built on one thread (as the thesis' implementation):
    /// the algorithmic gain, apart from how well each strategy uses several cores.
    pub speed_up_one_thread: f64,
    /// Problems (QPs) Plan-N solved.
    pub naive_problems: usize,
    /// Problems (QPs) Plan-Cont solved.
    pub containment_problems: usize,
    /// Entries Plan-Cont inferred stable by containment (activated), unstable (blocked), stable
    /// between two operations the candidate holds or in the hull of the wrenches it holds
    /// (interpolated), and unstable by an earlier
    /// operation's infeasibility certificate (certified).
    pub inferred: [usize; 4],
    /// Entries Plan-Cont decided itself, by solving, between two operations or by a certificate
    /// (not by containment),
    /// summed over the operations: comparable with `fewest_solves`.
    pub containment_solves: usize,
    /// The fewest any pick order of Algorithm 4 could solve on this set, summed over the
    /// operations ([`fewest_containment_solves`]; our inference across operations aside): what the
    /// set's containment relation allows.
    pub fewest_solves: usize,
    /// `naive_problems / fewest_solves`: each entry Algorithm 4 solves costs at least one problem,
    /// so no pick order of it solves fewer than `1 / problem_ceiling` of Plan-N's problems on this
    /// set (our inference across operations, which solves none, aside). Plan-Cont's time follows
    /// its problems, so this caps the speed-up of Algorithm 4 alone.
    pub problem_ceiling: f64,
    /// Whether both tables are the same (they must be).
    pub identical_tables: bool,
    /// Containment graph build alone (table 6.3), s.
    pub containment_graph_s: f64,
    /// Links of the containment graph.
    pub containment_links: usize,
    /// Operation graph build and Dijkstra (contact-change weights), s.
    pub operation_graph_s: f64,
    /// Configuration changes of the plan found (when every operation is covered).
    pub proposed_changes: Option<u32>,
    /// Table 6.2's Plan-N and Plan-Cont times, s.
    pub thesis_operation_graph_s: Option<(f64, f64)>,
    /// Table 6.3's containment-graph time, s.
    pub thesis_containment_graph_s: Option<f64>,
}

/// Runs tables 6.2 and 6.3 (thesis §6.4.2): for each task and size, the candidate set of
/// [`super::config_changes::run`], then `repeats` times the naive and the containment stability
/// tables (compared entry by entry), [`ContainmentGraph::build`] on the candidates' contact
/// configurations, and [`OperationGraph::build`] with its shortest sequence.
///
/// # Complexity
/// Per task and size: naive `size x (operations x nF + 1)` QPs (the primitives, and the weight
/// alone once per configuration); containment fewer, plus the graph's
/// O(size^2) contact-set comparisons within gravity groups.
pub fn run(settings: &Settings) -> Result<Vec<Row>, GraphError> {
    settings.validate()?;
    let chains = ArmChains::new(&RobotModel::baxter().map_err(ExperimentError::from)?)?;
    let mut rows = Vec::new();
    for &number in &settings.sets.tasks {
        let prepared = Chapter6Task::by_number(number, "tasks")?.prepare()?;
        for &size in &settings.sets.sizes {
            let candidates = candidate_set(
                &prepared,
                size,
                settings.sets.seed,
                &settings.sets.candidates,
            )?;
            let seed = set_seed(settings.sets.seed, number, size);
            let table = |strategy, threads: usize| {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .map_err(|e| ExperimentError::bad_setting("threads", e.to_string()))?;
                let start = Instant::now();
                let (table, counts) = pool.install(|| {
                    contact_table(
                        &prepared,
                        &candidates,
                        &chains,
                        &settings.sets.limits,
                        &settings.sets.options,
                        strategy,
                        seed,
                    )
                })?;
                Ok::<_, GraphError>((table, counts, start.elapsed().as_secs_f64()))
            };
            let configs: Vec<_> = candidates
                .iter()
                .map(|c| c.contact_configuration(prepared.object.friction))
                .collect();
            let mut row = Row {
                task: number,
                operations: prepared.operations.len(),
                set_size: size,
                naive_table_s: 0.0,
                containment_table_s: 0.0,
                speed_up: 0.0,
                speed_up_one_thread: 0.0,
                naive_problems: 0,
                containment_problems: 0,
                inferred: [0; 4],
                containment_solves: 0,
                fewest_solves: 0,
                problem_ceiling: 0.0,
                identical_tables: true,
                containment_graph_s: 0.0,
                containment_links: 0,
                operation_graph_s: 0.0,
                proposed_changes: None,
                thesis_operation_graph_s: thesis_operation_graph_s(number, size),
                thesis_containment_graph_s: thesis_containment_graph_s(number, size),
            };
            let (mut naive_one_thread_s, mut containment_one_thread_s) = (0.0, 0.0);
            for _ in 0..settings.repeats {
                let containment = FindStrategy::Containment(settings.sets.tolerance);
                let (naive, naive_counts, naive_s) = table(FindStrategy::Naive, ALL_CORES)?;
                let (cont, cont_counts, cont_s) = table(containment, ALL_CORES)?;
                let (naive_1, _, naive_1_s) = table(FindStrategy::Naive, 1)?;
                let (cont_1, _, cont_1_s) = table(containment, 1)?;
                row.identical_tables &= naive == cont && naive_1 == naive && cont_1 == naive;
                naive_one_thread_s += naive_1_s;
                containment_one_thread_s += cont_1_s;
                row.naive_table_s += naive_s;
                row.containment_table_s += cont_s;
                row.naive_problems = naive_counts.problems_solved;
                row.containment_problems = cont_counts.problems_solved;
                row.inferred = [
                    cont_counts.activated,
                    cont_counts.blocked,
                    cont_counts.interpolated,
                    cont_counts.certified,
                ];
                let start = Instant::now();
                let graph = ContainmentGraph::build(&configs, &settings.sets.tolerance);
                row.containment_graph_s += start.elapsed().as_secs_f64();
                row.containment_links = graph.edge_count();
                row.containment_solves = naive.stable.len() - row.inferred[0] - row.inferred[1];
                row.fewest_solves = fewest_solves(&graph, &naive);
                let start = Instant::now();
                row.proposed_changes = shortest_changes(&cont, &candidates)?;
                row.operation_graph_s += start.elapsed().as_secs_f64();
            }
            let n = settings.repeats as f64;
            row.naive_table_s /= n;
            row.containment_table_s /= n;
            row.containment_graph_s /= n;
            row.operation_graph_s /= n;
            row.speed_up = row.naive_table_s / row.containment_table_s.max(1e-12);
            row.speed_up_one_thread = naive_one_thread_s / containment_one_thread_s.max(1e-12);
            row.problem_ceiling = row.naive_problems as f64 / row.fewest_solves.max(1) as f64;
            rows.push(row);
        }
    }
    Ok(rows)
}

/// [`fewest_containment_solves`] of every operation of `table`, summed.
fn fewest_solves(graph: &ContainmentGraph, table: &crate::graph::StableTable) -> usize {
    (0..table.operations)
        .map(|o| {
            let column: Vec<bool> = (0..table.candidates)
                .map(|c| table.stable[c * table.operations + o])
                .collect();
            fewest_containment_solves(graph, &column)
        })
        .sum()
}

/// A rayon pool size for every core.
const ALL_CORES: usize = 0;

/// Keys, operation graph and Dijkstra: the plan's configuration changes (`None` when an operation
/// is uncovered).
fn shortest_changes(
    table: &crate::graph::StableTable,
    candidates: &[crate::graph::Candidate],
) -> Result<Option<u32>, GraphError> {
    if table.first_uncovered().is_some() {
        return Ok(None);
    }
    let keys = ContactKeys::new(candidates, None);
    let graph = OperationGraph::build(table, &keys, LinkWeight::ContactChanges, None)?;
    Ok(graph
        .shortest_sequence(&keys)
        .map(|s| s.configuration_changes))
}

/// The rows as markdown tables beside the thesis' (tables 6.2 and 6.3).
pub fn format_table(rows: &[Row]) -> String {
    let mut table = String::from(
        "| task | Qs | Plan-N table, s | Plan-Cont table, s | N / Cont | N / Cont, 1 thread | QPs N | QPs Cont | inferred stable / unstable / interpolated / certified | decided Cont (fewest by containment) | ceiling N / Cont, QPs (Algorithm 4 alone) | same table | thesis Plan-N, s | thesis Plan-Cont, s | thesis N / Cont |\n\
         |---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|\n",
    );
    for r in rows {
        let (tn, tc, tr) = r.thesis_operation_graph_s.map_or(
            ("-".to_owned(), "-".to_owned(), "-".to_owned()),
            |(n, c)| {
                (
                    format!("{n:.1}"),
                    format!("{c:.1}"),
                    format!("{:.1}", n / c),
                )
            },
        );
        let _ = writeln!(
            table,
            "| {} | {} | {:.3} | {:.3} | {:.1} | {:.1} | {} | {} | {} / {} / {} / {} | {} ({}) | {:.1} | {} | {tn} | {tc} | {tr} |",
            r.task,
            r.set_size,
            r.naive_table_s,
            r.containment_table_s,
            r.speed_up,
            r.speed_up_one_thread,
            r.naive_problems,
            r.containment_problems,
            r.inferred[0],
            r.inferred[1],
            r.inferred[2],
            r.inferred[3],
            r.containment_solves,
            r.fewest_solves,
            r.problem_ceiling,
            if r.identical_tables { "yes" } else { "NO" },
        );
    }
    table.push_str(
        "\n| task | Qs | containment graph, s | links | thesis (table 6.3), s | operation graph + Dijkstra, s | changes |\n\
         |---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for r in rows {
        let thesis = r
            .thesis_containment_graph_s
            .map_or("-".to_owned(), |t| format!("{t:.2}"));
        let changes = r.proposed_changes.map_or("-".to_owned(), |c| c.to_string());
        let _ = writeln!(
            table,
            "| {} | {} | {:.4} | {} | {thesis} | {:.4} | {changes} |",
            r.task, r.set_size, r.containment_graph_s, r.containment_links, r.operation_graph_s,
        );
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small_settings() -> Settings {
        Settings {
            sets: SetSettings {
                sizes: vec![60],
                tasks: vec![2, 4],
                ..SetSettings::default()
            },
            ..Settings::default()
        }
    }

    #[test]
    fn containment_gives_the_naive_table_with_fewer_problems() {
        let rows = run(&small_settings()).unwrap();
        assert_eq!(rows.len(), 2);
        for row in &rows {
            assert!(row.identical_tables, "{row:?}");
            assert!(row.containment_problems <= row.naive_problems, "{row:?}");
            assert!(row.fewest_solves <= row.containment_solves, "{row:?}");
            assert!(row.fewest_solves > 0, "{row:?}");
            if row.inferred[2] == 0 {
                let saved = row.naive_problems as f64 / row.containment_problems as f64;
                assert!(row.problem_ceiling >= saved, "{row:?}");
            }
            assert!(row.naive_table_s > 0.0 && row.containment_graph_s >= 0.0);
        }
    }

    #[test]
    fn the_table_shows_the_thesis_numbers() {
        let row = Row {
            task: 2,
            operations: 28,
            set_size: 1172,
            naive_table_s: 2.0,
            containment_table_s: 1.0,
            speed_up: 2.0,
            speed_up_one_thread: 3.5,
            naive_problems: 10,
            containment_problems: 5,
            inferred: [1, 2, 3, 4],
            containment_solves: 7,
            fewest_solves: 6,
            problem_ceiling: 5432.1,
            identical_tables: true,
            containment_graph_s: 0.01,
            containment_links: 3,
            operation_graph_s: 0.02,
            proposed_changes: Some(1),
            thesis_operation_graph_s: thesis_operation_graph_s(2, 1172),
            thesis_containment_graph_s: thesis_containment_graph_s(2, 1172),
        };
        let table = format_table(&[row]);
        for text in [
            "2087.8",
            "135.8",
            "15.4",
            "1.25",
            "7 (6)",
            "| 3.5 |",
            "| 5432.1 |",
        ] {
            assert!(table.contains(text), "{text} missing:\n{table}");
        }
    }

    #[test]
    fn bad_settings_name_the_field() {
        let settings = Settings {
            repeats: 0,
            ..Settings::default()
        };
        assert!(
            settings
                .validate()
                .unwrap_err()
                .to_string()
                .contains("repeats")
        );
        assert!(serde_norway::from_str::<Settings>("repeat: 2\n").is_err());
    }
}
