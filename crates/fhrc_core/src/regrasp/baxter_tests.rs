//! MotionPlan on the real Baxter model, each plan re-validated by the independent checker.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::*;
use crate::experiments::{GraspSampler, GraspSamplingSettings, sample_grasp_configuration};
use crate::robot::collision::{
    AllowedCollisions, CollisionChecker, Environment, EnvironmentBox, HeldObject, Placement,
};
use crate::robot::{ARM_DOF, Arm, BimanualGrasp, BimanualIk, IkSettings, RobotModel};
use crate::stability::{CheckOptions, GripLimits};

const ALLOWED: &str = include_str!("../../../../config/robot/baxter_allowed_collisions.yaml");
const FLAT_TABLE: &str = include_str!("../../../../config/environments/flat_table.yaml");
/// Baxter's neutral arm pose (`baxter_interface` `move_to_neutral`), either arm.
const NEUTRAL: [f64; ARM_DOF] = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];

fn joint_names(arms: &[Arm]) -> Vec<String> {
    let suffixes = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];
    arms.iter()
        .flat_map(|arm| suffixes.map(|s| format!("{}_{s}", arm.name())))
        .collect()
}

/// The flat table with a 0.5 m post standing on it where Baxter's left gripper is in the neutral
/// pose.
fn table_with_post() -> Environment {
    let mut environment = Environment::from_yaml_str(FLAT_TABLE).unwrap();
    environment.boxes.push(EnvironmentBox {
        name: "post".into(),
        pose: Placement {
            translation: [0.65, 0.84, 0.05],
            ..Placement::default()
        },
        size: Vector3::new(0.1, 0.1, 0.5),
        surfaces: Vec::new(),
    });
    environment
}

/// The planner's margin around the environment's boxes, m.
const PADDING: f64 = 0.01;

fn checker(environment: &Environment) -> CollisionChecker {
    let (model, allowed) = (
        RobotModel::baxter().unwrap(),
        AllowedCollisions::from_yaml_str(ALLOWED).unwrap(),
    );
    CollisionChecker::new(&model, &allowed, environment).unwrap()
}

/// A scene in `environment` holding `object`, if any, searched with the boxes padded by
/// [`PADDING`].
fn padded_scene(environment: &Environment, object: Option<&HeldObject>) -> BaxterScene {
    let holding = |checker: CollisionChecker| match object {
        Some(object) => checker.with_object(object).unwrap(),
        None => checker,
    };
    let padded = holding(checker(&padded_environment(environment, PADDING)));
    scene(holding(checker(environment))).with_search_checker(padded)
}

/// A scene with both arms at neutral.
fn scene(checker: CollisionChecker) -> BaxterScene {
    let mut q = checker.model().zero_configuration();
    let model = checker.model().clone();
    for arm in Arm::BOTH {
        let chain = arm.chain(&model).unwrap();
        chain
            .chain()
            .write_into_model_configuration(&NEUTRAL, &mut q)
            .unwrap();
    }
    BaxterScene::new(checker, q).unwrap()
}

/// The left arm in the neutral pose turned by `s0` about the shoulder.
fn left_arm_turned(s0: f64) -> [f64; ARM_DOF] {
    let mut q = NEUTRAL;
    q[0] = s0;
    q
}

fn fast_settings() -> MotionSettings {
    MotionSettings {
        rrt: RrtSettings {
            time_budget: 20.0,
            ..RrtSettings::default()
        },
        shortcut: ShortcutSettings { attempts: 60 },
        ..MotionSettings::default()
    }
}

/// The check of a left-arm trajectory planned in `scene`, against its exact (unpadded) checker.
fn left_arm_spec(scene: &BaxterScene) -> TrajectorySpec<'_> {
    TrajectorySpec {
        checker: scene.checker(),
        joint_names: joint_names(&[Arm::Left]),
        rest: scene.model_configuration(&[]),
        held: None,
        settings: ValidationSettings::default(),
    }
}

/// A left-arm motion planned with padded obstacles.
struct LeftArmPlan {
    scene: BaxterScene,
    motion: PlannedMotion<ARM_DOF>,
}

fn plan_left_arm_around_the_post() -> LeftArmPlan {
    let scene = padded_scene(&table_with_post(), None);
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let (start, goal) = (left_arm_turned(0.4), left_arm_turned(-0.4));
    let valid = |q: &[f64; ARM_DOF]| scene.arm_is_valid(Arm::Left, q, &ObjectPlacement::None, None);
    assert!(valid(&start) && valid(&goal));
    assert!(
        !motion_is_valid(&start, &goal, 0.02, &mut { valid }),
        "the post must block the straight motion"
    );
    let motion = ArmMotion {
        arm: Arm::Left,
        start,
        goal,
        placement: ObjectPlacement::None,
        hold: None,
    };
    let planned = plan_arm_motion(&scene, &motion, &fast_settings(), &mut rng).unwrap();
    LeftArmPlan {
        scene,
        motion: planned,
    }
}

#[test]
fn left_arm_plans_around_a_post_on_the_flat_table_and_the_checker_accepts_it() {
    let LeftArmPlan { scene, motion } = plan_left_arm_around_the_post();
    assert!(motion.iterations > 0);
    let trajectory = &motion.trajectory;
    assert_eq!(trajectory.points[0].positions, motion.path[0]);
    assert_eq!(
        trajectory.points.last().unwrap().positions,
        *motion.path.last().unwrap()
    );
    let checked = validate_trajectory(trajectory, &left_arm_spec(&scene)).unwrap();
    assert!(checked >= trajectory.points.len());
}

#[test]
fn checker_rejects_a_faster_a_colliding_and_a_jumping_trajectory() {
    let LeftArmPlan { scene, motion } = plan_left_arm_around_the_post();
    let spec = left_arm_spec(&scene);
    let mut fast = motion.trajectory.clone();
    for p in &mut fast.points {
        p.time_from_start *= 0.5;
        p.velocities = p.velocities.map(|v| 2.0 * v);
        p.accelerations = p.accelerations.map(|a| 4.0 * a);
    }
    assert!(matches!(
        validate_trajectory(&fast, &spec),
        Err(TrajectoryViolation::VelocityLimit { .. }
            | TrajectoryViolation::AccelerationLimit { .. })
    ));
    // The straight motion, timed: it runs through the post.
    let straight = [motion.path[0], *motion.path.last().unwrap()];
    let timed = time_parameterise(
        &straight,
        &scene.velocity_limits(Arm::Left),
        &TimingSettings::default(),
    );
    assert!(matches!(
        validate_trajectory(&timed.unwrap(), &spec),
        Err(TrajectoryViolation::Collision { .. })
    ));
    let mut jump = motion.trajectory.clone();
    let middle = jump.points.len() / 2;
    jump.points[middle].positions[0] += 0.05;
    assert!(matches!(
        validate_trajectory(&jump, &spec),
        Err(TrajectoryViolation::Inconsistent { .. })
    ));
}

#[test]
fn start_inside_the_post_is_refused() {
    let scene = scene(checker(&table_with_post()));
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    // Neutral, the gripper in the post.
    let (start, goal) = (NEUTRAL, left_arm_turned(0.4));
    let motion = ArmMotion {
        arm: Arm::Left,
        start,
        goal,
        placement: ObjectPlacement::None,
        hold: None,
    };
    let planned = plan_arm_motion(&scene, &motion, &fast_settings(), &mut rng);
    assert_eq!(planned, Err(RegraspError::StartInvalid));
}

/// The board held by both grippers over the flat table, its scene and gravity check.
struct HeldBoard {
    scene: BaxterScene,
    hold: GravityHold,
    ik: BimanualIk<ARM_DOF>,
    sampler: GraspSampler,
}

fn held_board() -> HeldBoard {
    let board = GraspSamplingSettings::default().board.object();
    let touching = ["left_gripper_base", "right_gripper_base"];
    let held = HeldObject::new("board", board.shape.clone(), touching);
    let scene = padded_scene(
        &Environment::from_yaml_str(FLAT_TABLE).unwrap(),
        Some(&held),
    );
    let ik = BimanualIk::baxter(scene.model(), IkSettings::default()).unwrap();
    HeldBoard {
        scene,
        hold: GravityHold::thesis(board),
        ik,
        sampler: GraspSampler::baxter(GraspSamplingSettings::default()).unwrap(),
    }
}

/// A stable, collision-free bimanual grasp of the default board at chapter 5's task pose.
fn stable_bimanual_sample(
    board: &HeldBoard,
    rng: &mut ChaCha8Rng,
) -> (BimanualGrasp, Isometry3<f64>, BimanualConfiguration) {
    let scene = &board.scene;
    for _ in 0..2000 {
        let Some(sample) = sample_grasp_configuration(&board.sampler, rng).unwrap() else {
            continue;
        };
        let [left, right] = [&sample.arms[0], &sample.arms[1]];
        let q = concat(&left.joints, &right.joints);
        let pose = sample.configuration.object_pose;
        let arms = [
            (scene.chain(Arm::Left), left.side, &left.joints),
            (scene.chain(Arm::Right), right.side, &right.joints),
        ];
        if scene.bimanual_is_valid(&q, Some(&pose)) && board.hold.arms_hold(&pose, &arms).unwrap() {
            let grasp = BimanualGrasp {
                left: left.grasp.pose,
                right: right.grasp.pose,
            };
            return (grasp, pose, q);
        }
    }
    panic!("no stable collision-free bimanual sample");
}

fn board_spec<'a>(board: &'a HeldBoard, grasp: &BimanualGrasp) -> TrajectorySpec<'a> {
    let stability = (
        board.hold.object().clone(),
        GripLimits::thesis(),
        CheckOptions::default(),
    );
    TrajectorySpec {
        checker: board.scene.checker(),
        joint_names: joint_names(&Arm::BOTH),
        rest: board.scene.model_configuration(&[]),
        held: Some(HeldObjectCheck {
            grasps: vec![
                (side_of(Arm::Left), grasp.left),
                (side_of(Arm::Right), grasp.right),
            ],
            stability: Some(stability),
        }),
        settings: ValidationSettings::default(),
    }
}

#[test]
fn board_held_by_both_grippers_is_lifted_and_turned_stably() {
    let board = held_board();
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    let (mut planned, mut failures) = (0, Vec::new());
    for _ in 0..8 {
        let (grasp, start_pose, start) = stable_bimanual_sample(&board, &mut rng);
        let turn = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.1);
        let goal_pose = Isometry3::from_parts(
            Translation3::new(0.0, 0.0, 0.06) * start_pose.translation,
            turn * start_pose.rotation,
        );
        let motion = ObjectMotion {
            grasp,
            start_pose,
            goal_pose,
            goal_joints: GoalJoints::Any,
        };
        let settings = MotionSettings::default();
        let hold = Some(&board.hold);
        let result = plan_object_motion(
            &board.scene,
            &board.ik,
            &motion,
            &start,
            hold,
            &settings,
            &mut rng,
        );
        let Ok(motion) = result else {
            failures.push(result.unwrap_err());
            continue;
        };
        validate_trajectory(&motion.trajectory, &board_spec(&board, &grasp)).unwrap();
        let end = split(&motion.trajectory.points.last().unwrap().positions).0;
        let reached = board.scene.chain(Arm::Left).pose(&end).unwrap() * grasp.left.inverse();
        assert!((reached.translation.vector - goal_pose.translation.vector).norm() < 1e-3);
        planned += 1;
    }
    assert!(planned >= 2, "planned {planned}, failures {failures:?}");
}

#[test]
fn checker_rejects_a_moved_grasp() {
    let board = held_board();
    let mut rng = ChaCha8Rng::seed_from_u64(15);
    let (grasp, _, start) = stable_bimanual_sample(&board, &mut rng);
    let mut moved = start;
    moved[ARM_DOF + 3] += 0.1;
    let velocity = board.scene.bimanual_velocity_limits();
    let timed = time_parameterise(&[start, moved], &velocity, &TimingSettings::default()).unwrap();
    assert!(matches!(
        validate_trajectory(&timed, &board_spec(&board, &grasp)),
        Err(TrajectoryViolation::GraspMoved { .. })
    ));
}

#[test]
fn unreachable_object_goal_is_an_error_not_a_hang() {
    let board = held_board();
    let mut rng = ChaCha8Rng::seed_from_u64(14);
    let (grasp, start_pose, start) = stable_bimanual_sample(&board, &mut rng);
    let motion = ObjectMotion {
        grasp,
        start_pose,
        goal_pose: Translation3::new(2.0, 0.0, 0.0) * start_pose,
        goal_joints: GoalJoints::Any,
    };
    let settings = MotionSettings::default();
    let hold = Some(&board.hold);
    let planned = plan_object_motion(
        &board.scene,
        &board.ik,
        &motion,
        &start,
        hold,
        &settings,
        &mut rng,
    );
    assert!(matches!(
        planned,
        Err(RegraspError::Unreachable { .. }
            | RegraspError::JointJump { .. }
            | RegraspError::WaypointRejected { .. }
            | RegraspError::TrajectoryRejected { .. })
    ));
}

#[test]
fn carried_object_follows_the_gripper() {
    let board = held_board();
    let scene = &board.scene;
    // The board 0.35 m beyond the finger tips.
    let grasp = Isometry3::from_parts(
        Translation3::new(0.0, 0.0, -0.35),
        UnitQuaternion::identity(),
    );
    let mut rng = ChaCha8Rng::seed_from_u64(16);
    let mut verdicts = Vec::new();
    for _ in 0..40 {
        let q = scene.bounds(Arm::Left).sample(&mut rng);
        let object = scene.chain(Arm::Left).pose(&q).unwrap() * grasp.inverse();
        let carried = scene.arm_is_valid(Arm::Left, &q, &ObjectPlacement::Carried(grasp), None);
        let placed = scene.arm_is_valid(Arm::Left, &q, &ObjectPlacement::Static(object), None);
        assert_eq!(carried, placed);
        verdicts.push(carried);
    }
    assert!(verdicts.contains(&true) && verdicts.contains(&false));
}

#[test]
fn checker_rejects_bad_timing() {
    let LeftArmPlan { scene, motion } = plan_left_arm_around_the_post();
    let spec = left_arm_spec(&scene);
    let mut late = motion.trajectory.clone();
    late.points[0].time_from_start = 0.001;
    assert!(matches!(
        validate_trajectory(&late, &spec),
        Err(TrajectoryViolation::Timing { waypoint: 0, .. })
    ));
    let mut sparse = motion.trajectory.clone();
    sparse.points.remove(1);
    assert!(matches!(
        validate_trajectory(&sparse, &spec),
        Err(TrajectoryViolation::Timing { waypoint: 1, .. })
    ));
    let mut moving = motion.trajectory.clone();
    moving.points.last_mut().unwrap().velocities[0] = 0.1;
    assert!(matches!(
        validate_trajectory(&moving, &spec),
        Err(TrajectoryViolation::NotAtRest { .. })
    ));
}

#[test]
fn checker_rejects_a_board_left_to_one_gripper() {
    // Held at one short edge only, the 0.5 kg board's weight is about 1.5 N m about the gripper,
    // beyond the grip's 0.5 / 0.1 N m limits.
    let board = held_board();
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let (grasp, _, start) = stable_bimanual_sample(&board, &mut rng);
    let velocity = board.scene.bimanual_velocity_limits();
    let still = time_parameterise(&[start], &velocity, &TimingSettings::default()).unwrap();
    let mut spec = board_spec(&board, &grasp);
    validate_trajectory(&still, &spec).unwrap();
    if let Some(held) = &mut spec.held {
        held.grasps.truncate(1);
    }
    assert_eq!(
        validate_trajectory(&still, &spec),
        Err(TrajectoryViolation::Unstable { waypoint: 0 })
    );
}

#[test]
fn both_arms_plan_together_in_fourteen_joints() {
    let environment = table_with_post();
    let scene = padded_scene(&environment, None);
    let mut right_out = NEUTRAL;
    right_out[0] = 0.3;
    let start = concat(&left_arm_turned(0.4), &NEUTRAL);
    let goal = concat(&left_arm_turned(-0.4), &right_out);
    let mut rng = ChaCha8Rng::seed_from_u64(18);
    let planned =
        plan_bimanual_motion(&scene, &start, &goal, None, &fast_settings(), &mut rng).unwrap();
    assert!(planned.iterations > 0);
    let spec = TrajectorySpec {
        checker: scene.checker(),
        joint_names: joint_names(&Arm::BOTH),
        rest: scene.model_configuration(&[]),
        held: None,
        settings: ValidationSettings::default(),
    };
    validate_trajectory(&planned.trajectory, &spec).unwrap();
}

#[test]
fn left_gripper_leaves_a_light_board_held_by_the_right_one() {
    // Algorithm 1's regrasp step: the right gripper alone holds the board still, the left one
    // releases its grasp and moves away (thesis §5.2.3, a light board, Fig. 5.11).
    let mut board = held_board();
    let mut light = board.hold.object().clone();
    light.mass = 0.05;
    board.hold = GravityHold::thesis(light.clone());
    let mut rng = ChaCha8Rng::seed_from_u64(19);
    let (grasp, pose, q) = (0..50)
        .map(|_| stable_bimanual_sample(&board, &mut rng))
        .find(|(_, pose, q)| {
            let right = split(q).1;
            let arms = [(board.scene.chain(Arm::Right), side_of(Arm::Right), &right)];
            board.hold.arms_hold(pose, &arms).unwrap()
        })
        .expect("a bimanual sample whose right grasp alone holds the light board");
    let (left, right) = split(&q);
    let rest = board.scene.model_configuration(&[(Arm::Right, &right)]);
    let scene = BaxterScene::new(board.scene.checker().clone(), rest.clone())
        .unwrap()
        .with_search_checker(board.scene.search_checker().clone());
    let motion = ArmMotion {
        arm: Arm::Left,
        start: left,
        goal: NEUTRAL,
        placement: ObjectPlacement::Static(pose),
        hold: None,
    };
    let planned = plan_arm_motion(&scene, &motion, &fast_settings(), &mut rng).unwrap();
    let spec = TrajectorySpec {
        checker: scene.checker(),
        joint_names: joint_names(&[Arm::Left]),
        rest,
        held: Some(HeldObjectCheck {
            grasps: vec![(side_of(Arm::Right), grasp.right)],
            stability: Some((light, GripLimits::thesis(), CheckOptions::default())),
        }),
        settings: ValidationSettings::default(),
    };
    validate_trajectory(&planned.trajectory, &spec).unwrap();
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(6))]
    /// Every trajectory the planner returns passes the independent checker against the real
    /// (unpadded) obstacles.
    #[test]
    fn random_left_arm_queries_give_trajectories_the_checker_accepts(seed in 0u64..1_000_000) {
        let environment = table_with_post();
        let scene = padded_scene(&environment, None);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let valid = |q: &[f64; ARM_DOF]| {
            scene.arm_is_valid(Arm::Left, q, &ObjectPlacement::None, None)
        };
        let mut random_valid = || {
            std::iter::repeat_with(|| scene.bounds(Arm::Left).sample(&mut rng))
                .find(valid)
                .unwrap()
        };
        let motion = ArmMotion {
            arm: Arm::Left,
            start: random_valid(),
            goal: random_valid(),
            placement: ObjectPlacement::None,
            hold: None,
        };
        match plan_arm_motion(&scene, &motion, &fast_settings(), &mut rng) {
            Ok(planned) => {
                validate_trajectory(&planned.trajectory, &left_arm_spec(&scene)).unwrap();
            }
            Err(e) => proptest::prop_assert!(
                matches!(e, RegraspError::IterationsExhausted { .. } | RegraspError::TimeExhausted { .. }),
                "{e}"
            ),
        }
    }
}

/// IK solutions of the board at `pose` with `grasp`, valid and holding it, whose joints differ from
/// `near` by at least `min_change` in some joint (another IK branch).
fn other_branch(
    board: &HeldBoard,
    grasp: &BimanualGrasp,
    pose: &Isometry3<f64>,
    near: &BimanualConfiguration,
    min_change: f64,
    rng: &mut ChaCha8Rng,
) -> Option<BimanualConfiguration> {
    let (left_target, right_target) = grasp.gripper_targets(pose);
    let lefts = board.ik.left().solve_many(&left_target, 20, rng).ok()?;
    let rights = board.ik.right().solve_many(&right_target, 20, rng).ok()?;
    let mut candidates = lefts
        .iter()
        .flat_map(|l| rights.iter().map(move |r| concat(&l.q, &r.q)))
        .filter(|q| max_joint_step(q, near) >= min_change);
    candidates.find(|q| held_by_both(board, q, pose))
}

/// Whether `q` is collision-free with the board at `pose` and both grippers hold it there.
fn held_by_both(board: &HeldBoard, q: &BimanualConfiguration, pose: &Isometry3<f64>) -> bool {
    let scene = &board.scene;
    let (left, right) = split(q);
    let arms = [
        (scene.chain(Arm::Left), side_of(Arm::Left), &left),
        (scene.chain(Arm::Right), side_of(Arm::Right), &right),
    ];
    scene.bimanual_is_valid(q, Some(pose)) && board.hold.arms_hold(pose, &arms).unwrap()
}

#[test]
fn closed_chain_search_reaches_another_ik_branch_of_the_goal_pose() {
    let board = held_board();
    let scene = &board.scene;
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    // The default 50 ms wall-clock budget is for a regrasp's many searches; here the searches
    // are ended by their sample cap, so the test does not fail on a loaded machine (CI runs
    // tests in parallel on two cores, where 13 of 16 searches once ran out of their 50 ms).
    let defaults = ClosedChainSettings::default();
    let settings = ClosedChainSettings {
        search: ClosedChainSearchSettings {
            time_budget: 2.0,
            ..defaults.search
        },
        ..defaults
    };
    let (mut searched, mut failures) = (0, Vec::new());
    for _ in 0..16 {
        let (grasp, start_pose, start) = stable_bimanual_sample(&board, &mut rng);
        let goal_pose = Translation3::new(0.0, 0.0, 0.05) * start_pose;
        let Some(goal) = other_branch(&board, &grasp, &goal_pose, &start, 1.0, &mut rng) else {
            continue;
        };
        let check =
            |q: &BimanualConfiguration, pose: &Isometry3<f64>| held_by_both(&board, q, pose);
        let found = search_closed_chain(
            &board.ik,
            &grasp,
            &start,
            &goal,
            &settings.search,
            check,
            &mut rng,
        );
        let path = match found {
            Ok(path) => path,
            Err(e) => {
                failures.push(e);
                continue;
            }
        };
        assert_eq!((path[0], path[path.len() - 1]), (start, goal));
        for pair in path.windows(2) {
            assert!(max_joint_step(&pair[0], &pair[1]) <= 2.0 * settings.search.resolution + 1e-12);
        }
        for q in &path {
            let (left, right) = split(q);
            let pose = scene.chain(Arm::Left).pose(&left).unwrap() * grasp.left.inverse();
            let gap = scene
                .chain(Arm::Right)
                .pose(&right)
                .unwrap()
                .translation
                .vector
                - (pose * grasp.right).translation.vector;
            assert!(gap.norm() < 1e-4, "the chain opens by {} m", gap.norm());
            assert!(check(q, &pose));
        }
        searched += 1;
    }
    assert!(searched >= 4, "searched {searched}, failures {failures:?}");
}

#[test]
fn an_object_motion_that_must_end_at_another_ik_branch_is_searched_for_and_validates() {
    let board = held_board();
    let mut rng = ChaCha8Rng::seed_from_u64(22);
    // As in the test above: the closed-chain search ends at its sample cap, not at the default
    // 50 ms wall-clock budget, so a loaded machine does not change the outcome.
    let mut sample_capped = MotionSettings::default();
    sample_capped.closed_chain.search.time_budget = 2.0;
    let (mut planned, mut failures) = (0, Vec::new());
    for _ in 0..12 {
        let (grasp, start_pose, start) = stable_bimanual_sample(&board, &mut rng);
        let goal_pose = Translation3::new(0.0, 0.0, 0.05) * start_pose;
        let Some(goal) = other_branch(&board, &grasp, &goal_pose, &start, 1.0, &mut rng) else {
            continue;
        };
        let motion = ObjectMotion {
            grasp,
            start_pose,
            goal_pose,
            goal_joints: GoalJoints::Required(goal),
        };
        let plan = |settings: &MotionSettings, rng: &mut ChaCha8Rng| {
            let hold = Some(&board.hold);
            plan_object_motion(
                &board.scene,
                &board.ik,
                &motion,
                &start,
                hold,
                settings,
                rng,
            )
        };
        let mut straight_only = MotionSettings::default();
        straight_only.closed_chain.search.enabled = false;
        let straight = plan(&straight_only, &mut rng);
        assert!(
            matches!(
                straight,
                Err(RegraspError::OtherGoalJoints { .. }
                    | RegraspError::JointJump { .. }
                    | RegraspError::WaypointRejected { .. }
                    | RegraspError::Unreachable { .. })
            ),
            "the straight path reached another IK branch: {straight:?}"
        );
        match plan(&sample_capped, &mut rng) {
            Ok(motion) => {
                validate_trajectory(&motion.trajectory, &board_spec(&board, &grasp)).unwrap();
                let end = motion.trajectory.points.last().unwrap().positions;
                assert!(max_joint_step(&end, &goal) <= GOAL_JOINTS_TOLERANCE);
                planned += 1;
            }
            Err(e) => failures.push(e),
        }
    }
    assert!(planned >= 3, "planned {planned}, failures {failures:?}");
}

#[test]
fn closed_chain_search_settings_refuse_a_bias_beyond_one() {
    let settings = ClosedChainSearchSettings {
        goal_bias: 1.5,
        ..ClosedChainSearchSettings::default()
    };
    assert!(matches!(
        settings.validate(),
        Err(RegraspError::BadSetting { .. })
    ));
}
