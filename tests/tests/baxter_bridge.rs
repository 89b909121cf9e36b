//! System tests of baxter_bridge on sim_baxter over DDS: a plan executed step by step with the
//! person's presses, the head screen and prompts, and the safety around the command path
//! (stop within one period, injected tracking error, stale feedback, a disabled robot, a killed
//! bridge, bad plans).
use std::time::{Duration, Instant};

use fhrc_msgs::action::{ExecutePlanFeedback, ExecutePlanGoal, ExecutePlanResult};
use fhrc_msgs::builtin_interfaces::Duration as RosDuration;
use fhrc_msgs::msg::{
    Configuration, GripperEvent, ManipulationPlan, OperatorCommand, OperatorPrompt, PlanStep,
    SimFault, Transition,
};
use fhrc_msgs::sensor_msgs::{Image, JointState};
use fhrc_msgs::std_msgs::{Bool, Header};
use fhrc_msgs::trajectory_msgs::{JointTrajectory, JointTrajectoryPoint};
use fhrc_ros::execute_client::{self, ExecuteClient};
use fhrc_ros::names;
use fhrc_ros::topics::subscribe_with;
use fhrc_system_tests::ros::TestNode;
use fhrc_system_tests::{NodeProcess, fresh_domain, require_isolation};
use ros2_client::{Publisher, Subscription};

const JOINTS: [&str; 14] = [
    "left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2", "right_s0",
    "right_s1", "right_e0", "right_e1", "right_w0", "right_w1", "right_w2",
];
/// sim_baxter's initial pose (config/sim_baxter.yaml), both arms.
const NEUTRAL: [f64; 14] = [
    0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0, 0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0,
];

struct Cell {
    sim: NodeProcess,
    bridge: NodeProcess,
    test: TestNode,
    client: ExecuteClient,
    states: Subscription<JointState>,
    prompts: Subscription<OperatorPrompt>,
    operator: Publisher<OperatorCommand>,
    domain: u16,
}

impl Cell {
    fn start(sim_args: &[&str], bridge_args: &[&str]) -> Self {
        let domain = fresh_domain();
        let sim = NodeProcess::spawn("sim_baxter", sim_args, domain, &[]);
        let bridge = NodeProcess::spawn("baxter_bridge", bridge_args, domain, &[]);
        sim.wait_ready();
        bridge.wait_ready();
        let mut test = TestNode::start(domain, "bridge_test");
        let mapping = ros2_client::ServiceMapping::Enhanced;
        let client = execute_client::create(test.node_mut(), mapping).unwrap();
        let states = test.subscription::<JointState>("/robot/joint_states");
        let prompts = subscribe_with(
            test.node_mut(),
            names::OPERATOR_PROMPT,
            fhrc_ros::qos::latched(),
        )
        .unwrap();
        let operator = test.publisher::<OperatorCommand>(names::OPERATOR);
        Self {
            sim,
            bridge,
            test,
            client,
            states,
            prompts,
            operator,
            domain,
        }
    }

    async fn execute(
        &self,
        goal: ExecutePlanGoal,
        feedback: &mut Vec<ExecutePlanFeedback>,
    ) -> ExecutePlanResult {
        execute_client::execute(
            self.test.node(),
            &self.client,
            goal,
            Duration::from_secs(15),
            Duration::from_secs(60),
            |f| feedback.push(f.clone()),
        )
        .await
        .expect("an execution result")
    }

    async fn positions(&self) -> [f64; 14] {
        while self.states.take().ok().flatten().is_some() {}
        let state = tokio::time::timeout(Duration::from_secs(5), self.states.async_take())
            .await
            .expect("a joint state")
            .unwrap()
            .0;
        let mut out = [f64::NAN; 14];
        for (j, name) in JOINTS.iter().enumerate() {
            let i = state
                .name
                .iter()
                .position(|n| n == name)
                .expect("arm joint in the state");
            out[j] = state.position[i];
        }
        out
    }

    async fn fault(&mut self, fault: SimFault) {
        let publisher = self.test.publisher::<SimFault>("/fhrc/sim/fault");
        self.test.wait_matched(&publisher).await;
        publisher.publish(fault).unwrap();
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

fn shifted(by: f64) -> [f64; 14] {
    let mut q = NEUTRAL;
    q[0] += by;
    q[3] += by;
    q[7] -= by;
    q
}

fn configuration(q: [f64; 14]) -> Configuration {
    Configuration {
        joint_names: JOINTS.iter().map(|s| s.to_string()).collect(),
        joint_positions: q.to_vec(),
        ..Configuration::default()
    }
}

fn trajectory(from: [f64; 14], to: [f64; 14], duration: f64) -> JointTrajectory {
    let n = (duration / 0.1).ceil() as usize;
    JointTrajectory {
        joint_names: JOINTS.iter().map(|s| s.to_string()).collect(),
        points: (0..=n)
            .map(|i| {
                let s = i as f64 / n as f64;
                let smooth = s * s * (3.0 - 2.0 * s);
                JointTrajectoryPoint {
                    positions: from
                        .iter()
                        .zip(&to)
                        .map(|(a, b)| a + smooth * (b - a))
                        .collect(),
                    time_from_start: RosDuration::from_secs_f64(s * duration),
                    ..JointTrajectoryPoint::default()
                }
            })
            .collect(),
        ..JointTrajectory::default()
    }
}

/// A plan of `targets.len()` steps, moving there in `duration` s each, the right gripper
/// opening and closing on the way to the second step.
fn plan(targets: &[[f64; 14]], duration: f64) -> ManipulationPlan {
    let mut transitions = Vec::new();
    let mut from = NEUTRAL;
    for (k, to) in targets.iter().enumerate() {
        let mut transition = Transition {
            from_start: k == 0,
            from_step: k.saturating_sub(1) as u32,
            to_step: k as u32,
            trajectory: trajectory(from, *to, duration),
            ..Transition::default()
        };
        if k == 1 {
            transition.gripper_events = vec![
                event(GripperEvent::ACTION_OPEN, 0.0, 100.0),
                event(GripperEvent::ACTION_CLOSE, duration, 0.0),
            ];
        }
        transitions.push(transition);
        from = *to;
    }
    ManipulationPlan {
        header: Header::now("base"),
        task_id: "bridge_test".into(),
        configurations: targets.iter().map(|q| configuration(*q)).collect(),
        steps: (0..targets.len())
            .map(|k| PlanStep {
                configuration_index: k as u32,
                operation_indices: vec![2 * k as u32, 2 * k as u32 + 1],
                instruction: format!("Cut segments {} and {}", 2 * k + 1, 2 * k + 2),
                ..PlanStep::default()
            })
            .collect(),
        transitions,
        ..ManipulationPlan::default()
    }
}

fn event(action: u8, at: f64, position: f64) -> GripperEvent {
    GripperEvent {
        side: GripperEvent::SIDE_RIGHT,
        action,
        time_from_start: RosDuration::from_secs_f64(at),
        position,
    }
}

fn goal(plan: ManipulationPlan, skip_prompts: bool) -> ExecutePlanGoal {
    ExecutePlanGoal {
        plan,
        skip_operator_prompts: skip_prompts,
        speed_scale: 1.0,
    }
}

fn distance(a: &[f64; 14], b: &[f64; 14]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

const ENABLE: [&str; 2] = ["--set", "enable_robot=true"];

/// Presses Next at each prompt, checking the robot is at the step's configuration then.
async fn operator_at_each_prompt(cell: &Cell, targets: &[[f64; 14]]) -> Vec<u32> {
    let mut steps = Vec::new();
    for (k, target) in targets.iter().enumerate() {
        let prompt = tokio::time::timeout(Duration::from_secs(30), cell.prompts.async_take())
            .await
            .expect("a prompt")
            .unwrap()
            .0;
        assert_eq!(prompt.step as usize, k);
        assert_eq!(
            prompt.operation_indices,
            vec![2 * k as u32, 2 * k as u32 + 1]
        );
        let error = distance(&cell.positions().await, target);
        assert!(
            error < 0.03,
            "step {k}: the robot is {error} rad from the configuration"
        );
        steps.push(prompt.step);
        tokio::time::sleep(Duration::from_millis(300)).await;
        let command = OperatorCommand {
            header: Header::now(""),
            task_id: "bridge_test".into(),
            command: if k + 1 < targets.len() {
                OperatorCommand::REGRASP
            } else {
                OperatorCommand::NEXT
            },
        };
        cell.operator.publish(command).unwrap();
    }
    steps
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_plan_runs_step_by_step_with_the_persons_presses_and_the_robot_follows_it() {
    require_isolation();
    let cell = Cell::start(&[], &ENABLE);
    let screen = {
        let mut test = TestNode::start(cell.domain, "bridge_screen");
        let images = test.subscription::<Image>("/robot/xdisplay");
        (test, images)
    };
    let targets = [shifted(0.2), shifted(0.4), shifted(0.1)];
    let mut feedback = Vec::new();
    let started = Instant::now();
    let (result, steps) = tokio::join!(
        cell.execute(goal(plan(&targets, 1.0), false), &mut feedback),
        operator_at_each_prompt(&cell, &targets)
    );
    assert_eq!(
        result.error_code,
        ExecutePlanResult::ERROR_NONE,
        "{}",
        result.message
    );
    assert_eq!(result.steps_completed, 3);
    assert_eq!(steps, [0, 1, 2]);
    assert!(
        started.elapsed() > Duration::from_secs(3),
        "three 1 s motions at full speed"
    );
    let phases: Vec<&str> = feedback.iter().map(|f| f.phase.as_str()).collect();
    assert!(
        phases.contains(&"moving")
            && phases.contains(&"gripper")
            && phases.contains(&"waiting_for_operator"),
        "{phases:?}"
    );
    assert!(
        feedback
            .windows(2)
            .all(|w| w[0].progress <= w[1].progress + 1e-6),
        "progress never goes back"
    );
    let image = tokio::time::timeout(Duration::from_secs(5), screen.1.async_take())
        .await
        .expect("a head-screen image")
        .unwrap()
        .0;
    assert_eq!(
        (
            image.width,
            image.height,
            image.encoding.as_str(),
            image.data.len()
        ),
        (1024, 600, "bgr8", 1024 * 600 * 3)
    );
    let text = cell.bridge.output_text();
    assert!(
        text.contains("right gripper") || text.contains("step 3 of 3"),
        "{text}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn stop_holds_the_robot_within_one_command_period() {
    require_isolation();
    let mut cell = Cell::start(&[], &ENABLE);
    let stop = cell.test.publisher::<Bool>(names::STOP);
    cell.test.wait_matched(&stop).await;
    let mut feedback = Vec::new();
    let mut far = plan(&[shifted(0.2)], 1.0);
    far.transitions[0].trajectory = trajectory(shifted(0.5), shifted(0.2), 1.0);
    let result = cell.execute(goal(far, true), &mut feedback).await;
    assert_eq!(
        result.error_code,
        ExecutePlanResult::ERROR_BAD_PLAN,
        "{}",
        result.message
    );
    assert!(
        result.message.contains("PlanTask.start"),
        "{}",
        result.message
    );
    let targets = [shifted(0.6)];
    let stopper = async {
        tokio::time::sleep(Duration::from_millis(1500)).await;
        stop.publish(Bool { data: true }).unwrap();
        tokio::time::sleep(Duration::from_millis(40)).await;
        let a = cell.positions().await;
        tokio::time::sleep(Duration::from_millis(300)).await;
        let b = cell.positions().await;
        (a, b)
    };
    let (result, (a, b)) = tokio::join!(
        cell.execute(goal(plan(&targets, 3.0), true), &mut feedback),
        stopper
    );
    assert_eq!(
        result.error_code,
        ExecutePlanResult::ERROR_STOPPED,
        "{}",
        result.message
    );
    assert!(
        distance(&a, &NEUTRAL) > 0.05,
        "the robot was moving when stopped"
    );
    assert!(
        distance(&a, &b) < 0.02,
        "the robot kept moving after the stop: {}",
        distance(&a, &b)
    );
    let _ = &mut cell;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_injected_tracking_error_aborts_with_a_clear_message() {
    require_isolation();
    let mut cell = Cell::start(&[], &ENABLE);
    let publisher = cell.test.publisher::<SimFault>("/fhrc/sim/fault");
    cell.test.wait_matched(&publisher).await;
    let offset = SimFault {
        fault: SimFault::FAULT_TRACKING_OFFSET,
        joint: "left_e1".into(),
        value: 0.4,
    };
    let injector = async {
        tokio::time::sleep(Duration::from_millis(1200)).await;
        publisher.publish(offset).unwrap();
    };
    let mut feedback = Vec::new();
    let (result, ()) = tokio::join!(
        cell.execute(goal(plan(&[shifted(0.4)], 3.0), true), &mut feedback),
        injector
    );
    assert_eq!(
        result.error_code,
        ExecutePlanResult::ERROR_TRACKING,
        "{}",
        result.message
    );
    assert!(
        result.message.contains("left_e1") && result.message.contains("tracking error"),
        "{}",
        result.message
    );
    let _ = &mut cell;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn dropped_feedback_stops_the_execution_and_the_robot_holds() {
    require_isolation();
    let mut cell = Cell::start(&[], &ENABLE);
    let mut feedback = Vec::new();
    let publisher = cell.test.publisher::<SimFault>("/fhrc/sim/fault");
    cell.test.wait_matched(&publisher).await;
    let dropper = async {
        tokio::time::sleep(Duration::from_millis(1200)).await;
        publisher
            .publish(SimFault {
                fault: SimFault::FAULT_DROP_FEEDBACK,
                ..SimFault::default()
            })
            .unwrap();
    };
    let (result, ()) = tokio::join!(
        cell.execute(goal(plan(&[shifted(0.6)], 4.0), true), &mut feedback),
        dropper
    );
    assert_eq!(
        result.error_code,
        ExecutePlanResult::ERROR_STALE_STATE,
        "{}",
        result.message
    );
    cell.fault(SimFault {
        fault: SimFault::FAULT_CLEAR,
        ..SimFault::default()
    })
    .await;
    let a = cell.positions().await;
    tokio::time::sleep(Duration::from_millis(400)).await;
    assert!(
        distance(&a, &cell.positions().await) < 1e-6,
        "the robot holds once commands stop"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_disabled_robot_and_bad_plans_get_clear_errors_and_the_bridge_keeps_running() {
    require_isolation();
    let cell = Cell::start(&[], &["--set", "robot_timeout=1.0"]);
    let mut feedback = Vec::new();
    let result = cell
        .execute(goal(plan(&[shifted(0.2)], 1.0), true), &mut feedback)
        .await;
    assert_eq!(
        result.error_code,
        ExecutePlanResult::ERROR_ROBOT_NOT_ENABLED,
        "{}",
        result.message
    );
    assert!(
        result.message.contains("set_super_enable"),
        "{}",
        result.message
    );

    let mut bad = plan(&[shifted(0.2), shifted(0.3)], 1.0);
    bad.configurations[1].joint_positions[3] = f64::NAN;
    let result = cell.execute(goal(bad, true), &mut feedback).await;
    assert_eq!(
        result.error_code,
        ExecutePlanResult::ERROR_BAD_PLAN,
        "{}",
        result.message
    );
    assert!(result.message.contains("left_e1"), "{}", result.message);
    let mut bridge = cell.bridge;
    assert!(bridge.is_running(), "the bridge survives bad goals");
    let _ = cell.sim;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_killed_bridge_leaves_the_robot_holding_after_the_command_timeout() {
    require_isolation();
    let cell = Cell::start(&[], &ENABLE);
    let Cell {
        sim: _sim,
        bridge,
        test,
        client,
        states,
        ..
    } = cell;
    let run = async {
        let mut feedback = Vec::new();
        let _ = execute_client::execute(
            test.node(),
            &client,
            goal(plan(&[shifted(0.8)], 4.0), true),
            Duration::from_secs(15),
            Duration::from_secs(4),
            |f| feedback.push(f.clone()),
        )
        .await;
    };
    let killer = async {
        tokio::time::sleep(Duration::from_millis(1500)).await;
        bridge.kill();
        tokio::time::sleep(Duration::from_millis(300)).await;
        let first = latest(&states).await;
        tokio::time::sleep(Duration::from_millis(500)).await;
        (first, latest(&states).await)
    };
    let ((), (a, b)) = tokio::join!(run, killer);
    assert!(distance(&a, &NEUTRAL) > 0.05, "the robot had moved");
    assert!(
        distance(&a, &b) < 1e-6,
        "the robot holds 0.2 s after the last command"
    );
}

async fn latest(states: &Subscription<JointState>) -> [f64; 14] {
    while states.take().ok().flatten().is_some() {}
    let state = states.async_take().await.unwrap().0;
    let mut out = [0.0; 14];
    for (j, name) in JOINTS.iter().enumerate() {
        out[j] = state.position[state.name.iter().position(|n| n == name).unwrap()];
    }
    out
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_dry_run_sends_nothing_to_the_robot_and_prints_what_it_would_send() {
    require_isolation();
    let cell = Cell::start(&[], &["--set", "dry_run=true"]);
    let before = cell.positions().await;
    let mut feedback = Vec::new();
    let result = cell
        .execute(
            goal(plan(&[shifted(0.3), shifted(0.5)], 1.5), true),
            &mut feedback,
        )
        .await;
    assert_eq!(
        result.error_code,
        ExecutePlanResult::ERROR_NONE,
        "{}",
        result.message
    );
    assert_eq!(result.steps_completed, 2);
    let after = cell.positions().await;
    assert!(
        distance(&before, &after) < 1e-9,
        "the robot must not move in a dry run"
    );
    let text = cell.bridge.output_text();
    assert!(
        text.contains("dry run: would send left joint_command"),
        "{text}"
    );
    assert!(text.contains("dry run: right gripper go"), "{text}");
    assert!(
        !text.contains("enabling it"),
        "a dry run does not enable the robot"
    );
}
