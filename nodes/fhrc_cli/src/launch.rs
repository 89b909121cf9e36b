//! `fhrc launch`: starts the whole suite from `config/launch.yaml` without a ROS install and
//! supervises it: each node's output prefixed with its name, a restart policy per node (always,
//! on failure, never; at most `max_restarts` within `restart_window`), and a clean shutdown on
//! Ctrl-C or SIGTERM (SIGTERM to every node, SIGKILL after `stop_timeout`).
use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::process::{ExitCode, ExitStatus, Stdio};
use std::time::{Duration, Instant};

use clap::Args;
use nix::sys::signal::{Signal, kill};
use nix::unistd::Pid;
use serde::Deserialize;
use tokio::io::{AsyncBufReadExt, AsyncRead, BufReader};
use tokio::process::{Child, Command};
use tokio::sync::mpsc;

/// Options of `fhrc launch`.
#[derive(Debug, Args)]
pub struct LaunchArgs {
    /// The launch file (default: config/launch.yaml).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Start only these nodes (comma-separated names from the launch file).
    #[arg(long, value_delimiter = ',')]
    only: Vec<String>,
    /// Leave these nodes out (comma-separated).
    #[arg(long, value_delimiter = ',')]
    without: Vec<String>,
    /// Where the node binaries are (default: the directory of this `fhrc`).
    #[arg(long)]
    bin_dir: Option<PathBuf>,
}

/// When a node that exited is started again.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Restart {
    /// Whenever it exits.
    Always,
    /// When it exits with an error or a signal.
    OnFailure,
    /// Never.
    Never,
}

/// `config/launch.yaml`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LaunchFile {
    /// Default restart policy.
    #[serde(default = "default_restart")]
    pub restart: Restart,
    /// Most restarts of one node within `restart_window` s before it is given up.
    #[serde(default = "default_max_restarts")]
    pub max_restarts: usize,
    /// See `max_restarts`, s.
    #[serde(default = "default_restart_window")]
    pub restart_window: f64,
    /// Pause before a restart, s.
    #[serde(default = "default_restart_delay")]
    pub restart_delay: f64,
    /// Time between SIGTERM and SIGKILL at shutdown, s.
    #[serde(default = "default_stop_timeout")]
    pub stop_timeout: f64,
    /// The nodes, started in this order.
    pub nodes: Vec<NodeEntry>,
}

/// One node of the launch file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NodeEntry {
    /// The node's name (and its binary's, unless `binary` is given).
    pub name: String,
    /// The binary, when it differs from `name`.
    #[serde(default)]
    pub binary: Option<String>,
    /// Arguments, e.g. `["--set", "enable_robot=true"]`.
    #[serde(default)]
    pub args: Vec<String>,
    /// Overrides the file's restart policy.
    #[serde(default)]
    pub restart: Option<Restart>,
}

fn default_restart() -> Restart {
    Restart::OnFailure
}
fn default_max_restarts() -> usize {
    5
}
fn default_restart_window() -> f64 {
    60.0
}
fn default_restart_delay() -> f64 {
    1.0
}
fn default_stop_timeout() -> f64 {
    5.0
}

impl LaunchFile {
    /// Reads and checks a launch file.
    pub fn load(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let file: Self =
            serde_norway::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        file.validate()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(file)
    }

    fn validate(&self) -> Result<(), String> {
        for (name, value) in [
            ("restart_window", self.restart_window),
            ("restart_delay", self.restart_delay),
            ("stop_timeout", self.stop_timeout),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(format!("{name} must be a number >= 0, got {value}"));
            }
        }
        let mut names: Vec<&str> = self.nodes.iter().map(|n| n.name.as_str()).collect();
        names.sort_unstable();
        if let Some(pair) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(format!("node {:?} is listed twice", pair[0]));
        }
        Ok(())
    }

    /// The nodes selected by `only` and `without`; an unknown name is an error.
    pub fn select(&self, only: &[String], without: &[String]) -> Result<Vec<NodeEntry>, String> {
        for name in only.iter().chain(without) {
            if !self.nodes.iter().any(|n| &n.name == name) {
                return Err(format!("no node {name:?} in the launch file"));
            }
        }
        Ok(self
            .nodes
            .iter()
            .filter(|n| only.is_empty() || only.contains(&n.name))
            .filter(|n| !without.contains(&n.name))
            .cloned()
            .collect())
    }

    /// Whether a node that exited with `status` is started again, given its recent restarts.
    pub fn should_restart(&self, node: &NodeEntry, status: ExitStatus, recent: usize) -> bool {
        let wanted = match node.restart.unwrap_or(self.restart) {
            Restart::Always => true,
            Restart::OnFailure => !status.success(),
            Restart::Never => false,
        };
        wanted && recent < self.max_restarts
    }
}

/// One supervised node.
struct Supervised {
    entry: NodeEntry,
    child: Option<Child>,
    restarts: VecDeque<Instant>,
    ready: bool,
}

enum Event {
    Line { node: usize, line: String },
    Exited { node: usize, status: ExitStatus },
}

/// Runs `fhrc launch` until Ctrl-C or SIGTERM.
pub async fn run(args: LaunchArgs) -> Result<ExitCode, String> {
    launch(args).await.map(|()| ExitCode::SUCCESS)
}

async fn launch(args: LaunchArgs) -> Result<(), String> {
    let path = args
        .config
        .clone()
        .unwrap_or_else(|| fhrc_ros::config::config_dir().join("launch.yaml"));
    let file = LaunchFile::load(&path)?;
    let entries = file.select(&args.only, &args.without)?;
    if entries.is_empty() {
        return Err("no node to launch".into());
    }
    let bin_dir = match args.bin_dir {
        Some(dir) => dir,
        None => std::env::current_exe()
            .ok()
            .and_then(|exe| exe.parent().map(Path::to_path_buf))
            .ok_or("cannot find the binaries' directory: pass --bin-dir")?,
    };
    let (events, mut received) = mpsc::unbounded_channel();
    let mut nodes: Vec<Supervised> = entries
        .into_iter()
        .map(|entry| Supervised {
            entry,
            child: None,
            restarts: VecDeque::new(),
            ready: false,
        })
        .collect();
    for (index, node) in nodes.iter_mut().enumerate() {
        start(node, index, &bin_dir, &events)?;
    }
    println!(
        "[launch] started {} nodes from {}",
        nodes.len(),
        path.display()
    );
    supervise(&file, &mut nodes, &bin_dir, &events, &mut received).await;
    shutdown(&file, &mut nodes, &mut received).await;
    Ok(())
}

fn start(
    node: &mut Supervised,
    index: usize,
    bin_dir: &Path,
    events: &mpsc::UnboundedSender<Event>,
) -> Result<(), String> {
    let binary = bin_dir.join(node.entry.binary.as_deref().unwrap_or(&node.entry.name));
    let mut child = Command::new(&binary)
        .args(&node.entry.args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .process_group(0)
        .kill_on_drop(true)
        .spawn()
        .map_err(|e| {
            format!(
                "cannot start {}: {e} (build it with cargo build --release)",
                binary.display()
            )
        })?;
    forward_lines(child.stdout.take(), index, events);
    forward_lines(child.stderr.take(), index, events);
    node.child = Some(child);
    node.ready = false;
    Ok(())
}

fn forward_lines(
    stream: Option<impl AsyncRead + Unpin + Send + 'static>,
    node: usize,
    events: &mpsc::UnboundedSender<Event>,
) {
    let Some(stream) = stream else { return };
    let events = events.clone();
    tokio::spawn(async move {
        let mut lines = BufReader::new(stream).lines();
        while let Ok(Some(line)) = lines.next_line().await {
            if events.send(Event::Line { node, line }).is_err() {
                return;
            }
        }
    });
}

/// Prints the nodes' output and restarts them by policy until Ctrl-C or SIGTERM.
async fn supervise(
    file: &LaunchFile,
    nodes: &mut [Supervised],
    bin_dir: &Path,
    events: &mpsc::UnboundedSender<Event>,
    received: &mut mpsc::UnboundedReceiver<Event>,
) {
    let shutdown = fhrc_ros::startup::shutdown_signal();
    tokio::pin!(shutdown);
    let mut poll = tokio::time::interval(Duration::from_millis(100));
    loop {
        tokio::select! {
            () = &mut shutdown => return,
            Some(event) = received.recv() => on_event(file, nodes, bin_dir, events, event).await,
            _ = poll.tick() => reap(nodes, events),
        }
    }
}

/// Reports nodes that exited (their `Child` is polled without blocking).
fn reap(nodes: &mut [Supervised], events: &mpsc::UnboundedSender<Event>) {
    for (index, node) in nodes.iter_mut().enumerate() {
        let exited = node
            .child
            .as_mut()
            .and_then(|child| child.try_wait().ok().flatten());
        if let Some(status) = exited {
            node.child = None;
            let _ = events.send(Event::Exited {
                node: index,
                status,
            });
        }
    }
}

/// What every node prints once it serves (`ready: serving /fhrc/plan`, ...). Not just "ready":
/// ros2-client's debug lines say "Already have matched".
const READY: &str = "ready: ";

async fn on_event(
    file: &LaunchFile,
    nodes: &mut [Supervised],
    bin_dir: &Path,
    events: &mpsc::UnboundedSender<Event>,
    event: Event,
) {
    match event {
        Event::Line { node, line } => {
            println!("[{}] {line}", nodes[node].entry.name);
            if !nodes[node].ready && line.contains(READY) {
                nodes[node].ready = true;
                if nodes.iter().all(|n| n.ready) {
                    println!("[launch] all {} nodes ready", nodes.len());
                }
            }
        }
        Event::Exited { node, status } => {
            let supervised = &mut nodes[node];
            let window = Duration::from_secs_f64(file.restart_window);
            supervised.restarts.retain(|at| at.elapsed() < window);
            let name = supervised.entry.name.clone();
            if !file.should_restart(&supervised.entry, status, supervised.restarts.len()) {
                println!("[launch] {name} exited ({status}); not restarting it");
                return;
            }
            println!(
                "[launch] {name} exited ({status}); restarting it in {} s",
                file.restart_delay
            );
            tokio::time::sleep(Duration::from_secs_f64(file.restart_delay)).await;
            supervised.restarts.push_back(Instant::now());
            if let Err(e) = start(supervised, node, bin_dir, events) {
                println!("[launch] {e}");
            }
        }
    }
}

/// SIGTERM to every node in reverse start order, SIGKILL to those still running after
/// `stop_timeout`; the nodes' last lines are printed.
async fn shutdown(
    file: &LaunchFile,
    nodes: &mut [Supervised],
    received: &mut mpsc::UnboundedReceiver<Event>,
) {
    println!(
        "[launch] stopping {} nodes",
        nodes.iter().filter(|n| n.child.is_some()).count()
    );
    for node in nodes.iter().rev() {
        if let Some(pid) = node.child.as_ref().and_then(Child::id) {
            let _ = kill(Pid::from_raw(pid as i32), Signal::SIGTERM);
        }
    }
    let deadline = Instant::now() + Duration::from_secs_f64(file.stop_timeout);
    for node in nodes.iter_mut() {
        let Some(child) = node.child.as_mut() else {
            continue;
        };
        let left = deadline.saturating_duration_since(Instant::now());
        match tokio::time::timeout(left, child.wait()).await {
            Ok(Ok(status)) => println!("[launch] {} stopped ({status})", node.entry.name),
            _ => {
                println!(
                    "[launch] {} did not stop within {} s: killing it",
                    node.entry.name, file.stop_timeout
                );
                let _ = child.kill().await;
            }
        }
        node.child = None;
    }
    while let Ok(Event::Line { node, line }) = received.try_recv() {
        println!("[{}] {line}", nodes[node].entry.name);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::os::unix::process::ExitStatusExt;

    fn file(text: &str) -> LaunchFile {
        let file: LaunchFile = serde_norway::from_str(text).unwrap();
        file.validate().unwrap();
        file
    }

    #[test]
    fn the_projects_launch_file_lists_every_node_once() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/launch.yaml");
        let file = LaunchFile::load(&path).unwrap();
        let names: Vec<&str> = file.nodes.iter().map(|n| n.name.as_str()).collect();
        for node in [
            "task_intake",
            "stability_service",
            "operation_graph_planner",
            "regrasp_planner",
            "comfort_optimiser",
            "baxter_bridge",
            "sim_baxter",
        ] {
            assert!(names.contains(&node), "{node} missing from {names:?}");
        }
    }

    #[test]
    fn restart_policies_and_their_limit() {
        let file = file(
            "restart: on-failure\nmax_restarts: 2\nnodes:\n  - name: a\n  - name: b\n    restart: never\n  - name: c\n    restart: always\n",
        );
        let (ok, failed) = (ExitStatus::from_raw(0), ExitStatus::from_raw(1 << 8));
        let [a, b, c] = [&file.nodes[0], &file.nodes[1], &file.nodes[2]];
        assert!(file.should_restart(a, failed, 0) && !file.should_restart(a, ok, 0));
        assert!(!file.should_restart(a, failed, 2), "at most max_restarts");
        assert!(!file.should_restart(b, failed, 0));
        assert!(file.should_restart(c, ok, 1));
    }

    #[test]
    fn selection_and_bad_files_get_clear_errors() {
        let file = file("nodes:\n  - name: a\n  - name: b\n");
        assert_eq!(file.select(&[], &["a".into()]).unwrap()[0].name, "b");
        assert!(file.select(&["zz".into()], &[]).unwrap_err().contains("zz"));
        let twice: LaunchFile =
            serde_norway::from_str("nodes:\n  - name: a\n  - name: a\n").unwrap();
        assert!(twice.validate().unwrap_err().contains("twice"));
        assert!(serde_norway::from_str::<LaunchFile>("nodes: []\nrestart: sometimes\n").is_err());
    }
}
