//! Experiment: the batch of thesis 6.4 through `/fhrc/check_stability` — 1172 chapter-6 candidate
//! configurations on the L-shaped structure (`fhrc_core::graph::contact_candidates`, seed 1) x the
//! 28 operations of the stool task x 4 primitive forces — with containment off (Algorithm 3) and on
//! (Algorithm 4) in the same run: identical matrices, both times and the ratio. The batch goes in chunks of at most 4096 entries (the service's reply limit). Run inside the isolated namespace after a release build:
//! `launch_scripts/isolated target/release/stability_batch [configurations]`
use std::time::{Duration, Instant};

use fhrc_core::graph::contact_candidates::{ContactCandidateSettings, contact_candidates};
use fhrc_core::robot::RobotModel;
use fhrc_core::robot::collision::Environment;
use fhrc_core::task::{OperationLibrary, TaskPattern, model_task};
use fhrc_msgs::msg::Configuration;
use fhrc_msgs::srv::{CheckStabilityRequest as Request, CheckStabilityResponse as Response};
use fhrc_ros::convert::{BaxterArms, candidate_to_msg};
use fhrc_ros::convert::{modelled_operation_to_msg, object_to_msg};
use fhrc_ros::service::{CallOptions, create_client};
use fhrc_ros::stability_client::{DEFAULT_MAX_ENTRIES, check_stability_batched};
use fhrc_ros::{RosNode, names};
use fhrc_system_tests::ros::node_args;
use fhrc_system_tests::workspace_root;
use fhrc_system_tests::{NodeProcess, fresh_domain, require_isolation};
use rand::SeedableRng;

/// The stool task (28 operations) on the thesis' foam board, as a request without configurations.
pub fn stool_request() -> Request {
    let task = TaskPattern::from_name("stool_fabrication")
        .unwrap()
        .generate(0)
        .unwrap();
    let modelled = model_task(&task, &OperationLibrary::thesis()).unwrap();
    Request {
        object: object_to_msg(&task.object),
        operations: modelled
            .operations
            .iter()
            .map(modelled_operation_to_msg)
            .collect(),
        ..Default::default()
    }
}

/// `count` chapter-6 candidates of the thesis board on `config/environments/l_shape.yaml`.
fn l_shape_candidates(count: usize) -> Vec<Configuration> {
    let path = workspace_root().join("config/environments/l_shape.yaml");
    let environment = Environment::from_yaml_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let object = TaskPattern::from_name("stool_fabrication")
        .unwrap()
        .generate(0)
        .unwrap()
        .object;
    let settings = ContactCandidateSettings {
        count,
        ..ContactCandidateSettings::default()
    };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let candidates = contact_candidates(&environment, &object, &settings, &mut rng).unwrap();
    let arms = BaxterArms::new(&RobotModel::baxter().unwrap()).unwrap();
    candidates
        .iter()
        .map(|c| candidate_to_msg(c, &arms))
        .collect()
}

#[tokio::main]
async fn main() {
    require_isolation();
    let count: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1172);
    let domain = fresh_domain();
    let service = NodeProcess::spawn("stability_service", &[], domain, &[]);
    service.wait_ready();
    let mut ros = RosNode::start(&node_args(domain), "stability_batch").unwrap();
    let client =
        create_client::<Request, Response>(&mut ros.node, ros.mapping, names::CHECK_STABILITY)
            .unwrap();
    let options = CallOptions {
        attempt_timeout: Duration::from_secs(
            std::env::var("FHRC_BATCH_TIMEOUT")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(600),
        ),
        attempts: 1,
        ..CallOptions::default()
    };
    let request = Request {
        configurations: l_shape_candidates(count),
        ..stool_request()
    };
    let mut rows = Vec::new();
    for use_containment in [false, true] {
        let started = Instant::now();
        let batch = Request {
            use_containment,
            ..request.clone()
        };
        let reply =
            check_stability_batched(&ros.node, &client, &batch, DEFAULT_MAX_ENTRIES, options)
                .await
                .unwrap_or_else(|e| {
                    panic!("{e}; stability_service printed:\n{}", service.output_text())
                });
        assert_eq!(reply.error_code, Response::ERROR_NONE, "{}", reply.message);
        rows.push((use_containment, started.elapsed().as_secs_f64(), reply));
    }
    assert_eq!(
        rows[0].2.stable, rows[1].2.stable,
        "containment changed the verdicts"
    );
    print_table(count, request.operations.len(), &rows);
    drop(client);
    ros.shutdown().await;
    assert!(service.stop(Duration::from_secs(10)).success());
}

fn print_table(configurations: usize, operations: usize, rows: &[(bool, f64, Response)]) {
    let stable = rows[0].2.stable.iter().filter(|s| **s).count();
    println!(
        "\n{configurations} chapter-6 candidates on l_shape x {operations} operations (stool task), conic model nF = 4, exact cones"
    );
    println!("stable entries: {stable} of {}", rows[0].2.stable.len());
    println!(
        "| FindStableConfigs | QPs solved | activated | blocked | service time (s) | round trip (s) |"
    );
    println!("|---|---|---|---|---|---|");
    for (containment, round_trip, reply) in rows {
        let name = if *containment {
            "containment (Alg. 4)"
        } else {
            "naive (Alg. 3)"
        };
        println!(
            "| {name} | {} | {} | {} | {:.2} | {:.2} |",
            reply.problems_solved, reply.activated, reply.blocked, reply.solve_time, round_trip
        );
    }
    println!(
        "identical matrices: yes; naive / containment time: {:.2}x",
        rows[0].2.solve_time / rows[1].2.solve_time
    );
}
