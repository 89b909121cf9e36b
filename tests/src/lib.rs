//! The system-test harness: starts the real node binaries as processes, waits for them to be
//! ready, stops them with SIGTERM and checks their exit codes. Every test runs inside one
//! loopback-only network namespace (`launch_scripts/isolated`), which [`require_isolation`]
//! checks, and each test takes its own DDS domain so tests can run in parallel.
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::atomic::{AtomicU16, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

pub mod contact_sets;
pub mod ros;
pub mod service_process;
pub mod tasks;

/// The directory holding the workspace's binaries (`target/<profile>`): the test binary's
/// directory, or its parent when the test binary lives in `deps/`.
pub fn binary_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    let dir = exe.parent().expect("executable directory");
    if dir.ends_with("deps") {
        dir.parent().expect("profile directory").to_path_buf()
    } else {
        dir.to_path_buf()
    }
}

/// The path of a workspace binary; panics with a hint when it has not been built.
pub fn binary(name: &str) -> PathBuf {
    let path = binary_dir().join(name);
    assert!(
        path.is_file(),
        "{} is missing: build the workspace binaries first (cargo build --release --workspace)",
        path.display()
    );
    path
}

/// The workspace root (for `config/`).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace root")
        .to_path_buf()
}

/// Panics unless this process runs in a network namespace whose only interface is loopback, so
/// no test can ever send DDS traffic to a real network.
pub fn require_isolation() {
    let interfaces = network_interfaces();
    assert!(
        !interfaces.is_empty() && interfaces.iter().all(|name| name == "lo"),
        "system tests must run in a loopback-only network namespace (launch_scripts/isolated cargo test ...); interfaces here: {interfaces:?}"
    );
}

/// The network interfaces of this process's network namespace (`/proc/self/net/dev` is per
/// namespace, unlike `/sys/class/net`).
fn network_interfaces() -> Vec<String> {
    let table = std::fs::read_to_string("/proc/self/net/dev").unwrap_or_default();
    table
        .lines()
        .skip(2)
        .filter_map(|line| line.split(':').next())
        .map(|name| name.trim().to_string())
        .collect()
}

static NEXT_DOMAIN: AtomicU16 = AtomicU16::new(0);

/// A DDS domain id no other test of this process uses (each test binary starts at its own base
/// from `FHRC_TEST_DOMAIN_BASE` or the process id, so parallel binaries rarely collide).
pub fn fresh_domain() -> u16 {
    let base = std::env::var("FHRC_TEST_DOMAIN_BASE")
        .ok()
        .and_then(|s| s.parse::<u16>().ok())
        .unwrap_or_else(|| (std::process::id() % 20) as u16 * 10);
    1 + (base + NEXT_DOMAIN.fetch_add(1, Ordering::SeqCst)) % 200
}

/// A running node process with its output collected.
#[derive(Debug)]
pub struct NodeProcess {
    name: String,
    child: Option<Child>,
    output: Arc<Mutex<Vec<String>>>,
}

impl NodeProcess {
    /// Starts `binary` with `args` on DDS `domain`, extra `env`, output collected.
    pub fn spawn(binary_name: &str, args: &[&str], domain: u16, env: &[(&str, &str)]) -> Self {
        let mut command = Command::new(binary(binary_name));
        command
            .args(args)
            .env("ROS_DOMAIN_ID", domain.to_string())
            .env("ROS_DISTRO", "jazzy")
            .env("FHRC_CONFIG_DIR", workspace_root().join("config"))
            .env(
                "RUST_LOG",
                "info,rustdds=error,ros2_client=error,ros2_client::rosout=info",
            )
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        for (key, value) in env {
            command.env(key, value);
        }
        let mut child = command
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start {binary_name}: {e}"));
        let output = Arc::new(Mutex::new(Vec::new()));
        collect_lines(child.stdout.take(), &output);
        collect_lines(child.stderr.take(), &output);
        Self {
            name: binary_name.to_string(),
            child: Some(child),
            output,
        }
    }

    /// Waits until a line containing `needle` was printed.
    pub fn wait_for_line(&self, needle: &str, timeout: Duration) {
        let deadline = Instant::now() + timeout;
        while Instant::now() < deadline {
            if self.output_text().contains(needle) {
                return;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        panic!(
            "{} did not print {needle:?} within {timeout:?}; output:\n{}",
            self.name,
            self.output_text()
        );
    }

    /// Waits for the node's `ready` line.
    pub fn wait_ready(&self) {
        self.wait_for_line("ready", Duration::from_secs(20));
    }

    /// Everything the process printed so far.
    pub fn output_text(&self) -> String {
        self.output
            .lock()
            .map(|lines| lines.join("\n"))
            .unwrap_or_default()
    }

    /// Whether the process is still running.
    pub fn is_running(&mut self) -> bool {
        self.child
            .as_mut()
            .is_some_and(|c| matches!(c.try_wait(), Ok(None)))
    }

    /// Sends SIGTERM and waits for the exit (killing it after `timeout`).
    pub fn stop(mut self, timeout: Duration) -> ExitStatus {
        let mut child = self.child.take().expect("child");
        let _ = Command::new("kill")
            .args(["-TERM", &child.id().to_string()])
            .status();
        wait_with_timeout(&mut child, timeout).unwrap_or_else(|| {
            let _ = child.kill();
            panic!(
                "{} did not exit within {timeout:?} after SIGTERM; output:\n{}",
                self.name,
                self.output_text()
            )
        })
    }

    /// Kills the process at once (SIGKILL), as a crash would.
    pub fn kill(mut self) {
        if let Some(mut child) = self.child.take() {
            let _ = child.kill();
            let _ = child.wait();
        }
    }

    /// Waits for the process to exit by itself.
    pub fn wait(mut self, timeout: Duration) -> ExitStatus {
        let mut child = self.child.take().expect("child");
        wait_with_timeout(&mut child, timeout).unwrap_or_else(|| {
            let _ = child.kill();
            panic!(
                "{} did not exit within {timeout:?}; output:\n{}",
                self.name,
                self.output_text()
            )
        })
    }
}

impl Drop for NodeProcess {
    /// SIGTERM, then SIGKILL after 2 s: a launcher gets the chance to stop its nodes.
    fn drop(&mut self) {
        if let Some(child) = self.child.as_mut() {
            let _ = Command::new("kill")
                .args(["-TERM", &child.id().to_string()])
                .status();
            if wait_with_timeout(child, Duration::from_secs(2)).is_none() {
                let _ = child.kill();
                let _ = child.wait();
            }
        }
    }
}

fn wait_with_timeout(child: &mut Child, timeout: Duration) -> Option<ExitStatus> {
    let deadline = Instant::now() + timeout;
    while Instant::now() < deadline {
        if let Ok(Some(status)) = child.try_wait() {
            return Some(status);
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    None
}

fn collect_lines(
    stream: Option<impl std::io::Read + Send + 'static>,
    output: &Arc<Mutex<Vec<String>>>,
) {
    let Some(stream) = stream else { return };
    let output = Arc::clone(output);
    std::thread::spawn(move || {
        for line in BufReader::new(stream).lines().map_while(Result::ok) {
            if let Ok(mut lines) = output.lock() {
                lines.push(line);
            }
        }
    });
}

/// Runs a command to completion and returns (exit status, stdout + stderr).
pub fn run_to_end(
    binary_name: &str,
    args: &[&str],
    domain: u16,
    timeout: Duration,
) -> (ExitStatus, String) {
    let process = NodeProcess::spawn(binary_name, args, domain, &[]);
    let output = Arc::clone(&process.output);
    let status = process.wait(timeout);
    std::thread::sleep(Duration::from_millis(50));
    let text = output
        .lock()
        .map(|lines| lines.join("\n"))
        .unwrap_or_default();
    (status, text)
}
