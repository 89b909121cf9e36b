//! The grasp check of Eq. 4.2 per primitive force, unimanual and bimanual, with the reduced solver
//! (closed form / dense active-set LP on a configuration prepared once) against a plain clarabel
//! set-up and solve of the unreduced margin LP on the same instances in the same run; and the contact
//! QP of Eq. 4.3 (board on a table: 4 corner contacts and a press). Prints medians and ratios.

#[path = "../tests/support/stability_cases.rs"]
mod stability_cases;

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use fhrc_core::stability::{
    CheckOptions, ContactConfiguration, ContactPoint, ContactRegion, FrictionModel,
    GraspConfiguration, GripLimits, PreparedContacts, PreparedGrasp, Verdict,
    grasp_margin_clarabel,
};
use fhrc_core::task::{
    ObjectDescription, OperationModel, primitive_wrenches, wrenches_to_object_frame,
};
use nalgebra::{Isometry3, Point3, Translation3, Vector3, Vector6};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use stability_cases::{board, configuration, rotation};

const INSTANCES: usize = 300;

struct Instance {
    config: GraspConfiguration,
    object: ObjectDescription,
    primitives: Vec<Vector6<f64>>,
}

/// A drilling-like cone (fz 19, fx = fy = 6 N, nF = 4) at a random tool pose, scaled log-uniformly.
fn primitives(rng: &mut ChaCha8Rng) -> Vec<Vector6<f64>> {
    let pose = Isometry3::from_parts(
        Translation3::new(
            rng.random_range(-0.2..0.2),
            rng.random_range(-0.2..0.2),
            0.01,
        ),
        rotation(rng),
    );
    let scale = 10f64.powf(rng.random_range(-2.0..0.3));
    let model = OperationModel::new(19.0 * scale, 6.0 * scale, 6.0 * scale);
    wrenches_to_object_frame(&pose, &primitive_wrenches(&model))
}

fn instances(bimanual: bool, seed: u64) -> Vec<Instance> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..INSTANCES)
        .map(|_| Instance {
            config: configuration(&mut rng, bimanual),
            object: board(rng.random_range(0.2..3.0), Point3::origin()),
            primitives: primitives(&mut rng),
        })
        .collect()
}

fn median(mut times: Vec<f64>) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// Per-primitive time of preparing the configuration and checking its primitives up to the first
/// failure, in seconds, and the number of primitives solved.
fn ours(instance: &Instance) -> (f64, usize) {
    let start = Instant::now();
    let prepared = PreparedGrasp::new(
        &instance.config,
        &instance.object,
        &GripLimits::thesis(),
        &CheckOptions::default(),
    )
    .unwrap();
    let verdict = black_box(prepared.check_wrenches(&instance.primitives).unwrap());
    let elapsed = start.elapsed().as_secs_f64();
    let solved = match verdict {
        Verdict::Stable { .. } => instance.primitives.len(),
        Verdict::Unstable {
            failing_primitive, ..
        } => failing_primitive.map_or(1, |i| i + 1),
    };
    (elapsed / solved as f64, solved)
}

/// Per-primitive time of plain clarabel (set-up and solve per primitive) on the same primitives.
fn clarabel(instance: &Instance, solved: usize) -> f64 {
    let start = Instant::now();
    for w in &instance.primitives[..solved] {
        black_box(
            grasp_margin_clarabel(
                &instance.config,
                &instance.object,
                w,
                &GripLimits::thesis(),
                &CheckOptions::default(),
            )
            .unwrap(),
        );
    }
    start.elapsed().as_secs_f64() / solved as f64
}

fn report(label: &str, instances: &[Instance]) {
    for instance in instances.iter().take(20) {
        ours(instance); // warm caches
    }
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for instance in instances {
        let (t, solved) = ours(instance);
        a.push(t);
        b.push(clarabel(instance, solved));
    }
    let (ma, mb) = (median(a), median(b));
    println!(
        "grasp check {label}: median per primitive-force check {:.2} us (set-up amortised over the \
         primitives), plain clarabel {:.1} us, ratio clarabel/ours = {:.0}",
        ma * 1e6,
        mb * 1e6,
        mb / ma
    );
}

fn table_contacts() -> ContactConfiguration {
    let corner = |x: f64, y: f64| ContactPoint {
        position: Point3::new(x, y, -0.01),
        normal: -Vector3::z(),
        friction: 0.5,
    };
    ContactConfiguration {
        object_pose: Isometry3::translation(0.7, 0.0, 0.0),
        environment: vec![ContactRegion {
            surface: "table".into(),
            points: vec![
                corner(0.3, 0.2),
                corner(-0.3, 0.2),
                corner(0.3, -0.2),
                corner(-0.3, -0.2),
            ],
        }],
        presses: vec![ContactPoint {
            position: Point3::new(-0.25, 0.0, 0.01),
            normal: Vector3::z(),
            friction: 0.8,
        }],
        grasps: vec![],
    }
}

fn contact_report(friction_model: FrictionModel, label: &str) -> f64 {
    let options = CheckOptions {
        friction_model,
        ..CheckOptions::default()
    };
    let object = board(1.0, Point3::origin());
    let config = table_contacts();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let wrenches: Vec<Vector6<f64>> = (0..200).flat_map(|_| primitives(&mut rng)).collect();
    let mut prepared =
        PreparedContacts::new(&config, &object, &GripLimits::thesis(), &options).unwrap();
    let solve: Vec<f64> = wrenches
        .iter()
        .map(|w| {
            let start = Instant::now();
            black_box(prepared.solve(w).unwrap()).ok();
            start.elapsed().as_secs_f64()
        })
        .collect();
    let setup_and_solve: Vec<f64> = wrenches
        .iter()
        .take(200)
        .map(|w| {
            let start = Instant::now();
            let mut p =
                PreparedContacts::new(&config, &object, &GripLimits::thesis(), &options).unwrap();
            black_box(p.solve(w).unwrap()).ok();
            start.elapsed().as_secs_f64()
        })
        .collect();
    let m = median(solve);
    println!(
        "contact QP ({label}, 5 contacts): median {:.1} us per primitive on a prepared \
         configuration, {:.1} us with set-up",
        m * 1e6,
        median(setup_and_solve) * 1e6
    );
    m
}

fn stability(c: &mut Criterion) {
    let unimanual = instances(false, 1);
    let bimanual = instances(true, 2);
    report("unimanual", &unimanual);
    report("bimanual", &bimanual);
    contact_report(FrictionModel::Cone, "second-order cones");
    contact_report(FrictionModel::pyramid(), "8-sided pyramids");
    let mut group = c.benchmark_group("stability");
    group
        .sample_size(20)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1));
    group.bench_function("bimanual_300_configs_x_4_primitives", |b| {
        b.iter(|| bimanual.iter().map(|i| ours(i).1).sum::<usize>())
    });
    group.bench_function("unimanual_300_configs_x_4_primitives", |b| {
        b.iter(|| unimanual.iter().map(|i| ours(i).1).sum::<usize>())
    });
    group.finish();
}

criterion_group!(benches, stability);
criterion_main!(benches);
