//! Collision checking of the Baxter model (urdf/baxter.urdf) in the environments of
//! config/environments/, with the committed allowed-collision list and a held board.

use std::collections::HashMap;

use fhrc_core::robot::RobotModel;
use fhrc_core::robot::collision::{
    AllowedCollisions, AllowedReason, Body, CollidingPair, CollisionChecker, CollisionError,
    CollisionSettings, Environment, HeldObject, SamplingSettings, adjacent_link_pairs,
    sample_collision_statistics,
};
use fhrc_core::task::ObjectShape;
use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3};
use rand::{RngExt, SeedableRng};

const ALLOWED: &str = include_str!("../../../config/robot/baxter_allowed_collisions.yaml");
const FLAT_TABLE: &str = include_str!("../../../config/environments/flat_table.yaml");
const L_SHAPE: &str = include_str!("../../../config/environments/l_shape.yaml");
const T_SHAPE: &str = include_str!("../../../config/environments/t_shape.yaml");
const URDF: &str = include_str!("../../../urdf/baxter.urdf");

/// Baxter's neutral pose (baxter_interface `move_to_neutral`), per arm: s0 s1 e0 e1 w0 w1 w2.
const NEUTRAL: [f64; 7] = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];

/// A left-arm configuration with the left gripper pointing along -y (towards the right gripper),
/// fingers closing along z, in front of the robot above the table; the right arm mirrors it.
/// Found once with `IkSolver` for the left gripper at (0.70, 0.30, 0.05) m in `base`, z along -y,
/// y along +z, rounded to 1 mrad; `grasp_configuration_has_the_grippers_facing_each_other`
/// checks it.
const GRASP_LEFT: [f64; 7] = [-0.05, 0.292, -0.85, 0.451, -0.367, 1.854, -2.551];

fn baxter() -> RobotModel {
    RobotModel::from_urdf_str(URDF).expect("urdf/baxter.urdf loads")
}

fn allowed() -> AllowedCollisions {
    AllowedCollisions::from_yaml_str(ALLOWED).expect("the allowed-collision list parses")
}

fn environment(text: &str) -> Environment {
    Environment::from_yaml_str(text).expect("the environment file parses")
}

fn checker(text: &str) -> CollisionChecker {
    CollisionChecker::new(&baxter(), &allowed(), &environment(text)).expect("the checker builds")
}

/// A model configuration from per-arm joint values (s0 .. w2), everything else 0.
fn configuration(model: &RobotModel, left: [f64; 7], right: [f64; 7]) -> Vec<f64> {
    let joints = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];
    let mut values = HashMap::new();
    for (j, name) in joints.iter().enumerate() {
        values.insert(format!("left_{name}"), left[j]);
        values.insert(format!("right_{name}"), right[j]);
    }
    let names = model.movable_joint_names();
    names
        .map(|n| values.get(n).copied().unwrap_or(0.0))
        .collect()
}

/// The mirror image of a left-arm configuration for the right arm (Baxter's arms mirror about
/// the x-z plane: the twist joints change sign).
fn mirrored(left: [f64; 7]) -> [f64; 7] {
    let [s0, s1, e0, e1, w0, w1, w2] = left;
    [-s0, s1, -e0, e1, -w0, w1, -w2]
}

fn neutral(model: &RobotModel) -> Vec<f64> {
    configuration(model, NEUTRAL, mirrored(NEUTRAL))
}

fn grasp(model: &RobotModel) -> Vec<f64> {
    configuration(model, GRASP_LEFT, mirrored(GRASP_LEFT))
}

const BOARD_THICKNESS: f64 = 0.012;
const BOARD_WIDTH: f64 = 0.30;
/// How far each board edge reaches between the fingers, behind the `<side>_gripper` frame.
const GRASP_DEPTH: f64 = 0.03;

/// The board held by both grippers at `q`: spanning from gripper to gripper (each edge
/// `GRASP_DEPTH` inside the fingers), its thickness along the fingers' closing axis.
fn board_between_grippers(model: &RobotModel, q: &[f64]) -> (HeldObject, Isometry3<f64>) {
    let left = model.frame_pose(q, "left_gripper").unwrap();
    let right = model.frame_pose(q, "right_gripper").unwrap();
    let span = right.translation.vector - left.translation.vector;
    let x = span.normalize();
    let closing = left.rotation * Vector3::y();
    let z = (closing - x * x.dot(&closing)).normalize();
    let rotation = Rotation3::from_basis_unchecked(&[x, z.cross(&x), z]);
    let centre = left.translation.vector + span / 2.0;
    let pose = Isometry3::from_parts(
        Translation3::from(centre),
        UnitQuaternion::from_rotation_matrix(&rotation),
    );
    let size = Vector3::new(
        span.norm() + 2.0 * GRASP_DEPTH,
        BOARD_WIDTH,
        BOARD_THICKNESS,
    );
    let board = HeldObject::new(
        "board",
        ObjectShape::Box { size },
        ["left_gripper_base", "right_gripper_base"],
    );
    (board, pose)
}

fn link(name: &str) -> Body {
    Body::Link(name.to_owned())
}

fn involves(pair: &CollidingPair, body: &Body) -> bool {
    &pair.a == body || &pair.b == body
}

#[test]
fn grasp_configuration_has_the_grippers_facing_each_other() {
    let model = baxter();
    let q = grasp(&model);
    let left = model.frame_pose(&q, "left_gripper").unwrap();
    let right = model.frame_pose(&q, "right_gripper").unwrap();
    let towards = (right.translation.vector - left.translation.vector).normalize();
    assert!((left.rotation * Vector3::z()).dot(&towards) > 0.95);
    assert!((right.rotation * Vector3::z()).dot(&towards) < -0.95);
    assert!(
        (left.rotation * Vector3::y()).z.abs() > 0.95,
        "fingers close vertically"
    );
}

#[test]
fn neutral_configuration_is_collision_free_in_every_environment() {
    for text in [FLAT_TABLE, L_SHAPE, T_SHAPE] {
        let checker = checker(text);
        let q = neutral(checker.model());
        let pairs = checker.colliding_pairs(&q, None).unwrap();
        assert!(pairs.is_empty(), "{}: {pairs:?}", environment(text).name);
        assert!(checker.is_collision_free(&q, None).unwrap());
    }
}

#[test]
fn arm_driven_into_the_table_collides_and_names_the_pair() {
    let checker = checker(FLAT_TABLE);
    // The left arm lowered forward, elbow straight: the wrist ends in the table top.
    let down = [0.0, 0.7, 0.0, 0.0, 0.0, 0.6, 0.0];
    let q = configuration(checker.model(), down, mirrored(NEUTRAL));
    assert!(!checker.is_collision_free(&q, None).unwrap());
    let pairs = checker.colliding_pairs(&q, None).unwrap();
    let expected = CollidingPair {
        a: link("left_wrist"),
        b: Body::Environment("table".into()),
    };
    assert_eq!(pairs, vec![expected]);
}

#[test]
fn held_board_grasped_by_both_grippers_is_not_a_collision() {
    let model = baxter();
    let q = grasp(&model);
    let (board, pose) = board_between_grippers(&model, &q);
    let checker = checker(FLAT_TABLE).with_object(&board).unwrap();
    let pairs = checker.colliding_pairs(&q, Some(&pose)).unwrap();
    assert!(pairs.is_empty(), "{pairs:?}");
    assert!(checker.is_collision_free(&q, Some(&pose)).unwrap());
}

#[test]
fn board_touching_the_fingers_without_a_grasp_is_a_collision() {
    let model = baxter();
    let q = grasp(&model);
    let (mut board, pose) = board_between_grippers(&model, &q);
    board.touch_links.clear();
    let checker = checker(FLAT_TABLE).with_object(&board).unwrap();
    let pairs = checker.colliding_pairs(&q, Some(&pose)).unwrap();
    let object = Body::Object("board".into());
    assert!(pairs.iter().any(|p| involves(p, &object)), "{pairs:?}");
}

#[test]
fn board_pushed_into_the_torso_collides() {
    let model = baxter();
    let q = grasp(&model);
    let (board, grasped) = board_between_grippers(&model, &q);
    let pushed = Isometry3::from_parts(
        Translation3::new(0.1, 0.0, grasped.translation.z.max(0.25)),
        grasped.rotation,
    );
    let checker = checker(FLAT_TABLE).with_object(&board).unwrap();
    assert!(!checker.is_collision_free(&q, Some(&pushed)).unwrap());
    let pairs = checker.colliding_pairs(&q, Some(&pushed)).unwrap();
    let expected = CollidingPair {
        a: link("torso"),
        b: Body::Object("board".into()),
    };
    assert!(pairs.contains(&expected), "{pairs:?}");
}

#[test]
fn board_resting_on_the_table_is_contact_and_sunk_into_it_is_collision() {
    let model = baxter();
    let q = neutral(&model);
    let board = HeldObject::new(
        "board",
        ObjectShape::Box {
            size: Vector3::new(0.3, 0.3, BOARD_THICKNESS),
        },
        ["left_gripper_base"],
    );
    let checker = checker(FLAT_TABLE).with_object(&board).unwrap();
    let resting = Isometry3::translation(0.8, 0.0, -0.2 + BOARD_THICKNESS / 2.0);
    assert!(checker.is_collision_free(&q, Some(&resting)).unwrap());
    let sunk = Isometry3::translation(0.8, 0.0, -0.2 + BOARD_THICKNESS / 2.0 - 0.01);
    let pairs = checker.colliding_pairs(&q, Some(&sunk)).unwrap();
    let expected = CollidingPair {
        a: Body::Object("board".into()),
        b: Body::Environment("table".into()),
    };
    assert_eq!(pairs, vec![expected]);
}

#[test]
fn arms_swung_across_each_other_collide_with_each_other() {
    let checker = checker(FLAT_TABLE);
    let inward = [-0.9, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let q = configuration(checker.model(), inward, mirrored(inward));
    let pairs = checker.colliding_pairs(&q, None).unwrap();
    let left_right = |p: &CollidingPair| match (&p.a, &p.b) {
        (Body::Link(a), Body::Link(b)) => a.starts_with("left") != b.starts_with("left"),
        _ => false,
    };
    assert!(pairs.iter().any(left_right), "{pairs:?}");
}

#[test]
fn clearance_is_positive_when_free_and_shrinks_towards_the_table() {
    let checker = checker(FLAT_TABLE);
    let mut previous = f64::INFINITY;
    for step in 0..=5 {
        let s1 = 0.2 + 0.1 * step as f64;
        let left = [0.0, s1, 0.0, 0.0, 0.0, 0.6, 0.0];
        let q = configuration(checker.model(), left, mirrored(NEUTRAL));
        let clearance = checker.clearance(&q, None).unwrap();
        let table = clearance.robot_environment.clone().unwrap();
        let free = checker.is_collision_free(&q, None).unwrap();
        assert!(table.distance < previous, "step {step}: {table:?}");
        assert_eq!(
            free,
            clearance.robot_minimum().unwrap().distance > 0.0,
            "step {step}"
        );
        previous = table.distance;
    }
    assert!(previous < 0.0, "the last step is in the table");
}

#[test]
fn clearance_reports_the_closest_pair_of_each_category() {
    let model = baxter();
    let q = grasp(&model);
    let (board, pose) = board_between_grippers(&model, &q);
    let checker = checker(FLAT_TABLE).with_object(&board).unwrap();
    let clearance = checker.clearance(&q, Some(&pose)).unwrap();
    let environment = clearance.robot_environment.unwrap();
    assert!(environment.distance > 0.0 && environment.b == Body::Environment("table".into()));
    assert!(clearance.robot_object.unwrap().distance > 0.0);
    assert!(clearance.self_collision.unwrap().distance > 0.0);
    assert!(clearance.object_environment.unwrap().distance > 0.0);
}

#[test]
fn filtered_check_agrees_with_the_naive_check_on_random_configurations() {
    let model = baxter();
    let (board, pose) = board_between_grippers(&model, &grasp(&model));
    let checker = checker(T_SHAPE).with_object(&board).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let ranges: Vec<(f64, f64)> = model.limits().map(|l| l.sampling_range()).collect();
    let mut collisions = 0;
    for _ in 0..2000 {
        let q: Vec<f64> = ranges
            .iter()
            .map(|&(lo, hi)| rng.random_range(lo..=hi))
            .collect();
        let fast = checker.is_collision_free(&q, Some(&pose)).unwrap();
        assert_eq!(
            fast,
            checker.is_collision_free_naive(&q, Some(&pose)).unwrap()
        );
        let pairs = checker.colliding_pairs(&q, Some(&pose)).unwrap();
        assert_eq!(fast, pairs.is_empty(), "{pairs:?}");
        collisions += usize::from(!fast);
    }
    assert!(
        collisions > 100 && collisions < 1900,
        "{collisions} collisions: both verdicts seen"
    );
}

#[test]
fn clearance_is_positive_exactly_when_the_robot_is_collision_free() {
    let checker = checker(L_SHAPE);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let model = checker.model();
    let ranges: Vec<(f64, f64)> = model.limits().map(|l| l.sampling_range()).collect();
    for _ in 0..300 {
        let q: Vec<f64> = ranges
            .iter()
            .map(|&(lo, hi)| rng.random_range(lo..=hi))
            .collect();
        let clearance = checker.clearance(&q, None).unwrap();
        let minimum = clearance.robot_minimum().unwrap().distance;
        assert_eq!(
            checker.is_collision_free(&q, None).unwrap(),
            minimum > 0.0,
            "{clearance:?}"
        );
    }
}

#[test]
fn held_cylinder_and_convex_objects_collide_only_with_links_not_grasping_them() {
    let model = baxter();
    let q = neutral(&model);
    let gripper = model.frame_pose(&q, "left_gripper").unwrap();
    let cylinder = ObjectShape::Cylinder {
        radius: 0.02,
        height: 0.2,
    };
    let wedge = ObjectShape::Convex {
        vertices: [
            [0.0, -0.1, -0.03],
            [0.0, 0.1, -0.03],
            [0.04, 0.0, 0.03],
            [-0.04, 0.0, 0.03],
        ]
        .map(|[x, y, z]| nalgebra::Point3::new(x, y, z))
        .to_vec(),
    };
    for shape in [cylinder, wedge] {
        let grasped = HeldObject::new("part", shape.clone(), ["left_gripper_base"]);
        let free = checker(FLAT_TABLE).with_object(&grasped).unwrap();
        assert!(
            free.is_collision_free(&q, Some(&gripper)).unwrap(),
            "{shape:?}"
        );
        let loose = HeldObject::new("part", shape.clone(), Vec::<String>::new());
        let touching = checker(FLAT_TABLE).with_object(&loose).unwrap();
        let pairs = touching.colliding_pairs(&q, Some(&gripper)).unwrap();
        assert!(!pairs.is_empty(), "{shape:?}");
        assert!(
            pairs.iter().all(|p| p.b == Body::Object("part".into())),
            "{pairs:?}"
        );
    }
}

#[test]
fn negative_contact_tolerance_is_an_error() {
    let settings = CollisionSettings {
        contact_tolerance: -0.001,
        ..CollisionSettings::default()
    };
    let error = checker(FLAT_TABLE).with_settings(settings).unwrap_err();
    assert!(
        matches!(error, CollisionError::BadSetting { field, .. } if field == "contact_tolerance")
    );
}

#[test]
fn nan_joint_is_an_error_naming_the_joint() {
    let checker = checker(FLAT_TABLE);
    let mut q = neutral(checker.model());
    let index = checker
        .model()
        .movable_joint_names()
        .position(|n| n == "left_e1")
        .unwrap();
    q[index] = f64::NAN;
    let error = checker.is_collision_free(&q, None).unwrap_err();
    assert!(error.to_string().contains("left_e1"), "{error}");
}

#[test]
fn wrong_joint_count_is_an_error() {
    let checker = checker(FLAT_TABLE);
    assert!(matches!(
        checker.clearance(&[0.0; 3], None),
        Err(CollisionError::Robot(_))
    ));
}

#[test]
fn object_pose_without_a_held_object_is_an_error() {
    let checker = checker(FLAT_TABLE);
    let q = neutral(checker.model());
    let error = checker.is_collision_free(&q, Some(&Isometry3::identity()));
    assert_eq!(error, Err(CollisionError::NoHeldObject));
}

#[test]
fn nan_object_pose_is_an_error_naming_it() {
    let model = baxter();
    let (board, _) = board_between_grippers(&model, &grasp(&model));
    let checker = checker(FLAT_TABLE).with_object(&board).unwrap();
    let pose = Isometry3::translation(f64::NAN, 0.0, 0.0);
    let error = checker
        .colliding_pairs(&grasp(&model), Some(&pose))
        .unwrap_err();
    assert!(matches!(error, CollisionError::NonFinite { field, .. } if field == "object_pose.x"));
}

#[test]
fn unknown_touch_link_is_an_error_naming_it() {
    let board = HeldObject::new(
        "board",
        ObjectShape::Box {
            size: Vector3::new(0.3, 0.3, 0.01),
        },
        ["left_gripper_base", "left_claw"],
    );
    let error = checker(FLAT_TABLE).with_object(&board).unwrap_err();
    assert!(matches!(error, CollisionError::UnknownLink { field, link }
        if field == "object.touch_links[1]" && link == "left_claw"));
}

#[test]
fn mesh_collision_geometry_is_rejected_naming_the_link() {
    let urdf = r#"<robot name="r"><link name="a"><collision><geometry>
        <mesh filename="package://p/m.stl"/></geometry></collision></link></robot>"#;
    let model = RobotModel::from_urdf_str(urdf).unwrap();
    let error = CollisionChecker::new(&model, &empty_allowed(), &environment(FLAT_TABLE));
    assert!(matches!(error, Err(CollisionError::UnsupportedGeometry { link, .. }) if link == "a"));
}

fn empty_allowed() -> AllowedCollisions {
    AllowedCollisions {
        robot: "r".into(),
        sampling: SamplingSettings::default(),
        default_configurations: vec![],
        pairs: vec![],
    }
}

#[test]
fn every_environment_file_loads_with_its_named_surfaces() {
    let expected: [(&str, &[&str]); 3] = [
        (FLAT_TABLE, &["table_top"]),
        (
            L_SHAPE,
            &["table_top", "l_horizontal", "l_vertical", "l_upright_top"],
        ),
        (T_SHAPE, &["table_top", "t_top"]),
    ];
    for (text, names) in expected {
        let surfaces = environment(text).surfaces().unwrap();
        let found: Vec<&str> = surfaces.iter().map(|s| s.name.as_str()).collect();
        assert_eq!(found, names);
        let environment = environment(text);
        let round_trip = Environment::from_yaml_str(&environment.to_yaml_string()).unwrap();
        assert_eq!(round_trip, environment);
    }
}

#[test]
fn l_shape_vertical_surface_faces_the_robot() {
    let vertical = environment(L_SHAPE).surface("l_vertical").unwrap().unwrap();
    let normal = vertical.pose.rotation * Vector3::z();
    assert!((normal + Vector3::x()).norm() < 1e-12);
    assert!((vertical.pose.translation.x - 0.9).abs() < 1e-12);
}

#[test]
fn allowed_collision_file_round_trips() {
    let list = allowed();
    let text = list.to_yaml_string("");
    assert_eq!(AllowedCollisions::from_yaml_str(&text).unwrap(), list);
}

#[test]
fn allowed_collision_file_with_an_unknown_key_is_an_error() {
    let text = ALLOWED.replacen("\nrobot:", "\nrobott:", 1);
    assert!(matches!(
        AllowedCollisions::from_yaml_str(&text),
        Err(CollisionError::Parse { .. })
    ));
}

#[test]
fn allowed_collision_file_contains_every_adjacent_pair() {
    let model = baxter();
    let checker = checker(FLAT_TABLE);
    let names = checker.robot_shapes().link_names();
    let list = allowed();
    for (a, b) in adjacent_link_pairs(checker.robot_shapes()) {
        let reason = list.reason(&names[a], &names[b]);
        assert_eq!(
            reason,
            Some(AllowedReason::Adjacent),
            "{} {}",
            names[a],
            names[b]
        );
    }
    assert_eq!(list.robot, model.name());
}

#[test]
fn allowed_collision_file_agrees_with_a_fresh_small_sampling() {
    let model = baxter();
    let list = allowed();
    let settings = SamplingSettings {
        samples: 3000,
        seed: list.sampling.seed + 1,
        ..list.sampling
    };
    let fresh =
        sample_collision_statistics(&model, &settings, &list.default_configurations).unwrap();
    let adjacent = list.with_reason(AllowedReason::Adjacent).count();
    assert_eq!(fresh.adjacent.len(), adjacent);
    for count in &fresh.counts {
        let reason = list.reason(&count.a, &count.b);
        let fraction = fresh.fraction(count);
        match reason {
            // A pair seen colliding here would refute the file's "never".
            Some(AllowedReason::Never) => assert_eq!(count.collisions, 0, "{count:?}"),
            Some(AllowedReason::Always) => assert!(fraction > 0.9, "{count:?}"),
            Some(AllowedReason::Default) => assert!(count.collisions > 0, "{count:?}"),
            Some(AllowedReason::Adjacent) => panic!("{count:?} is adjacent"),
            None => assert!(fraction < 0.99, "{count:?} collides nearly always"),
        }
    }
}

#[test]
fn every_default_pair_collides_in_one_of_the_default_configurations() {
    let model = baxter();
    let list = allowed();
    let nothing = Environment {
        name: "none".into(),
        description: String::new(),
        boxes: vec![],
    };
    let unfiltered = CollisionChecker::new(&model, &empty_allowed(), &nothing).unwrap();
    let in_defaults: Vec<CollidingPair> = list
        .default_configurations
        .iter()
        .map(|c| c.configuration(model.movable_joint_names()).unwrap())
        .flat_map(|q| unfiltered.colliding_pairs(&q, None).unwrap())
        .collect();
    let defaults: Vec<(&str, &str)> = list.with_reason(AllowedReason::Default).collect();
    assert!(!defaults.is_empty());
    for (a, b) in defaults {
        let found = in_defaults
            .iter()
            .any(|p| (p.a == link(a) && p.b == link(b)) || (p.a == link(b) && p.b == link(a)));
        assert!(found, "{a} {b} collides in no default configuration");
    }
}

#[test]
fn default_configuration_with_an_unknown_joint_is_an_error() {
    let mut list = allowed();
    list.default_configurations[0]
        .joints
        .insert("left_knee".into(), 0.1);
    let error = list.default_configurations[0]
        .configuration(baxter().movable_joint_names())
        .unwrap_err();
    assert!(matches!(error, CollisionError::UnknownJoint { joint, .. } if joint == "left_knee"));
}
