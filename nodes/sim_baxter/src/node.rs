//! The ROS side of sim_baxter: the robot's own topic names, a 100 Hz loop, clean shutdown.
use std::time::{Duration, Instant};

use fhrc_core::robot::RobotModel;
use fhrc_msgs::baxter_core_msgs::{
    AssemblyState, EndEffectorCommand, EndEffectorState, EndpointState, JointCommand,
};
use fhrc_msgs::builtin_interfaces::Time;
use fhrc_msgs::msg::SimFault;
use fhrc_msgs::sensor_msgs::JointState;
use fhrc_msgs::std_msgs::Bool;
use fhrc_ros::startup::{NodeLog, StartError, entity_error, shutdown_signal};
use fhrc_ros::topics::{advertise, subscribe};
use fhrc_ros::{NodeArgs, RosNode, config};
use ros2_client::{Node, Publisher, Subscription};

use crate::robot::{SIDES, SimRobot};
use crate::settings::Settings;

/// Where faults are injected.
pub const FAULT_TOPIC: &str = "/fhrc/sim/fault";

struct Inputs {
    joint_commands: [Subscription<JointCommand>; 2],
    gripper_commands: [Subscription<EndEffectorCommand>; 2],
    enable: Subscription<Bool>,
    faults: Subscription<SimFault>,
}

struct Outputs {
    joint_states: Publisher<JointState>,
    endpoints: [Publisher<EndpointState>; 2],
    grippers: [Publisher<EndEffectorState>; 2],
    assembly: Publisher<AssemblyState>,
}

/// Runs the simulated robot until SIGINT/SIGTERM.
pub async fn run(args: &NodeArgs) -> Result<(), StartError> {
    let settings: Settings = config::load(
        config::node_config_path(args.config.as_deref(), "sim_baxter.yaml").as_deref(),
        &args.overrides,
    )?;
    settings
        .validate()
        .map_err(|e| entity_error("the settings", e))?;
    let model = RobotModel::from_urdf_file(settings.urdf_path())
        .map_err(|e| entity_error("the robot model", e))?;
    let mut ros = RosNode::start(args, "sim_baxter")?;
    let log = ros.logger();
    let inputs = create_inputs(&mut ros.node)?;
    let outputs = create_outputs(&mut ros.node)?;
    let mut robot = SimRobot::new(model, &settings);
    log.info(&format!(
        "ready: simulated Baxter at {} Hz, {} ({} joints)",
        settings.rate_hz,
        if robot.enabled() {
            "enabled"
        } else {
            "disabled: enable with /robot/set_super_enable"
        },
        robot.arms.names().len()
    ));
    serve(&mut robot, &inputs, &outputs, &log, settings.rate_hz).await;
    log.info("shutting down");
    drop((inputs, outputs, log));
    ros.shutdown().await;
    Ok(())
}

fn create_inputs(node: &mut Node) -> Result<Inputs, StartError> {
    Ok(Inputs {
        joint_commands: [
            subscribe(node, "/robot/limb/left/joint_command")?,
            subscribe(node, "/robot/limb/right/joint_command")?,
        ],
        gripper_commands: [
            subscribe(node, "/robot/end_effector/left_gripper/command")?,
            subscribe(node, "/robot/end_effector/right_gripper/command")?,
        ],
        enable: subscribe(node, "/robot/set_super_enable")?,
        faults: subscribe(node, FAULT_TOPIC)?,
    })
}

fn create_outputs(node: &mut Node) -> Result<Outputs, StartError> {
    Ok(Outputs {
        joint_states: advertise(node, "/robot/joint_states")?,
        endpoints: [
            advertise(node, "/robot/limb/left/endpoint_state")?,
            advertise(node, "/robot/limb/right/endpoint_state")?,
        ],
        grippers: [
            advertise(node, "/robot/end_effector/left_gripper/state")?,
            advertise(node, "/robot/end_effector/right_gripper/state")?,
        ],
        assembly: advertise(node, "/robot/state")?,
    })
}

async fn serve(
    robot: &mut SimRobot,
    inputs: &Inputs,
    outputs: &Outputs,
    log: &NodeLog,
    rate_hz: f64,
) {
    let period = Duration::from_secs_f64(1.0 / rate_hz);
    let mut ticker = tokio::time::interval(period);
    ticker.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let started = Instant::now();
    let mut last_tick = 0.0;
    let mut ticks: u64 = 0;
    let shutdown = shutdown_signal();
    tokio::pin!(shutdown);
    loop {
        let now = started.elapsed().as_secs_f64();
        tokio::select! {
            () = &mut shutdown => return,
            _ = ticker.tick() => {
                robot.step(now, now - last_tick);
                last_tick = now;
                publish_states(robot, outputs, log, now, ticks.is_multiple_of(10));
                ticks += 1;
            }
            r = inputs.joint_commands[0].async_take() => on_joint_command(robot, 0, r, now, log),
            r = inputs.joint_commands[1].async_take() => on_joint_command(robot, 1, r, now, log),
            r = inputs.gripper_commands[0].async_take() => on_gripper_command(robot, 0, r, log),
            r = inputs.gripper_commands[1].async_take() => on_gripper_command(robot, 1, r, log),
            r = inputs.enable.async_take() => match r {
                Ok((msg, _)) => {
                    if msg.data != robot.enabled() {
                        log.info(if msg.data { "enabled" } else { "disabled" });
                    }
                    robot.set_enabled(msg.data);
                }
                Err(e) => log.warn(&format!("dropped an unreadable set_super_enable: {e:?}")),
            },
            r = inputs.faults.async_take() => match r {
                Ok((fault, _)) => match robot.fault(&fault) {
                    Ok(()) => log.warn(&format!("fault injected: {fault:?}")),
                    Err(e) => log.warn(&format!("ignored a fault: {e}")),
                },
                Err(e) => log.warn(&format!("dropped an unreadable fault: {e:?}")),
            },
        }
    }
}

type Taken<T> = Result<(T, ros2_client::MessageInfo), ros2_client::ReadError>;

fn on_joint_command(
    robot: &mut SimRobot,
    side: usize,
    received: Taken<JointCommand>,
    now: f64,
    log: &NodeLog,
) {
    match received {
        Ok((cmd, _)) => {
            if let Err(e) = robot.joint_command(side, &cmd, now) {
                log.warn(&format!("{} joint command refused: {e}", SIDES[side]));
            }
        }
        Err(e) => log.warn(&format!(
            "dropped an unreadable {} joint command: {e:?}",
            SIDES[side]
        )),
    }
}

fn on_gripper_command(
    robot: &mut SimRobot,
    side: usize,
    received: Taken<EndEffectorCommand>,
    log: &NodeLog,
) {
    match received {
        Ok((cmd, _)) => {
            if let Err(e) = robot.gripper_command(side, &cmd) {
                log.warn(&format!("{} gripper: {e}", SIDES[side]));
            }
        }
        Err(e) => log.warn(&format!(
            "dropped an unreadable {} gripper command: {e:?}",
            SIDES[side]
        )),
    }
}

fn publish_states(
    robot: &mut SimRobot,
    outputs: &Outputs,
    log: &NodeLog,
    now: f64,
    with_assembly: bool,
) {
    let stamp = Time::now();
    let mut failures = Vec::new();
    if let Some(state) = robot.joint_state(stamp) {
        failures.extend(
            outputs
                .joint_states
                .publish(state)
                .err()
                .map(|e| format!("{e:?}")),
        );
    }
    for side in 0..2 {
        if let Some(endpoint) = robot.endpoint_state(side, stamp, now) {
            failures.extend(
                outputs.endpoints[side]
                    .publish(endpoint)
                    .err()
                    .map(|e| format!("{e:?}")),
            );
        }
        failures.extend(
            outputs.grippers[side]
                .publish(robot.gripper_state(side, stamp))
                .err()
                .map(|e| format!("{e:?}")),
        );
    }
    if with_assembly {
        failures.extend(
            outputs
                .assembly
                .publish(robot.assembly_state())
                .err()
                .map(|e| format!("{e:?}")),
        );
    }
    if let Some(first) = failures.first() {
        log.warn(&format!("could not publish the state: {first}"));
    }
}
