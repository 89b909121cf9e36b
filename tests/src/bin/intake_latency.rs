//! Experiment: publish-to-status latency of task_intake over DDS between two processes, against
//! a baseline measured in the same run: the round trip of the `/fhrc/get_task` service between
//! the same two processes (DDS there and back, no task work). Prints a table.
//!
//! Run inside the isolated namespace after a release build:
//! `launch_scripts/isolated target/release/intake_latency [samples]`
use std::time::{Duration, Instant};

use fhrc_msgs::msg::TaskStatus;
use fhrc_msgs::srv::{GetTaskRequest, GetTaskResponse};
use fhrc_ros::names;
use fhrc_ros::service::{CallOptions, call, create_client};
use fhrc_system_tests::ros::TaskClient;
use fhrc_system_tests::tasks::puncture_circle;
use fhrc_system_tests::{NodeProcess, fresh_domain, require_isolation};

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

fn summary(name: &str, mut micros: Vec<f64>) -> (f64, f64) {
    micros.sort_by(f64::total_cmp);
    let (median, p99) = (percentile(&micros, 0.5), percentile(&micros, 0.99));
    println!(
        "| {name:<40} | {:>6} | {median:>10.0} | {p99:>10.0} |",
        micros.len()
    );
    (median, p99)
}

#[tokio::main]
async fn main() {
    require_isolation();
    let samples: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(200);
    let domain = fresh_domain();
    let store = tempfile::tempdir().unwrap();
    let store_arg = format!("store_dir={}", store.path().display());
    let history_arg = format!("history={}", samples + 10);
    let intake = NodeProcess::spawn(
        "task_intake",
        &["--set", &store_arg, "--set", &history_arg],
        domain,
        &[],
    );
    intake.wait_ready();
    let mut client = TaskClient::connect(domain).await;

    let mut publish_to_status = Vec::with_capacity(samples);
    for k in 0..samples {
        let started = Instant::now();
        let status = client
            .submit(puncture_circle(&format!("latency-{k}")))
            .await;
        publish_to_status.push(started.elapsed().as_secs_f64() * 1e6);
        assert_eq!(status.state, TaskStatus::STATE_ACCEPTED, "{status:?}");
    }

    let ros = client.ros.as_mut().unwrap();
    let get_task = create_client::<GetTaskRequest, GetTaskResponse>(
        &mut ros.node,
        ros.mapping,
        names::GET_TASK,
    )
    .unwrap();
    let options = CallOptions {
        attempt_timeout: Duration::from_secs(2),
        ..CallOptions::default()
    };
    call(&ros.node, &get_task, GetTaskRequest::default(), options)
        .await
        .unwrap();
    let mut service_rtt = Vec::with_capacity(samples);
    for _ in 0..samples {
        let started = Instant::now();
        let reply = get_task
            .async_call_service(GetTaskRequest {
                task_id: "latency-0".into(),
            })
            .await
            .unwrap();
        service_rtt.push(started.elapsed().as_secs_f64() * 1e6);
        assert!(reply.found);
    }

    println!("\ntask_intake latency, two processes over DDS (loopback), 20-operation task, µs");
    println!(
        "| {:<40} | {:>6} | {:>10} | {:>10} |",
        "measure", "n", "median", "p99"
    );
    println!("|{:-<42}|{:-<8}|{:-<12}|{:-<12}|", "", "", "", "");
    let (median, p99) = summary("publish ForcefulTask -> TaskStatus", publish_to_status);
    let (base_median, base_p99) = summary("baseline: get_task service round trip", service_rtt);
    println!(
        "ratio to baseline: median {:.2}x, p99 {:.2}x",
        median / base_median,
        p99 / base_p99
    );

    drop(get_task);
    client.close().await;
    assert!(intake.stop(Duration::from_secs(10)).success());
}
