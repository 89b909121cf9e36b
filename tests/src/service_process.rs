//! A service node under test: its process on a fresh domain, and a client in the test process.
use std::time::Duration;

use fhrc_msgs::RosInterface;
use fhrc_ros::RosNode;
use fhrc_ros::service::{CallOptions, call, create_client};
use ros2_client::{Client, Message};

use crate::ros::node_args;
use crate::{NodeProcess, fresh_domain};

/// A running service node and a client of its service.
#[allow(missing_debug_implementations)]
pub struct ServiceProcess<Req: Message, Resp: Message> {
    process: NodeProcess,
    ros: RosNode,
    client: Client<Req, Resp>,
    service: String,
    timeout: Duration,
}

impl<Req, Resp> ServiceProcess<Req, Resp>
where
    Req: Message + RosInterface + Clone + 'static,
    Resp: Message + 'static,
{
    /// Starts node `binary` (with `args`) on a fresh domain, waits until it is ready, and creates
    /// a client of `service`; each call waits at most `timeout` for its reply.
    pub fn start(binary: &str, service: &str, args: &[&str], timeout: Duration) -> Self {
        let domain = fresh_domain();
        let process = NodeProcess::spawn(binary, args, domain, &[]);
        process.wait_ready();
        let mut ros = RosNode::start(&node_args(domain), &format!("{binary}_test")).unwrap();
        let client = create_client::<Req, Resp>(&mut ros.node, ros.mapping, service).unwrap();
        Self {
            process,
            ros,
            client,
            service: service.to_owned(),
            timeout,
        }
    }

    /// Calls the service once; panics with the node's output when no reply comes.
    pub async fn call(&self, request: Req) -> Resp {
        let options = CallOptions {
            attempt_timeout: self.timeout,
            attempts: 1,
            ..CallOptions::default()
        };
        match call(&self.ros.node, &self.client, request, options).await {
            Ok(reply) => reply,
            Err(e) => panic!(
                "no reply from {}: {e:?}; the node said:\n{}",
                self.service,
                self.process.output_text()
            ),
        }
    }

    /// The test process's node and client, for calls of its own (e.g. batched).
    pub fn client(&self) -> (&ros2_client::Node, &Client<Req, Resp>) {
        (&self.ros.node, &self.client)
    }

    /// Another client of the service on the test process's node, for calls sent together (a
    /// reply to one of two concurrent calls on one client is read by whichever call reads first).
    pub fn another_client(&mut self) -> Client<Req, Resp> {
        create_client::<Req, Resp>(&mut self.ros.node, self.ros.mapping, &self.service).unwrap()
    }

    /// Closes the client and stops the node, which must exit cleanly.
    pub async fn stop(self) {
        drop(self.client);
        self.ros.shutdown().await;
        assert!(self.process.stop(Duration::from_secs(10)).success());
    }
}
