//! Hand-computed grasp checks (Eq. 4.2, ARCHITECTURE §4): the sign conventions of the grip wrench,
//! the gripper frame, gravity, the arm-gravity option and the conic model's first failure.

mod support;

use std::f64::consts::PI;

use fhrc_core::stability::{
    Bound, CheckOptions, GraspConfiguration, GripLimits, GripperState, PreparedGrasp, Side,
    StabilityError, UnstableReason, Verdict, check_grasp, grasp_margin_clarabel,
};
use fhrc_core::task::{
    ForcefulOperation, ForcefulTask, OperationLibrary, OperationType, model_task,
};
use nalgebra::{Isometry3, Point3, SMatrix, Translation3, UnitQuaternion, Vector3, Vector6};
use support::stability_cases::board;

const G: f64 = 9.81;

/// A gripper at `position` (base) with rotation `rotation`, `J = [I6 | 0]` (so `tau_j` is grip
/// wrench component `j`) and effort limits of 200 N m that never bind here.
fn gripper(side: Side, position: Vector3<f64>, rotation: UnitQuaternion<f64>) -> GripperState {
    GripperState {
        side,
        pose: Isometry3::from_parts(Translation3::from(position), rotation),
        jacobian: SMatrix::<f64, 6, 7>::identity(),
        effort_limit: [200.0; 7],
        gravity_torque: [0.0; 7],
    }
}

fn z_up() -> UnitQuaternion<f64> {
    UnitQuaternion::identity()
}

fn z_down() -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(PI, 0.0, 0.0)
}

fn one_gripper(rotation: UnitQuaternion<f64>) -> GraspConfiguration {
    GraspConfiguration {
        object_pose: Isometry3::identity(),
        grippers: vec![gripper(Side::Left, Vector3::zeros(), rotation)],
    }
}

fn margin(config: &GraspConfiguration, mass: f64, w: Vector6<f64>) -> f64 {
    let prepared = PreparedGrasp::new(
        config,
        &board(mass, Point3::origin()),
        &GripLimits::thesis(),
        &CheckOptions::default(),
    )
    .unwrap();
    prepared.margin(&w).unwrap().margin
}

fn verdict(config: &GraspConfiguration, mass: f64, options: &CheckOptions) -> Verdict {
    let prepared = PreparedGrasp::new(
        config,
        &board(mass, Point3::origin()),
        &GripLimits::thesis(),
        options,
    )
    .unwrap();
    prepared.check_wrenches(&[Vector6::zeros()]).unwrap()
}

#[test]
fn palm_up_carries_the_weight_with_a_positive_z_force() {
    // f_g = (0, 0, +m g): Pz = 19.62 N in [-13, 100], centre 43.5, half-width 56.5.
    let got = margin(&one_gripper(z_up()), 2.0, Vector6::zeros());
    let expected = 1.0 - (43.5 - 2.0 * G) / 56.5;
    assert!((got - expected).abs() < 1e-12, "{got} vs {expected}");
}

#[test]
fn palm_up_fails_above_one_hundred_newtons() {
    let v = verdict(&one_gripper(z_up()), 10.5, &CheckOptions::default());
    let reason = UnstableReason::GripLimit {
        gripper: 0,
        component: 2,
        bound: Bound::Upper,
    };
    assert_eq!(
        v,
        Verdict::Unstable {
            failing_primitive: Some(0),
            reason
        }
    );
}

#[test]
fn fingers_down_pull_with_a_negative_z_force_limited_to_thirteen_newtons() {
    // z down: R^T (0, 0, m g) = (0, 0, -m g); f-_z = -13 N holds 1.325 kg.
    assert!(verdict(&one_gripper(z_down()), 1.3, &CheckOptions::default()).is_stable());
    let v = verdict(&one_gripper(z_down()), 1.4, &CheckOptions::default());
    assert!(matches!(
        v,
        Verdict::Unstable {
            reason: UnstableReason::GripLimit {
                component: 2,
                bound: Bound::Lower,
                ..
            },
            ..
        }
    ));
}

#[test]
fn offset_centre_of_mass_needs_a_negative_y_moment() {
    // COM 0.1 m along +x of the gripper: the gripper must apply Ry = -0.1 m g (f-_Ry = -0.1 N m),
    // so 0.1 kg holds (Ry = -0.0981) and 0.11 kg does not.
    let config = one_gripper(z_up());
    let com = Point3::new(0.1, 0.0, 0.0);
    let check = |mass| {
        PreparedGrasp::new(
            &config,
            &board(mass, com),
            &GripLimits::thesis(),
            &CheckOptions::default(),
        )
        .unwrap()
        .check_wrenches(&[Vector6::zeros()])
        .unwrap()
    };
    assert!(check(0.1).is_stable());
    let reason = UnstableReason::GripLimit {
        gripper: 0,
        component: 4,
        bound: Bound::Lower,
    };
    assert_eq!(
        check(0.11),
        Verdict::Unstable {
            failing_primitive: Some(0),
            reason
        }
    );
}

#[test]
fn downward_push_adds_to_the_weight() {
    // A 19 N push along object -z at the COM: the palm must push Pz = m g + 19 N, which is also
    // tau_2 (J = [I | 0]); the joint binds first: 1 - 38.62 / 200 < 1 - |38.62 - 43.5| / 56.5.
    let got = margin(
        &one_gripper(z_up()),
        2.0,
        Vector6::new(0.0, 0.0, -19.0, 0.0, 0.0, 0.0),
    );
    let pz = 2.0 * G + 19.0;
    let expected = (1.0 - pz / 200.0).min(1.0 - (pz - 43.5).abs() / 56.5);
    assert!((got - expected).abs() < 1e-12);
}

#[test]
fn gravity_can_be_switched_off() {
    let options = CheckOptions {
        include_gravity: false,
        ..CheckOptions::default()
    };
    // Without gravity nothing loads the gripper: Pz = 0, margin = 1 - 43.5 / 56.5.
    let got = verdict(&one_gripper(z_up()), 50.0, &options)
        .margin()
        .unwrap();
    assert!((got - (1.0 - 43.5 / 56.5)).abs() < 1e-12);
}

#[test]
fn arm_gravity_torque_counts_only_when_enabled() {
    // tau_2 = Pz + g_2 = 19.62 + 190 > 200 with arm gravity.
    let mut config = one_gripper(z_up());
    config.grippers[0].gravity_torque[2] = 190.0;
    assert!(verdict(&config, 2.0, &CheckOptions::default()).is_stable());
    let options = CheckOptions {
        arm_gravity: true,
        ..CheckOptions::default()
    };
    let reason = UnstableReason::JointEffort {
        gripper: 0,
        joint: 2,
        bound: Bound::Upper,
    };
    assert_eq!(
        verdict(&config, 2.0, &options),
        Verdict::Unstable {
            failing_primitive: Some(0),
            reason
        }
    );
}

#[test]
fn joint_torque_is_jacobian_transpose_times_grip_wrench() {
    // J maps joint 0 to the base z force: tau_0 = f_z = m g = 19.62 N m against a 15 N m limit.
    let mut config = one_gripper(z_up());
    config.grippers[0].jacobian = SMatrix::zeros();
    config.grippers[0].jacobian[(2, 0)] = 1.0;
    config.grippers[0].effort_limit[0] = 15.0;
    let v = verdict(&config, 2.0, &CheckOptions::default());
    assert!(matches!(
        v,
        Verdict::Unstable {
            reason: UnstableReason::JointEffort {
                joint: 0,
                bound: Bound::Upper,
                ..
            },
            ..
        }
    ));
}

fn two_grippers() -> GraspConfiguration {
    GraspConfiguration {
        object_pose: Isometry3::identity(),
        grippers: vec![
            gripper(Side::Left, Vector3::new(0.2, 0.0, 0.0), z_up()),
            gripper(Side::Right, Vector3::new(-0.2, 0.0, 0.0), z_up()),
        ],
    }
}

#[test]
fn two_grippers_share_a_load_one_cannot_carry() {
    // 15 kg: 147 N > 100 N for one palm, 73.6 N each for two.
    assert!(!verdict(&one_gripper(z_up()), 15.0, &CheckOptions::default()).is_stable());
    let v = verdict(&two_grippers(), 15.0, &CheckOptions::default());
    assert!(v.is_stable(), "{v:?}");
    assert!(!verdict(&two_grippers(), 21.0, &CheckOptions::default()).is_stable());
}

#[test]
fn bimanual_margin_matches_clarabel() {
    let config = two_grippers();
    let object = board(15.0, Point3::origin());
    let w = Vector6::new(3.0, -2.0, -10.0, 0.2, 0.1, -0.05);
    let ours = margin(&config, 15.0, w);
    let theirs = grasp_margin_clarabel(
        &config,
        &object,
        &w,
        &GripLimits::thesis(),
        &CheckOptions::default(),
    )
    .unwrap()
    .unwrap();
    assert!((ours - theirs).abs() < 1e-6, "{ours} vs {theirs}");
}

#[test]
fn conic_check_reports_the_first_failing_primitive() {
    let prepared = PreparedGrasp::new(
        &one_gripper(z_up()),
        &board(2.0, Point3::origin()),
        &GripLimits::thesis(),
        &CheckOptions::default(),
    )
    .unwrap();
    let ok = Vector6::new(0.0, 0.0, -10.0, 0.0, 0.0, 0.0);
    let bad = Vector6::new(0.0, 0.0, -90.0, 0.0, 0.0, 0.0);
    let v = prepared.check_wrenches(&[ok, ok, bad, bad]).unwrap();
    assert!(matches!(
        v,
        Verdict::Unstable {
            failing_primitive: Some(2),
            ..
        }
    ));
}

#[test]
fn stable_margin_is_the_smallest_over_the_primitives() {
    let prepared = PreparedGrasp::new(
        &one_gripper(z_up()),
        &board(2.0, Point3::origin()),
        &GripLimits::thesis(),
        &CheckOptions::default(),
    )
    .unwrap();
    let ws = [
        Vector6::new(0.0, 0.0, -10.0, 0.0, 0.0, 0.0),
        Vector6::new(0.0, 0.0, -30.0, 0.0, 0.0, 0.0),
    ];
    let worst = prepared.margin(&ws[1]).unwrap().margin;
    assert_eq!(prepared.check_wrenches(&ws).unwrap().margin(), Some(worst));
}

#[test]
fn drilling_from_above_is_checked_through_the_task_model() {
    // Drilling at the top surface centre (tool +z = object -z): primitives (+-6, +-6, 19) N.
    let object = board(1.0, Point3::origin());
    let pose = Isometry3::from_parts(Translation3::new(0.0, 0.0, 0.01), z_down());
    let operation = support::stability_cases::drilling(&object, pose);
    let v = check_grasp(
        &one_gripper(z_up()),
        &object,
        &operation,
        &GripLimits::thesis(),
        &CheckOptions::default(),
    )
    .unwrap();
    // Px = 6 N of 13 and Pz = 28.8 N pass; the 0.01 m lever gives Rx, Ry = 0.06 N m of 0.1:
    // the worst is Rx/Ry at 1 - 0.06 / 0.1 = 0.4.
    let m = v.margin().unwrap();
    assert!((m - 0.4).abs() < 1e-9, "{v:?}");
}

#[test]
fn a_push_against_the_weight_does_not_hide_a_grip_that_drops_the_object_at_rest() {
    // Fingers down holding a 1.4 kg board: at rest they must pull Pz = -13.7 N, past f-_z = -13 N.
    // Drilling up from below at the centre (19 N along object +z) lifts the board, so each
    // primitive alone needs only Pz = +5.3 N: stable under the primitives, not between them and
    // zero force (the cone's apex, index nF = 4), where the board slides out.
    let object = board(1.4, Point3::origin());
    let pose = Isometry3::from_parts(Translation3::new(0.0, 0.0, -0.01), z_up());
    let operation = support::stability_cases::drilling(&object, pose);
    let check = |options: &CheckOptions| {
        check_grasp(
            &one_gripper(z_down()),
            &object,
            &operation,
            &GripLimits::thesis(),
            options,
        )
        .unwrap()
    };
    let primitives_only = CheckOptions {
        at_rest: false,
        ..CheckOptions::default()
    };
    assert!(check(&primitives_only).is_stable());
    let reason = UnstableReason::GripLimit {
        gripper: 0,
        component: 2,
        bound: Bound::Lower,
    };
    assert_eq!(
        check(&CheckOptions::default()),
        Verdict::Unstable {
            failing_primitive: Some(4),
            reason
        }
    );
}

#[test]
fn bad_input_is_an_error_not_a_verdict() {
    let object = board(1.0, Point3::origin());
    let build = |config: &GraspConfiguration| {
        PreparedGrasp::new(
            config,
            &object,
            &GripLimits::thesis(),
            &CheckOptions::default(),
        )
        .map(|_| ())
    };
    let mut none = one_gripper(z_up());
    none.grippers.clear();
    assert!(matches!(
        build(&none),
        Err(StabilityError::GripperCount { count: 0, .. })
    ));
    let mut three = two_grippers();
    three.grippers.push(three.grippers[0].clone());
    assert!(matches!(
        build(&three),
        Err(StabilityError::GripperCount { count: 3, .. })
    ));
    let mut same = two_grippers();
    same.grippers[1].side = Side::Left;
    assert!(matches!(
        build(&same),
        Err(StabilityError::DuplicateSide { .. })
    ));
    let mut nan = one_gripper(z_up());
    nan.grippers[0].jacobian[(3, 4)] = f64::NAN;
    assert_eq!(build(&nan).unwrap_err().field(), "grippers[0].jacobian[27]");
    let mut zero = one_gripper(z_up());
    zero.grippers[0].effort_limit[6] = 0.0;
    assert_eq!(
        build(&zero).unwrap_err().field(),
        "grippers[0].effort_limit[6]"
    );
    let prepared = PreparedGrasp::new(
        &one_gripper(z_up()),
        &object,
        &GripLimits::thesis(),
        &CheckOptions::default(),
    )
    .unwrap();
    let w = Vector6::new(f64::INFINITY, 0.0, 0.0, 0.0, 0.0, 0.0);
    assert_eq!(prepared.margin(&w).unwrap_err().field(), "wrench[0]");
}

#[test]
fn batch_matrix_equals_one_check_per_entry() {
    use fhrc_core::stability::check_batch;
    let object = board(2.0, Point3::origin());
    let poses = [(0.0, 0.0), (0.1, 0.05), (-0.2, 0.1)];
    let operations: Vec<ForcefulOperation> = poses
        .iter()
        .map(|(x, y)| {
            let pose = Isometry3::from_parts(Translation3::new(*x, *y, 0.01), z_down());
            ForcefulOperation::new(OperationType::Puncturing, "p", pose)
        })
        .collect();
    let task = ForcefulTask {
        id: "t".into(),
        description: String::new(),
        object: object.clone(),
        operations,
    };
    let modelled = model_task(&task, &OperationLibrary::thesis()).unwrap();
    let configs = [one_gripper(z_up()), two_grippers(), one_gripper(z_down())];
    let (limits, options) = (GripLimits::thesis(), CheckOptions::default());
    let matrix = check_batch(&object, &configs, &modelled.operations, &limits, &options).unwrap();
    assert_eq!((matrix.configurations, matrix.operations), (3, 3));
    for (c, config) in configs.iter().enumerate() {
        for (o, op) in modelled.operations.iter().enumerate() {
            let single = check_grasp(config, &object, op, &limits, &options).unwrap();
            assert_eq!(matrix.is_stable(c, o), single.is_stable());
            assert!(matrix.margin[c * 3 + o].is_some());
        }
    }
    assert!(matrix.problems_solved >= 9);
    // Every stable entry solved its 4 primitives; the weight alone once per configuration that
    // reached it, however many of its operations did.
    let stable_entries = matrix.stable.iter().filter(|s| **s).count();
    let rows_reaching_rest = (0..3)
        .filter(|&c| (0..3).any(|o| matrix.is_stable(c, o)))
        .count();
    assert!(stable_entries > rows_reaching_rest, "{:?}", matrix.stable);
    assert!(matrix.failing_primitive.iter().all(|p| *p != Some(4)));
    let unstable_solves: usize = (0..9)
        .filter(|&e| !matrix.stable[e])
        .map(|e| matrix.failing_primitive[e].unwrap() + 1)
        .sum();
    assert_eq!(
        matrix.problems_solved,
        4 * stable_entries + rows_reaching_rest + unstable_solves
    );
}
