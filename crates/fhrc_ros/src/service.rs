//! Creating service servers and clients, and calling a service. A client waits for the service to match, allows a short grace
//! period (the first request after a match can be lost against some peers, see the ros2-client
//! notes), and retries a call that got no reply within its timeout.
use std::time::Duration;

use fhrc_msgs::RosInterface;
use ros2_client::{Client, Message, Node, Server, ServiceMapping};

use crate::qos;
use crate::startup::{StartError, entity_error, ros_name};

/// Creates the server of service `name` (an absolute name such as `/fhrc/get_task`).
pub fn create_server<Req, Resp>(
    node: &mut Node,
    mapping: ServiceMapping,
    name: &str,
) -> Result<Server<Req, Resp>, StartError>
where
    Req: Message + RosInterface + Clone + 'static,
    Resp: Message + 'static,
{
    let service_type = fhrc_msgs::service_type_name::<Req>();
    node.create_server(
        mapping,
        &ros_name(name)?,
        &service_type,
        qos::service(),
        qos::service(),
    )
    .map_err(|e| entity_error(&format!("the server {name}"), e))
}

/// Creates a client of service `name`.
pub fn create_client<Req, Resp>(
    node: &mut Node,
    mapping: ServiceMapping,
    name: &str,
) -> Result<Client<Req, Resp>, StartError>
where
    Req: Message + RosInterface + Clone + 'static,
    Resp: Message + 'static,
{
    let service_type = fhrc_msgs::service_type_name::<Req>();
    node.create_client(
        mapping,
        &ros_name(name)?,
        &service_type,
        qos::service(),
        qos::service(),
    )
    .map_err(|e| entity_error(&format!("the client {name}"), e))
}

/// Timeouts of a service call.
#[derive(Debug, Clone, Copy)]
pub struct CallOptions {
    /// How long to wait for the service to appear.
    pub discovery_timeout: Duration,
    /// Pause after the match before the first request.
    pub grace: Duration,
    /// How long to wait for each reply.
    pub attempt_timeout: Duration,
    /// How many requests to send before giving up.
    pub attempts: u32,
}

impl Default for CallOptions {
    fn default() -> Self {
        Self {
            discovery_timeout: Duration::from_secs(10),
            grace: Duration::from_millis(100),
            attempt_timeout: Duration::from_secs(3),
            attempts: 3,
        }
    }
}

/// Why a call failed.
#[derive(Debug, thiserror::Error)]
pub enum CallError {
    /// No server matched within the discovery timeout.
    #[error("the service did not appear within {0:?}")]
    NotAvailable(Duration),
    /// No reply arrived to any attempt.
    #[error("no reply after {attempts} attempts of {timeout:?}")]
    NoReply { attempts: u32, timeout: Duration },
}

/// Waits for the service, then sends `request` and waits for its reply, retrying on timeout.
pub async fn call<Req, Resp>(
    node: &Node,
    client: &Client<Req, Resp>,
    request: Req,
    options: CallOptions,
) -> Result<Resp, CallError>
where
    Req: Message + Clone + 'static,
    Resp: Message + 'static,
{
    tokio::time::timeout(options.discovery_timeout, client.wait_for_service(node))
        .await
        .map_err(|_| CallError::NotAvailable(options.discovery_timeout))?;
    tokio::time::sleep(options.grace).await;
    for _ in 0..options.attempts.max(1) {
        let reply = tokio::time::timeout(
            options.attempt_timeout,
            client.async_call_service(request.clone()),
        )
        .await;
        if let Ok(Ok(response)) = reply {
            return Ok(response);
        }
    }
    Err(CallError::NoReply {
        attempts: options.attempts.max(1),
        timeout: options.attempt_timeout,
    })
}
