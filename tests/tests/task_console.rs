//! The task console in a real browser (issue 9): headless Chromium, driven by playwright-core
//! (tests/browser/console_test.mjs), draws a circular cut, submits it, plans it and presses
//! Regrasp through the whole execution on sim_baxter; and with only task_intake running, the page
//! says the planner and the bridge are down. Screenshots are kept in
//! `target/test-artifacts/task_console/<scenario>/`.
use std::io::{Read, Write};
use std::path::PathBuf;
use std::process::Command;
use std::time::{Duration, Instant};

use fhrc_system_tests::{NodeProcess, fresh_domain, require_isolation, workspace_root};

/// The browser, Debian's package unless `CHROMIUM` names another.
fn chromium() -> PathBuf {
    let path =
        std::env::var_os("CHROMIUM").map_or_else(|| "/usr/bin/chromium".into(), PathBuf::from);
    assert!(
        path.is_file(),
        "{} not found: install Debian's chromium (.ci/run does) or set CHROMIUM",
        path.display()
    );
    path
}

fn browser_dir() -> PathBuf {
    let dir = workspace_root().join("tests").join("browser");
    assert!(
        dir.join("node_modules").join("playwright-core").is_dir(),
        "playwright-core is not installed: run `npm ci --prefix tests/browser` (launch_scripts/test does)"
    );
    dir
}

fn artifacts(scenario: &str) -> PathBuf {
    let dir = workspace_root()
        .join("target")
        .join("test-artifacts")
        .join("task_console")
        .join(scenario);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// A free loopback port for the console.
fn free_port() -> u16 {
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    listener.local_addr().unwrap().port()
}

/// The console on `domain`, ready to serve, and its address.
fn start_console(domain: u16, expert_file: &std::path::Path) -> (NodeProcess, String) {
    let port = free_port().to_string();
    let expert = format!("expert_models_file={}", expert_file.display());
    let args = [
        "--set",
        &format!("port={port}"),
        "--set",
        &expert,
        "--set",
        "status_timeout=20",
    ];
    let console = NodeProcess::spawn("task_console", &args, domain, &[]);
    console.wait_for_line("ready: open http", Duration::from_secs(30));
    (console, format!("http://127.0.0.1:{port}/"))
}

/// Runs the browser scenario and fails with its output unless every check passed.
fn run_browser(scenario: &str, url: &str) {
    let shots = artifacts(scenario);
    let output = Command::new("node")
        .arg("console_test.mjs")
        .args([scenario, url])
        .arg(&shots)
        .current_dir(browser_dir())
        .env("CHROMIUM", chromium())
        .output()
        .expect("node runs (install Node.js)");
    let text = format!(
        "{}\n{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    println!("{text}");
    assert!(
        output.status.success(),
        "the browser scenario {scenario} failed (screenshots in {}):\n{text}",
        shots.display()
    );
    assert!(text.contains(&format!("{scenario}: all checks passed")));
}

fn state_dir() -> String {
    tempfile::tempdir().unwrap().keep().display().to_string()
}

#[test]
fn a_person_draws_plans_and_performs_a_circular_cut_in_the_browser() {
    require_isolation();
    let domain = fresh_domain();
    let state = state_dir();
    let suite = NodeProcess::spawn(
        "fhrc",
        &["launch", "--without", "task_console"],
        domain,
        &[("FHRC_STATE_DIR", state.as_str())],
    );
    suite.wait_for_line("all 7 nodes ready", Duration::from_secs(90));
    let expert = tempfile::tempdir().unwrap();
    let (console, url) = start_console(domain, &expert.path().join("models.yaml"));
    run_browser("perform", &url);
    console.stop(Duration::from_secs(5));
    suite.stop(Duration::from_secs(20));
}

#[test]
fn the_page_says_when_the_planner_and_the_bridge_are_down() {
    require_isolation();
    let domain = fresh_domain();
    let state = state_dir();
    let intake = NodeProcess::spawn(
        "task_intake",
        &[],
        domain,
        &[("FHRC_STATE_DIR", state.as_str())],
    );
    intake.wait_for_line("ready", Duration::from_secs(30));
    let expert = tempfile::tempdir().unwrap();
    let (console, url) = start_console(domain, &expert.path().join("models.yaml"));
    run_browser("down", &url);
    console.stop(Duration::from_secs(5));
    intake.stop(Duration::from_secs(5));
}

/// One HTTP/1.1 request to the console on loopback; the status and the JSON body.
fn http(url: &str, method: &str, path: &str, body: &str) -> (u16, serde_json::Value) {
    let address = url.trim_start_matches("http://").trim_end_matches('/');
    let mut stream = std::net::TcpStream::connect(address).unwrap();
    stream
        .set_read_timeout(Some(Duration::from_secs(30)))
        .unwrap();
    let request = format!(
        "{method} {path} HTTP/1.1\r\nHost: {address}\r\nContent-Type: application/json\r\n\
         Content-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    );
    stream.write_all(request.as_bytes()).unwrap();
    let mut reply = String::new();
    stream.read_to_string(&mut reply).unwrap();
    let status = reply
        .split(' ')
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let json = reply
        .split_once("\r\n\r\n")
        .and_then(|(_, b)| serde_json::from_str(b).ok())
        .unwrap_or(serde_json::Value::Null);
    (status, json)
}

#[test]
fn a_planner_that_stops_while_planning_is_reported_and_the_console_carries_on() {
    require_isolation();
    let domain = fresh_domain();
    let state = state_dir();
    let env = [("FHRC_STATE_DIR", state.as_str())];
    let intake = NodeProcess::spawn("task_intake", &[], domain, &env);
    let stability = NodeProcess::spawn("stability_service", &[], domain, &[]);
    let planner = NodeProcess::spawn("operation_graph_planner", &[], domain, &[]);
    for node in [&intake, &stability, &planner] {
        node.wait_for_line("ready", Duration::from_secs(30));
    }
    let expert = tempfile::tempdir().unwrap();
    let (console, url) = start_console(domain, &expert.path().join("models.yaml"));
    // The largest drawing the console takes, planned in the air over many candidates: seconds.
    let sketch =
        r#"{"shapes": [{"kind": "circle", "centre": [0, 0], "radius": 0.12, "count": 200}]}"#;
    let (status, reply) = http(&url, "POST", "/api/task", sketch);
    assert_eq!(status, 200, "{reply}");
    let deadline = Instant::now() + Duration::from_secs(30);
    while !http(&url, "GET", "/api/state", "").1["services"]["planner"]
        .as_bool()
        .unwrap_or(false)
    {
        assert!(
            Instant::now() < deadline,
            "the console never saw the planner"
        );
        std::thread::sleep(Duration::from_millis(200));
    }
    let options = r#"{"contacts": "environment", "environment": "flat_table", "samples": 3000, "motions": false}"#;
    let (status, reply) = http(&url, "POST", "/api/plan", options);
    assert_eq!(status, 200, "{reply}");
    std::thread::sleep(Duration::from_millis(500));
    // SIGTERM stops the planner mid-computation; DDS then drops it at once (a crash instead is
    // noticed when its participant lease runs out, 50 s in RustDDS).
    planner.stop(Duration::from_secs(5));
    let deadline = Instant::now() + Duration::from_secs(30);
    let planning = loop {
        let planning = http(&url, "GET", "/api/state", "").1["planning"].clone();
        if !planning["running"].as_bool().unwrap_or(true) {
            break planning;
        }
        assert!(
            Instant::now() < deadline,
            "the page still says planning: {planning}"
        );
        std::thread::sleep(Duration::from_millis(500));
    };
    let error = planning["error"].as_str().unwrap_or_default();
    assert!(error.contains("stopped while planning"), "{planning}");
    let (status, reply) = http(&url, "POST", "/api/plan", "{}");
    assert_eq!(status, 200, "the console takes a new plan request: {reply}");
    console.stop(Duration::from_secs(5));
    stability.stop(Duration::from_secs(5));
    intake.stop(Duration::from_secs(5));
}
