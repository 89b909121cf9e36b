//! Interop with an independent ROS 2 middleware: Eclipse Cyclone DDS (Python) publishes a
//! ForcefulTask on `rt/fhrc/task` with the ROS 2 DDS type name, exactly as a node on
//! rmw_cyclonedds would, and receives the TaskStatus from the Rust task_intake.
use std::time::Duration;

use fhrc_system_tests::{NodeProcess, fresh_domain, require_isolation, workspace_root};

/// The Python with `cyclonedds` installed: `$FHRC_PYTHON`, else the project's `.venv`.
fn python() -> String {
    std::env::var("FHRC_PYTHON").unwrap_or_else(|_| {
        workspace_root()
            .join(".venv/bin/python")
            .display()
            .to_string()
    })
}

#[test]
fn cyclone_dds_peer_publishes_a_task_and_receives_its_status() {
    require_isolation();
    let domain = fresh_domain();
    let store = tempfile::tempdir().unwrap();
    let store_arg = format!("store_dir={}", store.path().display());
    let intake = NodeProcess::spawn("task_intake", &["--set", &store_arg], domain, &[]);
    intake.wait_ready();
    let script = workspace_root().join("tests/interop/cyclone_task.py");
    let output = std::process::Command::new(python())
        .arg(&script)
        .arg(domain.to_string())
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "cannot run {} (install cyclonedds into .venv, see README): {e}",
                python()
            )
        });
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(
        output.status.success() && text.contains("PASS"),
        "cyclone peer failed:\n{text}\ntask_intake:\n{}",
        intake.output_text()
    );
    assert!(intake.stop(Duration::from_secs(10)).success());
}
