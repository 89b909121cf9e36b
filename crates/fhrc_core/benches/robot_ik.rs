//! Inverse kinematics per solve on random reachable gripper poses (forward kinematics of random
//! in-limit configurations, issue 3's target: >= 99 % success, median <= 100 us) for both arms:
//! the success rate and the time distribution (median, p90, p99, mean) of `IkSolver`, against two
//! baselines in the same run:
//! - plain undamped Jacobian-pseudoinverse Newton iterations (`dq = J^+ e`) from the middle of
//!   the limits, without restarts, clamping or damping (a solution outside the limits fails);
//! - the same damped, restarting solver written with heap-allocated `DMatrix` types.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use fhrc_core::robot::{
    Arm, BASE_FRAME, IkSettings, IkSolver, RobotModel, SerialChain, pose_error,
};
use nalgebra::{DMatrix, DVector, Isometry3, Point3};
use rand::{Rng, RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

const TARGETS: usize = 1000;

/// The outcome of one solve: whether it succeeded and how long it took.
type Outcome = (bool, Duration);

fn targets(solver: &IkSolver<7>) -> Vec<Isometry3<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    (0..TARGETS)
        .map(|_| {
            let q = solver.random_configuration(&mut rng);
            solver.chain().pose(&q).expect("finite")
        })
        .collect()
}

fn within(settings: &IkSettings, error: &nalgebra::Vector6<f64>) -> bool {
    error.fixed_rows::<3>(0).norm() <= settings.position_tolerance
        && error.fixed_rows::<3>(3).norm() <= settings.orientation_tolerance
}

/// Baseline 1: undamped pseudo-inverse Newton-Raphson, one start, no limits handling.
fn pseudo_inverse_ik(chain: &SerialChain, settings: &IkSettings, target: &Isometry3<f64>) -> bool {
    let mut q: Vec<f64> = chain.limits().iter().map(|l| l.middle()).collect();
    for _ in 0..100 {
        let (pose, jacobian) = chain.jacobian(&q, &Point3::origin()).expect("finite");
        let error = pose_error(target, &pose);
        if within(settings, &error) {
            return chain.check_limits(&q).is_ok();
        }
        let Ok(pseudo_inverse) = jacobian.pseudo_inverse(1e-12) else {
            return false;
        };
        let step = pseudo_inverse * DVector::from_column_slice(error.as_slice());
        q.iter_mut().zip(step.iter()).for_each(|(v, s)| *v += s);
        if q.iter().any(|v| !v.is_finite()) {
            return false;
        }
    }
    false
}

/// Baseline 2: the solver's algorithm (Sugihara LM, null-space limit avoidance, clamping,
/// restarts) with `DMatrix` types and an allocating Jacobian.
fn dynamic_lm_ik(
    chain: &SerialChain,
    settings: &IkSettings,
    target: &Isometry3<f64>,
    rng: &mut impl Rng,
) -> bool {
    let limits = chain.limits();
    let mut q: Vec<f64> = limits.iter().map(|l| l.middle()).collect();
    for _ in 0..settings.max_attempts {
        if dynamic_descent(chain, settings, target, &mut q) {
            return true;
        }
        q = limits
            .iter()
            .map(|l| {
                let (lo, hi) = l.sampling_range();
                rng.random_range(lo..=hi)
            })
            .collect();
    }
    false
}

fn dynamic_descent(
    chain: &SerialChain,
    settings: &IkSettings,
    target: &Isometry3<f64>,
    q: &mut [f64],
) -> bool {
    let n = q.len();
    let weights = DVector::from_fn(6, |i, _| {
        if i < 3 {
            1.0
        } else {
            settings.orientation_weight
        }
    });
    let (mut best, mut since_best) = (f64::INFINITY, 0);
    for _ in 0..settings.max_iterations {
        let (pose, jacobian) = chain.jacobian(q, &Point3::origin()).expect("finite");
        let error = pose_error(target, &pose);
        if within(settings, &error) {
            return true;
        }
        let weighted_error = DVector::from_column_slice(error.as_slice()).component_mul(&weights);
        let cost = 0.5 * weighted_error.norm_squared();
        if cost < 0.95 * best {
            (best, since_best) = (cost, 0);
        } else {
            since_best += 1;
            if since_best >= settings.stall_iterations {
                return false;
            }
        }
        let weighted: DMatrix<f64> = DMatrix::from_diagonal(&weights) * jacobian;
        let lambda = cost + settings.damping;
        let normal = weighted.transpose() * &weighted + DMatrix::identity(n, n) * lambda;
        let Some(cholesky) = normal.cholesky() else {
            return false;
        };
        let fade = ((2.0 * cost).sqrt() / 0.05).min(1.0);
        let gradient = weighted.transpose() * weighted_error
            + dynamic_limit_gradient(chain, settings, q) * (lambda * fade);
        let step = cholesky.solve(&gradient);
        for (i, l) in chain.limits().iter().enumerate() {
            q[i] = (q[i] + step[i]).clamp(l.lower, l.upper);
        }
    }
    false
}

/// `z = -k (q - q_mid) / half_range^2`, the joint-limit gradient of `IkSolver`.
fn dynamic_limit_gradient(chain: &SerialChain, settings: &IkSettings, q: &[f64]) -> DVector<f64> {
    DVector::from_fn(q.len(), |i, _| {
        let l = &chain.limits()[i];
        let half = 0.5 * (l.upper - l.lower);
        -settings.limit_avoidance_gain * (q[i] - l.middle()) / (half * half)
    })
}

fn run(targets: &[Isometry3<f64>], mut solve: impl FnMut(&Isometry3<f64>) -> bool) -> Vec<Outcome> {
    targets
        .iter()
        .map(|target| {
            let start = Instant::now();
            let solved = black_box(solve(black_box(target)));
            (solved, start.elapsed())
        })
        .collect()
}

fn summary(name: &str, outcomes: &[Outcome]) -> Duration {
    let mut times: Vec<Duration> = outcomes.iter().map(|(_, t)| *t).collect();
    times.sort();
    let successes = outcomes.iter().filter(|(ok, _)| *ok).count();
    let percentile = |p: usize| times[(times.len() * p / 100).min(times.len() - 1)];
    let mean = times.iter().sum::<Duration>() / times.len() as u32;
    println!(
        "  {name:<34} success {:6.2} %  median {:>10.1?}  p90 {:>10.1?}  p99 {:>10.1?}  mean {:>10.1?}",
        100.0 * successes as f64 / outcomes.len() as f64,
        percentile(50),
        percentile(90),
        percentile(99),
        mean
    );
    percentile(50)
}

fn print_distributions(arm: Arm, solver: &IkSolver<7>, targets: &[Isometry3<f64>]) {
    let settings = *solver.settings();
    let chain = solver.chain().chain().clone();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    println!(
        "robot_ik {arm:?} arm, {TARGETS} random reachable poses, tolerance {} m / {} rad:",
        settings.position_tolerance, settings.orientation_tolerance
    );
    let ours = run(targets, |t| solver.solve(t, None, &mut rng).is_ok());
    let ours_median = summary("IkSolver<7> (fixed-size LM)", &ours);
    let plain = run(targets, |t| pseudo_inverse_ik(&chain, &settings, t));
    let plain_median = summary("baseline: undamped J^+ no restarts", &plain);
    let dynamic = run(targets, |t| dynamic_lm_ik(&chain, &settings, t, &mut rng));
    let dynamic_median = summary("baseline: same LM with DMatrix", &dynamic);
    let ratio = |a: Duration| a.as_secs_f64() / ours_median.as_secs_f64();
    println!(
        "  median ratios: undamped J^+ / IkSolver = {:.2}, DMatrix LM / IkSolver = {:.2}",
        ratio(plain_median),
        ratio(dynamic_median)
    );
}

fn robot_ik(c: &mut Criterion) {
    let model = RobotModel::baxter().expect("urdf/baxter.urdf loads");
    let mut group = c.benchmark_group("robot_ik");
    group
        .sample_size(20)
        .warm_up_time(Duration::from_millis(200))
        .measurement_time(Duration::from_millis(700));
    for arm in Arm::BOTH {
        let solver: IkSolver<7> = IkSolver::from_model(
            &model,
            BASE_FRAME,
            arm.gripper_frame(),
            IkSettings::default(),
        )
        .expect("7-joint arm");
        let targets = targets(&solver);
        print_distributions(arm, &solver, &targets);
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let mut i = 0;
        group.bench_function(format!("solve_{}", arm.name()), |b| {
            b.iter(|| {
                i = (i + 1) % TARGETS;
                solver.solve(black_box(&targets[i]), None, &mut rng)
            })
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    // Plots would take most of the run; the printed figures and Criterion's estimates suffice.
    config = Criterion::default().without_plots();
    targets = robot_ik
}
criterion_main!(benches);
