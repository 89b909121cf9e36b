//! Calling `/fhrc/check_stability` with a batch of any size: the configurations are sent in
//! consecutive chunks whose replies stay within the service's `max_entries` (it keeps replies
//! compact; unpatched rustdds 0.15.1 lost replies that need DDS fragmentation), and the answers
//! are joined in order.
use fhrc_msgs::srv::{CheckStabilityRequest as Request, CheckStabilityResponse as Response};
use ros2_client::{Client, Node};

use crate::service::{CallError, CallOptions, call};

/// The service's default `max_entries` (config/stability_service.yaml).
pub const DEFAULT_MAX_ENTRIES: usize = 4096;

/// Checks `request` in chunks of at most `max_entries` configuration x operation entries. A chunk
/// that gets an error reply ends the batch with that reply (its message names the chunk).
pub async fn check_stability_batched(
    node: &Node,
    client: &Client<Request, Response>,
    request: &Request,
    max_entries: usize,
    options: CallOptions,
) -> Result<Response, CallError> {
    let per_chunk = (max_entries / request.operations.len().max(1)).max(1);
    let mut joined = Response {
        num_operations: request.operations.len() as u32,
        ..Default::default()
    };
    for (k, configurations) in request.configurations.chunks(per_chunk).enumerate() {
        let chunk = Request {
            configurations: configurations.to_vec(),
            ..request.clone()
        };
        // The match grace is needed once: later chunks go to the same, matched server.
        let options = if k == 0 {
            options
        } else {
            CallOptions {
                grace: std::time::Duration::ZERO,
                ..options
            }
        };
        let reply = call(node, client, chunk, options).await?;
        if reply.error_code != Response::ERROR_NONE {
            let first = k * per_chunk;
            let message = format!(
                "configurations[{first}..{}]: {}",
                first + configurations.len(),
                reply.message
            );
            return Ok(Response { message, ..reply });
        }
        append(&mut joined, reply);
    }
    joined.message = format!(
        "checked {} configurations x {} operations",
        joined.num_configurations, joined.num_operations
    );
    Ok(joined)
}

fn append(joined: &mut Response, reply: Response) {
    joined.num_configurations += reply.num_configurations;
    joined.stable.extend(reply.stable);
    joined.margin.extend(reply.margin);
    joined.failing_primitive.extend(reply.failing_primitive);
    joined.problems_solved += reply.problems_solved;
    joined.activated += reply.activated;
    joined.blocked += reply.blocked;
    joined.solve_time += reply.solve_time;
}
