//! The robot model: URDF loading (Baxter and generic trees), bad input, forward kinematics, Jacobians
//! and gravity torques checked against each other and against finite differences.

use fhrc_core::robot::{
    Arm, BASE_FRAME, CollisionShape, JointKind, LEFT_GRIPPER, RIGHT_GRIPPER, RobotError,
    RobotModel, STANDARD_GRAVITY,
};
use nalgebra::{Isometry3, Point3, Vector3};
use rand::{Rng, RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn baxter() -> RobotModel {
    RobotModel::baxter().expect("urdf/baxter.urdf loads")
}

fn random_model_configuration(model: &RobotModel, rng: &mut impl Rng) -> Vec<f64> {
    model
        .limits()
        .map(|l| {
            let (lo, hi) = l.sampling_range();
            if hi > lo {
                rng.random_range(lo..=hi)
            } else {
                lo
            }
        })
        .collect()
}

fn random_arm_configuration(model: &RobotModel, arm: Arm, rng: &mut impl Rng) -> [f64; 7] {
    let chain = arm.chain(model).unwrap();
    std::array::from_fn(|i| {
        let (lo, hi) = chain.limits()[i].sampling_range();
        rng.random_range(lo..=hi)
    })
}

fn pose_distance(a: &Isometry3<f64>, b: &Isometry3<f64>) -> f64 {
    (a.to_homogeneous() - b.to_homogeneous()).abs().max()
}

#[test]
fn baxter_urdf_collision_geometry_is_primitive_only() {
    let model = baxter();
    let shapes: Vec<&CollisionShape> = model
        .links()
        .iter()
        .flat_map(|l| l.collisions.iter().map(|c| &c.shape))
        .collect();
    assert!(shapes.len() >= 40, "{} collision elements", shapes.len());
    assert!(
        shapes
            .iter()
            .all(|s| !matches!(s, CollisionShape::Mesh { .. }))
    );
    assert_eq!(model.link("torso").unwrap().collisions.len(), 6);
}

#[test]
fn baxter_has_upstream_joints_and_limits() {
    let model = baxter();
    assert_eq!(model.dof(), 19);
    let s1 = model.joint("left_s1").unwrap();
    assert_eq!(s1.kind, JointKind::Revolute);
    assert_eq!(
        (
            s1.limits.lower,
            s1.limits.upper,
            s1.limits.velocity,
            s1.limits.effort
        ),
        (-2.147, 1.047, 1.5, 50.0)
    );
    let w1 = model.joint("right_w1").unwrap();
    assert_eq!((w1.limits.velocity, w1.limits.effort), (4.0, 15.0));
    let finger = model.joint("l_gripper_r_finger_joint").unwrap();
    assert_eq!(finger.kind, JointKind::Prismatic);
    assert_eq!(finger.mimic.as_ref().unwrap().multiplier, -1.0);
}

#[test]
fn arm_chains_list_the_seven_arm_joints() {
    let model = baxter();
    for arm in Arm::BOTH {
        let chain = model.chain(BASE_FRAME, arm.gripper_frame()).unwrap();
        let expected: Vec<String> = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"]
            .iter()
            .map(|j| format!("{}_{j}", arm.name()))
            .collect();
        assert_eq!(chain.joint_names(), expected.as_slice());
    }
}

#[test]
fn gripper_frame_is_0_1577_m_beyond_the_hand() {
    let model = baxter();
    let q = model.zero_configuration();
    let hand = model.frame_pose(&q, "left_hand").unwrap();
    let gripper = model.frame_pose(&q, LEFT_GRIPPER).unwrap();
    let offset = hand.inverse() * gripper;
    assert!((offset.translation.vector - Vector3::new(0.0, 0.0, 0.1577)).norm() < 1e-12);
}

#[test]
fn unknown_frame_is_named() {
    let error = baxter().chain(BASE_FRAME, "left_grpper").unwrap_err();
    assert_eq!(
        error,
        RobotError::UnknownFrame {
            name: "left_grpper".into()
        }
    );
}

#[test]
fn reversed_chain_is_not_a_chain() {
    let error = baxter().chain(LEFT_GRIPPER, BASE_FRAME).unwrap_err();
    assert!(matches!(error, RobotError::NotAChain { .. }), "{error}");
}

#[test]
fn nan_joint_value_is_named() {
    let chain = Arm::Left.chain(&baxter()).unwrap();
    let mut q = [0.0; 7];
    q[1] = f64::NAN;
    let error = chain.pose(&q).unwrap_err();
    assert!(
        matches!(error, RobotError::NonFinite { ref joint, .. } if joint == "left_s1"),
        "{error}"
    );
}

#[test]
fn wrong_joint_count_is_an_error() {
    let model = baxter();
    assert_eq!(
        model.link_poses(&[0.0; 3]).unwrap_err(),
        RobotError::WrongJointCount {
            expected: 19,
            got: 3
        }
    );
    let chain = model.chain(BASE_FRAME, RIGHT_GRIPPER).unwrap();
    assert!(matches!(
        chain.pose(&[0.0; 8]),
        Err(RobotError::WrongJointCount {
            expected: 7,
            got: 8
        })
    ));
    assert!(matches!(
        chain.fixed::<6>(),
        Err(RobotError::WrongJointCount { .. })
    ));
}

#[test]
fn out_of_limit_value_is_named_with_its_limits() {
    let chain = model_chain_left();
    let q = [0.0, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0];
    assert_eq!(
        chain.check_limits(&q).unwrap_err(),
        RobotError::OutOfLimit {
            joint: "left_s1".into(),
            value: 1.5,
            lower: -2.147,
            upper: 1.047
        }
    );
}

fn model_chain_left() -> fhrc_core::robot::SerialChain {
    baxter().chain(BASE_FRAME, LEFT_GRIPPER).unwrap()
}

#[test]
fn chain_pose_equals_tree_pose_of_the_tip() {
    let model = baxter();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for arm in Arm::BOTH {
        let chain = model.chain(BASE_FRAME, arm.gripper_frame()).unwrap();
        let fixed = chain.fixed::<7>().unwrap();
        let tip = model.link_index(arm.gripper_frame()).unwrap();
        for _ in 0..50 {
            let mut q_model = random_model_configuration(&model, &mut rng);
            for finger in model.movable_joints().iter().skip(15) {
                q_model[model.joints()[*finger].configuration_index.unwrap()] = 0.0;
            }
            let q: [f64; 7] = chain
                .read_from_model_configuration(&q_model)
                .unwrap()
                .try_into()
                .unwrap();
            let tree = model.link_poses(&q_model).unwrap()[tip];
            assert!(pose_distance(&tree, &chain.pose(&q).unwrap()) < 1e-12);
            assert!(pose_distance(&tree, &fixed.pose(&q).unwrap()) < 1e-12);
        }
    }
}

/// Central differences of the tip pose: `[dp/dq_i; rotation vector of R(q+h) R(q-h)^T / 2h]`.
fn numeric_jacobian_column(
    pose: impl Fn(&[f64; 7]) -> Isometry3<f64>,
    q: &[f64; 7],
    i: usize,
) -> [f64; 6] {
    let h = 1e-6;
    let (mut plus, mut minus) = (*q, *q);
    plus[i] += h;
    minus[i] -= h;
    let (a, b) = (pose(&plus), pose(&minus));
    let dp = (a.translation.vector - b.translation.vector) / (2.0 * h);
    let dr = (a.rotation * b.rotation.inverse()).scaled_axis() / (2.0 * h);
    [dp.x, dp.y, dp.z, dr.x, dr.y, dr.z]
}

#[test]
fn jacobian_matches_finite_differences() {
    let model = baxter();
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    for arm in Arm::BOTH {
        let chain = arm.chain(&model).unwrap();
        for _ in 0..20 {
            let q = random_arm_configuration(&model, arm, &mut rng);
            let (_, jacobian) = chain.jacobian(&q, &Point3::origin()).unwrap();
            for i in 0..7 {
                let numeric = numeric_jacobian_column(|q| chain.pose(q).unwrap(), &q, i);
                for (r, value) in numeric.iter().enumerate() {
                    assert!((jacobian[(r, i)] - value).abs() < 1e-7, "{arm:?} ({r},{i})");
                }
            }
        }
    }
}

#[test]
fn jacobian_at_a_point_adds_the_lever_arm() {
    let model = baxter();
    let chain = Arm::Right.chain(&model).unwrap();
    let q = [0.3, -0.5, 0.2, 1.1, -0.4, 0.9, 0.1];
    let offset = Point3::new(0.01, -0.02, 0.05);
    let (pose, at_origin) = chain.jacobian(&q, &Point3::origin()).unwrap();
    let (_, at_point) = chain.jacobian(&q, &offset).unwrap();
    let lever = pose.rotation * offset.coords;
    for i in 0..7 {
        let w: Vector3<f64> = at_origin.fixed_view::<3, 1>(3, i).into_owned();
        let v: Vector3<f64> = at_origin.fixed_view::<3, 1>(0, i).into_owned() + w.cross(&lever);
        assert!((at_point.fixed_view::<3, 1>(0, i) - v).norm() < 1e-14);
    }
}

#[test]
fn model_frame_jacobian_equals_chain_jacobian_in_arm_columns() {
    let model = baxter();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let q_model = random_model_configuration(&model, &mut rng);
    for arm in Arm::BOTH {
        let chain = model.chain(BASE_FRAME, arm.gripper_frame()).unwrap();
        let q = chain.read_from_model_configuration(&q_model).unwrap();
        let (_, chain_jacobian) = chain.jacobian(&q, &Point3::origin()).unwrap();
        let full = model
            .frame_jacobian(&q_model, arm.gripper_frame(), &Point3::origin())
            .unwrap();
        for (k, &column) in chain.configuration_indices().iter().enumerate() {
            assert!((full.column(column) - chain_jacobian.column(k)).norm() < 1e-13);
        }
        let others = (0..model.dof()).filter(|c| !chain.configuration_indices().contains(c));
        assert!(others.into_iter().all(|c| full.column(c).norm() == 0.0));
    }
}

/// The potential energy `V = sum m g z_com` of every link.
fn potential_energy(model: &RobotModel, q: &[f64]) -> f64 {
    let poses = model.link_poses(q).unwrap();
    model
        .links()
        .iter()
        .zip(&poses)
        .map(|(link, pose)| {
            link.inertial.mass * STANDARD_GRAVITY * (pose * link.inertial.center_of_mass()).z
        })
        .sum()
}

#[test]
fn gravity_torques_are_the_gradient_of_potential_energy() {
    let model = baxter();
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for _ in 0..10 {
        let q = random_model_configuration(&model, &mut rng);
        let torques = model.gravity_torques(&q).unwrap();
        for i in 0..model.dof() {
            let h = 1e-6;
            let (mut plus, mut minus) = (q.clone(), q.clone());
            plus[i] += h;
            minus[i] -= h;
            let numeric =
                (potential_energy(&model, &plus) - potential_energy(&model, &minus)) / (2.0 * h);
            assert!((torques[i] - numeric).abs() < 1e-6, "joint {i}");
        }
    }
}

#[test]
fn chain_gravity_equals_model_gravity_with_fingers_closed() {
    let model = baxter();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for arm in Arm::BOTH {
        let chain = model.chain(BASE_FRAME, arm.gripper_frame()).unwrap();
        let fixed = chain.fixed::<7>().unwrap();
        for _ in 0..20 {
            let q = random_arm_configuration(&model, arm, &mut rng);
            let mut q_model = model.zero_configuration();
            chain
                .write_into_model_configuration(&q, &mut q_model)
                .unwrap();
            let full = model.gravity_torques(&q_model).unwrap();
            let on_chain = fixed.gravity_torques(&q).unwrap();
            let dynamic = chain.gravity_torques(&q).unwrap();
            for (k, &column) in chain.configuration_indices().iter().enumerate() {
                assert!((full[column] - on_chain[k]).abs() < 1e-10, "{arm:?} {k}");
                assert!((dynamic[k] - on_chain[k]).abs() < 1e-12);
            }
        }
    }
}

const PLANAR: &str = r#"<robot name="planar">
  <link name="ground"/>
  <link name="upper"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="slider"><inertial><mass value="1"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="tool"/>
  <joint name="shoulder" type="continuous">
    <parent link="ground"/><child link="upper"/><axis xyz="0 -1 0"/>
  </joint>
  <joint name="extend" type="prismatic">
    <origin xyz="1 0 0"/><parent link="upper"/><child link="slider"/><axis xyz="2 0 0"/>
    <limit lower="0" upper="0.5" effort="10" velocity="1"/>
  </joint>
  <joint name="mount" type="fixed">
    <origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/><parent link="slider"/><child link="tool"/>
  </joint>
</robot>"#;

#[test]
fn generic_urdf_with_continuous_prismatic_and_fixed_joints() {
    let model = RobotModel::from_urdf_str(PLANAR).unwrap();
    assert_eq!(model.dof(), 2);
    assert!(model.joint("shoulder").unwrap().limits.upper.is_infinite());
    let angle: f64 = 0.4;
    let q = [angle, 0.25];
    let tool = model.frame_pose(&q, "tool").unwrap();
    // Rotation about -y by `angle` lifts +x towards +z and tilts +z towards -x.
    let reach = 1.25;
    let expected = Vector3::new(
        reach * angle.cos() - 0.1 * angle.sin(),
        0.0,
        reach * angle.sin() + 0.1 * angle.cos(),
    );
    assert!((tool.translation.vector - expected).norm() < 1e-12);
    let torques = model.gravity_torques(&q).unwrap();
    let shoulder = STANDARD_GRAVITY * (2.0 * 0.5 + 1.0 * reach) * angle.cos();
    assert!((torques[0] - shoulder).abs() < 1e-12);
    assert!((torques[1] - STANDARD_GRAVITY * angle.sin()).abs() < 1e-12);
}

fn urdf_error(text: &str) -> String {
    match RobotModel::from_urdf_str(text) {
        Err(RobotError::Urdf { reason }) => reason,
        other => panic!("expected a URDF error, got {other:?}"),
    }
}

#[test]
fn malformed_urdf_is_an_error() {
    assert!(urdf_error("<robot name=\"x\"><link name=\"a\">").contains("parse"));
}

#[test]
fn urdf_joint_to_a_missing_link_names_both() {
    let reason = urdf_error(
        r#"<robot name="x"><link name="a"/><joint name="j" type="fixed">
        <parent link="a"/><child link="b"/></joint></robot>"#,
    );
    assert!(
        reason.contains("joint j") && reason.contains("`b`"),
        "{reason}"
    );
}

#[test]
fn urdf_with_two_roots_is_an_error() {
    let reason = urdf_error(r#"<robot name="x"><link name="a"/><link name="b"/></robot>"#);
    assert!(reason.contains("more than one root"), "{reason}");
}

#[test]
fn urdf_cycle_is_an_error() {
    let reason = urdf_error(
        r#"<robot name="x"><link name="r"/><link name="a"/><link name="b"/>
        <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
        <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>"#,
    );
    assert!(reason.contains("cycle"), "{reason}");
}

#[test]
fn urdf_nan_origin_is_an_error_naming_the_joint() {
    let reason = urdf_error(
        r#"<robot name="x"><link name="a"/><link name="b"/>
        <joint name="j" type="fixed"><origin xyz="0 nan 0"/><parent link="a"/><child link="b"/></joint></robot>"#,
    );
    assert!(reason.contains("joint j origin"), "{reason}");
}

#[test]
fn urdf_floating_joint_is_unsupported() {
    let reason = urdf_error(
        r#"<robot name="x"><link name="a"/><link name="b"/>
        <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>"#,
    );
    assert!(reason.contains("joint free"), "{reason}");
}

#[test]
fn urdf_zero_axis_is_an_error() {
    let reason = urdf_error(
        r#"<robot name="x"><link name="a"/><link name="b"/>
        <joint name="j" type="continuous"><axis xyz="0 0 0"/><parent link="a"/><child link="b"/></joint></robot>"#,
    );
    assert!(reason.contains("zero axis"), "{reason}");
}

#[test]
fn missing_urdf_file_is_an_error_not_a_panic() {
    assert!(matches!(
        RobotModel::from_urdf_file("no/such/robot.urdf"),
        Err(RobotError::Urdf { .. })
    ));
}
