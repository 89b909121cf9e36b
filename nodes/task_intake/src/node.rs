//! The ROS side of task_intake: entities, the event loop and shutdown.
use fhrc_core::task::OperationLibrary;
use fhrc_msgs::msg::{ForcefulTask, ModelledTask, TaskStatus};
use fhrc_msgs::srv::{GetTaskRequest, GetTaskResponse};
use fhrc_ros::startup::{NodeLog, StartError, entity_error, shutdown_signal};
use fhrc_ros::topics::{advertise, advertise_with, subscribe};
use fhrc_ros::{NodeArgs, RosNode, config, names, qos, service};
use ros2_client::{Node, Publisher, Server, Subscription};

use crate::intake::TaskIntake;
use crate::settings::Settings;
use crate::store::TaskStore;

struct Endpoints {
    tasks_in: Subscription<ForcefulTask>,
    status_out: Publisher<TaskStatus>,
    modelled_out: Publisher<ModelledTask>,
    get_task: Server<GetTaskRequest, GetTaskResponse>,
}

/// Runs the node until SIGINT/SIGTERM.
pub async fn run(args: &NodeArgs) -> Result<(), StartError> {
    let settings: Settings = config::load(
        config::node_config_path(args.config.as_deref(), "task_intake.yaml").as_deref(),
        &args.overrides,
    )?;
    let mut ros = RosNode::start(args, "task_intake")?;
    let log = ros.logger();
    let mut intake = build_intake(&settings, &log)?;
    let endpoints = create_endpoints(&mut ros.node, ros.mapping)?;
    republish_held_tasks(&intake, &endpoints, &log);
    log.info(&format!(
        "ready: listening on {} ({} tasks held)",
        names::TASK,
        intake.tasks().count()
    ));
    serve(&mut intake, &endpoints, &log).await;
    log.info("shutting down");
    drop((endpoints, log));
    ros.shutdown().await;
    Ok(())
}

fn build_intake(settings: &Settings, log: &NodeLog) -> Result<TaskIntake, StartError> {
    let library = load_library(settings)?;
    let dir = settings.resolved_store_dir();
    let (store, warnings) =
        TaskStore::open(&dir, settings.history).map_err(|e| entity_error("the task store", e))?;
    for warning in warnings {
        log.warn(&warning);
    }
    Ok(TaskIntake::new(library, settings.limits, store))
}

fn load_library(settings: &Settings) -> Result<OperationLibrary, StartError> {
    config::operation_library(&settings.operations_file)
        .map_err(|e| entity_error("the operation library", e))
}

fn create_endpoints(
    node: &mut Node,
    mapping: ros2_client::ServiceMapping,
) -> Result<Endpoints, StartError> {
    Ok(Endpoints {
        tasks_in: subscribe(node, names::TASK)?,
        status_out: advertise(node, names::TASK_STATUS)?,
        modelled_out: advertise_with(node, names::TASKS, qos::latched())?,
        get_task: service::create_server(node, mapping, names::GET_TASK)?,
    })
}

fn republish_held_tasks(intake: &TaskIntake, endpoints: &Endpoints, log: &NodeLog) {
    for task in intake.tasks() {
        if let Err(e) = endpoints.modelled_out.publish(task.clone()) {
            log.warn(&format!("could not republish {}: {e:?}", task.id));
        }
    }
}

async fn serve(intake: &mut TaskIntake, endpoints: &Endpoints, log: &NodeLog) {
    let shutdown = shutdown_signal();
    tokio::pin!(shutdown);
    loop {
        tokio::select! {
            () = &mut shutdown => return,
            received = endpoints.tasks_in.async_take() => match received {
                Ok((task, _)) => handle_task(intake, endpoints, log, &task),
                Err(e) => log.warn(&format!("dropped a task message that could not be read: {e:?}")),
            },
            request = endpoints.get_task.async_receive_request() => match request {
                Ok((id, request)) => {
                    let response = intake.get(&request);
                    if let Err(e) = endpoints.get_task.async_send_response(id, response).await {
                        log.warn(&format!("could not answer get_task: {e:?}"));
                    }
                }
                Err(e) => log.warn(&format!("dropped a get_task request that could not be read: {e:?}")),
            },
        }
    }
}

fn handle_task(intake: &mut TaskIntake, endpoints: &Endpoints, log: &NodeLog, task: &ForcefulTask) {
    let outcome = intake.receive(task);
    log.info(&outcome.status.message);
    if let Some(modelled) = outcome.accepted
        && let Err(e) = endpoints.modelled_out.publish(modelled)
    {
        log.warn(&format!("could not publish the modelled task: {e:?}"));
    }
    if let Err(e) = endpoints.status_out.publish(outcome.status) {
        log.warn(&format!("could not publish the status: {e:?}"));
    }
}
