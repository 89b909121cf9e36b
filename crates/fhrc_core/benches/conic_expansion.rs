//! `model_task` on a 1000-operation circular cut against a straightforward baseline that recomputes
//! the pyramid for every operation (thesis §4.1.2) and moves it to the object frame with an explicit
//! 6x6 wrench matrix (ARCHITECTURE §4). Prints both medians and their ratio.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use fhrc_core::task::patterns::CircularCut;
use fhrc_core::task::{
    ForcefulOperation, ForcefulTask, ModelledOperation, ModelledTask, OperationLibrary, TaskError,
    model_task, primitive_wrenches, wrench_adjoint_matrix,
};
use nalgebra::Vector6;

const OPERATIONS: usize = 1000;

fn thousand_cut_task() -> ForcefulTask {
    let pattern = CircularCut {
        count: OPERATIONS,
        ..CircularCut::default()
    };
    pattern
        .generate()
        .expect("the default board fits the default circle")
}

/// The straightforward expansion: a fresh pyramid per operation, transformed by `Ad * w`.
fn naive_model_task(
    task: &ForcefulTask,
    library: &OperationLibrary,
) -> Result<ModelledTask, TaskError> {
    let operations = task
        .operations
        .iter()
        .enumerate()
        .map(|(index, operation)| naive_model_operation(index, operation, library))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(ModelledTask {
        task: task.clone(),
        operations,
    })
}

fn naive_model_operation(
    index: usize,
    operation: &ForcefulOperation,
    library: &OperationLibrary,
) -> Result<ModelledOperation, TaskError> {
    let model = match operation.model {
        Some(model) => model,
        None => *library
            .model(operation.kind)
            .ok_or_else(|| TaskError::MissingModel {
                field: format!("operations[{index}].model"),
                kind: operation.kind,
            })?,
    };
    model.validate()?;
    let mut pose = operation.pose;
    pose.rotation.renormalize();
    let primitives_tool = primitive_wrenches(&model);
    let adjoint = wrench_adjoint_matrix(&pose);
    let primitives_object: Vec<Vector6<f64>> =
        primitives_tool.iter().map(|w| adjoint * w).collect();
    let operation = ForcefulOperation {
        pose,
        model: Some(model),
        ..operation.clone()
    };
    Ok(ModelledOperation {
        index,
        operation,
        model,
        primitives_tool,
        primitives_object,
    })
}

/// Median wall times of `a` and `b` over `rounds` interleaved runs (so machine load and clock
/// changes hit both alike).
fn interleaved_medians(
    rounds: usize,
    mut a: impl FnMut(),
    mut b: impl FnMut(),
) -> (Duration, Duration) {
    let time = |f: &mut dyn FnMut()| {
        let start = Instant::now();
        f();
        start.elapsed()
    };
    let (mut times_a, mut times_b): (Vec<Duration>, Vec<Duration>) =
        (0..rounds).map(|_| (time(&mut a), time(&mut b))).unzip();
    times_a.sort();
    times_b.sort();
    (times_a[rounds / 2], times_b[rounds / 2])
}

fn print_ratio(task: &ForcefulTask, library: &OperationLibrary) {
    let (optimised, naive) = interleaved_medians(
        2000,
        || drop(black_box(model_task(black_box(task), library))),
        || drop(black_box(naive_model_task(black_box(task), library))),
    );
    println!(
        "conic_expansion ({OPERATIONS} operations, interleaved medians): model_task {optimised:?}, \
         naive baseline {naive:?}, ratio naive/model_task = {:.2}",
        naive.as_secs_f64() / optimised.as_secs_f64()
    );
}

fn conic_expansion(c: &mut Criterion) {
    let task = thousand_cut_task();
    let library = OperationLibrary::thesis();
    assert_same_expansion(
        &model_task(&task, &library),
        &naive_model_task(&task, &library),
    );
    print_ratio(&task, &library);
    let mut group = c.benchmark_group("conic_expansion");
    group
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    group.bench_function("model_task_1000", |b| {
        b.iter(|| model_task(black_box(&task), &library))
    });
    group.bench_function("naive_baseline_1000", |b| {
        b.iter(|| naive_model_task(black_box(&task), &library))
    });
    group.finish();
}

/// Both expansions give the same primitives (to rounding), so the comparison is fair.
fn assert_same_expansion(a: &Result<ModelledTask, TaskError>, b: &Result<ModelledTask, TaskError>) {
    let (Ok(a), Ok(b)) = (a, b) else {
        panic!("both expansions must succeed")
    };
    let pairs = a.operations.iter().zip(&b.operations);
    let wrench_pairs =
        pairs.flat_map(|(x, y)| x.primitives_object.iter().zip(&y.primitives_object));
    let worst = wrench_pairs
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max);
    assert!(
        a.operations.len() == b.operations.len() && worst < 1e-12,
        "expansions differ by {worst}"
    );
}

criterion_group!(benches, conic_expansion);
criterion_main!(benches);
