//! Building the operation graph's stability matrix (thesis §6.3, Table 6.2): 1172 chapter-6
//! candidates (l_shape environment, 0.6 x 0.4 x 0.02 m board) against the 28 operations of the
//! stool fabrication task, with FindStableConfigs naive (Algorithm 3) and containment-based
//! (Algorithm 4) in the same run. Checks that both give the same verdicts and prints the times,
//! their ratio, the QPs solved and the stable fraction.

use std::time::Instant;

use fhrc_core::graph::contact_candidates::{ContactCandidateSettings, contact_candidates};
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

fn build(
    configs: &[fhrc_core::stability::ContactConfiguration],
    operations: &[fhrc_core::task::ModelledOperation],
    strategy: FindStrategy,
) -> (StabilityMatrix, f64) {
    let object = Board::default().object();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let start = Instant::now();
    let matrix = check_contact_batch(
        &object,
        configs,
        operations,
        &GripLimits::thesis(),
        &CheckOptions::default(),
        strategy,
        &mut rng,
    )
    .expect("valid input");
    (matrix, start.elapsed().as_secs_f64())
}

fn main() {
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
    let (fast, t_fast) = build(&configs, operations, containment);
    let random = FindStrategy::ContainmentRandom(ContainmentTolerance::default());
    let (thesis, t_thesis) = build(&configs, operations, random);
    let (naive, t_naive) = build(&configs, operations, FindStrategy::Naive);
    assert_eq!(naive.stable, fast.stable, "containment must match naive");
    assert_eq!(
        naive.stable, thesis.stable,
        "random containment must match naive"
    );
    let stable = naive.stable.iter().filter(|s| **s).count() as f64 / naive.stable.len() as f64;
    println!(
        "operation_graph_build: {} candidates (generated in {generation:.3} s) x {} operations",
        configs.len(),
        operations.len()
    );
    println!(
        "  naive       {t_naive:8.3} s, {:7} QPs",
        naive.problems_solved
    );
    println!(
        "  containment {t_fast:8.3} s, {:7} QPs (activated {}, blocked {})",
        fast.problems_solved, fast.activated, fast.blocked
    );
    println!(
        "  random pick {t_thesis:8.3} s, {:7} QPs (thesis' Algorithm 4 order, ratio {:.2}x)",
        thesis.problems_solved,
        t_naive / t_thesis
    );
    println!(
        "  ratio {:.2}x, stable fraction {:.3}",
        t_naive / t_fast,
        stable
    );
}
