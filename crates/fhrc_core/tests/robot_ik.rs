//! Inverse kinematics of Baxter's arms: round trips on random reachable poses, limits, distinct
//! solutions, bimanual grasps, and bad input.

use fhrc_core::robot::{
    Arm, BASE_FRAME, BimanualGrasp, BimanualIk, IkSettings, IkSolver, RobotError, RobotModel,
};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const SAMPLES: usize = 500;

fn solver(arm: Arm) -> IkSolver<7> {
    let model = RobotModel::baxter().unwrap();
    IkSolver::from_model(
        &model,
        BASE_FRAME,
        arm.gripper_frame(),
        IkSettings::default(),
    )
    .unwrap()
}

/// Position and orientation distance between two poses.
fn distance(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    (
        (a.translation.vector - b.translation.vector).norm(),
        a.rotation.angle_to(&b.rotation),
    )
}

fn assert_reaches(solver: &IkSolver<7>, q: &[f64; 7], target: &Isometry3<f64>) {
    let settings = solver.settings();
    let (position, orientation) = distance(&solver.chain().pose(q).unwrap(), target);
    assert!(
        position <= settings.position_tolerance && orientation <= settings.orientation_tolerance,
        "missed by {position} m, {orientation} rad"
    );
    solver.chain().chain().check_limits(q).unwrap();
}

fn round_trip_success_rate(arm: Arm, seed: u64) -> f64 {
    let solver = solver(arm);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut solved = 0;
    for _ in 0..SAMPLES {
        let target = solver
            .chain()
            .pose(&solver.random_configuration(&mut rng))
            .unwrap();
        if let Ok(solution) = solver.solve(&target, None, &mut rng) {
            assert_reaches(&solver, &solution.q, &target);
            solved += 1;
        }
    }
    solved as f64 / SAMPLES as f64
}

#[test]
fn left_arm_round_trips_at_least_99_percent_of_reachable_poses() {
    let rate = round_trip_success_rate(Arm::Left, 11);
    assert!(rate >= 0.99, "success rate {rate}");
}

#[test]
fn right_arm_round_trips_at_least_99_percent_of_reachable_poses() {
    let rate = round_trip_success_rate(Arm::Right, 12);
    assert!(rate >= 0.99, "success rate {rate}");
}

#[test]
fn solution_from_a_nearby_seed_converges_in_one_attempt() {
    let solver = solver(Arm::Left);
    let q = [0.2, -0.6, 0.1, 1.2, -0.3, 0.8, 0.4];
    let target = solver.chain().pose(&q).unwrap();
    let mut seed = q;
    seed[3] += 0.05;
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    let solution = solver.solve(&target, Some(&seed), &mut rng).unwrap();
    assert_eq!(solution.attempts, 1);
    assert_reaches(&solver, &solution.q, &target);
}

#[test]
fn out_of_limit_seed_is_clamped_not_rejected() {
    let solver = solver(Arm::Right);
    let target = solver
        .chain()
        .pose(&[0.0, -0.5, 0.0, 1.0, 0.0, 1.0, 0.0])
        .unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(14);
    let solution = solver.solve(&target, Some(&[9.0; 7]), &mut rng).unwrap();
    assert_reaches(&solver, &solution.q, &target);
}

#[test]
fn solve_many_returns_distinct_solutions_reaching_the_target() {
    let solver = solver(Arm::Left);
    let mut rng = ChaCha8Rng::seed_from_u64(15);
    let target = solver
        .chain()
        .pose(&[0.1, -0.4, -0.2, 1.3, 0.2, 0.7, -0.1])
        .unwrap();
    let solutions = solver.solve_many(&target, 5, &mut rng).unwrap();
    assert_eq!(solutions.len(), 5);
    let tolerance = solver.settings().distinct_tolerance;
    for (i, a) in solutions.iter().enumerate() {
        assert_reaches(&solver, &a.q, &target);
        for b in &solutions[i + 1..] {
            let differ = a.q.iter().zip(&b.q).any(|(x, y)| (x - y).abs() > tolerance);
            assert!(differ, "{:?} and {:?} are not distinct", a.q, b.q);
        }
    }
}

#[test]
fn unreachable_pose_is_an_error_naming_the_frame() {
    let solver = solver(Arm::Left);
    let mut rng = ChaCha8Rng::seed_from_u64(16);
    let far = Isometry3::translation(3.0, 0.0, 0.0);
    match solver.solve(&far, None, &mut rng) {
        Err(RobotError::Unreachable {
            frame,
            position_error,
            ..
        }) => {
            assert_eq!(frame, "left_gripper");
            assert!(position_error > 1.0);
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
    assert!(matches!(
        solver.solve_many(&far, 3, &mut rng),
        Err(RobotError::Unreachable { .. })
    ));
}

#[test]
fn nan_target_is_an_error_naming_the_component() {
    let solver = solver(Arm::Right);
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let target = Isometry3::from_parts(
        Translation3::new(0.5, f64::NAN, 0.2),
        UnitQuaternion::identity(),
    );
    let error = solver.solve(&target, None, &mut rng).unwrap_err();
    assert!(
        matches!(error, RobotError::NonFiniteTarget { ref component, value }
            if component == "translation.y" && value.is_nan()),
        "{error}"
    );
}

#[test]
fn nan_seed_is_an_error_naming_the_joint() {
    let solver = solver(Arm::Left);
    let mut rng = ChaCha8Rng::seed_from_u64(18);
    let mut seed = [0.0; 7];
    seed[6] = f64::INFINITY;
    let error = solver
        .solve(&Isometry3::identity(), Some(&seed), &mut rng)
        .unwrap_err();
    assert!(
        matches!(error, RobotError::NonFinite { ref joint, .. } if joint == "left_w2"),
        "{error}"
    );
}

#[test]
fn solver_for_a_chain_of_another_length_is_an_error() {
    let model = RobotModel::baxter().unwrap();
    let error =
        IkSolver::<6>::from_model(&model, BASE_FRAME, "left_gripper", IkSettings::default())
            .unwrap_err();
    assert!(matches!(
        error,
        RobotError::WrongJointCount {
            expected: 7,
            got: 6
        }
    ));
}

#[test]
fn bimanual_ik_puts_both_grippers_on_the_grasp() {
    let model = RobotModel::baxter().unwrap();
    let bimanual = BimanualIk::baxter(&model, IkSettings::default()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(19);
    // A grasp made from two reachable gripper poses and an object between them.
    let left = bimanual
        .left()
        .chain()
        .pose(&[-0.3, -0.4, 0.0, 1.2, 0.0, 0.8, 0.0])
        .unwrap();
    let right = bimanual
        .right()
        .chain()
        .pose(&[0.3, -0.4, 0.0, 1.2, 0.0, 0.8, 0.0])
        .unwrap();
    let object = Isometry3::from_parts(
        Translation3::from((left.translation.vector + right.translation.vector) / 2.0),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.3),
    );
    let grasp = BimanualGrasp {
        left: object.inverse() * left,
        right: object.inverse() * right,
    };
    let solution = bimanual.solve(&object, &grasp, None, &mut rng).unwrap();
    assert_reaches(bimanual.left(), &solution.left.q, &left);
    assert_reaches(bimanual.right(), &solution.right.q, &right);
}

#[test]
fn bimanual_ik_names_the_arm_that_cannot_reach() {
    let model = RobotModel::baxter().unwrap();
    let bimanual = BimanualIk::baxter(&model, IkSettings::default()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(20);
    let reachable = bimanual
        .left()
        .chain()
        .pose(&[-0.3, -0.4, 0.0, 1.2, 0.0, 0.8, 0.0])
        .unwrap();
    let grasp = BimanualGrasp {
        left: reachable,
        right: Isometry3::translation(0.0, -4.0, 0.0),
    };
    match bimanual.solve(&Isometry3::identity(), &grasp, None, &mut rng) {
        Err(RobotError::Unreachable { frame, .. }) => assert_eq!(frame, "right_gripper"),
        other => panic!("expected Unreachable, got {other:?}"),
    }
}

/// The reach bound never rejects a pose the arm reaches (its tip at random configurations), and
/// rejects points beyond the arm's length.
#[test]
fn the_reach_bound_keeps_every_reached_tip_and_drops_far_points() {
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    for arm in [Arm::Left, Arm::Right] {
        let ik = solver(arm);
        let bound = ik
            .chain()
            .reach_bound()
            .expect("Baxter's joints all rotate");
        for _ in 0..SAMPLES {
            let q = ik.random_configuration(&mut rng);
            let tip = ik.chain().pose(&q).unwrap().translation.vector;
            assert!(
                bound.may_reach(&tip.into()),
                "{arm:?}: tip {tip:?} rejected"
            );
        }
        let shoulder = bound.centre.coords;
        for direction in [
            Vector3::x(),
            -Vector3::z(),
            Vector3::new(1.0, -1.0, -1.0).normalize(),
        ] {
            let far = shoulder + direction * (bound.radius + bound.beyond + 0.01);
            assert!(!bound.may_reach(&far.into()), "{arm:?}: {far:?} kept");
        }
        assert!(
            bound.beyond < 1.3 && bound.beyond > 0.9,
            "{arm:?}: Baxter's arm reaches about 1.1 m beyond its shoulder, not {}",
            bound.beyond
        );
    }
}
