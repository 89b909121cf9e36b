//! System tests of sim_baxter over DDS: the real robot's topics, enable switch, command timeout,
//! gripper protocol and fault injection.
use std::time::{Duration, Instant};

use fhrc_msgs::baxter_core_msgs::{EndEffectorCommand, EndEffectorState, JointCommand};
use fhrc_msgs::msg::SimFault;
use fhrc_msgs::sensor_msgs::JointState;
use fhrc_msgs::std_msgs::Bool;
use fhrc_system_tests::ros::{TestNode, next_matching};
use fhrc_system_tests::{NodeProcess, fresh_domain, require_isolation};
use ros2_client::{Publisher, Subscription};

const LEFT_S0_VELOCITY: f64 = 1.5;

fn start_sim(domain: u16) -> NodeProcess {
    let sim = NodeProcess::spawn("sim_baxter", &[], domain, &[]);
    sim.wait_ready();
    sim
}

fn position(state: &JointState, joint: &str) -> Option<f64> {
    state
        .name
        .iter()
        .position(|n| n == joint)
        .map(|i| state.position[i])
}

/// left_s0 from a fresh joint state: the queue of older samples is drained first.
async fn left_s0(states: &Subscription<JointState>) -> f64 {
    while states.take().ok().flatten().is_some() {}
    next_matching(states, Duration::from_secs(5), |s| position(s, "left_s0")).await
}

/// Streams a left_s0 position command at 100 Hz for `duration`.
async fn stream_left_s0(commands: &Publisher<JointCommand>, target: f64, duration: Duration) {
    let started = Instant::now();
    while started.elapsed() < duration {
        let command = JointCommand {
            mode: JointCommand::POSITION_MODE,
            command: vec![target],
            names: vec!["left_s0".into()],
        };
        commands.publish(command).unwrap();
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
}

async fn enable(test: &mut TestNode) {
    let enable = test.publisher::<Bool>("/robot/set_super_enable");
    test.wait_matched(&enable).await;
    enable.publish(Bool { data: true }).unwrap();
    tokio::time::sleep(Duration::from_millis(100)).await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn disabled_robot_ignores_commands_and_enabled_robot_follows_within_the_velocity_limit() {
    require_isolation();
    let domain = fresh_domain();
    let sim = start_sim(domain);
    let mut test = TestNode::start(domain, "sim_test_follow");
    let states = test.subscription::<JointState>("/robot/joint_states");
    let commands = test.publisher::<JointCommand>("/robot/limb/left/joint_command");
    test.wait_matched(&commands).await;
    let start = left_s0(&states).await;
    stream_left_s0(&commands, start + 0.6, Duration::from_millis(500)).await;
    assert!(
        (left_s0(&states).await - start).abs() < 1e-9,
        "a disabled robot must not move"
    );

    enable(&mut test).await;
    let before = left_s0(&states).await;
    let t0 = Instant::now();
    stream_left_s0(&commands, start + 0.6, Duration::from_millis(200)).await;
    let moved = left_s0(&states).await - before;
    let elapsed = t0.elapsed().as_secs_f64();
    assert!(moved > 0.05, "the enabled robot should move, moved {moved}");
    assert!(
        moved <= LEFT_S0_VELOCITY * (elapsed + 0.05),
        "moved {moved} rad in {elapsed} s: faster than 1.5 rad/s"
    );
    stream_left_s0(&commands, start + 0.6, Duration::from_millis(600)).await;
    assert!(
        (left_s0(&states).await - (start + 0.6)).abs() < 1e-3,
        "reaches the target"
    );
    drop((states, commands));
    test.close().await;
    assert!(sim.stop(Duration::from_secs(10)).success());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn limb_holds_still_once_commands_stop_for_the_timeout() {
    require_isolation();
    let domain = fresh_domain();
    let sim = start_sim(domain);
    let mut test = TestNode::start(domain, "sim_test_timeout");
    let states = test.subscription::<JointState>("/robot/joint_states");
    let commands = test.publisher::<JointCommand>("/robot/limb/left/joint_command");
    test.wait_matched(&commands).await;
    enable(&mut test).await;
    let start = left_s0(&states).await;
    stream_left_s0(&commands, start - 1.5, Duration::from_millis(150)).await;
    tokio::time::sleep(Duration::from_millis(400)).await;
    let held = left_s0(&states).await;
    tokio::time::sleep(Duration::from_millis(500)).await;
    let later = left_s0(&states).await;
    assert!((held - start).abs() > 0.1, "it moved while commanded");
    assert!(
        (held - (start - 1.5)).abs() > 0.3,
        "it stopped short of the target after the timeout"
    );
    assert!(
        (later - held).abs() < 1e-9,
        "it holds still: {held} then {later}"
    );
    drop((states, commands));
    test.close().await;
    assert!(sim.stop(Duration::from_secs(10)).success());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn gripper_calibrates_and_closes_with_the_robots_protocol() {
    require_isolation();
    let domain = fresh_domain();
    let sim = start_sim(domain);
    let mut test = TestNode::start(domain, "sim_test_gripper");
    let states = test.subscription::<EndEffectorState>("/robot/end_effector/right_gripper/state");
    let commands =
        test.publisher::<EndEffectorCommand>("/robot/end_effector/right_gripper/command");
    test.wait_matched(&commands).await;
    enable(&mut test).await;
    let id = next_matching(&states, Duration::from_secs(5), |s| Some(s.id)).await;
    let send = |command: &str, args: &str, sequence: u32| {
        let sender = "sim_test".to_string();
        commands
            .publish(EndEffectorCommand {
                id,
                command: command.into(),
                args: args.into(),
                sender,
                sequence,
            })
            .unwrap();
    };
    send("calibrate", "", 1);
    next_matching(&states, Duration::from_secs(5), |s| {
        (s.calibrated == 1 && s.command_sequence == 1).then_some(())
    })
    .await;
    send("go", r#"{"position": 0.0}"#, 2);
    let closed = next_matching(&states, Duration::from_secs(5), |s| {
        (s.position < 0.5 && s.ready == 1).then_some(s.clone())
    })
    .await;
    assert_eq!(
        (
            closed.command.as_str(),
            closed.command_sender.as_str(),
            closed.command_sequence
        ),
        ("go", "sim_test", 2)
    );
    drop((states, commands));
    test.close().await;
    assert!(sim.stop(Duration::from_secs(10)).success());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn injected_faults_offset_and_then_silence_the_feedback() {
    require_isolation();
    let domain = fresh_domain();
    let sim = start_sim(domain);
    let mut test = TestNode::start(domain, "sim_test_faults");
    let states = test.subscription::<JointState>("/robot/joint_states");
    let faults = test.publisher::<SimFault>("/fhrc/sim/fault");
    test.wait_matched(&faults).await;
    let truth = left_s0(&states).await;
    faults
        .publish(SimFault {
            fault: SimFault::FAULT_TRACKING_OFFSET,
            joint: "left_s0".into(),
            value: 0.25,
        })
        .unwrap();
    next_matching(&states, Duration::from_secs(5), |s| {
        position(s, "left_s0").filter(|q| (q - truth - 0.25).abs() < 1e-9)
    })
    .await;
    faults
        .publish(SimFault {
            fault: SimFault::FAULT_DROP_FEEDBACK,
            ..Default::default()
        })
        .unwrap();
    tokio::time::sleep(Duration::from_millis(300)).await;
    while states.take().ok().flatten().is_some() {}
    tokio::time::sleep(Duration::from_millis(300)).await;
    assert!(
        states.take().ok().flatten().is_none(),
        "joint states keep coming after FAULT_DROP_FEEDBACK"
    );
    drop((states, faults));
    test.close().await;
    assert!(sim.output_text().contains("fault injected"));
    assert!(sim.stop(Duration::from_secs(10)).success());
}
