//! The console's ROS side: it publishes tasks and the person's commands, calls `/fhrc/plan`
//! and `/fhrc/execute_plan`, and folds what the suite publishes into the page's state.
use std::sync::Arc;
use std::time::Duration;

use fhrc_msgs::action::{ExecutePlanFeedback, ExecutePlanGoal};
use fhrc_msgs::baxter_core_msgs::AssemblyState;
use fhrc_msgs::msg::{
    ForcefulTask, ManipulationPlan, OperatorCommand, OperatorPrompt, PlanProgress, TaskStatus,
};
use fhrc_msgs::srv::{PlanTaskRequest, PlanTaskResponse};
use fhrc_msgs::std_msgs::{Bool, Header};
use fhrc_ros::execute_client::{self, ExecuteClient};
use fhrc_ros::service::{CallOptions, call, create_client};
use fhrc_ros::startup::{NodeLog, StartError};
use fhrc_ros::topics::{advertise, subscribe, subscribe_with};
use fhrc_ros::{RosNode, names, qos};
use ros2_client::{Client, Publisher, Subscription};

use crate::state::{Console, ExecutionState, Services};

/// The endpoints the console uses, shared by the web handlers.
pub struct Ros {
    /// The node (its Context is needed for discovery queries).
    pub node: RosNode,
    outputs: Outputs,
    /// Logs to stdout and `/rosout`.
    pub log: NodeLog,
}

/// What the console sends.
struct Outputs {
    task: Publisher<ForcefulTask>,
    operator: Publisher<OperatorCommand>,
    stop: Publisher<Bool>,
    plan: Client<PlanTaskRequest, PlanTaskResponse>,
    execute: ExecuteClient,
}

impl std::fmt::Debug for Ros {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Ros").field("node", &self.node).finish()
    }
}

/// What the console listens to.
pub struct Inputs {
    status: Subscription<TaskStatus>,
    progress: Subscription<PlanProgress>,
    prompt: Subscription<OperatorPrompt>,
    robot: Subscription<AssemblyState>,
}

impl Ros {
    /// Creates the endpoints on a started node.
    pub fn create(mut node: RosNode) -> Result<(Self, Inputs), StartError> {
        let mapping = node.mapping;
        let n = &mut node.node;
        let inputs = Inputs {
            status: subscribe(n, names::TASK_STATUS)?,
            progress: subscribe(n, names::PLAN_PROGRESS)?,
            prompt: subscribe_with(n, names::OPERATOR_PROMPT, qos::latched())?,
            robot: subscribe(n, "/robot/state")?,
        };
        let outputs = Outputs {
            task: advertise(n, names::TASK)?,
            operator: advertise(n, names::OPERATOR)?,
            stop: advertise(n, names::STOP)?,
            plan: create_client(n, mapping, names::PLAN)?,
            execute: execute_client::create(n, mapping)?,
        };
        let log = node.logger();
        let ros = Self { node, outputs, log };
        Ok((ros, inputs))
    }

    /// Removes the endpoints, then the node (in that order, so DDS lets go of each entity).
    pub async fn shutdown(self) {
        let Self { node, outputs, log } = self;
        drop((outputs, log));
        node.shutdown().await;
    }

    /// Publishes a task on `/fhrc/task` once a subscriber (task_intake) has been discovered, so
    /// that the task is not lost on a topic nobody reads yet (it is volatile).
    pub async fn publish_task(
        &self,
        task: ForcefulTask,
        discovery: Duration,
    ) -> Result<(), String> {
        let matched = tokio::time::timeout(
            discovery,
            fhrc_ros::topics::wait_for_subscription(&self.node.node, &self.outputs.task),
        );
        if matched.await.is_err() {
            return Err(format!(
                "nobody subscribes to {} within {discovery:?}: is task_intake running?",
                names::TASK
            ));
        }
        tokio::time::sleep(Duration::from_millis(300)).await;
        self.outputs
            .task
            .publish(task)
            .map_err(|e| format!("could not publish the task: {e:?}"))
    }

    /// Publishes the person's command on `/fhrc/operator`.
    pub fn publish_operator(&self, task_id: &str, command: u8) -> Result<(), String> {
        let message = OperatorCommand {
            header: Header::default(),
            task_id: task_id.to_owned(),
            command,
        };
        self.outputs
            .operator
            .publish(message)
            .map_err(|e| format!("could not publish the command: {e:?}"))
    }

    /// Publishes `true` on `/fhrc/stop`: the bridge holds the robot at once.
    pub fn publish_stop(&self) -> Result<(), String> {
        self.outputs
            .stop
            .publish(Bool { data: true })
            .map_err(|e| format!("could not publish the stop: {e:?}"))
    }

    /// Calls `/fhrc/plan` once (planning is not idempotent in time: no retries).
    pub async fn plan(
        &self,
        request: PlanTaskRequest,
        discovery: Duration,
        timeout: Duration,
    ) -> Result<PlanTaskResponse, String> {
        let options = CallOptions {
            discovery_timeout: discovery,
            attempt_timeout: timeout,
            attempts: 1,
            ..CallOptions::default()
        };
        call(&self.node.node, &self.outputs.plan, request, options)
            .await
            .map_err(|e| format!("{}: {e}: is operation_graph_planner running?", names::PLAN))
    }

    /// Runs `plan` on `/fhrc/execute_plan`, folding the feedback into `console`.
    pub async fn execute(
        &self,
        plan: ManipulationPlan,
        speed_scale: f64,
        console: &Console,
        discovery: Duration,
        timeout: Duration,
    ) -> Result<(u16, String), String> {
        let goal = ExecutePlanGoal {
            plan,
            skip_operator_prompts: false,
            speed_scale,
        };
        let on_feedback =
            |f: &ExecutePlanFeedback| console.update(|s| feedback(&mut s.execution, f));
        execute_client::execute(
            &self.node.node,
            &self.outputs.execute,
            goal,
            discovery,
            timeout,
            on_feedback,
        )
        .await
        .map(|r| (r.error_code, r.message))
        .map_err(|e| e.to_string())
    }

    /// Which nodes are running now, from the endpoints discovered on the DDS domain.
    pub fn services(&self) -> Services {
        let participant = self.node.context.domain_participant();
        let readers: Vec<String> = participant
            .discovered_readers()
            .into_iter()
            .map(|r| r.subscription_topic_data.topic_name().clone())
            .collect();
        let serves = |service: &str| {
            let request_topic = format!("rq{service}Request");
            readers.contains(&request_topic)
        };
        Services {
            task_intake: serves(names::GET_TASK),
            planner: serves(names::PLAN),
            regrasp_planner: serves(names::PLAN_REGRASP),
            comfort_optimiser: serves(names::OPTIMISE_COMFORT),
            bridge: serves(&format!("{}/_action/send_goal", names::EXECUTE_PLAN)),
        }
    }
}

fn feedback(execution: &mut ExecutionState, f: &ExecutePlanFeedback) {
    execution.step = f.step;
    execution.total_steps = f.total_steps;
    execution.operations = f.operation_indices.clone();
    execution.phase = f.phase.clone();
    execution.progress = f.progress;
}

/// Folds the suite's topics into `console` until the node shuts down.
pub async fn listen(inputs: Inputs, console: Console, ros: Arc<Ros>, period: Duration) {
    let mut ticker = tokio::time::interval(period);
    ticker.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    loop {
        tokio::select! {
            r = inputs.status.async_take() => match r {
                Ok((status, _)) => on_status(&console, &status),
                Err(e) => ros.log.warn(&format!("dropped an unreadable task status: {e:?}")),
            },
            r = inputs.progress.async_take() => match r {
                Ok((progress, _)) => on_progress(&console, &progress),
                Err(e) => ros.log.warn(&format!("dropped an unreadable plan progress: {e:?}")),
            },
            r = inputs.prompt.async_take() => match r {
                Ok((prompt, _)) => on_prompt(&console, &prompt),
                Err(e) => ros.log.warn(&format!("dropped an unreadable prompt: {e:?}")),
            },
            r = inputs.robot.async_take() => match r {
                Ok((robot, _)) => on_robot(&console, &robot),
                Err(e) => ros.log.warn(&format!("dropped an unreadable robot state: {e:?}")),
            },
            _ = ticker.tick() => {
                let services = ros.services();
                console.update_if(|s| {
                    let changed = s.services != services;
                    s.services = services;
                    changed
                });
            }
        }
    }
}

fn on_status(console: &Console, status: &TaskStatus) {
    console.update_if(|s| {
        let Some(task) = s.task.as_mut().filter(|t| t.id == status.task_id) else {
            return false;
        };
        let verdict = match status.state {
            TaskStatus::STATE_ACCEPTED => "accepted",
            TaskStatus::STATE_REJECTED => "rejected",
            _ => return false,
        };
        task.status = verdict.into();
        task.message = status.message.clone();
        task.field = status.field.clone();
        true
    });
}

fn on_progress(console: &Console, progress: &PlanProgress) {
    console.update_if(|s| {
        let ours = s.task.as_ref().is_some_and(|t| t.id == progress.task_id);
        if !(ours && s.planning.running) {
            return false;
        }
        s.planning.fraction = progress.fraction;
        s.planning.layer = progress.layer.clone();
        s.planning.message = progress.message.clone();
        true
    });
}

fn on_prompt(console: &Console, prompt: &OperatorPrompt) {
    console.update_if(|s| {
        let ours = s.task.as_ref().is_some_and(|t| t.id == prompt.task_id);
        if !ours {
            return false;
        }
        s.execution.prompt = prompt.text.clone();
        if s.execution.running {
            s.execution.step = prompt.step;
            s.execution.total_steps = prompt.total_steps;
            s.execution.operations = prompt.operation_indices.clone();
        }
        true
    });
}

fn on_robot(console: &Console, robot: &AssemblyState) {
    console.update_if(|s| {
        let changed =
            !s.robot.seen || s.robot.enabled != robot.enabled || s.robot.stopped != robot.stopped;
        s.robot.seen = true;
        s.robot.enabled = robot.enabled;
        s.robot.stopped = robot.stopped;
        changed
    });
}
