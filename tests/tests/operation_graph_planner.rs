//! System tests of operation_graph_planner: a task published on `/fhrc/task`, then `/fhrc/plan`
//! called from another process, with the plan re-checked here by the core library.
use std::sync::{Mutex, MutexGuard};
use std::time::Duration;

use fhrc_core::graph::{ArmChains, ArmContact};
use fhrc_core::regrasp::{
    ContactTransitionScene, GravityHold, GripperAction, GripperEvent, HeldObjectCheck, NEUTRAL_ARM,
    RegraspPlan, RegraspScene, RegraspState, RegraspTimes, TrajectorySpec, ValidationSettings,
    concat, full_joints, split, validate_trajectory, validate_trajectory_around,
};
use fhrc_core::robot::RobotModel;
use fhrc_core::robot::collision::{AllowedCollisions, Environment};
use fhrc_core::stability::{CheckOptions, GripLimits, Side, check_contacts, check_grasp};
use fhrc_core::task::{
    ModelledOperation, ObjectDescription, OperationLibrary, TaskPattern, model_task,
};
use fhrc_msgs::msg::{Configuration, GripperEvent as EventMsg, ManipulationPlan, Transition};
use fhrc_msgs::srv::{PlanTaskRequest as Request, PlanTaskResponse as Response};
use fhrc_ros::convert::{
    BaxterArms, candidate_from_msg, pose_from_msg, task_to_msg, trajectory_from_msg,
};
use fhrc_ros::service::{CallOptions, call, create_client};
use fhrc_ros::{RosNode, names};
use fhrc_system_tests::ros::{TaskClient, node_args};
use fhrc_system_tests::{NodeProcess, fresh_domain, require_isolation, workspace_root};
use ros2_client::Client;

/// The plan service's reply limit in `config/operation_graph_planner.yaml` (`max_reply_bytes`),
/// which the planner keeps a reply within by thinning its trajectories.
const PLAN_REPLY_LIMIT: usize = 1_000_000;

/// One suite at a time: each test's planning keeps both cores busy, and a second suite starting
/// beside it could miss DDS discovery deadlines.
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

struct Suite {
    nodes: Vec<NodeProcess>,
    domain: u16,
    _turn: MutexGuard<'static, ()>,
}

impl Suite {
    fn start() -> Self {
        Self::start_with(&[])
    }

    /// The planner's suite and `extra` nodes.
    fn start_with(extra: &[&str]) -> Self {
        require_isolation();
        let turn = ONE_AT_A_TIME
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let domain = fresh_domain();
        let state = tempfile::tempdir().unwrap();
        let state_dir = state.keep();
        let env = [("FHRC_STATE_DIR", state_dir.to_str().unwrap())];
        let nodes: Vec<NodeProcess> = [
            "task_intake",
            "stability_service",
            "operation_graph_planner",
        ]
        .iter()
        .chain(extra)
        .map(|n| NodeProcess::spawn(n, &[], domain, &env))
        .collect();
        nodes.iter().for_each(NodeProcess::wait_ready);
        Self {
            nodes,
            domain,
            _turn: turn,
        }
    }

    fn output(&self) -> String {
        self.nodes
            .iter()
            .map(NodeProcess::output_text)
            .collect::<Vec<_>>()
            .join("\n")
    }

    fn stop(self) {
        let Self { nodes, _turn, .. } = self;
        for node in nodes {
            assert!(
                node.stop(Duration::from_secs(10)).success(),
                "a node did not stop cleanly"
            );
        }
    }
}

fn task(pattern: &str, seed: u64, id: &str) -> fhrc_core::task::ForcefulTask {
    let mut task = TaskPattern::from_name(pattern)
        .unwrap()
        .generate(seed)
        .unwrap();
    task.id = id.to_owned();
    task
}

/// A `/fhrc/plan` client in this test process.
struct Planner {
    ros: RosNode,
    client: Client<Request, Response>,
}

impl Planner {
    fn connect(domain: u16) -> Self {
        let mut ros = RosNode::start(&node_args(domain), "plan_test").unwrap();
        let client =
            create_client::<Request, Response>(&mut ros.node, ros.mapping, names::PLAN).unwrap();
        Self { ros, client }
    }

    async fn plan(&self, request: Request) -> Response {
        let options = CallOptions {
            discovery_timeout: Duration::from_secs(15),
            attempt_timeout: Duration::from_secs(120),
            attempts: 1,
            ..CallOptions::default()
        };
        call(&self.ros.node, &self.client, request, options)
            .await
            .expect("no reply from /fhrc/plan")
    }

    async fn close(self) {
        drop(self.client);
        self.ros.shutdown().await;
    }
}

/// Every operation covered once, in order, by consecutive steps.
fn assert_covers_in_order(plan: &ManipulationPlan, operations: usize) {
    let covered: Vec<u32> = plan
        .steps
        .iter()
        .flat_map(|s| s.operation_indices.clone())
        .collect();
    assert_eq!(covered, (0..operations as u32).collect::<Vec<_>>());
    assert_eq!(plan.configurations.len(), plan.steps.len());
    assert_eq!(plan.transitions.len(), plan.steps.len() - 1);
}

/// Each configuration re-checked by the core library against the operations it covers.
fn assert_stable(
    plan: &ManipulationPlan,
    object: &ObjectDescription,
    operations: &[ModelledOperation],
) {
    let model = RobotModel::baxter().unwrap();
    let (arms, chains) = (
        BaxterArms::new(&model).unwrap(),
        ArmChains::new(&model).unwrap(),
    );
    let (limits, options) = (GripLimits::thesis(), CheckOptions::default());
    for step in &plan.steps {
        let msg = &plan.configurations[step.configuration_index as usize];
        let candidate = candidate_from_msg(msg, "configuration", &arms).unwrap();
        for &o in &step.operation_indices {
            let operation = &operations[o as usize];
            let verdict = if candidate.is_grasp_only() {
                let config = chains.grasp_configuration(&candidate).unwrap();
                check_grasp(&config, object, operation, &limits, &options)
            } else {
                let config = candidate.contact_configuration(object.friction);
                check_contacts(&config, object, operation, &limits, &options)
            };
            assert!(
                verdict.unwrap().is_stable(),
                "{} is not stable against operation {o}",
                msg.id
            );
        }
    }
}

/// The regrasp count is the sum of the transitions' gripper moves (the path weight).
fn assert_counts(plan: &ManipulationPlan) {
    let moves: u32 = plan.transitions.iter().map(|t| t.gripper_moves).sum();
    let changes: u32 = plan.transitions.iter().map(|t| t.contact_changes).sum();
    assert_eq!(plan.regrasp_count, moves);
    assert_eq!(plan.configuration_changes, changes);
    for (k, t) in plan.transitions.iter().enumerate() {
        assert!(!t.from_start, "no start configuration was given");
        assert_eq!((t.from_step, t.to_step), (k as u32, k as u32 + 1));
    }
}

/// A plan reply: no error, every operation covered in order, each configuration re-checked stable,
/// and its counts the sums of its transitions'.
fn assert_valid_plan(
    reply: &Response,
    suite: &Suite,
    object: &ObjectDescription,
    operations: &[ModelledOperation],
) {
    assert_eq!(
        reply.error_code,
        Response::ERROR_NONE,
        "{}\n{}",
        reply.message,
        suite.output()
    );
    assert_covers_in_order(&reply.plan, operations.len());
    assert_stable(&reply.plan, object, operations);
    assert_counts(&reply.plan);
}

#[tokio::test(flavor = "multi_thread")]
async fn a_published_task_gets_a_stable_min_regrasp_plan_no_worse_than_the_baselines() {
    let suite = Suite::start();
    let core_task = task("random_puncturing", 4, "punctures");
    let client = TaskClient::connect(suite.domain).await;
    let status = client
        .submit(task_to_msg(&core_task, Default::default()))
        .await;
    assert_eq!(status.error_code, 0, "{}", status.message);
    client.close().await;
    let modelled = model_task(&core_task, &OperationLibrary::thesis()).unwrap();
    let planner = Planner::connect(suite.domain);
    let mut regrasps = Vec::new();
    for kind in [
        Request::PLANNER_MIN_CHANGES,
        Request::PLANNER_GREEDY,
        Request::PLANNER_RANDOM,
    ] {
        let request = Request {
            task_id: "punctures".into(),
            planner: kind,
            sample_count: 200,
            seed: 5,
            ..Default::default()
        };
        let reply = planner.plan(request).await;
        assert_valid_plan(&reply, &suite, &core_task.object, &modelled.operations);
        assert_eq!(reply.plan.task_id, "punctures");
        regrasps.push(reply.plan.regrasp_count);
    }
    assert!(
        regrasps[0] <= regrasps[1] && regrasps[0] <= regrasps[2],
        "min-regrasp {regrasps:?}"
    );
    planner.close().await;
    suite.stop();
}

#[tokio::test(flavor = "multi_thread")]
async fn an_inline_circular_cut_is_planned_with_environment_contacts() {
    let suite = Suite::start();
    let core_task = task("circular_cut", 0, "inline-cut");
    let modelled = model_task(&core_task, &OperationLibrary::thesis()).unwrap();
    let planner = Planner::connect(suite.domain);
    let request = Request {
        use_inline_task: true,
        task: task_to_msg(&core_task, Default::default()),
        contact_mode: Request::CONTACTS_ENVIRONMENT,
        environment: "flat_table".into(),
        sample_count: 144,
        seed: 2,
        ..Default::default()
    };
    let reply = planner.plan(request).await;
    assert_valid_plan(&reply, &suite, &core_task.object, &modelled.operations);
    assert!(
        reply
            .plan
            .configurations
            .iter()
            .all(|c| !c.environment_contacts.is_empty())
    );
    planner.close().await;
    suite.stop();
}

#[tokio::test(flavor = "multi_thread")]
async fn bad_plan_requests_get_clear_errors_and_the_planner_keeps_serving() {
    let suite = Suite::start();
    let planner = Planner::connect(suite.domain);
    let inline = |task: fhrc_core::task::ForcefulTask| Request {
        use_inline_task: true,
        task: task_to_msg(&task, Default::default()),
        sample_count: 50,
        ..Default::default()
    };
    let mut nan = task("random_puncturing", 0, "nan");
    nan.operations[2].pose.translation.vector.x = f64::NAN;
    let cases = [
        (
            Request {
                task_id: "no-such-task".into(),
                ..Default::default()
            },
            Response::ERROR_UNKNOWN_TASK,
            "no-such-task",
        ),
        (
            Request {
                planner: 9,
                ..inline(task("random_puncturing", 0, "p"))
            },
            Response::ERROR_BAD_REQUEST,
            "planner 9",
        ),
        (
            Request {
                contact_mode: 7,
                ..inline(task("random_puncturing", 0, "p"))
            },
            Response::ERROR_BAD_REQUEST,
            "contact_mode 7",
        ),
        (
            Request {
                sample_count: 1_000_000,
                ..inline(task("random_puncturing", 0, "p"))
            },
            Response::ERROR_BAD_REQUEST,
            "max_samples",
        ),
        (
            Request {
                environment: "no_such_room".into(),
                ..inline(task("random_puncturing", 0, "p"))
            },
            Response::ERROR_BAD_REQUEST,
            "no_such_room",
        ),
        (inline(nan), Response::ERROR_BAD_REQUEST, "operations[2]"),
        (
            Request {
                plan_motions: true,
                ..inline(task("random_puncturing", 0, "p"))
            },
            Response::ERROR_SERVICE_UNAVAILABLE,
            "plan_regrasp",
        ),
        (
            Request {
                sample_count: 3,
                ..inline(task("circular_cut", 0, "cut"))
            },
            Response::ERROR_NO_STABLE_CONFIGURATION,
            "operation",
        ),
    ];
    for (request, code, needle) in cases {
        let reply = planner.plan(request).await;
        assert_eq!(reply.error_code, code, "{}", reply.message);
        assert!(
            reply.message.contains(needle),
            "{:?} lacks {needle:?}",
            reply.message
        );
    }
    let request = Request {
        sample_count: 1000,
        seed: 1,
        ..inline(task("random_puncturing", 1, "fine"))
    };
    let reply = planner.plan(request).await;
    assert_eq!(
        reply.error_code,
        Response::ERROR_NONE,
        "{}\n{}",
        reply.message,
        suite.output()
    );
    planner.close().await;
    suite.stop();
}

#[tokio::test(flavor = "multi_thread")]
async fn comfort_moves_each_step_to_a_stable_pose_for_the_person() {
    let suite = Suite::start_with(&["comfort_optimiser"]);
    let core_task = task("drilling_grid", 0, "grid");
    let modelled = model_task(&core_task, &OperationLibrary::thesis()).unwrap();
    let planner = Planner::connect(suite.domain);
    let request = |optimise_comfort| Request {
        use_inline_task: true,
        task: task_to_msg(&core_task, Default::default()),
        sample_count: 300,
        seed: 3,
        optimise_comfort,
        ..Default::default()
    };
    let plain = planner.plan(request(false)).await;
    assert_valid_plan(&plain, &suite, &core_task.object, &modelled.operations);
    let reply = planner.plan(request(true)).await;
    assert_eq!(
        reply.error_code,
        Response::ERROR_NONE,
        "{}\n{}",
        reply.message,
        suite.output()
    );
    let plan = &reply.plan;
    assert_eq!(
        plan.steps.len(),
        plain.plan.steps.len(),
        "comfort changes no grasp"
    );
    assert_stable(plan, &core_task.object, &modelled.operations);
    assert!(
        reply.message.contains("comfort optimised for"),
        "{}",
        reply.message
    );
    assert!(plan.layer_names.iter().any(|n| n == "comfort"));
    let optimised: Vec<_> = plan.steps.iter().filter(|s| s.comfort_optimised).collect();
    assert!(!optimised.is_empty(), "{}", reply.message);
    for step in optimised {
        let moved = &plan.configurations[step.configuration_index as usize];
        assert!(moved.id.ends_with("-comfort"), "{}", moved.id);
        assert!(step.muscular_comfort > 0.0 && step.peripersonal_comfort > 0.0);
        assert_eq!(step.human_joint_positions.len(), 7);
    }
    planner.close().await;
    suite.stop();
}

/// The chapter-6 motion scene of `object` (the independent checker's collision model).
fn motion_scene(object: &ObjectDescription, environment: &str) -> ContactTransitionScene {
    let read = |path: &str| std::fs::read_to_string(workspace_root().join(path)).unwrap();
    let allowed =
        AllowedCollisions::from_yaml_str(&read("config/robot/baxter_allowed_collisions.yaml"))
            .unwrap();
    let environment = if environment.is_empty() {
        fhrc_core::experiments::CollisionFilter::empty_environment()
    } else {
        Environment::from_yaml_str(&read(&format!("config/environments/{environment}.yaml")))
            .unwrap()
    };
    let model = RobotModel::baxter().unwrap();
    ContactTransitionScene::new(&model, &allowed, &environment, object, 0.0).unwrap()
}

/// The 14 joints of a configuration message, a free arm at the neutral pose.
fn configuration_joints(msg: &Configuration) -> [f64; 14] {
    let arms = BaxterArms::new(&RobotModel::baxter().unwrap()).unwrap();
    let candidate = candidate_from_msg(msg, "configuration", &arms).unwrap();
    full_joints(&candidate)
}

/// Every transition carries a trajectory that starts at its `from` configuration (the neutral
/// pose for the first), ends at its `to` configuration, has its gripper events at its points, and
/// passes the independent checker with the object where the `from` configuration has it, or, for
/// the regrasps of a board `held` in the air, with the board moving with the grippers that hold
/// it ([`assert_held_regrasp`]). Returns the trajectories' durations, s.
fn assert_executable_motions(
    plan: &ManipulationPlan,
    scene: &ContactTransitionScene,
    held: Option<&ObjectDescription>,
) -> Vec<f64> {
    assert_eq!(plan.transitions.len(), plan.steps.len(), "from_start first");
    assert!(plan.transitions[0].from_start);
    let mut durations = Vec::new();
    for (k, t) in plan.transitions.iter().enumerate() {
        let names = &t.trajectory.joint_names;
        assert_eq!(names.len(), 14);
        assert_eq!(
            (names[0].as_str(), names[13].as_str()),
            ("left_s0", "right_w2")
        );
        let trajectory = trajectory_from_msg(&t.trajectory, "trajectory").unwrap();
        let to = &plan.configurations[t.to_step as usize];
        let (from_joints, object) = if t.from_start {
            (concat(&NEUTRAL_ARM, &NEUTRAL_ARM), to)
        } else {
            let from = &plan.configurations[t.from_step as usize];
            (configuration_joints(from), from)
        };
        let close =
            |a: &[f64; 14], b: &[f64; 14]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-3);
        let (first, last) = (&trajectory.points[0], trajectory.points.last().unwrap());
        assert!(
            close(&first.positions, &from_joints),
            "transition {k} start"
        );
        assert!(
            close(&last.positions, &configuration_joints(to)),
            "transition {k} end"
        );
        for e in &t.gripper_events {
            assert!(
                t.trajectory
                    .points
                    .iter()
                    .any(|p| p.time_from_start == e.time_from_start)
            );
        }
        let spec = TrajectorySpec {
            checker: scene.checker(true, true),
            joint_names: names.clone(),
            rest: scene.rest().to_vec(),
            held: None,
            // The reply has a point every 0.1 s (0.4 s at most for long plans); the follower interpolates.
            settings: ValidationSettings {
                max_period: 0.5,
                ..ValidationSettings::default()
            },
        };
        let pose = pose_from_msg(&object.object_pose, "object_pose").unwrap();
        match held {
            Some(board) if !t.from_start => assert_held_regrasp(k, t, object, board),
            _ => {
                if let Err(e) = validate_trajectory_around(&trajectory, &spec, &pose) {
                    panic!("transition {k}: {e}");
                }
            }
        }
        durations.push(trajectory.duration());
    }
    durations
}

/// The regrasp state of a `from` configuration message.
fn regrasp_start(from: &Configuration) -> RegraspState {
    let arms = BaxterArms::new(&RobotModel::baxter().unwrap()).unwrap();
    let candidate = candidate_from_msg(from, "from", &arms).unwrap();
    let grasp = |contact: &ArmContact| match contact {
        ArmContact::Grasp(g) => Some(*g),
        _ => None,
    };
    RegraspState {
        object_pose: candidate.object_pose,
        joints: full_joints(&candidate),
        left: grasp(&candidate.left.contact),
        right: grasp(&candidate.right.contact),
    }
}

/// The gripper events of transition `t` (trajectory `q`) as the core's, each closing gripper's
/// grasp where it closes on the board the other gripper holds.
fn regrasp_events(
    t: &Transition,
    start: &RegraspState,
    q: &fhrc_core::regrasp::JointTrajectory<14>,
) -> Vec<GripperEvent> {
    let chains = ArmChains::new(&RobotModel::baxter().unwrap()).unwrap();
    let gripper = |side: Side, joints: &[f64; 14]| {
        let (l, r) = split(joints);
        let arm = if side == Side::Left { l } else { r };
        chains.chain(side).pose(&arm).unwrap()
    };
    let (mut left, mut right) = (start.left, start.right);
    let mut events = Vec::new();
    for e in &t.gripper_events {
        let time = f64::from(e.time_from_start.sec) + f64::from(e.time_from_start.nanosec) * 1e-9;
        let side = if e.side == EventMsg::SIDE_LEFT {
            Side::Left
        } else {
            Side::Right
        };
        let point = q
            .points
            .iter()
            .find(|p| (p.time_from_start - time).abs() < 1e-6)
            .unwrap();
        let (action, grasp) = if e.action == EventMsg::ACTION_OPEN {
            (GripperAction::Open, None)
        } else {
            let (kept, g) = match side {
                Side::Left => (Side::Right, right.expect("a gripper holds the board")),
                Side::Right => (Side::Left, left.expect("a gripper holds the board")),
            };
            let board = gripper(kept, &point.positions) * g.inverse();
            let closed = board.inverse() * gripper(side, &point.positions);
            (GripperAction::Close, Some(closed))
        };
        match side {
            Side::Left => left = grasp,
            Side::Right => right = grasp,
        }
        events.push(GripperEvent {
            side,
            action,
            time,
            grasp,
        });
    }
    events
}

/// An in-air regrasp `t` from `from`, cut at its gripper events: every stretch passes the
/// independent checker with the board moving with the grippers that hold it, stable under
/// gravity (thesis grip limits) at every waypoint.
fn assert_held_regrasp(k: usize, t: &Transition, from: &Configuration, board: &ObjectDescription) {
    let model = RobotModel::baxter().unwrap();
    let read = |path: &str| std::fs::read_to_string(workspace_root().join(path)).unwrap();
    let allowed =
        AllowedCollisions::from_yaml_str(&read("config/robot/baxter_allowed_collisions.yaml"))
            .unwrap();
    let environment = fhrc_core::experiments::CollisionFilter::empty_environment();
    let hold = GravityHold::thesis(board.clone());
    let scene = RegraspScene::new(&model, &allowed, &environment, hold, 0.0).unwrap();
    let start = regrasp_start(from);
    let trajectory = trajectory_from_msg(&t.trajectory, "trajectory").unwrap();
    let events = regrasp_events(t, &start, &trajectory);
    let regrasp = RegraspPlan {
        trajectory,
        events,
        grasps: Vec::new(),
        waypoints: Vec::new(),
        attempts: 1,
        times: RegraspTimes::default(),
    };
    for (i, phase) in regrasp.phases(&start).iter().enumerate() {
        let grasps: Vec<_> = [(Side::Left, phase.left), (Side::Right, phase.right)]
            .into_iter()
            .filter_map(|(side, g)| g.map(|g| (side, g)))
            .collect();
        let spec = TrajectorySpec {
            checker: scene.checker(),
            joint_names: t.trajectory.joint_names.clone(),
            rest: scene.model_configuration(&[0.0; 14]),
            held: Some(HeldObjectCheck {
                grasps,
                stability: Some((board.clone(), GripLimits::thesis(), CheckOptions::default())),
            }),
            settings: ValidationSettings {
                max_period: 0.5,
                ..ValidationSettings::default()
            },
        };
        if let Err(e) = validate_trajectory(&phase.trajectory, &spec) {
            panic!("transition {k}, phase {i}: {e}");
        }
    }
}

/// Plans `pattern` on `environment` with environment contacts and motions, checks every motion
/// and returns the reply and the time it took, s.
async fn plan_contact_motions(pattern: &str, environment: &str, samples: u32) -> (Response, f64) {
    let suite = Suite::start();
    let core_task = task(pattern, 0, "contact-motions");
    let request = Request {
        contact_mode: Request::CONTACTS_ENVIRONMENT,
        environment: environment.into(),
        sample_count: samples,
        seed: 2,
        ..Default::default()
    };
    let (reply, elapsed) =
        plan_checked_motions(&suite, &core_task, request, environment, pattern).await;
    assert!(fhrc_ros::service::cdr_size(&reply) <= PLAN_REPLY_LIMIT);
    suite.stop();
    (reply, elapsed)
}

/// Plans `task` inline with motions (the rest of the request as given), and checks the plan:
/// every operation covered in order from the start transition, every configuration stable for its
/// operations, every motion executable in `environment`'s scene. The reply and its time, s.
async fn plan_checked_motions(
    suite: &Suite,
    task: &fhrc_core::task::ForcefulTask,
    request: Request,
    environment: &str,
    what: &str,
) -> (Response, f64) {
    let modelled = model_task(task, &OperationLibrary::thesis()).unwrap();
    let planner = Planner::connect(suite.domain);
    let request_mode = request.contact_mode;
    let request = Request {
        use_inline_task: true,
        task: task_to_msg(task, Default::default()),
        plan_motions: true,
        ..request
    };
    let started = std::time::Instant::now();
    let reply = planner.plan(request).await;
    let elapsed = started.elapsed().as_secs_f64();
    assert_eq!(
        reply.error_code,
        Response::ERROR_NONE,
        "{}\n{}",
        reply.message,
        suite.output()
    );
    assert_covers_in_order_with_start(&reply.plan, modelled.operations.len());
    assert_stable(&reply.plan, &task.object, &modelled.operations);
    let scene = motion_scene(&task.object, environment);
    let in_air = (request_mode != Request::CONTACTS_ENVIRONMENT).then_some(&task.object);
    let durations = assert_executable_motions(&reply.plan, &scene, in_air);
    eprintln!(
        "{what} with motions: {elapsed:.2} s, {} transitions, durations {durations:.1?} s, reply {} bytes, layers {:?} {:.2?}; {}",
        reply.plan.transitions.len(),
        fhrc_ros::service::cdr_size(&reply),
        reply.plan.layer_names,
        reply.plan.layer_times,
        reply.message
    );
    planner.close().await;
    (reply, elapsed)
}

#[tokio::test(flavor = "multi_thread")]
async fn a_circular_cut_on_the_table_is_planned_with_executable_motions() {
    let (reply, _) = plan_contact_motions("circular_cut", "flat_table", 144).await;
    assert!(reply.plan.layer_names.iter().any(|n| n == "motions"));
}

#[tokio::test(flavor = "multi_thread")]
async fn a_grasps_only_plan_gets_its_regrasps_from_the_regrasp_planner() {
    let suite = Suite::start_with(&["regrasp_planner"]);
    // A light board (thesis Fig. 5.11): released and regrasped where it is. With the pattern's
    // 0.5 kg board the regrasp planner finds no stable manifold intersection for most links.
    let mut core_task = task("drilling_grid", 0, "grid-motions");
    core_task.object.mass = 0.1;
    let request = Request {
        sample_count: 1000,
        seed: 3,
        ..Default::default()
    };
    let (reply, _) = plan_checked_motions(&suite, &core_task, request, "", "drilling grid").await;
    assert!(reply.plan.regrasp_count > 0, "{}", reply.message);
    assert!(
        reply.plan.transitions[1..]
            .iter()
            .all(|t| !t.gripper_events.is_empty())
    );
    suite.stop();
}

#[tokio::test(flavor = "multi_thread")]
async fn an_in_air_circular_cut_is_planned_with_executable_motions_by_the_default_config() {
    // No stable grasp resists the whole circular cut at the configured task pose, so the default
    // config holds the board at its fallback pose (two adjacent edges). A light board (thesis
    // Fig. 5.11) is regrasped where it is; the plan's regrasps make a reply over one datagram.
    let suite = Suite::start_with(&["regrasp_planner"]);
    let mut core_task = task("circular_cut", 0, "air-cut-motions");
    core_task.object.mass = 0.05;
    let request = Request {
        sample_count: 1000,
        seed: 1,
        ..Default::default()
    };
    let (reply, elapsed) =
        plan_checked_motions(&suite, &core_task, request, "", "in-air circular cut").await;
    assert!(reply.plan.regrasp_count > 0, "{}", reply.message);
    assert!(
        reply.message.contains("fallback_grasp_pose"),
        "{}",
        reply.message
    );
    let size = fhrc_ros::service::cdr_size(&reply);
    assert!(size > fhrc_ros::service::MAX_REPLY_BYTES, "{size} bytes");
    // Target 5 s on the 2-core development machine; the bound leaves room for a loaded CI host.
    assert!(elapsed < 30.0, "{elapsed:.1} s");
    suite.stop();
}

#[tokio::test(flavor = "multi_thread")]
async fn grasp_motions_without_the_regrasp_planner_are_a_clear_error() {
    let suite = Suite::start();
    let planner = Planner::connect(suite.domain);
    let request = Request {
        use_inline_task: true,
        task: task_to_msg(&task("random_puncturing", 4, "p"), Default::default()),
        sample_count: 200,
        plan_motions: true,
        ..Default::default()
    };
    let reply = planner.plan(request).await;
    assert_eq!(reply.error_code, Response::ERROR_SERVICE_UNAVAILABLE);
    assert!(
        reply.message.contains("regrasp_planner"),
        "{}",
        reply.message
    );
    planner.close().await;
    suite.stop();
}

/// Every operation covered in order; one transition per step, from the start first.
fn assert_covers_in_order_with_start(plan: &ManipulationPlan, operations: usize) {
    let covered: Vec<u32> = plan
        .steps
        .iter()
        .flat_map(|s| s.operation_indices.clone())
        .collect();
    assert_eq!(covered, (0..operations as u32).collect::<Vec<_>>());
    for (k, t) in plan.transitions.iter().enumerate().skip(1) {
        assert_eq!((t.from_step, t.to_step), (k as u32 - 1, k as u32));
    }
}
