//! The subcommands.
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use fhrc_msgs::msg::{ForcefulTask, TaskStatus};
use fhrc_msgs::srv::{GetTaskRequest, GetTaskResponse};
use fhrc_ros::service::{CallOptions, call, create_client};
use fhrc_ros::topics::{advertise, subscribe, wait_for_publisher, wait_for_subscription};
use fhrc_ros::{NodeArgs, RosNode, names};

use crate::task_file;

/// Where the task to publish comes from.
#[derive(Debug)]
pub struct TaskSource {
    /// A task file.
    pub file: Option<PathBuf>,
    /// A pattern name.
    pub pattern: Option<String>,
    /// Pattern parameters.
    pub params: Vec<String>,
    /// Pattern seed.
    pub seed: u64,
}

pub fn load_task(source: &TaskSource) -> Result<ForcefulTask, String> {
    match (&source.file, &source.pattern) {
        (Some(file), _) => task_file::read(file),
        (None, Some(name)) => {
            let pattern = task_file::pattern_from_args(name, &source.params)?;
            task_file::from_pattern(&pattern, source.seed)
        }
        (None, None) => Err("give a task file or --pattern".into()),
    }
}

fn fresh_id() -> String {
    let millis = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap_or_default()
        .as_millis();
    format!("cli-{millis}-{}", std::process::id())
}

/// `fhrc task publish`: exit 0 when ACCEPTED, 1 when REJECTED, 2 on error or timeout.
pub async fn publish(
    args: &NodeArgs,
    source: &TaskSource,
    id: Option<String>,
    timeout: f64,
) -> Result<ExitCode, String> {
    let mut task = load_task(source)?;
    if let Some(id) = id {
        task.id = id;
    }
    if task.id.is_empty() {
        task.id = fresh_id();
    }
    let wait = Duration::from_secs_f64(timeout.max(0.1));
    let status = publish_and_wait(args, task, wait).await?;
    println!(
        "{}: {} (error_code {}{})",
        status.task_id,
        state_name(status.state),
        status.error_code,
        field_note(&status)
    );
    println!("{}", status.message);
    Ok(if status.state == TaskStatus::STATE_ACCEPTED {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn field_note(status: &TaskStatus) -> String {
    if status.field.is_empty() {
        String::new()
    } else {
        format!(", field {}", status.field)
    }
}

async fn publish_and_wait(
    args: &NodeArgs,
    task: ForcefulTask,
    wait: Duration,
) -> Result<TaskStatus, String> {
    let mut ros = RosNode::start(args, &format!("fhrc_cli_{}", std::process::id()))
        .map_err(|e| e.to_string())?;
    let statuses =
        subscribe::<TaskStatus>(&mut ros.node, names::TASK_STATUS).map_err(|e| e.to_string())?;
    let publisher =
        advertise::<ForcefulTask>(&mut ros.node, names::TASK).map_err(|e| e.to_string())?;
    let id = task.id.clone();
    let outcome = tokio::time::timeout(wait, async {
        wait_for_subscription(&ros.node, &publisher).await;
        wait_for_publisher(&ros.node, &statuses).await;
        tokio::time::sleep(Duration::from_millis(200)).await;
        publisher
            .publish(task)
            .map_err(|e| format!("publish failed: {e:?}"))?;
        loop {
            match statuses.async_take().await {
                Ok((status, _)) if status.task_id == id => return Ok(status),
                Ok(_) => {}
                Err(e) => eprintln!("fhrc: ignored an unreadable status: {e:?}"),
            }
        }
    })
    .await;
    drop((statuses, publisher));
    ros.shutdown().await;
    outcome.map_err(|_| {
        format!("no status for task {id} within {wait:?}: is task_intake running on this domain?")
    })?
}

fn state_name(state: u8) -> &'static str {
    match state {
        TaskStatus::STATE_ACCEPTED => "ACCEPTED",
        TaskStatus::STATE_REJECTED => "REJECTED",
        TaskStatus::STATE_PLANNING => "PLANNING",
        TaskStatus::STATE_PLANNED => "PLANNED",
        TaskStatus::STATE_EXECUTING => "EXECUTING",
        TaskStatus::STATE_DONE => "DONE",
        TaskStatus::STATE_FAILED => "FAILED",
        TaskStatus::STATE_ABORTED => "ABORTED",
        _ => "UNKNOWN",
    }
}

/// `fhrc task list`.
pub async fn list(args: &NodeArgs, id: Option<String>, timeout: f64) -> Result<ExitCode, String> {
    let mut ros = RosNode::start(args, &format!("fhrc_cli_{}", std::process::id()))
        .map_err(|e| e.to_string())?;
    let client = create_client::<GetTaskRequest, GetTaskResponse>(
        &mut ros.node,
        ros.mapping,
        names::GET_TASK,
    )
    .map_err(|e| e.to_string())?;
    let options = CallOptions {
        discovery_timeout: Duration::from_secs_f64(timeout.max(0.1)),
        ..CallOptions::default()
    };
    let request = GetTaskRequest {
        task_id: id.clone().unwrap_or_default(),
    };
    let response = call(&ros.node, &client, request, options).await;
    drop(client);
    ros.shutdown().await;
    let response = response.map_err(|e| format!("{}: {e}", names::GET_TASK))?;
    print_listing(&response, id.is_some());
    Ok(if response.error_code == GetTaskResponse::ERROR_NONE {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn print_listing(response: &GetTaskResponse, show_task: bool) {
    if !show_task {
        println!("{} tasks:", response.task_ids.len());
        response.task_ids.iter().for_each(|id| println!("  {id}"));
        return;
    }
    if !response.found {
        println!("{}", response.message);
        return;
    }
    let task = &response.task;
    println!(
        "{} ({}), object {}: {} operations",
        task.id,
        task.description,
        task.object.name,
        task.operations.len()
    );
    for op in &task.operations {
        let p = &op.operation.pose.position;
        println!(
            "  [{:>3}] type {} {:<12} at ({:+.3}, {:+.3}, {:+.3}) fz {:.1} N, {} primitives",
            op.index,
            op.operation.r#type,
            op.operation.name,
            p.x,
            p.y,
            p.z,
            op.operation.model.fz,
            op.primitives_tool.len()
        );
    }
}

/// `fhrc task patterns`.
pub fn patterns() -> Result<ExitCode, String> {
    for name in fhrc_core::task::TaskPattern::names() {
        println!("{name}");
    }
    Ok(ExitCode::SUCCESS)
}
