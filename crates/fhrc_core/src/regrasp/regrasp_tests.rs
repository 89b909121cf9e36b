//! PlanRegrasp on the real Baxter model over the flat table: every returned regrasp is cut at its
//! gripper events and each stretch re-validated by the independent checker (collision-free, within
//! the limits, the grasps held unchanged, the object stable under gravity at every waypoint).

use std::time::Instant;

use nalgebra::Isometry3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::*;
use crate::experiments::{GraspSamplingSettings, sample_edge_grasp};
use crate::robot::collision::{AllowedCollisions, Environment, EnvironmentBox, Placement};
use crate::robot::{ARM_DOF, Arm, RobotModel};
use crate::stability::{CheckOptions, GripLimits, Side};

/// A board one gripper cannot hold level by its short edge (see the heavy-board test); at 0.5 kg
/// (the default board) Baxter cannot turn the board far enough with both grippers on it.
const HEAVY: f64 = 0.2;

const ALLOWED: &str = include_str!("../../../../config/robot/baxter_allowed_collisions.yaml");
const FLAT_TABLE: &str = include_str!("../../../../config/environments/flat_table.yaml");

fn joint_names() -> Vec<String> {
    let suffixes = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];
    Arm::BOTH
        .iter()
        .flat_map(|arm| suffixes.map(|s| format!("{}_{s}", arm.name())))
        .collect()
}

/// The chapter-5 board of `mass` kg held over the flat table.
fn scene(mass: f64) -> RegraspScene {
    let mut object = GraspSamplingSettings::default().board.object();
    object.mass = mass;
    let model = RobotModel::baxter().unwrap();
    let allowed = AllowedCollisions::from_yaml_str(ALLOWED).unwrap();
    let environment = Environment::from_yaml_str(FLAT_TABLE).unwrap();
    RegraspScene::new(
        &model,
        &allowed,
        &environment,
        GravityHold::thesis(object),
        0.01,
    )
    .unwrap()
}

fn board_pose() -> Isometry3<f64> {
    GraspSamplingSettings::default().object_pose()
}

/// A random edge grasp of `side`'s gripper at the board pose solved by IK from `seed`.
fn grasp_arm(
    scene: &RegraspScene,
    side: Side,
    rng: &mut ChaCha8Rng,
) -> Option<(Isometry3<f64>, [f64; ARM_DOF])> {
    let settings = GraspSamplingSettings::default();
    let grasp = sample_edge_grasp(&settings.board, &settings.edge, rng).ok()?;
    let solver = match side {
        Side::Left => scene.ik().left(),
        Side::Right => scene.ik().right(),
    };
    let seed = solver.random_configuration(rng);
    let q = solver
        .solve(&(board_pose() * grasp.pose), Some(&seed), rng)
        .ok()?;
    Some((grasp.pose, q.q))
}

/// A valid bimanual state at the board pose; `keep` fixes one arm (its grasp and joints).
fn bimanual_state(
    scene: &RegraspScene,
    keep: Option<(Side, &RegraspState)>,
    rng: &mut ChaCha8Rng,
) -> RegraspState {
    for _ in 0..5000 {
        let mut arm = |side: Side| match keep {
            Some((kept, state)) if kept == side => state
                .grasp(side)
                .map(|g| (g, state.arm(regrasp_scene_arm(side)))),
            _ => grasp_arm(scene, side, rng),
        };
        let (Some(left), Some(right)) = (arm(Side::Left), arm(Side::Right)) else {
            continue;
        };
        let state = RegraspState {
            object_pose: board_pose(),
            joints: concat(&left.1, &right.1),
            left: Some(left.0),
            right: Some(right.0),
        };
        let apart = (left.0.translation.vector - right.0.translation.vector).norm() >= 0.15;
        let baxter = scene.baxter_scene(&state.joints).unwrap();
        if apart && scene.state_is_valid(&baxter, &state) {
            return state;
        }
    }
    panic!("no valid bimanual state");
}

fn regrasp_scene_arm(side: Side) -> Arm {
    match side {
        Side::Left => Arm::Left,
        Side::Right => Arm::Right,
    }
}

/// Every stretch between gripper events passes the independent checker with the grasps held.
fn validate_plan(
    scene: &RegraspScene,
    start: &RegraspState,
    goal: &RegraspState,
    plan: &RegraspPlan,
) {
    let last = plan.trajectory.points.last().unwrap().positions;
    assert!(
        last.iter()
            .zip(goal.joints)
            .all(|(a, b)| (a - b).abs() < 1e-9),
        "the regrasp does not end at the goal"
    );
    assert_eq!(plan.trajectory.points[0].positions, start.joints);
    let phases = plan.phases(start);
    assert_eq!(phases.len(), plan.events.len() + 1);
    for (i, phase) in phases.iter().enumerate() {
        let grasps: Vec<_> = [(Side::Left, phase.left), (Side::Right, phase.right)]
            .into_iter()
            .filter_map(|(side, g)| g.map(|g| (side, g)))
            .collect();
        assert!(!grasps.is_empty(), "phase {i} holds nothing");
        let spec = TrajectorySpec {
            checker: scene.checker(),
            joint_names: joint_names(),
            rest: scene.model_configuration(&[0.0; 2 * ARM_DOF]),
            held: Some(HeldObjectCheck {
                grasps,
                stability: Some((
                    scene.object().clone(),
                    GripLimits::thesis(),
                    CheckOptions::default(),
                )),
            }),
            settings: ValidationSettings::default(),
        };
        if let Err(e) = validate_trajectory(&phase.trajectory, &spec) {
            panic!("phase {i} of {}: {e}", phases.len());
        }
    }
}

fn settings() -> RegraspSettings {
    RegraspSettings {
        time_budget: 8.0,
        ..RegraspSettings::default()
    }
}

#[test]
fn a_light_board_is_regrasped_in_place_with_both_grippers_moving() {
    let scene = scene(0.05);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let start = bimanual_state(&scene, None, &mut rng);
    let goal = bimanual_state(&scene, None, &mut rng);
    let plan = plan_regrasp(&scene, &start, &goal, &settings(), &mut rng).unwrap();
    assert_eq!(
        plan.grasps.len(),
        5,
        "two regrasps through one gripper each"
    );
    let actions: Vec<_> = plan.events.iter().map(|e| e.action).collect();
    use GripperAction::{Close, Open};
    assert_eq!(actions, [Open, Close, Open, Close]);
    for w in &plan.waypoints {
        assert!(
            same_placement(&w.object_pose, &start.object_pose),
            "the light board moved"
        );
    }
    validate_plan(&scene, &start, &goal, &plan);
}

#[test]
fn a_heavy_board_is_moved_where_one_gripper_holds_it_before_the_other_lets_go() {
    // One gripper cannot hold a level 0.2 kg board by its short edge (0.2 x 9.81 x 0.3 = 0.59 N m
    // about the grasp, beyond the 0.5 N m limit): it must be turned first (thesis Fig. 5.11).
    let scene = scene(HEAVY);
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let (mut planned, mut failures) = (0, Vec::new());
    for _ in 0..6 {
        let start = bimanual_state(&scene, None, &mut rng);
        let goal = bimanual_state(&scene, Some((Side::Left, &start)), &mut rng);
        let baxter = scene.baxter_scene(&start.joints).unwrap();
        if scene.holds(&baxter, &start, &[Side::Left]) {
            continue;
        }
        match plan_regrasp(&scene, &start, &goal, &settings(), &mut rng) {
            Ok(plan) => {
                assert_eq!(plan.events.len(), 2);
                let release = &plan.waypoints[0];
                assert!(!same_placement(&release.object_pose, &start.object_pose));
                validate_plan(&scene, &start, &goal, &plan);
                planned += 1;
            }
            Err(e) => failures.push(e.to_string()),
        }
        if planned > 0 {
            break;
        }
    }
    assert!(planned > 0, "failures: {failures:?}");
}

#[test]
fn a_colliding_start_is_refused() {
    let clear = scene(0.05);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let start = bimanual_state(&clear, None, &mut rng);
    let goal = bimanual_state(&clear, None, &mut rng);
    // A post through the board where both states hold it.
    let mut environment = Environment::from_yaml_str(FLAT_TABLE).unwrap();
    let centre = board_pose().translation.vector;
    environment.boxes.push(EnvironmentBox {
        name: "post".into(),
        pose: Placement {
            translation: [centre.x, centre.y, centre.z],
            ..Placement::default()
        },
        size: nalgebra::Vector3::new(0.05, 0.05, 0.5),
        surfaces: Vec::new(),
    });
    let model = RobotModel::baxter().unwrap();
    let allowed = AllowedCollisions::from_yaml_str(ALLOWED).unwrap();
    let hold = GravityHold::thesis(clear.object().clone());
    let blocked = RegraspScene::new(&model, &allowed, &environment, hold, 0.01).unwrap();
    let planned = plan_regrasp(&blocked, &start, &goal, &settings(), &mut rng);
    assert_eq!(planned, Err(RegraspError::StartInvalid));
}

#[test]
fn grippers_away_from_their_grasps_are_refused() {
    let scene = scene(0.05);
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let start = bimanual_state(&scene, None, &mut rng);
    let mut goal = bimanual_state(&scene, None, &mut rng);
    goal.joints[3] += 0.2;
    let planned = plan_regrasp(&scene, &start, &goal, &settings(), &mut rng);
    assert!(
        matches!(planned, Err(RegraspError::StartMismatch { .. })),
        "{planned:?}"
    );
}

#[test]
fn a_state_holding_nothing_is_bad_input() {
    let scene = scene(0.05);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let start = bimanual_state(&scene, None, &mut rng);
    let mut goal = start;
    goal.left = None;
    goal.right = None;
    let planned = plan_regrasp(&scene, &start, &goal, &settings(), &mut rng);
    assert!(
        matches!(planned, Err(RegraspError::BadInput { .. })),
        "{planned:?}"
    );
}

#[test]
fn the_same_configuration_needs_no_motion() {
    let scene = scene(0.05);
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    let start = bimanual_state(&scene, None, &mut rng);
    let plan = plan_regrasp(&scene, &start, &start, &settings(), &mut rng).unwrap();
    assert_eq!(plan.trajectory.points.len(), 1);
    assert!(plan.events.is_empty());
}

#[test]
fn a_tiny_time_budget_ends_in_a_timeout_not_a_hang() {
    let scene = scene(0.5);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let start = bimanual_state(&scene, None, &mut rng);
    let goal = bimanual_state(&scene, None, &mut rng);
    let settings = RegraspSettings {
        time_budget: 0.05,
        ..RegraspSettings::default()
    };
    let started = Instant::now();
    let planned = plan_regrasp(&scene, &start, &goal, &settings, &mut rng);
    assert!(started.elapsed().as_secs_f64() < 2.0);
    assert!(
        matches!(
            planned,
            Err(RegraspError::Timeout { .. } | RegraspError::NoRegrasp { .. })
        ),
        "{planned:?}"
    );
}

/// Success rates and times over random queries, light and heavy (table 5.2's SampInt and
/// Connect columns for one regrasp): `cargo test --release -p fhrc_core regrasp_statistics --
/// --ignored --nocapture`.
#[test]
#[ignore]
fn regrasp_statistics() {
    for (name, mass, one_side) in [
        ("light", 0.05, false),
        ("light", 0.05, true),
        ("heavy", HEAVY, true),
    ] {
        let scene = scene(mass);
        let (mut ok, mut total, mut times) = (0, 0, Vec::new());
        let mut errors = std::collections::BTreeMap::<String, usize>::new();
        for query in 0..20 {
            // Each query (and its planning) draws from its own seed, so a change to the planner
            // leaves the later queries as they are.
            let mut rng = ChaCha8Rng::seed_from_u64(100 + query);
            let start = bimanual_state(&scene, None, &mut rng);
            let keep = one_side.then_some((Side::Left, &start));
            let goal = bimanual_state(&scene, keep, &mut rng);
            total += 1;
            match plan_regrasp(&scene, &start, &goal, &settings(), &mut rng) {
                Ok(plan) => {
                    validate_plan(&scene, &start, &goal, &plan);
                    ok += 1;
                    times.push(plan.times);
                }
                Err(e) => {
                    let key: String = e.to_string().chars().take(60).collect();
                    *errors.entry(key).or_default() += 1;
                }
            }
        }
        let mean = |f: fn(&RegraspTimes) -> f64| {
            times.iter().map(f).sum::<f64>() / times.len().max(1) as f64
        };
        println!(
            "{name} (mass {mass}, {}): {ok}/{total} planned; mean total {:.3} s, graph {:.4} s, sampling {:.3} s, motion {:.3} s; failures {errors:?}",
            if one_side {
                "one gripper moves"
            } else {
                "both move"
            },
            mean(|t| t.total),
            mean(|t| t.graph),
            mean(|t| t.sampling),
            mean(|t| t.motion)
        );
    }
}

/// The bimanual grasp of a state holding the object with both grippers.
fn grasp_of(state: &RegraspState) -> crate::robot::BimanualGrasp {
    crate::robot::BimanualGrasp {
        left: state.left.unwrap(),
        right: state.right.unwrap(),
    }
}

/// SampleIntersection draws its poses and IK seeds in order and solves each round in parallel:
/// one thread and three find the same intersections of a light board's manifolds.
#[test]
fn sample_intersection_does_not_depend_on_the_number_of_threads() {
    let scene = scene(0.05);
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let near = bimanual_state(&scene, None, &mut rng);
    let grasp = grasp_of(&near);
    let settings = IntersectionSettings {
        samples: 5,
        max_draws: 200,
        ..IntersectionSettings::default()
    };
    let found_on = |threads| {
        crate::test_support::on_threads(threads, || {
            let mut rng = ChaCha8Rng::seed_from_u64(4);
            sample_intersection(&scene, &grasp, Side::Left, &near, &settings, None, &mut rng).0
        })
    };
    let one = found_on(1);
    assert!(
        one.len() > 1,
        "a light board has intersections around its pose"
    );
    let three = found_on(3);
    assert_eq!(one.len(), three.len());
    for (a, b) in one.iter().zip(&three) {
        assert_eq!(a.object_pose, b.object_pose);
        assert_eq!(a.joints, b.joints);
    }
}

/// SampleIntersection accounts for every pose it tried: each is an intersection, out of the
/// grippers' reach, in collision or out of limits, or not held by the kept gripper alone (a heavy
/// board whose kept gripper cannot hold it where it is: that first pose is not held).
#[test]
fn sample_intersection_accounts_for_every_pose_it_tried() {
    let scene = scene(HEAVY);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let near = loop {
        let near = bimanual_state(&scene, None, &mut rng);
        let baxter = scene.baxter_scene(&near.joints).unwrap();
        if !scene.holds(&baxter, &near, &[Side::Left]) {
            break near;
        }
    };
    let grasp = grasp_of(&near);
    let settings = IntersectionSettings {
        samples: 1000,
        max_draws: 200,
        ..IntersectionSettings::default()
    };
    let (found, tally) =
        sample_intersection(&scene, &grasp, Side::Left, &near, &settings, None, &mut rng);
    assert_eq!(tally.drawn, 201, "{tally}");
    let missed = tally.unreachable + tally.colliding + tally.not_held;
    assert_eq!(found.len() + missed, tally.drawn, "{tally}");
    assert!(tally.not_held >= 1, "{tally}");
    let shown = tally.to_string();
    assert!(shown.starts_with("201 object poses tried: "), "{shown}");
}
