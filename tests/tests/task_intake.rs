//! System tests of task_intake: real processes over DDS in the isolated namespace.
use std::time::Duration;

use fhrc_msgs::geometry_msgs::Quaternion;
use fhrc_msgs::msg::{OperationModel, TaskStatus};
use fhrc_system_tests::ros::{TaskClient, late_subscriber_receives, publish_garbage};
use fhrc_system_tests::tasks::drilling_task;
use fhrc_system_tests::{NodeProcess, fresh_domain, require_isolation, run_to_end, workspace_root};

const STOP: Duration = Duration::from_secs(10);

fn start_intake(domain: u16, store: &std::path::Path, extra: &[&str]) -> NodeProcess {
    let store_arg = format!("store_dir={}", store.display());
    let mut args = vec!["--set", &store_arg];
    args.extend_from_slice(extra);
    let node = NodeProcess::spawn("task_intake", &args, domain, &[]);
    node.wait_ready();
    node
}

fn assert_rejected(status: &TaskStatus, code: u16, field: &str) {
    assert_eq!(status.state, TaskStatus::STATE_REJECTED, "{status:?}");
    assert_eq!(status.error_code, code, "{status:?}");
    assert_eq!(status.field, field, "{status:?}");
    assert!(
        status.message.contains(field),
        "the message should name {field}: {status:?}"
    );
}

#[test]
fn circular_cut_from_the_cli_is_accepted_and_listed() {
    require_isolation();
    let domain = fresh_domain();
    let store = tempfile::tempdir().unwrap();
    let intake = start_intake(domain, store.path(), &[]);
    let task_file = workspace_root().join("config/tasks/circular_cut.yaml");
    let task_file = task_file.to_str().unwrap();
    let (status, output) = run_to_end(
        "fhrc",
        &["task", "publish", task_file, "--id", "demo-1"],
        domain,
        Duration::from_secs(30),
    );
    assert!(status.success(), "publish failed: {output}");
    assert!(output.contains("demo-1: ACCEPTED"), "{output}");
    let (status, output) = run_to_end(
        "fhrc",
        &["task", "list", "--id", "demo-1"],
        domain,
        Duration::from_secs(30),
    );
    assert!(status.success(), "list failed: {output}");
    assert!(output.contains("20 operations"), "{output}");
    assert!(intake.stop(STOP).success());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn invalid_tasks_are_rejected_naming_the_field_and_the_node_keeps_serving() {
    require_isolation();
    let domain = fresh_domain();
    let store = tempfile::tempdir().unwrap();
    let mut intake = start_intake(domain, store.path(), &["--set", "limits.max_operations=5"]);
    let client = TaskClient::connect(domain).await;

    let mut nan_force = drilling_task("nan-force");
    nan_force.operations[0].use_default_model = false;
    nan_force.operations[0].model = OperationModel {
        fz: f64::NAN,
        fx: 1.0,
        fy: 1.0,
        tz: 0.0,
        n_primitives: 4,
    };
    assert_rejected(
        &client.submit(nan_force).await,
        TaskStatus::ERROR_NON_FINITE,
        "operations[0].model.fz",
    );

    let mut unknown_type = drilling_task("unknown-type");
    unknown_type.operations[0].r#type = 42;
    assert_rejected(
        &client.submit(unknown_type).await,
        TaskStatus::ERROR_UNKNOWN_OPERATION_TYPE,
        "operations[0].type",
    );

    let mut no_operations = drilling_task("no-operations");
    no_operations.operations.clear();
    assert_rejected(
        &client.submit(no_operations).await,
        TaskStatus::ERROR_NO_OPERATIONS,
        "operations",
    );

    let mut too_many = drilling_task("too-many");
    too_many.operations = vec![too_many.operations[0].clone(); 6];
    assert_rejected(
        &client.submit(too_many).await,
        TaskStatus::ERROR_TOO_MANY_OPERATIONS,
        "operations",
    );

    let mut bad_quaternion = drilling_task("bad-quaternion");
    bad_quaternion.operations[0].pose.orientation = Quaternion {
        x: 0.5,
        y: 0.0,
        z: 0.0,
        w: 0.5,
    };
    assert_rejected(
        &client.submit(bad_quaternion).await,
        TaskStatus::ERROR_BAD_QUATERNION,
        "operations[0].pose.orientation",
    );

    let mut off_surface = drilling_task("off-surface");
    off_surface.operations[0].pose.position.z = 0.2;
    let status = client.submit(off_surface).await;
    assert_eq!(
        (status.state, status.error_code),
        (TaskStatus::STATE_REJECTED, TaskStatus::ERROR_OFF_SURFACE),
        "{status:?}"
    );
    assert!(status.field.starts_with("operations[0]"), "{status:?}");

    publish_garbage(domain).await;
    let status = client.submit(drilling_task("valid-after-errors")).await;
    assert_eq!(status.state, TaskStatus::STATE_ACCEPTED, "{status:?}");
    assert!(intake.is_running());
    intake.wait_for_line("could not be read", Duration::from_secs(5));
    client.close().await;
    assert!(intake.stop(STOP).success());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn restarted_intake_still_serves_a_persisted_task() {
    require_isolation();
    let domain = fresh_domain();
    let store = tempfile::tempdir().unwrap();
    let intake = start_intake(domain, store.path(), &[]);
    let client = TaskClient::connect(domain).await;
    let status = client.submit(drilling_task("persisted")).await;
    assert_eq!(status.state, TaskStatus::STATE_ACCEPTED, "{status:?}");
    client.close().await;
    assert!(
        intake.stop(STOP).success(),
        "task_intake did not exit cleanly on SIGTERM"
    );

    let restarted = start_intake(domain, store.path(), &[]);
    let (status, output) = tokio::task::spawn_blocking(move || {
        run_to_end(
            "fhrc",
            &["task", "list", "--id", "persisted"],
            domain,
            Duration::from_secs(30),
        )
    })
    .await
    .unwrap();
    assert!(status.success(), "{output}");
    assert!(
        output.contains("persisted") && output.contains("1 operations"),
        "{output}"
    );
    assert!(restarted.stop(STOP).success());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn planner_started_later_still_receives_the_modelled_task() {
    require_isolation();
    let domain = fresh_domain();
    let store = tempfile::tempdir().unwrap();
    let intake = start_intake(domain, store.path(), &[]);
    let client = TaskClient::connect(domain).await;
    assert_eq!(
        client.submit(drilling_task("for-the-planner")).await.state,
        TaskStatus::STATE_ACCEPTED
    );
    client.close().await;
    let task = late_subscriber_receives(domain, "for-the-planner").await;
    assert_eq!(task.operations.len(), 1);
    assert_eq!(
        task.operations[0].primitives_tool.len(),
        4,
        "the conic model gives nF = 4 primitive wrenches"
    );
    assert!(
        (task.operations[0].operation.model.fz - 19.0).abs() < 1e-12,
        "drilling model of the thesis"
    );
    assert!(intake.stop(STOP).success());
}
