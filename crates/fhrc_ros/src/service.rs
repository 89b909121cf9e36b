//! Creating service servers and clients, and calling a service. A client waits for the service to match, allows a short grace
//! period (the first request after a match can be lost against some peers, see the ros2-client
//! notes), and retries a call that got no reply within its timeout.
use std::sync::Arc;
use std::time::Duration;

use fhrc_msgs::RosInterface;
use ros2_client::{Client, Message, Node, Server, ServiceMapping};

use crate::qos;
use crate::startup::{NodeLog, StartError, entity_error, ros_name, shutdown_signal};

/// How a service node answers, for [`serve_blocking`].
pub trait BlockingService<Req, Resp>: Send + Sync + 'static {
    /// The reply to one request (bad input gets an error reply, never a panic).
    fn answer(&self, request: &Req) -> Resp;
    /// The reply when answering failed unexpectedly (`reason`: the panic).
    fn internal_error(&self, reason: String) -> Resp;
    /// The line logged for a reply.
    fn describe(&self, response: &Resp) -> String;
}

/// Serves `server` until SIGINT/SIGTERM, answering up to `workers` requests at once (at least
/// one), each on a blocking thread so the node keeps spinning (discovery, further requests) while
/// it computes. Requests are read as they arrive and queued here, not left in the reader (whose
/// history keeps only the last few), and answered in arrival order; a reply goes out as soon as its
/// request is answered (each carries its request's id).
pub async fn serve_blocking<Req, Resp, S>(
    server: &Server<Req, Resp>,
    service: &Arc<S>,
    log: &NodeLog,
    workers: usize,
) where
    Req: Message + Send + 'static,
    Resp: Message + Send + 'static,
    S: BlockingService<Req, Resp>,
{
    use futures::StreamExt;
    let shutdown = shutdown_signal();
    tokio::pin!(shutdown);
    let requests = server.receive_request_stream();
    tokio::pin!(requests);
    let mut queue = std::collections::VecDeque::new();
    let mut in_flight = futures::stream::FuturesUnordered::new();
    loop {
        while in_flight.len() < workers.max(1)
            && let Some((id, request)) = queue.pop_front()
        {
            let worker = Arc::clone(service);
            let answer = tokio::task::spawn_blocking(move || worker.answer(&request));
            in_flight.push(async move { (id, answer.await) });
        }
        tokio::select! {
            () = &mut shutdown => return,
            request = requests.next() => match request {
                Some(Ok(request)) => queue.push_back(request),
                Some(Err(e)) => log.warn(&format!("dropped a request that could not be read: {e:?}")),
                None => return,
            },
            Some((id, answered)) = in_flight.next() => {
                let response = answered.unwrap_or_else(|e| service.internal_error(e.to_string()));
                log.info(&service.describe(&response));
                if let Err(e) = server.async_send_response(id, response).await {
                    log.warn(&format!("could not answer: {e:?}"));
                }
            }
        }
    }
}

/// The number of requests a node answers at once when its config says 0: one per core.
pub fn workers_or_cores(workers: usize) -> usize {
    if workers > 0 {
        workers
    } else {
        std::thread::available_parallelism().map_or(1, std::num::NonZero::get)
    }
}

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

/// Waits until `client` has matched a server: its request reader and its reply writer (see
/// [`crate::topics::until_matched`]: ros2-client's own wait can miss the match).
pub async fn wait_for_service<Req, Resp>(node: &Node, client: &Client<Req, Resp>)
where
    Req: Message + 'static,
    Resp: Message + 'static,
{
    crate::topics::until_matched(|| client.wait_for_service(node)).await;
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
    tokio::time::timeout(options.discovery_timeout, wait_for_service(node, client))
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

/// A client whose calls wait the match grace ([`CallOptions::grace`]) only until one of them was
/// answered: the first request after a match can be lost against some peers, later ones go to a
/// matched server. A node that calls a service many times per request (the plan service's
/// regrasps and stability chunks) saves the grace on every call but the first. A call that fails
/// (no server, no reply: the server may have restarted) re-arms the grace for the next one.
pub struct MatchedClient<Req: Message, Resp: Message> {
    client: Client<Req, Resp>,
    answered: std::sync::atomic::AtomicBool,
}

impl<Req: Message, Resp: Message> std::fmt::Debug for MatchedClient<Req, Resp> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MatchedClient")
            .field("answered", &self.answered)
            .finish_non_exhaustive()
    }
}

impl<Req, Resp> MatchedClient<Req, Resp>
where
    Req: Message + Clone + 'static,
    Resp: Message + 'static,
{
    /// Wraps `client`; its first call waits the grace.
    pub fn new(client: Client<Req, Resp>) -> Self {
        Self {
            client,
            answered: std::sync::atomic::AtomicBool::new(false),
        }
    }

    /// The client itself.
    pub fn client(&self) -> &Client<Req, Resp> {
        &self.client
    }

    /// `options` with no grace once a call was answered.
    pub fn options(&self, options: CallOptions) -> CallOptions {
        if self.answered.load(std::sync::atomic::Ordering::Relaxed) {
            CallOptions {
                grace: Duration::ZERO,
                ..options
            }
        } else {
            options
        }
    }

    /// Records whether a call through [`Self::client`] was answered (a failed one re-arms the
    /// grace).
    pub fn set_answered(&self, answered: bool) {
        self.answered
            .store(answered, std::sync::atomic::Ordering::Relaxed);
    }

    /// [`call`] with the grace only until a call was answered.
    pub async fn call(
        &self,
        node: &Node,
        request: Req,
        options: CallOptions,
    ) -> Result<Resp, CallError> {
        let reply = call(node, &self.client, request, self.options(options)).await;
        self.answered
            .store(reply.is_ok(), std::sync::atomic::Ordering::Relaxed);
        reply
    }
}

/// The size of `message` in CDR (little endian), bytes: what a reply costs on the wire before the
/// DDS headers. Nodes that answer with long trajectories measure them to keep replies compact
/// (unpatched rustdds 0.15.1 lost every reply over about 64 KB; vendor/README.md).
pub fn cdr_size<T: serde::Serialize>(message: &T) -> usize {
    cdr_encoding::to_vec::<T, byteorder::LittleEndian>(message).map_or(usize::MAX, |b| b.len())
}

/// One loopback datagram, bytes, with a margin for the DDS-RPC headers: the largest reply that
/// reaches a peer on an unpatched rustdds (which drops fragmented replies). The plan service's
/// default limit is larger (`operation_graph_planner`'s `max_reply_bytes`, 1 MB: plans with
/// regrasps need it); set it to this for such peers.
pub const MAX_REPLY_BYTES: usize = 60_000;
