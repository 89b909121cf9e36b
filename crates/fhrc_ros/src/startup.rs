//! Node start-up shared by every fhrc process: one ros2-client Context per node (two Nodes in
//! one Context steal each other's match events), the domain id, the discovery range, logging to
//! stdout and `/rosout`, and a clean shutdown on SIGINT/SIGTERM.
use std::net::Ipv4Addr;

use clap::{Args, ValueEnum};
use ros2_client::dds::rustdds::DomainParticipantBuilder;
use ros2_client::rosout::{NodeLoggingHandle, RosoutRaw};
use ros2_client::{Context, Name, Node, NodeName, NodeOptions, ServiceMapping, ros2::LogLevel};
use tokio::task::JoinHandle;

/// Which request/reply mapping services use; the two ends must agree.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Default)]
pub enum MappingSetting {
    /// DDS-RPC enhanced: rmw_fastrtps (the default RMW) and other ros2-client nodes.
    #[default]
    Enhanced,
    /// rmw_cyclonedds' in-band header: for peers on rmw_cyclonedds_cpp.
    Cyclone,
}

impl From<MappingSetting> for ServiceMapping {
    fn from(setting: MappingSetting) -> Self {
        match setting {
            MappingSetting::Enhanced => ServiceMapping::Enhanced,
            MappingSetting::Cyclone => ServiceMapping::Cyclone,
        }
    }
}

/// The command-line arguments every node takes (flatten them into the node's own parser).
#[derive(Debug, Clone, Args)]
pub struct NodeArgs {
    /// ROS namespace of the node.
    #[arg(long, default_value = "/")]
    pub namespace: String,
    /// Node name (defaults to the node's own name).
    #[arg(long)]
    pub node_name: Option<String>,
    /// DDS domain id.
    #[arg(long, env = "ROS_DOMAIN_ID", default_value_t = 0)]
    pub domain_id: u16,
    /// Service request/reply mapping.
    #[arg(long, env = "FHRC_SERVICE_MAPPING", value_enum, default_value_t = MappingSetting::Enhanced)]
    pub service_mapping: MappingSetting,
    /// YAML configuration file (defaults to the node's file in config/).
    #[arg(long)]
    pub config: Option<std::path::PathBuf>,
    /// Override one configuration value, e.g. `--set max_operations=500` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub overrides: Vec<String>,
}

/// Why a node could not start.
#[derive(Debug, thiserror::Error)]
pub enum StartError {
    /// The DDS participant could not be created.
    #[error("cannot create the DDS participant on domain {domain}: {reason}")]
    Participant { domain: u16, reason: String },
    /// The node name or namespace is not a valid ROS name.
    #[error("invalid node name {namespace:?}/{name:?}: {reason}")]
    Name {
        namespace: String,
        name: String,
        reason: String,
    },
    /// A publisher, subscription, service or client could not be created.
    #[error("cannot create {what}: {reason}")]
    Entity { what: String, reason: String },
    /// The configuration is invalid.
    #[error(transparent)]
    Config(#[from] crate::config::ConfigError),
}

/// A started node: its Context, Node, Spinner task and settings.
pub struct RosNode {
    /// The node's own Context (one per node).
    pub context: Context,
    /// The ros2-client node.
    pub node: Node,
    /// The service mapping from the command line.
    pub mapping: ServiceMapping,
    spinner: Option<JoinHandle<()>>,
}

impl std::fmt::Debug for RosNode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RosNode")
            .field("node", &self.node.fully_qualified_name())
            .finish_non_exhaustive()
    }
}

/// Whether `ROS_LOCALHOST_ONLY=1` or `ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST` asks for
/// localhost-only discovery.
pub fn localhost_only() -> bool {
    let var = |name| std::env::var(name).unwrap_or_default();
    var("ROS_LOCALHOST_ONLY") == "1"
        || var("ROS_AUTOMATIC_DISCOVERY_RANGE").eq_ignore_ascii_case("LOCALHOST")
}

/// Sets up logging to stdout once per process (`RUST_LOG` filters, default `info`; RustDDS's own
/// chatter is kept at `error`: it warns on every datagram over 1500 bytes).
pub fn init_logging() {
    let filter = tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| {
        tracing_subscriber::EnvFilter::new(
            "info,rustdds=error,ros2_client=warn,ros2_client::rosout=info",
        )
    });
    let _ = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_target(false)
        .with_ansi(std::io::IsTerminal::is_terminal(&std::io::stdout()))
        .try_init();
}

impl RosNode {
    /// Creates the Context and the node `default_name` (or `--node-name`) and starts its Spinner.
    /// Must be called inside a tokio runtime.
    pub fn start(args: &NodeArgs, default_name: &str) -> Result<Self, StartError> {
        init_logging();
        let context = create_context(args.domain_id)?;
        let name = args.node_name.as_deref().unwrap_or(default_name);
        let node_name = NodeName::new(&args.namespace, name).map_err(|e| StartError::Name {
            namespace: args.namespace.clone(),
            name: name.to_string(),
            reason: format!("{e:?}"),
        })?;
        let mut node = context
            .new_node(node_name, NodeOptions::new().enable_rosout(true))
            .map_err(|e| entity_error("the node", e))?;
        let spinner = node.spinner().map_err(|e| entity_error("the spinner", e))?;
        let spinner = tokio::spawn(async move {
            if let Err(e) = spinner.spin().await {
                tracing::warn!("spinner stopped: {e:?}");
            }
        });
        Ok(Self {
            context,
            node,
            mapping: args.service_mapping.into(),
            spinner: Some(spinner),
        })
    }

    /// A handle that logs to stdout and `/rosout`; it can be moved to other tasks.
    pub fn logger(&self) -> NodeLog {
        NodeLog {
            handle: std::sync::Arc::new(self.node.logging_handle()),
        }
    }

    /// Drops the node and waits for its Spinner: the shutdown order that prints no errors.
    /// Drop every publisher, subscription, server and client of the node before calling it.
    pub async fn shutdown(mut self) {
        let spinner = self.spinner.take();
        drop(self.node);
        if let Some(spinner) = spinner {
            let _ = tokio::time::timeout(std::time::Duration::from_secs(2), spinner).await;
        }
        drop(self.context);
    }
}

fn create_context(domain: u16) -> Result<Context, StartError> {
    let mut builder = DomainParticipantBuilder::new(domain);
    if localhost_only() {
        builder = builder.with_only_networks([Ipv4Addr::LOCALHOST]);
    }
    let participant = builder.build().map_err(|e| StartError::Participant {
        domain,
        reason: format!("{e:?}"),
    })?;
    Context::from_domain_participant(participant).map_err(|e| StartError::Participant {
        domain,
        reason: format!("{e:?}"),
    })
}

/// Wraps a ros2-client creation error.
pub fn entity_error(what: &str, error: impl std::fmt::Debug) -> StartError {
    StartError::Entity {
        what: what.to_string(),
        reason: format!("{error:?}"),
    }
}

/// Parses an absolute ROS name such as `/fhrc/task`.
pub fn ros_name(full_name: &str) -> Result<Name, StartError> {
    Name::parse(full_name).map_err(|e| entity_error(&format!("the name {full_name}"), e))
}

/// Logs to stdout (tracing) and to `/rosout`.
#[derive(Clone)]
pub struct NodeLog {
    handle: std::sync::Arc<NodeLoggingHandle>,
}

impl std::fmt::Debug for NodeLog {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("NodeLog")
    }
}

impl NodeLog {
    /// Logs at info level.
    pub fn info(&self, text: &str) {
        self.log(LogLevel::Info, text);
    }

    /// Logs at warn level.
    pub fn warn(&self, text: &str) {
        self.log(LogLevel::Warn, text);
    }

    /// Logs at error level.
    pub fn error(&self, text: &str) {
        self.log(LogLevel::Error, text);
    }

    fn log(&self, level: LogLevel, text: &str) {
        let now = ros2_client::builtin_interfaces::Time::now();
        self.handle.rosout_raw(
            now,
            level,
            self.handle.base_name(),
            text,
            file!(),
            "fhrc",
            line!(),
        );
    }
}

/// Resolves when the process receives SIGINT or SIGTERM.
pub async fn shutdown_signal() {
    use tokio::signal::unix::{SignalKind, signal};
    let mut terminate = signal(SignalKind::terminate()).ok();
    let term = async {
        match terminate.as_mut() {
            Some(stream) => {
                stream.recv().await;
            }
            None => std::future::pending::<()>().await,
        }
    };
    tokio::select! {
        _ = tokio::signal::ctrl_c() => {}
        () = term => {}
    }
}

/// Ends a node's process: exit code 0, or the start-up error printed as `<node>: <error>` and 1.
///
/// The process exits at once, without waiting for the runtime's blocking threads: a computation
/// that SIGTERM interrupted (a plan being made) must not keep a stopped node alive. Call it when
/// the node has shut its ROS side down.
pub fn exit_code(node: &str, result: Result<(), StartError>) -> ! {
    let code = match result {
        Ok(()) => 0,
        Err(error) => {
            eprintln!("{node}: {error}");
            1
        }
    };
    use std::io::Write as _;
    let _ = std::io::stdout().flush();
    std::process::exit(code)
}
