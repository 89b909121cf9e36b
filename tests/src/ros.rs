//! A test-side ROS node: publishes tasks and collects statuses over real DDS.
use std::time::Duration;

use fhrc_msgs::msg::{ForcefulTask, TaskStatus};
use fhrc_ros::startup::{MappingSetting, ros_name};
use fhrc_ros::{NodeArgs, RosNode, names, qos};
use ros2_client::{Message, Publisher, Subscription};

/// Node arguments for domain `domain`.
pub fn node_args(domain: u16) -> NodeArgs {
    NodeArgs {
        namespace: "/".into(),
        node_name: None,
        domain_id: domain,
        service_mapping: MappingSetting::Enhanced,
        config: None,
        overrides: vec![],
    }
}

/// A task publisher and status subscriber, as any ROS 2 user process would have.
#[allow(missing_debug_implementations)]
pub struct TaskClient {
    /// The node (keep it alive while publishing).
    pub ros: Option<RosNode>,
    publisher: Option<Publisher<ForcefulTask>>,
    statuses: Option<Subscription<TaskStatus>>,
}

impl TaskClient {
    /// Creates the node and its endpoints and waits for task_intake to match.
    pub async fn connect(domain: u16) -> Self {
        let mut ros = RosNode::start(&node_args(domain), "system_test_client").expect("test node");
        let node = &mut ros.node;
        let task_topic = node
            .create_topic(
                &ros_name(names::TASK).unwrap(),
                fhrc_msgs::message_type_name::<ForcefulTask>(),
                &qos::topic(),
            )
            .unwrap();
        let status_topic = node
            .create_topic(
                &ros_name(names::TASK_STATUS).unwrap(),
                fhrc_msgs::message_type_name::<TaskStatus>(),
                &qos::topic(),
            )
            .unwrap();
        let statuses = node
            .create_subscription::<TaskStatus>(&status_topic, None)
            .unwrap();
        let publisher = node
            .create_publisher::<ForcefulTask>(&task_topic, None)
            .unwrap();
        tokio::time::timeout(Duration::from_secs(15), async {
            publisher.wait_for_subscription(&ros.node).await;
            statuses.wait_for_publisher(&ros.node).await;
        })
        .await
        .expect("task_intake did not match within 15 s");
        tokio::time::sleep(Duration::from_millis(300)).await;
        Self {
            ros: Some(ros),
            publisher: Some(publisher),
            statuses: Some(statuses),
        }
    }

    /// Publishes `task` and returns the status that names its id.
    pub async fn submit(&self, task: ForcefulTask) -> TaskStatus {
        let id = task.id.clone();
        self.publisher
            .as_ref()
            .unwrap()
            .publish(task)
            .expect("publish");
        self.status_for(&id).await
    }

    /// Waits for the status of task `id`.
    pub async fn status_for(&self, id: &str) -> TaskStatus {
        let statuses = self.statuses.as_ref().unwrap();
        tokio::time::timeout(Duration::from_secs(10), async {
            loop {
                if let Ok((status, _)) = statuses.async_take().await
                    && status.task_id == id
                {
                    return status;
                }
            }
        })
        .await
        .unwrap_or_else(|_| panic!("no status for {id} within 10 s"))
    }

    /// Closes the endpoints and the node cleanly.
    pub async fn close(mut self) {
        self.publisher = None;
        self.statuses = None;
        if let Some(ros) = self.ros.take() {
            ros.shutdown().await;
        }
    }
}

/// A message that is NOT a ForcefulTask but is published under its type name: task_intake
/// cannot decode it.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Garbage {
    /// One byte, far too short for a ForcefulTask.
    pub byte: u8,
}

impl Message for Garbage {}

/// Publishes one undecodable sample on `/fhrc/task` from its own node.
pub async fn publish_garbage(domain: u16) {
    let mut ros = RosNode::start(&node_args(domain), "system_test_garbage").expect("garbage node");
    let topic = ros
        .node
        .create_topic(
            &ros_name(names::TASK).unwrap(),
            fhrc_msgs::message_type_name::<ForcefulTask>(),
            &qos::topic(),
        )
        .unwrap();
    let publisher = ros.node.create_publisher::<Garbage>(&topic, None).unwrap();
    let _ = tokio::time::timeout(
        Duration::from_secs(10),
        publisher.wait_for_subscription(&ros.node),
    )
    .await;
    tokio::time::sleep(Duration::from_millis(300)).await;
    publisher.publish(Garbage { byte: 7 }).unwrap();
    tokio::time::sleep(Duration::from_millis(300)).await;
    drop(publisher);
    ros.shutdown().await;
}

/// Subscribes `/fhrc/tasks` (transient-local) as a late-starting planner would and returns the
/// first modelled task with id `id`.
pub async fn late_subscriber_receives(domain: u16, id: &str) -> fhrc_msgs::msg::ModelledTask {
    use fhrc_msgs::msg::ModelledTask;
    let mut ros =
        RosNode::start(&node_args(domain), "system_test_late_planner").expect("late node");
    let topic = ros
        .node
        .create_topic(
            &ros_name(names::TASKS).unwrap(),
            fhrc_msgs::message_type_name::<ModelledTask>(),
            &qos::latched(),
        )
        .unwrap();
    let tasks = ros
        .node
        .create_subscription::<ModelledTask>(&topic, None)
        .unwrap();
    let found = tokio::time::timeout(Duration::from_secs(15), async {
        loop {
            if let Ok((task, _)) = tasks.async_take().await
                && task.id == id
            {
                return task;
            }
        }
    })
    .await
    .unwrap_or_else(|_| panic!("a late subscriber of /fhrc/tasks did not get {id} within 15 s"));
    drop(tasks);
    ros.shutdown().await;
    found
}
