//! System tests of regrasp_planner: `/fhrc/plan_regrasp` called from another process, the
//! returned trajectory cut at its gripper events and each stretch re-validated here by the
//! library's independent checker (collision-free, limits, grasps held, the board stable).
use std::time::Duration;

use fhrc_core::experiments::{GraspSampler, GraspSamplingSettings, sample_grasp_configuration};
use fhrc_core::regrasp::{
    GravityHold, GripperAction, GripperEvent, HeldObjectCheck, JointTrajectory, RegraspPlan,
    RegraspScene, RegraspState, RegraspTimes, TrajectoryPoint, TrajectorySpec, ValidationSettings,
    concat, validate_trajectory,
};
use fhrc_core::robot::RobotModel;
use fhrc_core::robot::collision::{AllowedCollisions, Environment};
use fhrc_core::stability::{CheckOptions, GripLimits, Side};
use fhrc_core::task::ObjectDescription;
use fhrc_msgs::msg::{Configuration, GripperEvent as EventMsg};
use fhrc_msgs::srv::{PlanRegraspRequest as Request, PlanRegraspResponse as Response};
use fhrc_ros::convert::{BaxterArms, object_to_msg, pose_to_msg};
use fhrc_ros::names;
use fhrc_ros::service::{CallOptions, call};
use fhrc_system_tests::service_process::ServiceProcess;
use fhrc_system_tests::{require_isolation, workspace_root};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const ENVIRONMENT: &str = "flat_table";

/// The chapter-5 board, light enough for one gripper to hold it anywhere.
fn light_board() -> ObjectDescription {
    let mut board = GraspSamplingSettings::default().board.object();
    board.mass = 0.05;
    board
}

fn scene(object: &ObjectDescription) -> RegraspScene {
    let model = RobotModel::baxter().unwrap();
    let read = |path: &str| std::fs::read_to_string(workspace_root().join(path)).unwrap();
    let allowed =
        AllowedCollisions::from_yaml_str(&read("config/robot/baxter_allowed_collisions.yaml"))
            .unwrap();
    let environment =
        Environment::from_yaml_str(&read(&format!("config/environments/{ENVIRONMENT}.yaml")))
            .unwrap();
    RegraspScene::new(
        &model,
        &allowed,
        &environment,
        GravityHold::thesis(object.clone()),
        0.01,
    )
    .unwrap()
}

/// Valid bimanual states of the board at chapter 5's task pose.
fn states(scene: &RegraspScene, count: usize, seed: u64) -> Vec<RegraspState> {
    let sampler = GraspSampler::baxter(GraspSamplingSettings::default()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut found = Vec::new();
    while found.len() < count {
        let Some(s) = sample_grasp_configuration(&sampler, &mut rng).unwrap() else {
            continue;
        };
        let state = RegraspState {
            object_pose: s.configuration.object_pose,
            joints: concat(&s.arms[0].joints, &s.arms[1].joints),
            left: Some(s.arms[0].grasp.pose),
            right: Some(s.arms[1].grasp.pose),
        };
        let baxter = scene.baxter_scene(&state.joints).unwrap();
        if scene.state_is_valid(&baxter, &state) {
            found.push(state);
        }
    }
    found
}

fn configuration(state: &RegraspState, arms: &BaxterArms) -> Configuration {
    let names: Vec<String> = [Side::Left, Side::Right]
        .iter()
        .flat_map(|s| arms.joint_names(*s).iter().cloned())
        .collect();
    let grasp =
        |g: Option<nalgebra::Isometry3<f64>>| g.map(|g| pose_to_msg(&g)).unwrap_or_default();
    Configuration {
        id: "state".into(),
        object_pose: pose_to_msg(&state.object_pose),
        joint_names: names,
        joint_positions: state.joints.to_vec(),
        left_mode: Configuration::ARM_GRASP,
        right_mode: Configuration::ARM_GRASP,
        left_grasp: grasp(state.left),
        right_grasp: grasp(state.right),
        environment_contacts: Vec::new(),
    }
}

fn request(object: &ObjectDescription, start: &RegraspState, goal: &RegraspState) -> Request {
    let arms = BaxterArms::new(&RobotModel::baxter().unwrap()).unwrap();
    Request {
        object: object_to_msg(object),
        start: configuration(start, &arms),
        goal: configuration(goal, &arms),
        environment: ENVIRONMENT.into(),
        seed: 3,
        ..Default::default()
    }
}

type Service = ServiceProcess<Request, Response>;

fn start_service() -> Service {
    ServiceProcess::start(
        "regrasp_planner",
        names::PLAN_REGRASP,
        &[],
        Duration::from_secs(20),
    )
}

fn seconds(d: &fhrc_msgs::builtin_interfaces::Duration) -> f64 {
    f64::from(d.sec) + f64::from(d.nanosec) * 1e-9
}

/// The reply as the library's plan: each close event's grasp is that of the waypoint where it
/// closes (one waypoint per event).
fn plan_of(reply: &Response) -> RegraspPlan {
    assert_eq!(reply.waypoints.len(), reply.gripper_events.len());
    let points = reply
        .trajectory
        .points
        .iter()
        .map(|p| TrajectoryPoint {
            positions: std::array::from_fn(|i| p.positions[i]),
            velocities: std::array::from_fn(|i| p.velocities[i]),
            accelerations: std::array::from_fn(|i| p.accelerations[i]),
            time_from_start: seconds(&p.time_from_start),
        })
        .collect();
    let events = reply
        .gripper_events
        .iter()
        .zip(&reply.waypoints)
        .map(|(e, w)| {
            let side = if e.side == EventMsg::SIDE_LEFT {
                Side::Left
            } else {
                Side::Right
            };
            let (action, grasp) = if e.action == EventMsg::ACTION_CLOSE {
                let pose = if side == Side::Left {
                    &w.left_grasp
                } else {
                    &w.right_grasp
                };
                (
                    GripperAction::Close,
                    Some(fhrc_ros::convert::pose_from_msg(pose, "grasp").unwrap()),
                )
            } else {
                (GripperAction::Open, None)
            };
            GripperEvent {
                side,
                action,
                time: seconds(&e.time_from_start),
                grasp,
            }
        })
        .collect();
    RegraspPlan {
        trajectory: JointTrajectory { points },
        events,
        grasps: Vec::new(),
        waypoints: Vec::new(),
        attempts: 1,
        times: RegraspTimes::default(),
    }
}

/// Every stretch between events passes the independent checker; the plan ends at the goal.
fn assert_executable(
    scene: &RegraspScene,
    reply: &Response,
    start: &RegraspState,
    goal: &RegraspState,
) {
    assert_eq!(reply.trajectory.joint_names.len(), 14);
    assert_eq!(reply.trajectory.joint_names[0], "left_s0");
    let plan = plan_of(reply);
    let last = plan.trajectory.points.last().unwrap().positions;
    assert!(
        last.iter()
            .zip(goal.joints)
            .all(|(a, b)| (a - b).abs() < 1e-6)
    );
    for (i, phase) in plan.phases(start).iter().enumerate() {
        let grasps: Vec<_> = [(Side::Left, phase.left), (Side::Right, phase.right)]
            .into_iter()
            .filter_map(|(s, g)| g.map(|g| (s, g)))
            .collect();
        let spec = TrajectorySpec {
            checker: scene.checker(),
            joint_names: reply.trajectory.joint_names.clone(),
            rest: scene.model_configuration(&[0.0; 14]),
            held: Some(HeldObjectCheck {
                grasps,
                stability: Some((
                    scene.object().clone(),
                    GripLimits::thesis(),
                    CheckOptions::default(),
                )),
            }),
            // The reply samples the 100 Hz plan every 0.1 s or more (regrasp_planner.yaml).
            settings: ValidationSettings {
                max_period: 0.5,
                ..ValidationSettings::default()
            },
        };
        if let Err(e) = validate_trajectory(&phase.trajectory, &spec) {
            panic!("phase {i}: {e}");
        }
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_light_board_is_regrasped_from_another_process_and_the_trajectory_validates() {
    require_isolation();
    let object = light_board();
    let scene = scene(&object);
    let found = states(&scene, 2, 11);
    let (start, goal) = (&found[0], &found[1]);
    let service = start_service();
    let reply = service.call(request(&object, start, goal)).await;
    assert_eq!(reply.error_code, Response::ERROR_NONE, "{}", reply.message);
    assert!(reply.planning_time > 0.0);
    assert_eq!(reply.gripper_events.len(), 4, "{}", reply.message);
    assert_executable(&scene, &reply, start, goal);
    service.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn requests_sent_together_are_each_answered_with_their_own_regrasp() {
    require_isolation();
    let object = light_board();
    let scene = scene(&object);
    let found = states(&scene, 4, 13);
    let mut service = ServiceProcess::<Request, Response>::start(
        "regrasp_planner",
        names::PLAN_REGRASP,
        &["--set", "workers=2"],
        Duration::from_secs(20),
    );
    let second = service.another_client();
    let (node, first) = service.client();
    let options = CallOptions {
        attempt_timeout: Duration::from_secs(60),
        attempts: 1,
        ..CallOptions::default()
    };
    let (one, two) = tokio::join!(
        call(node, first, request(&object, &found[0], &found[1]), options),
        call(
            node,
            &second,
            request(&object, &found[2], &found[3]),
            options
        ),
    );
    for (reply, (start, goal)) in [(one, (&found[0], &found[1])), (two, (&found[2], &found[3]))] {
        let reply = reply.expect("a reply to each of the two requests");
        assert_eq!(reply.error_code, Response::ERROR_NONE, "{}", reply.message);
        assert_executable(&scene, &reply, start, goal);
    }
    drop(second);
    service.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_requests_get_clear_error_codes_and_the_service_keeps_serving() {
    require_isolation();
    let object = light_board();
    let scene = scene(&object);
    let found = states(&scene, 2, 12);
    let (start, goal) = (&found[0], &found[1]);
    let service = start_service();
    let expect = |reply: &Response, code: u16, what: &str| {
        assert_eq!(reply.error_code, code, "{what}: {}", reply.message);
        assert!(!reply.message.is_empty());
    };

    let mut nan = request(&object, start, goal);
    nan.start.object_pose.position.x = f64::NAN;
    expect(
        &service.call(nan).await,
        Response::ERROR_BAD_REQUEST,
        "NaN pose",
    );

    let mut press = request(&object, start, goal);
    press.goal.left_mode = Configuration::ARM_PRESS;
    expect(
        &service.call(press).await,
        Response::ERROR_UNKNOWN_GRASP,
        "a press",
    );

    let mut off = request(&object, start, goal);
    off.goal.joint_positions[3] += 0.3;
    expect(
        &service.call(off).await,
        Response::ERROR_UNKNOWN_GRASP,
        "joints off the grasp",
    );

    // The board 3 m away, the arms to be solved by IK.
    let mut far = request(&object, start, goal);
    far.goal.object_pose.position.x = 3.0;
    far.goal.joint_names.clear();
    far.goal.joint_positions.clear();
    expect(
        &service.call(far).await,
        Response::ERROR_UNREACHABLE,
        "out of reach",
    );

    // The board sunk into the table top (z = -0.20), the arms solved by IK.
    let mut sunk = request(&object, start, goal);
    sunk.start.object_pose.position.z = -0.21;
    sunk.start.joint_names.clear();
    sunk.start.joint_positions.clear();
    let reply = service.call(sunk).await;
    assert!(
        [Response::ERROR_START_INVALID, Response::ERROR_UNREACHABLE].contains(&reply.error_code),
        "a colliding start: {} {}",
        reply.error_code,
        reply.message
    );

    let mut quick = request(&object, start, goal);
    quick.timeout = -1.0;
    expect(
        &service.call(quick).await,
        Response::ERROR_BAD_REQUEST,
        "a negative timeout",
    );

    let reply = service.call(request(&object, start, goal)).await;
    assert_eq!(reply.error_code, Response::ERROR_NONE, "{}", reply.message);
    assert_executable(&scene, &reply, start, goal);
    service.stop().await;
}
