//! Waiting for a match when many endpoints match at once (the end-to-end test's clients that
//! never matched the suite). ros2-client 0.12.1's `wait_for_service` re-reads the match table
//! only on a match event of its kind in its own 8-event channel, and the Spinner drops the
//! events that do not fit: after a burst of other matches it misses the server's and never
//! resolves. `fhrc_ros::service::wait_for_service` starts the wait anew until it resolves.
use std::time::Duration;

use fhrc_msgs::msg::TaskStatus;
use fhrc_msgs::srv::{GetTaskRequest, GetTaskResponse};
use fhrc_ros::service::{create_client, create_server, wait_for_service};
use fhrc_ros::topics::{advertise, subscribe, wait_for_publisher};
use fhrc_ros::{RosNode, names};
use fhrc_system_tests::ros::node_args;
use fhrc_system_tests::{fresh_domain, require_isolation};
use ros2_client::ServiceMapping;

/// More matches than a wait's event channel holds (8).
const BURST: usize = 12;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_client_matched_after_a_burst_of_other_matches_is_seen_as_matched() {
    require_isolation();
    let domain = fresh_domain();
    let mut server_node = RosNode::start(&node_args(domain), "matching_server").unwrap();
    let mut client_node = RosNode::start(&node_args(domain), "matching_client").unwrap();
    let topics: Vec<String> = (0..BURST)
        .map(|k| format!("/fhrc/test/burst_{k}"))
        .collect();
    let subscriptions: Vec<_> = topics
        .iter()
        .map(|t| subscribe::<TaskStatus>(&mut client_node.node, t).unwrap())
        .collect();
    let client = create_client::<GetTaskRequest, GetTaskResponse>(
        &mut client_node.node,
        ServiceMapping::Enhanced,
        names::GET_TASK,
    )
    .unwrap();

    // ros2-client's own wait, started (its event channel registered) before the server exists.
    let mut raw = Box::pin(client.wait_for_service(&client_node.node));
    assert!(
        tokio::time::timeout(Duration::from_millis(300), &mut raw)
            .await
            .is_err(),
        "no server yet"
    );
    // A burst of matches fills its channel while it is not polled, then the server matches.
    let publishers: Vec<_> = topics
        .iter()
        .map(|t| advertise::<TaskStatus>(&mut server_node.node, t).unwrap())
        .collect();
    for subscription in &subscriptions {
        tokio::time::timeout(
            Duration::from_secs(15),
            wait_for_publisher(&client_node.node, subscription),
        )
        .await
        .expect("the burst topics match within 15 s");
    }
    let server = create_server::<GetTaskRequest, GetTaskResponse>(
        &mut server_node.node,
        ServiceMapping::Enhanced,
        names::GET_TASK,
    )
    .unwrap();
    tokio::time::timeout(
        Duration::from_secs(15),
        wait_for_service(&client_node.node, &client),
    )
    .await
    .expect("the server matches within 15 s");
    // The match is in the node's table; ros2-client's wait missed it (if this fails, ros2-client
    // was fixed and `fhrc_ros::topics::until_matched` can go).
    assert!(
        tokio::time::timeout(Duration::from_secs(2), &mut raw)
            .await
            .is_err(),
        "ros2-client's wait_for_service resolved after the burst"
    );

    drop(raw);
    drop((server, client, subscriptions, publishers));
    client_node.shutdown().await;
    server_node.shutdown().await;
}
