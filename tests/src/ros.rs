//! A test-side ROS node: publishes tasks and collects statuses over real DDS.
use std::time::Duration;

use fhrc_msgs::msg::{ForcefulTask, TaskStatus};
use fhrc_ros::startup::{MappingSetting, ros_name};
use fhrc_ros::topics::{self, advertise, subscribe, subscribe_with};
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
        let statuses = subscribe::<TaskStatus>(&mut ros.node, names::TASK_STATUS).unwrap();
        let publisher = advertise::<ForcefulTask>(&mut ros.node, names::TASK).unwrap();
        tokio::time::timeout(Duration::from_secs(30), async {
            topics::wait_for_subscription(&ros.node, &publisher).await;
            topics::wait_for_publisher(&ros.node, &statuses).await;
        })
        .await
        .expect("task_intake did not match within 30 s");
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
        topics::wait_for_subscription(&ros.node, &publisher),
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
    let tasks =
        subscribe_with::<ModelledTask>(&mut ros.node, names::TASKS, qos::latched()).unwrap();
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

/// A plain test node that can publish and subscribe any mirrored message on any topic, with the
/// project's default topic QoS.
#[allow(missing_debug_implementations)]
pub struct TestNode {
    ros: Option<RosNode>,
}

impl TestNode {
    /// Starts a node named `name` on `domain`.
    pub fn start(domain: u16, name: &str) -> Self {
        Self {
            ros: Some(RosNode::start(&node_args(domain), name).expect("test node")),
        }
    }

    /// The node, to create other endpoints on.
    pub fn node_mut(&mut self) -> &mut ros2_client::Node {
        &mut self.ros.as_mut().expect("node").node
    }

    /// The node.
    pub fn node(&self) -> &ros2_client::Node {
        &self.ros.as_ref().expect("node").node
    }

    /// A publisher on `topic`.
    pub fn publisher<T>(&mut self, topic: &str) -> Publisher<T>
    where
        T: Message + fhrc_msgs::RosInterface + serde::Serialize,
    {
        advertise(self.node_mut(), topic).unwrap()
    }

    /// A subscription of `topic`.
    pub fn subscription<T>(&mut self, topic: &str) -> Subscription<T>
    where
        T: Message + fhrc_msgs::RosInterface + serde::de::DeserializeOwned + 'static,
    {
        subscribe(self.node_mut(), topic).unwrap()
    }

    /// Waits until `publisher` has matched a subscriber.
    pub async fn wait_matched<T: serde::Serialize>(&self, publisher: &Publisher<T>) {
        let node = &self.ros.as_ref().expect("node").node;
        tokio::time::timeout(
            Duration::from_secs(15),
            topics::wait_for_subscription(node, publisher),
        )
        .await
        .expect("no subscriber matched within 15 s");
        tokio::time::sleep(Duration::from_millis(200)).await;
    }

    /// Stops the node (drop its endpoints first).
    pub async fn close(mut self) {
        if let Some(ros) = self.ros.take() {
            ros.shutdown().await;
        }
    }
}

/// The next sample of `subscription` for which `accept` returns `Some`, within `timeout`.
pub async fn next_matching<T, R>(
    subscription: &Subscription<T>,
    timeout: Duration,
    mut accept: impl FnMut(&T) -> Option<R>,
) -> R
where
    T: Message + 'static,
{
    tokio::time::timeout(timeout, async {
        loop {
            if let Ok((sample, _)) = subscription.async_take().await
                && let Some(result) = accept(&sample)
            {
                return result;
            }
        }
    })
    .await
    .unwrap_or_else(|_| panic!("no matching sample within {timeout:?}"))
}
