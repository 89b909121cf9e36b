//! A client of the action `/fhrc/execute_plan` (baxter_bridge): sends a plan, reports the
//! feedback as it comes and returns the result.
use std::time::Duration;

use fhrc_msgs::action::{ExecutePlanFeedback, ExecutePlanGoal, ExecutePlanResult};
use futures::StreamExt;
use ros2_client::action::{ActionClient, ActionClientQosPolicies};
use ros2_client::{ActionTypeName, Node, ServiceMapping};

use crate::startup::{StartError, entity_error, ros_name};
use crate::{names, qos};

/// The action client.
pub type ExecuteClient = ActionClient<ExecutePlanGoal, ExecutePlanResult, ExecutePlanFeedback>;

/// Why an execution could not be asked for or followed.
#[derive(Debug, thiserror::Error)]
pub enum ExecuteError {
    /// No bridge matched.
    #[error("/fhrc/execute_plan is not available within {0:?}: is baxter_bridge running?")]
    NotAvailable(Duration),
    /// The goal got no answer or an error.
    #[error("the goal could not be sent: {0}")]
    Goal(String),
    /// The bridge rejected the goal (it runs one plan at a time).
    #[error("baxter_bridge rejected the goal: a plan is already running")]
    Rejected,
    /// The result did not arrive.
    #[error("the result did not arrive: {0}")]
    Result(String),
}

/// Creates the client on `node`.
pub fn create(node: &mut Node, mapping: ServiceMapping) -> Result<ExecuteClient, StartError> {
    let policies = ActionClientQosPolicies {
        goal_service: qos::service(),
        result_service: qos::service(),
        cancel_service: qos::service(),
        feedback_subscription: qos::topic(),
        status_subscription: qos::latched(),
    };
    node.create_action_client(
        mapping,
        &ros_name(names::EXECUTE_PLAN)?,
        &ActionTypeName::new("fhrc_msgs", "ExecutePlan"),
        policies,
    )
    .map_err(|e| entity_error("the execute_plan client", e))
}

/// Sends `goal`, calls `on_feedback` for each feedback and returns the result. The goal is
/// sent once (a lost goal is not resent, so a plan never runs twice); `timeout` bounds the
/// whole execution, operator waits included.
pub async fn execute(
    node: &Node,
    client: &ExecuteClient,
    goal: ExecutePlanGoal,
    discovery_timeout: Duration,
    timeout: Duration,
    mut on_feedback: impl FnMut(&ExecutePlanFeedback),
) -> Result<ExecutePlanResult, ExecuteError> {
    let matched = async {
        crate::service::wait_for_service(node, client.goal_client()).await;
        crate::service::wait_for_service(node, client.result_client()).await;
    };
    tokio::time::timeout(discovery_timeout, matched)
        .await
        .map_err(|_| ExecuteError::NotAvailable(discovery_timeout))?;
    tokio::time::sleep(Duration::from_millis(300)).await;
    let (goal_id, response) =
        tokio::time::timeout(Duration::from_secs(10), client.async_send_goal(goal))
            .await
            .map_err(|_| ExecuteError::Goal("no answer within 10 s".into()))?
            .map_err(|e| ExecuteError::Goal(format!("{e:?}")))?;
    if !response.accepted {
        return Err(ExecuteError::Rejected);
    }
    let feedback = client.feedback_stream(goal_id);
    futures::pin_mut!(feedback);
    let result = client.async_request_result(goal_id);
    futures::pin_mut!(result);
    let deadline = tokio::time::sleep(timeout);
    tokio::pin!(deadline);
    loop {
        tokio::select! {
            () = &mut deadline => return Err(ExecuteError::Result(format!("no result within {timeout:?}"))),
            Some(Ok(f)) = feedback.next() => on_feedback(&f),
            r = &mut result => {
                return r
                    .map(|(_, result)| result)
                    .map_err(|e| ExecuteError::Result(format!("{e:?}")));
            }
        }
    }
}
