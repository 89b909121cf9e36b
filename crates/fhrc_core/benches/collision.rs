//! Whole-robot collision check of Baxter (urdf/baxter.urdf, all its primitives, the committed
//! allowed-collision list) against the flat table while both grippers hold a board
//! (issue 3 target: median <= 10 us), against the naive baseline in the same run: the same pairs,
//! each through parry's exact test, without the bounding-box pre-filter. Prints both medians and
//! their ratio.
//!
//! The configuration is collision-free, so no query stops early: the worst case for a free
//! configuration, the common case in planning.

use std::collections::HashMap;
use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use fhrc_core::robot::RobotModel;
use fhrc_core::robot::collision::{AllowedCollisions, CollisionChecker, Environment, HeldObject};
use fhrc_core::task::ObjectShape;
use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3};

const ALLOWED: &str = include_str!("../../../config/robot/baxter_allowed_collisions.yaml");
const FLAT_TABLE: &str = include_str!("../../../config/environments/flat_table.yaml");

/// Left arm (s0 .. w2) with the gripper at (0.70, 0.30, 0.05) m facing the right gripper; the
/// right arm mirrors it (as in tests/collision.rs).
const GRASP_LEFT: [f64; 7] = [-0.05, 0.292, -0.85, 0.451, -0.367, 1.854, -2.551];

fn grasp_configuration(model: &RobotModel) -> Vec<f64> {
    let names = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];
    let mirror = [-1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0];
    let mut values = HashMap::new();
    for (i, name) in names.iter().enumerate() {
        values.insert(format!("left_{name}"), GRASP_LEFT[i]);
        values.insert(format!("right_{name}"), mirror[i] * GRASP_LEFT[i]);
    }
    let joints = model.movable_joint_names();
    joints
        .map(|n| values.get(n).copied().unwrap_or(0.0))
        .collect()
}

/// A 12 mm board spanning from gripper to gripper, 3 cm inside each gripper's fingers.
fn held_board(model: &RobotModel, q: &[f64]) -> (HeldObject, Isometry3<f64>) {
    let left = model.frame_pose(q, "left_gripper").unwrap();
    let right = model.frame_pose(q, "right_gripper").unwrap();
    let span = right.translation.vector - left.translation.vector;
    let x = span.normalize();
    let closing = left.rotation * Vector3::y();
    let z = (closing - x * x.dot(&closing)).normalize();
    let rotation = Rotation3::from_basis_unchecked(&[x, z.cross(&x), z]);
    let pose = Isometry3::from_parts(
        Translation3::from(left.translation.vector + span / 2.0),
        UnitQuaternion::from_rotation_matrix(&rotation),
    );
    let size = Vector3::new(span.norm() + 0.06, 0.30, 0.012);
    let grippers = ["left_gripper_base", "right_gripper_base"];
    let board = HeldObject::new("board", ObjectShape::Box { size }, grippers);
    (board, pose)
}

/// Median wall times of `a` and `b` over `rounds` interleaved runs of `batch` calls each.
fn interleaved_medians(
    rounds: usize,
    batch: u32,
    mut a: impl FnMut(),
    mut b: impl FnMut(),
) -> (Duration, Duration) {
    let time = |f: &mut dyn FnMut()| {
        let start = Instant::now();
        (0..batch).for_each(|_| f());
        start.elapsed() / batch
    };
    let (mut times_a, mut times_b): (Vec<Duration>, Vec<Duration>) =
        (0..rounds).map(|_| (time(&mut a), time(&mut b))).unzip();
    times_a.sort();
    times_b.sort();
    (times_a[rounds / 2], times_b[rounds / 2])
}

fn setup() -> (CollisionChecker, Vec<f64>, Isometry3<f64>) {
    let model = RobotModel::baxter().expect("the built-in Baxter model loads");
    let allowed = AllowedCollisions::from_yaml_str(ALLOWED).expect("the allowed list parses");
    let table = Environment::from_yaml_str(FLAT_TABLE).expect("the table parses");
    let q = grasp_configuration(&model);
    let (board, pose) = held_board(&model, &q);
    let checker = CollisionChecker::new(&model, &allowed, &table)
        .and_then(|c| c.with_object(&board))
        .expect("the checker builds");
    (checker, q, pose)
}

fn print_ratio(checker: &CollisionChecker, q: &[f64], pose: &Isometry3<f64>) {
    let (filtered, naive) = interleaved_medians(
        2000,
        20,
        || {
            drop(black_box(
                checker.is_collision_free(black_box(q), Some(pose)),
            ))
        },
        || {
            drop(black_box(
                checker.is_collision_free_naive(black_box(q), Some(pose)),
            ))
        },
    );
    println!(
        "collision (Baxter, {} shapes, {} self pairs, table + held board; interleaved medians): \
         is_collision_free {filtered:?}, naive baseline {naive:?}, ratio naive/filtered = {:.1}",
        checker.robot_shapes().shape_count(),
        checker.self_pair_count(),
        naive.as_secs_f64() / filtered.as_secs_f64()
    );
}

fn collision(c: &mut Criterion) {
    let (checker, q, pose) = setup();
    assert_eq!(checker.is_collision_free(&q, Some(&pose)), Ok(true));
    assert_eq!(checker.is_collision_free_naive(&q, Some(&pose)), Ok(true));
    print_ratio(&checker, &q, &pose);
    let link_poses = checker.model().link_poses(&q).unwrap();
    let mut group = c.benchmark_group("collision");
    group
        .sample_size(50)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    group.bench_function("is_collision_free_table_board", |b| {
        b.iter(|| checker.is_collision_free(black_box(&q), Some(&pose)))
    });
    group.bench_function("is_collision_free_at_given_link_poses", |b| {
        b.iter(|| checker.is_collision_free_at(black_box(&link_poses), Some(&pose)))
    });
    group.bench_function("naive_baseline_table_board", |b| {
        b.iter(|| checker.is_collision_free_naive(black_box(&q), Some(&pose)))
    });
    group.bench_function("clearance_table_board", |b| {
        b.iter(|| checker.clearance(black_box(&q), Some(&pose)))
    });
    group.finish();
}

criterion_group!(benches, collision);
criterion_main!(benches);
