//! Forward kinematics and geometric Jacobians of Baxter's arms on the fixed-size chain
//! (`FixedChain<7>`), against baselines in the same run: the same chain with a heap-allocated
//! `Matrix6xX` Jacobian, and the whole-tree routines (`link_poses`, `frame_jacobian`). Prints the
//! medians and their ratios.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use fhrc_core::robot::{Arm, FixedChain, RobotModel};
use nalgebra::Point3;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

const CONFIGURATIONS: usize = 256;

fn configurations(chain: &FixedChain<7>) -> Vec<[f64; 7]> {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    (0..CONFIGURATIONS)
        .map(|_| {
            std::array::from_fn(|i| {
                let (lo, hi) = chain.limits()[i].sampling_range();
                rng.random_range(lo..=hi)
            })
        })
        .collect()
}

/// Median time per call of `f` over the configurations, repeated `rounds` times.
fn median_per_call(rounds: usize, mut f: impl FnMut(usize)) -> Duration {
    let mut times: Vec<Duration> = (0..rounds)
        .map(|_| {
            let start = Instant::now();
            (0..CONFIGURATIONS).for_each(&mut f);
            start.elapsed() / CONFIGURATIONS as u32
        })
        .collect();
    times.sort();
    times[rounds / 2]
}

fn print_ratios(model: &RobotModel, arm: Arm, chain: &FixedChain<7>, qs: &[[f64; 7]]) {
    let dynamic = chain.chain().clone();
    let mut q_model = model.zero_configuration();
    let mut poses = Vec::new();
    let origin = Point3::origin();
    let fk = median_per_call(200, |i| drop(black_box(chain.pose(&qs[i]))));
    let jacobian = median_per_call(200, |i| drop(black_box(chain.jacobian(&qs[i], &origin))));
    let dynamic_jacobian =
        median_per_call(200, |i| drop(black_box(dynamic.jacobian(&qs[i], &origin))));
    let tree_poses = median_per_call(50, |i| {
        dynamic
            .write_into_model_configuration(&qs[i], &mut q_model)
            .unwrap();
        black_box(model.link_poses_into(&q_model, &mut poses)).unwrap();
    });
    let tree_jacobian = median_per_call(50, |i| {
        dynamic
            .write_into_model_configuration(&qs[i], &mut q_model)
            .unwrap();
        drop(black_box(model.frame_jacobian(
            &q_model,
            arm.gripper_frame(),
            &origin,
        )));
    });
    let ratio = |a: Duration, b: Duration| a.as_secs_f64() / b.as_secs_f64();
    println!(
        "robot_kinematics {arm:?} arm (median per call): FK {fk:?}, Jacobian {jacobian:?}; \
         baselines: Matrix6xX Jacobian {dynamic_jacobian:?} ({:.2}x), whole-tree link poses \
         {tree_poses:?} ({} links), tree frame Jacobian {tree_jacobian:?} ({:.2}x)",
        ratio(dynamic_jacobian, jacobian),
        model.links().len(),
        ratio(tree_jacobian, jacobian),
    );
}

fn robot_kinematics(c: &mut Criterion) {
    let model = RobotModel::baxter().expect("urdf/baxter.urdf loads");
    let mut group = c.benchmark_group("robot_kinematics");
    group
        .sample_size(30)
        .warm_up_time(Duration::from_millis(200))
        .measurement_time(Duration::from_millis(500));
    for arm in Arm::BOTH {
        let chain = arm.chain(&model).expect("7-joint arm");
        let qs = configurations(&chain);
        print_ratios(&model, arm, &chain, &qs);
        let mut i = 0;
        let mut next = move || {
            i = (i + 1) % CONFIGURATIONS;
            i
        };
        group.bench_function(format!("fk_{}", arm.name()), |b| {
            b.iter(|| chain.pose(black_box(&qs[next()])))
        });
        group.bench_function(format!("jacobian_{}", arm.name()), |b| {
            b.iter(|| chain.jacobian(black_box(&qs[next()]), &Point3::origin()))
        });
        group.bench_function(format!("gravity_{}", arm.name()), |b| {
            b.iter(|| chain.gravity_torques(black_box(&qs[next()])))
        });
    }
    let q = model.zero_configuration();
    let mut poses = Vec::new();
    group.bench_function("link_poses_all_links", |b| {
        b.iter(|| model.link_poses_into(black_box(&q), &mut poses))
    });
    group.finish();
}

criterion_group! {
    name = benches;
    // Plots would take most of the run; the printed figures and Criterion's estimates suffice.
    config = Criterion::default().without_plots();
    targets = robot_kinematics
}
criterion_main!(benches);
