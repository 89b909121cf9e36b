//! The ROS side of baxter_bridge: the action server `/fhrc/execute_plan`, the robot's own
//! command and state topics, the person's buttons, the stop topic and a fixed-rate loop that
//! steps the running [`Execution`]; what RViz needs (`/robot_description`, `/tf`) is in
//! [`crate::rviz`].
use std::collections::VecDeque;
use std::sync::Arc;
use std::time::{Duration, Instant};

use fhrc_core::robot::RobotModel;
use fhrc_msgs::action::{ExecutePlanFeedback, ExecutePlanGoal, ExecutePlanResult};
use fhrc_msgs::baxter_core_msgs::{
    AssemblyState, EndEffectorCommand, EndEffectorState, JointCommand,
};
use fhrc_msgs::msg::{ModelledTask, OperatorCommand, OperatorPrompt};
use fhrc_msgs::sensor_msgs::{Image, JointState};
use fhrc_msgs::std_msgs::{Bool, Header};
use fhrc_ros::startup::{NodeLog, StartError, entity_error, ros_name, shutdown_signal};
use fhrc_ros::topics::{advertise, advertise_with, subscribe, subscribe_with};
use fhrc_ros::{NodeArgs, RosNode, config, names, qos};
use ros2_client::action::{
    ActionServerQosPolicies, AsyncActionServer, ExecutingGoalHandle, GoalEndStatus,
};
use ros2_client::{ActionTypeName, Node, Publisher, ServiceMapping, Subscription};

use crate::display::{self, Prompt};
use crate::execution::{Execution, SENDER, Tick, side_name};
use crate::limits::{ARM_DOF, ARM_JOINTS, ArmJoints};
use crate::robot_view::RobotView;
use crate::rviz::{PlanFrames, RvizOutputs};
use crate::script::{ArmPositions, compile};
use crate::settings::Settings;

type Server = AsyncActionServer<ExecutePlanGoal, ExecutePlanResult, ExecutePlanFeedback>;
type Handle = ExecutingGoalHandle<ExecutePlanGoal>;

/// Tasks kept for the head screen.
const KNOWN_TASKS: usize = 32;

struct Inputs {
    joint_states: Subscription<JointState>,
    assembly: Subscription<AssemblyState>,
    grippers: [Subscription<EndEffectorState>; 2],
    operator: Subscription<OperatorCommand>,
    stop: Subscription<Bool>,
    tasks: Subscription<ModelledTask>,
}

struct Outputs {
    joint_commands: [Publisher<JointCommand>; 2],
    grippers: [Publisher<EndEffectorCommand>; 2],
    xdisplay: Publisher<Image>,
    enable: Publisher<Bool>,
    prompt: Publisher<OperatorPrompt>,
    rviz: RvizOutputs,
}

/// The goal being executed.
struct Running {
    execution: Execution,
    handle: Handle,
    task_id: String,
    done_operations: Vec<u32>,
    last_dry_run_print: Option<Instant>,
    frames: PlanFrames,
}

/// Everything the loop owns.
struct Bridge {
    settings: Settings,
    joints: ArmJoints,
    view: RobotView,
    tasks: VecDeque<ModelledTask>,
    running: Option<Running>,
    log: NodeLog,
}

/// Runs the bridge until SIGINT/SIGTERM.
pub async fn run(args: &NodeArgs) -> Result<(), StartError> {
    let settings: Settings = config::load(
        config::node_config_path(args.config.as_deref(), "baxter_bridge.yaml").as_deref(),
        &args.overrides,
    )?;
    settings
        .validate()
        .map_err(|e| entity_error("the settings", e))?;
    let model = RobotModel::from_urdf_file(settings.urdf_path())
        .map_err(|e| entity_error("the robot model", e))?;
    let joints = ArmJoints::from_model(&model).map_err(|e| entity_error("the robot model", e))?;
    let mut ros = RosNode::start(args, "baxter_bridge")?;
    let log = ros.logger();
    let inputs = create_inputs(&mut ros.node)?;
    let outputs = create_outputs(&mut ros.node, &settings.urdf_path())?;
    let server = Arc::new(create_server(&mut ros.node, ros.mapping)?);
    log.info(&format!(
        "ready: {} on {} at {} Hz{}",
        names::EXECUTE_PLAN,
        if settings.dry_run {
            "nothing (dry run: printing what would be sent)"
        } else {
            "/robot/limb/{left,right}/joint_command"
        },
        settings.rate_hz,
        if settings.enable_robot {
            ", enabling the robot when a goal arrives"
        } else {
            ""
        }
    ));
    let mut bridge = Bridge {
        settings,
        joints,
        view: RobotView::default(),
        tasks: VecDeque::new(),
        running: None,
        log: log.clone(),
    };
    serve(&mut bridge, &server, &inputs, &outputs).await;
    if let Some(running) = bridge.running.take() {
        let outcome = running.execution.stop_outcome("the bridge was shut down");
        finish(&server, running.handle, outcome, &log);
    }
    log.info("shutting down");
    tokio::time::sleep(Duration::from_millis(200)).await;
    drop((inputs, outputs, server, bridge, log));
    ros.shutdown().await;
    Ok(())
}

fn create_inputs(node: &mut Node) -> Result<Inputs, StartError> {
    Ok(Inputs {
        joint_states: subscribe(node, "/robot/joint_states")?,
        assembly: subscribe(node, "/robot/state")?,
        grippers: [
            subscribe(node, "/robot/end_effector/left_gripper/state")?,
            subscribe(node, "/robot/end_effector/right_gripper/state")?,
        ],
        operator: subscribe(node, names::OPERATOR)?,
        stop: subscribe(node, names::STOP)?,
        tasks: subscribe_with(node, names::TASKS, qos::latched())?,
    })
}

fn create_outputs(node: &mut Node, urdf: &std::path::Path) -> Result<Outputs, StartError> {
    Ok(Outputs {
        joint_commands: [
            advertise(node, "/robot/limb/left/joint_command")?,
            advertise(node, "/robot/limb/right/joint_command")?,
        ],
        grippers: [
            advertise(node, "/robot/end_effector/left_gripper/command")?,
            advertise(node, "/robot/end_effector/right_gripper/command")?,
        ],
        xdisplay: advertise(node, "/robot/xdisplay")?,
        enable: advertise(node, "/robot/set_super_enable")?,
        prompt: advertise_with(node, names::OPERATOR_PROMPT, qos::latched())?,
        rviz: RvizOutputs::create(node, urdf)?,
    })
}

fn create_server(node: &mut Node, mapping: ServiceMapping) -> Result<Server, StartError> {
    let policies = ActionServerQosPolicies {
        goal_service: qos::service(),
        result_service: qos::service(),
        cancel_service: qos::service(),
        feedback_publisher: qos::topic(),
        status_publisher: qos::latched(),
    };
    let server = node
        .create_action_server(
            mapping,
            &ros_name(names::EXECUTE_PLAN)?,
            &ActionTypeName::new("fhrc_msgs", "ExecutePlan"),
            policies,
        )
        .map_err(|e| entity_error("the action server", e))?;
    Ok(AsyncActionServer::new(server))
}

async fn serve(bridge: &mut Bridge, server: &Arc<Server>, inputs: &Inputs, outputs: &Outputs) {
    let mut ticker = tokio::time::interval(Duration::from_secs_f64(bridge.settings.period()));
    ticker.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let shutdown = shutdown_signal();
    tokio::pin!(shutdown);
    loop {
        tokio::select! {
            () = &mut shutdown => return,
            goal = server.receive_new_goal() => match goal {
                Ok(handle) => bridge.on_goal(server, handle).await,
                Err(e) => bridge.log.warn(&format!("dropped an unreadable goal: {e:?}")),
            },
            cancel = server.receive_cancel_request() => match cancel {
                Ok(cancel) => bridge.on_cancel(server, &cancel).await,
                Err(e) => bridge.log.warn(&format!("dropped an unreadable cancel request: {e:?}")),
            },
            _ = ticker.tick() => bridge.on_tick(server, outputs).await,
            r = inputs.joint_states.async_take() => match r {
                Ok((state, _)) if !bridge.settings.dry_run || bridge.running.is_none() => {
                    if let Err(e) = bridge.view.on_joint_state(&state, Instant::now()) {
                        bridge.log.warn(&format!("dropped a joint state: {e}"));
                    }
                }
                Ok(_) => {}
                Err(e) => bridge.log.warn(&format!("dropped an unreadable joint state: {e:?}")),
            },
            r = inputs.assembly.async_take() => match r {
                Ok((state, _)) => bridge.view.assembly = Some(state),
                Err(e) => bridge.log.warn(&format!("dropped an unreadable /robot/state: {e:?}")),
            },
            r = inputs.grippers[0].async_take() => bridge.on_gripper_state(0, r),
            r = inputs.grippers[1].async_take() => bridge.on_gripper_state(1, r),
            r = inputs.operator.async_take() => match r {
                Ok((command, _)) => bridge.on_operator(server, &command),
                Err(e) => bridge.log.warn(&format!("dropped an unreadable operator command: {e:?}")),
            },
            r = inputs.stop.async_take() => match r {
                Ok((stop, _)) if stop.data => bridge.on_stop(server),
                Ok(_) => {}
                Err(e) => bridge.log.warn(&format!("dropped an unreadable stop: {e:?}")),
            },
            r = inputs.tasks.async_take() => match r {
                Ok((task, _)) => bridge.remember_task(task),
                Err(e) => bridge.log.warn(&format!("dropped an unreadable task: {e:?}")),
            },
        }
    }
}

type Taken<T> = Result<(T, ros2_client::MessageInfo), ros2_client::ReadError>;

impl Bridge {
    async fn on_goal(
        &mut self,
        server: &Arc<Server>,
        handle: ros2_client::action::NewGoalHandle<ExecutePlanGoal>,
    ) {
        if self.running.is_some() {
            self.log
                .warn("rejected a goal: a plan is already running (one at a time)");
            let _ = server.reject_goal(handle).await;
            return;
        }
        let Some(goal) = server.get_new_goal(handle.clone()) else {
            self.log.warn("a goal vanished before it was accepted");
            return;
        };
        let accepted = match server.accept_goal(handle).await {
            Ok(accepted) => accepted,
            Err(e) => return self.log.warn(&format!("could not accept a goal: {e:?}")),
        };
        let executing = match server.start_executing_goal(accepted).await {
            Ok(executing) => executing,
            Err(e) => return self.log.warn(&format!("could not start a goal: {e:?}")),
        };
        let task_id = goal.plan.task_id.clone();
        let frames = PlanFrames::new(&goal.plan);
        let started = compile(&goal.plan, &self.joints)
            .map_err(|e| ExecutePlanResult {
                error_code: ExecutePlanResult::ERROR_BAD_PLAN,
                message: format!("bad plan: {e}"),
                steps_completed: 0,
            })
            .and_then(|script| {
                Execution::new(
                    script,
                    self.joints.clone(),
                    self.settings.clone(),
                    goal.speed_scale,
                    goal.skip_operator_prompts,
                    Instant::now(),
                )
            });
        match started {
            Ok(execution) => {
                self.log.info(&format!(
                    "executing the plan of task {task_id:?}: {} steps, {:.1} s of planned motion",
                    execution.script().total_steps(),
                    execution.script().motion_time
                ));
                self.running = Some(Running {
                    execution,
                    handle: executing,
                    task_id,
                    done_operations: Vec::new(),
                    last_dry_run_print: None,
                    frames,
                });
            }
            Err(outcome) => finish(server, executing, outcome, &self.log),
        }
    }

    async fn on_cancel(
        &mut self,
        server: &Arc<Server>,
        cancel: &ros2_client::action::CancelHandle,
    ) {
        let current = self.running.as_ref().map(|r| r.handle.goal_id());
        let cancelled: Vec<_> = cancel.goals().filter(|g| Some(*g) == current).collect();
        if let Err(e) = server
            .respond_to_cancel_requests(cancel, cancelled.iter().copied())
            .await
        {
            self.log
                .warn(&format!("could not answer a cancel request: {e:?}"));
        }
        if !cancelled.is_empty() {
            self.end(
                server,
                ExecutePlanResult::ERROR_STOPPED,
                "cancelled by the action client",
            );
        }
    }

    fn on_stop(&mut self, server: &Arc<Server>) {
        if self.running.is_some() {
            self.end(
                server,
                ExecutePlanResult::ERROR_STOPPED,
                "stopped by /fhrc/stop: holding",
            );
        } else {
            self.log.info("/fhrc/stop: nothing is running");
        }
    }

    fn on_operator(&mut self, server: &Arc<Server>, command: &OperatorCommand) {
        let Some(running) = &mut self.running else {
            return self
                .log
                .info("an operator command arrived while nothing runs: ignored");
        };
        if !command.task_id.is_empty() && command.task_id != running.task_id {
            return self.log.warn(&format!(
                "ignored an operator command for task {:?} while running {:?}",
                command.task_id, running.task_id
            ));
        }
        match command.command {
            OperatorCommand::ABORT => {
                self.end(
                    server,
                    ExecutePlanResult::ERROR_ABORTED,
                    "the person pressed Abort",
                );
            }
            OperatorCommand::NEXT | OperatorCommand::REGRASP => {
                if !running.execution.operator_next() {
                    self.log.info("a Next/Regrasp press while the robot is not waiting for the person: ignored");
                }
            }
            other => self
                .log
                .warn(&format!("ignored an unknown operator command {other}")),
        }
    }

    fn on_gripper_state(&mut self, side: usize, received: Taken<EndEffectorState>) {
        match received {
            Ok((state, _)) => self.view.grippers[side] = Some(state),
            Err(e) => self.log.warn(&format!(
                "dropped an unreadable {} gripper state: {e:?}",
                side_name(side)
            )),
        }
    }

    fn remember_task(&mut self, task: ModelledTask) {
        self.tasks.retain(|t| t.id != task.id);
        self.tasks.push_back(task);
        while self.tasks.len() > KNOWN_TASKS {
            self.tasks.pop_front();
        }
    }

    /// Ends the running goal with an error; the robot holds (no further command).
    fn end(&mut self, server: &Arc<Server>, code: u16, message: &str) {
        if let Some(mut running) = self.running.take() {
            let outcome = running.execution.stop(code, message.to_string());
            self.log.warn(&format!("execution ended: {message}"));
            finish(server, running.handle, outcome, &self.log);
        }
    }

    async fn on_tick(&mut self, server: &Arc<Server>, outputs: &Outputs) {
        let Some(running) = &mut self.running else {
            return;
        };
        let now = Instant::now();
        let tick = running.execution.tick(&self.view, now);
        running.frames.on_tick(&tick, now, &outputs.rviz, &self.log);
        if self.settings.dry_run
            && let Some(command) = &tick.command
        {
            self.view.set_positions(command, now);
        }
        self.send(&tick, outputs, now);
        if let Some(feedback) = tick.feedback.clone()
            && let Some(running) = &self.running
        {
            let _ = server
                .publish_feedback(running.handle.clone(), feedback)
                .await;
        }
        if let Some(step) = tick.prompt {
            self.show_prompt(step, outputs);
        }
        if let Some(outcome) = tick.outcome
            && let Some(running) = self.running.take()
        {
            finish(server, running.handle, outcome, &self.log);
        }
    }

    fn send(&mut self, tick: &Tick, outputs: &Outputs, now: Instant) {
        let dry_run = self.settings.dry_run;
        if tick.enable {
            self.log
                .info("the robot is disabled: enabling it (/robot/set_super_enable true)");
            if !dry_run {
                publish(
                    &outputs.enable,
                    Bool { data: true },
                    "set_super_enable",
                    &self.log,
                );
            }
        }
        for (side, command) in &tick.grippers {
            if dry_run {
                self.log.info(&format!(
                    "dry run: {} gripper {} {}",
                    side_name(*side),
                    command.command,
                    command.args
                ));
            } else {
                publish(
                    &outputs.grippers[*side],
                    command.clone(),
                    "gripper command",
                    &self.log,
                );
            }
        }
        if let Some(positions) = &tick.command {
            if dry_run {
                self.print_dry_run(positions, now);
            } else {
                for side in 0..2 {
                    publish(
                        &outputs.joint_commands[side],
                        joint_command(positions, side),
                        "joint command",
                        &self.log,
                    );
                }
            }
        }
    }

    fn print_dry_run(&mut self, positions: &ArmPositions, now: Instant) {
        let Some(running) = &mut self.running else {
            return;
        };
        if running
            .last_dry_run_print
            .is_some_and(|at| now.duration_since(at) < Duration::from_secs(1))
        {
            return;
        }
        running.last_dry_run_print = Some(now);
        let text = |side: usize| {
            positions[side * ARM_DOF..(side + 1) * ARM_DOF]
                .iter()
                .map(|q| format!("{q:.3}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        self.log.info(&format!(
            "dry run: would send left joint_command [{}], right [{}] (POSITION_MODE, every {:.0} ms)",
            text(0),
            text(1),
            1000.0 * self.settings.period()
        ));
    }

    fn show_prompt(&mut self, step: usize, outputs: &Outputs) {
        let Some(running) = &mut self.running else {
            return;
        };
        let script = running.execution.script();
        let operations = script.step_operations[step].clone();
        let text = if script.instructions[step].is_empty() {
            format!("Apply operations {operations:?}")
        } else {
            script.instructions[step].clone()
        };
        let total_steps = script.total_steps();
        self.log
            .info(&format!("step {} of {total_steps}: {text}", step + 1));
        let prompt = OperatorPrompt {
            header: Header::now("base"),
            task_id: running.task_id.clone(),
            step: step as u32,
            total_steps: total_steps as u32,
            operation_indices: operations.clone(),
            text: text.clone(),
        };
        publish(&outputs.prompt, prompt, "operator prompt", &self.log);
        if self.settings.head_display && !self.settings.dry_run {
            let task = self.tasks.iter().find(|t| t.id == running.task_id);
            let image = display::render(&Prompt {
                task,
                step,
                total_steps,
                operations: &operations,
                done: &running.done_operations,
                text: &text,
            });
            publish(&outputs.xdisplay, image, "xdisplay", &self.log);
        }
        running.done_operations.extend(operations);
    }
}

impl Execution {
    /// The outcome of a stop with `message`.
    fn stop_outcome(mut self, message: &str) -> ExecutePlanResult {
        self.stop(ExecutePlanResult::ERROR_STOPPED, message.to_string())
    }
}

/// A POSITION_MODE command for one arm (0 left, 1 right).
pub fn joint_command(positions: &ArmPositions, side: usize) -> JointCommand {
    let range = side * ARM_DOF..(side + 1) * ARM_DOF;
    JointCommand {
        mode: JointCommand::POSITION_MODE,
        command: positions[range.clone()].to_vec(),
        names: ARM_JOINTS[range].iter().map(|s| s.to_string()).collect(),
    }
}

fn publish<T: serde::Serialize + std::fmt::Debug>(
    publisher: &Publisher<T>,
    message: T,
    what: &str,
    log: &NodeLog,
) {
    if let Err(e) = publisher.publish(message) {
        log.warn(&format!("could not publish a {what}: {e:?}"));
    }
}

/// Sends the result on its own task: the result service answers when the client asks for it.
fn finish(server: &Arc<Server>, handle: Handle, outcome: ExecutePlanResult, log: &NodeLog) {
    let status = match outcome.error_code {
        ExecutePlanResult::ERROR_NONE => GoalEndStatus::Succeeded,
        ExecutePlanResult::ERROR_STOPPED => GoalEndStatus::Canceled,
        _ => GoalEndStatus::Aborted,
    };
    log.info(&format!(
        "result: code {} after {} steps: {}",
        outcome.error_code, outcome.steps_completed, outcome.message
    ));
    let server = Arc::clone(server);
    let log = log.clone();
    let _ = SENDER;
    tokio::spawn(async move {
        let sent = tokio::time::timeout(
            Duration::from_secs(60),
            server.send_result_response(handle, status, outcome),
        )
        .await;
        match sent {
            Ok(Ok(())) => {}
            Ok(Err(e)) => log.warn(&format!("could not send a result: {e:?}")),
            Err(_) => log.warn("no client asked for the result within 60 s"),
        }
    });
}
