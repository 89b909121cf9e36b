//! Building the operation graph's stability matrix (thesis §6.3, Table 6.2): 1172 chapter-6
//! candidates (l_shape environment, 0.6 x 0.4 x 0.02 m board) against the 28 operations of the
//! stool fabrication task, with FindStableConfigs naive (Algorithm 3) and containment-based
//! (Algorithm 4) in the same run. Checks that both give the same verdicts and prints the times,
//! their ratio, the QPs solved and the stable fraction.
//!
//! Each strategy runs on one thread (a 1-thread rayon pool: the sequential code path, one
//! configuration solved at a time) and on the default pool (every core) in the same run, so the
//! parallel speed-up is a same-run ratio. Then the wave cut (task 4) and the circular cut on the
//! flat table (the stable sequence: candidates, table, operation graph and Dijkstra) at 144 and
//! 1172 candidates, containment-based, one thread against every core.

use std::time::Instant;

use fhrc_core::experiments::config_changes::{
    Chapter6Task, PreparedTask, TASKS, candidate_set, contact_table,
};
use fhrc_core::graph::contact_candidates::{ContactCandidateSettings, contact_candidates};
use fhrc_core::graph::{ArmChains, ContactKeys, LinkWeight, min_changes_plan};
use fhrc_core::robot::RobotModel;
use fhrc_core::robot::collision::Environment;
use fhrc_core::stability::{
    CheckOptions, ContainmentTolerance, FindStrategy, GripLimits, StabilityMatrix,
    check_contact_batch,
};
use fhrc_core::task::patterns::{Board, TaskPattern};
use fhrc_core::task::{OperationLibrary, model_task};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const L_SHAPE: &str = include_str!("../../../config/environments/l_shape.yaml");

/// The process' CPU time (user + system, all threads), s, from `/proc/self/stat` (0 elsewhere).
fn cpu_s() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let fields: Vec<&str> = stat
        .rsplit_once(')')
        .map_or(Vec::new(), |(_, rest)| rest.split_whitespace().collect());
    let ticks = |k: usize| {
        fields
            .get(k)
            .and_then(|f| f.parse::<f64>().ok())
            .unwrap_or(0.0)
    };
    // Fields 14 and 15 of stat(5) (utime, stime), counted after the command name; 100 ticks/s.
    (ticks(11) + ticks(12)) / 100.0
}

/// Runs `f` on a rayon pool of `threads` threads (0: every core), with its wall and CPU times, s.
fn on_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> (T, f64, f64) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool");
    pool.install(|| {
        let cpu = cpu_s();
        let start = Instant::now();
        let value = f();
        (value, start.elapsed().as_secs_f64(), cpu_s() - cpu)
    })
}

fn build(
    configs: &[fhrc_core::stability::ContactConfiguration],
    operations: &[fhrc_core::task::ModelledOperation],
    strategy: FindStrategy,
    threads: usize,
) -> (StabilityMatrix, f64, f64) {
    let object = Board::default().object();
    on_threads(threads, || {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        check_contact_batch(
            &object,
            configs,
            operations,
            &GripLimits::thesis(),
            &CheckOptions::default(),
            strategy,
            &mut rng,
        )
        .expect("valid input")
    })
}

fn stool() {
    let environment = Environment::from_yaml_str(L_SHAPE).expect("l_shape parses");
    let object = Board::default().object();
    let settings = ContactCandidateSettings {
        count: 1172,
        ..ContactCandidateSettings::default()
    };
    let start = Instant::now();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let candidates =
        contact_candidates(&environment, &object, &settings, &mut rng).expect("1172 candidates");
    let generation = start.elapsed().as_secs_f64();
    let configs: Vec<_> = candidates
        .iter()
        .map(|c| c.contact_configuration(object.friction))
        .collect();
    let task = TaskPattern::from_name("stool_fabrication")
        .expect("known pattern")
        .generate(0)
        .expect("stool task");
    let modelled = model_task(&task, &OperationLibrary::thesis()).expect("modelled");
    let operations = &modelled.operations;
    let containment = FindStrategy::Containment(ContainmentTolerance::default());
    let (fast1, t_fast1, c_fast1) = build(&configs, operations, containment, 1);
    let (fast, t_fast, c_fast) = build(&configs, operations, containment, 0);
    let random = FindStrategy::ContainmentRandom(ContainmentTolerance::default());
    let (thesis, t_thesis, _) = build(&configs, operations, random, 0);
    let (naive1, t_naive1, c_naive1) = build(&configs, operations, FindStrategy::Naive, 1);
    let (naive, t_naive, c_naive) = build(&configs, operations, FindStrategy::Naive, 0);
    for (other, what) in [
        (&fast1, "containment (1 thread)"),
        (&fast, "containment"),
        (&thesis, "random containment"),
        (&naive1, "naive (1 thread)"),
    ] {
        assert_eq!(naive.stable, other.stable, "{what} must match naive");
    }
    let stable = naive.stable.iter().filter(|s| **s).count() as f64 / naive.stable.len() as f64;
    println!(
        "operation_graph_build: {} candidates (generated in {generation:.3} s) x {} operations, \
         {} threads",
        configs.len(),
        operations.len(),
        rayon::current_num_threads()
    );
    println!(
        "  naive       1 thread {t_naive1:8.3} s (CPU {c_naive1:.2} s), all {t_naive:8.3} s (CPU \
         {c_naive:.2} s) ({:.2}x), {:7} QPs",
        t_naive1 / t_naive,
        naive.problems_solved
    );
    println!(
        "  containment 1 thread {t_fast1:8.3} s (CPU {c_fast1:.2} s), all {t_fast:8.3} s (CPU \
         {c_fast:.2} s) ({:.2}x), {:7} QPs (1 thread \
         {}; activated {}, blocked {})",
        t_fast1 / t_fast,
        fast.problems_solved,
        fast1.problems_solved,
        fast.activated,
        fast.blocked
    );
    println!(
        "  random pick {t_thesis:8.3} s, {:7} QPs (thesis' Algorithm 4 order, ratio {:.2}x)",
        thesis.problems_solved,
        t_naive / t_thesis
    );
    println!(
        "  ratio naive/containment {:.2}x on 1 thread, {:.2}x on all; stable fraction {stable:.3}",
        t_naive1 / t_fast1,
        t_naive / t_fast,
    );
}

/// The stable sequence of `prepared` at `size` candidates: candidates, the containment-based
/// table, the operation graph and Dijkstra; the times of the whole and of the table.
fn sequence(prepared: &PreparedTask, chains: &ArmChains, size: usize, threads: usize) -> String {
    let ((changes, table_s, problems), total_s, cpu) = on_threads(threads, || {
        let settings = ContactCandidateSettings::default();
        let candidates = candidate_set(prepared, size, 7, &settings).expect("candidates");
        let start = Instant::now();
        let (table, counts) = contact_table(
            prepared,
            &candidates,
            chains,
            &GripLimits::thesis(),
            &CheckOptions::default(),
            FindStrategy::Containment(ContainmentTolerance::default()),
            7,
        )
        .expect("table");
        let table_s = start.elapsed().as_secs_f64();
        let keys = ContactKeys::new(&candidates, None);
        let plan = min_changes_plan(&table, &keys, LinkWeight::ContactChanges, None)
            .map(|s| s.configuration_changes);
        (plan.ok(), table_s, counts.problems_solved)
    });
    format!(
        "{total_s:.3} s (CPU {cpu:.2} s; table {table_s:.3} s, {problems} QPs), changes {changes:?}"
    )
}

fn sequences() {
    let chains = ArmChains::new(&RobotModel::baxter().expect("baxter")).expect("chains");
    let wave = Chapter6Task::by_number(4, "task")
        .expect("task 4")
        .prepare()
        .expect("wave cut");
    let mut circular = TASKS[0].prepare().expect("flat table task");
    let task = TaskPattern::from_name("circular_cut")
        .expect("known pattern")
        .generate(0)
        .expect("circular cut");
    circular.operations = model_task(&task, &OperationLibrary::thesis())
        .expect("modelled")
        .operations;
    circular.object = task.object;
    for (name, prepared) in [
        ("wave cut (t_shape)", &wave),
        ("circular cut (flat_table)", &circular),
    ] {
        for size in [144, 1172] {
            let one = sequence(prepared, &chains, size, 1);
            let all = sequence(prepared, &chains, size, 0);
            println!(
                "{name}, {size} candidates x {} operations, stable sequence: 1 thread {one}; all {all}",
                prepared.operations.len()
            );
        }
    }
}

fn main() {
    stool();
    sequences();
}
