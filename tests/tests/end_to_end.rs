//! The whole cell over DDS (issue 8's end-to-end test): the supervised suite (`fhrc launch`)
//! with sim_baxter and baxter_bridge; a task published, planned with its motions, executed step
//! by step with the person's presses; sim_baxter's joint states follow the plan; a bag records
//! the run and is read back by our reader and by rosbags. The committed bags of a task
//! publication and of an operator's presses are replayed into the running suite.
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use fhrc_bag::BagReader;
use fhrc_msgs::action::{ExecutePlanGoal, ExecutePlanResult};
use fhrc_msgs::msg::{ManipulationPlan, OperatorCommand, OperatorPrompt};
use fhrc_msgs::sensor_msgs::JointState;
use fhrc_msgs::srv::{PlanTaskRequest, PlanTaskResponse};
use fhrc_msgs::std_msgs::Header;
use fhrc_ros::execute_client;
use fhrc_ros::names;
use fhrc_ros::service::{CallOptions, call, create_client};
use fhrc_ros::topics::subscribe_with;
use fhrc_system_tests::ros::TestNode;
use fhrc_system_tests::{NodeProcess, fresh_domain, require_isolation, run_to_end, workspace_root};
use ros2_client::ServiceMapping;

const JOINTS: [&str; 14] = [
    "left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2", "right_s0",
    "right_s1", "right_e0", "right_e1", "right_w0", "right_w1", "right_w2",
];
/// The two tests each run a whole cell (eight processes); one at a time on a 2-core machine.
static ONE_CELL_AT_A_TIME: tokio::sync::Mutex<()> = tokio::sync::Mutex::const_new(());

/// Longest run of one scenario, s.
const SCENARIO_TIMEOUT: Duration = Duration::from_secs(240);

/// Runs `scenario` in a fresh cell, and once more in another fresh cell if the first fails or
/// hangs (a whole cell on a 2-core machine); a second failure fails the test with its message.
/// The clients that once never matched within a minute were ros2-client's waits missing the
/// match, not discovery: `fhrc_ros::topics::until_matched`.
async fn with_one_retry<F, Fut>(name: &str, scenario: F)
where
    F: Fn() -> Fut,
    Fut: std::future::Future<Output = ()> + Send + 'static,
{
    for attempt in 1..=2 {
        let mut run = tokio::spawn(scenario());
        match tokio::time::timeout(SCENARIO_TIMEOUT, &mut run).await {
            Ok(Ok(())) => return,
            Ok(Err(e)) if attempt == 1 => {
                eprintln!("{name}: attempt 1 failed ({e}); once more in a fresh cell")
            }
            Ok(Err(e)) => std::panic::resume_unwind(e.into_panic()),
            Err(_) => {
                run.abort();
                let _ = run.await;
                assert!(
                    attempt == 1,
                    "{name}: timed out twice after {SCENARIO_TIMEOUT:?}"
                );
                eprintln!("{name}: attempt 1 timed out; once more in a fresh cell");
            }
        }
    }
}

/// How far the measured joints may stray from the planned path, rad.
const PATH_TOLERANCE: f64 = 0.05;

/// The suite as `fhrc launch` starts it, on its own domain.
fn start_suite(domain: u16) -> NodeProcess {
    start_suite_with(domain, &[], 8)
}

/// `fhrc launch <args>`, waiting for its `nodes` to be ready.
fn start_suite_with(domain: u16, args: &[&str], nodes: usize) -> NodeProcess {
    let state = tempfile::tempdir().unwrap().keep();
    let state = state.display().to_string();
    let mut launch = vec!["launch"];
    launch.extend_from_slice(args);
    let suite = NodeProcess::spawn(
        "fhrc",
        &launch,
        domain,
        &[("FHRC_STATE_DIR", state.as_str())],
    );
    suite.wait_for_line(&format!("all {nodes} nodes ready"), Duration::from_secs(60));
    suite
}

fn fhrc(domain: u16, args: &[&str]) -> String {
    let (status, output) = run_to_end("fhrc", args, domain, Duration::from_secs(90));
    assert!(status.success(), "fhrc {args:?} failed: {output}");
    output
}

async fn plan_with_motions(test: &mut TestNode, task_id: &str, samples: u32) -> ManipulationPlan {
    let client = create_client::<PlanTaskRequest, PlanTaskResponse>(
        test.node_mut(),
        ServiceMapping::Enhanced,
        names::PLAN,
    )
    .unwrap();
    let request = PlanTaskRequest {
        task_id: task_id.into(),
        contact_mode: PlanTaskRequest::CONTACTS_ENVIRONMENT,
        environment: "flat_table".into(),
        sample_count: samples,
        seed: 1,
        plan_motions: true,
        ..PlanTaskRequest::default()
    };
    let options = CallOptions {
        discovery_timeout: Duration::from_secs(60),
        attempt_timeout: Duration::from_secs(120),
        attempts: 1,
        ..CallOptions::default()
    };
    let reply = call(test.node(), &client, request, options)
        .await
        .expect("a plan reply");
    assert_eq!(
        reply.error_code,
        PlanTaskResponse::ERROR_NONE,
        "{}",
        reply.message
    );
    reply.plan
}

/// Arm positions of a joint state.
fn arm(state: &JointState) -> Option<[f64; 14]> {
    let mut out = [0.0; 14];
    for (j, name) in JOINTS.iter().enumerate() {
        out[j] = state.position[state.name.iter().position(|n| n == name)?];
    }
    Some(out)
}

/// Every point of the plan's trajectories, densified to 0.005 rad steps.
fn planned_path(plan: &ManipulationPlan) -> Vec<[f64; 14]> {
    let mut path = Vec::new();
    for transition in &plan.transitions {
        let names = &transition.trajectory.joint_names;
        let points: Vec<[f64; 14]> = transition
            .trajectory
            .points
            .iter()
            .map(|p| {
                let mut q = [0.0; 14];
                for (j, name) in JOINTS.iter().enumerate() {
                    q[j] = p.positions[names.iter().position(|n| n == name).expect("14 joints")];
                }
                q
            })
            .collect();
        for pair in points.windows(2) {
            let steps = (distance(&pair[0], &pair[1]) / 0.005).ceil().max(1.0) as usize;
            for k in 0..=steps {
                let s = k as f64 / steps as f64;
                let mut q = [0.0; 14];
                for j in 0..14 {
                    q[j] = pair[0][j] + s * (pair[1][j] - pair[0][j]);
                }
                path.push(q);
            }
        }
    }
    path
}

fn distance(a: &[f64; 14], b: &[f64; 14]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_published_task_is_planned_executed_on_sim_baxter_prompted_in_order_and_recorded() {
    require_isolation();
    let _cell = ONE_CELL_AT_A_TIME.lock().await;
    with_one_retry("published task", published_task_scenario).await;
}

async fn published_task_scenario() {
    let domain = fresh_domain();
    let suite = start_suite(domain);
    let bag_dir = tempfile::tempdir().unwrap();
    let bag = bag_dir.path().join("run");
    let bag_arg = bag.display().to_string();
    let recorder = NodeProcess::spawn(
        "fhrc",
        &[
            "bag",
            "record",
            "-o",
            &bag_arg,
            names::TASK,
            names::TASK_STATUS,
            names::OPERATOR_PROMPT,
            names::OPERATOR,
            "/robot/joint_states",
            "/robot/limb/left/joint_command",
            "/robot/limb/right/joint_command",
        ],
        domain,
        &[],
    );
    recorder.wait_for_line("recording 7 topics", Duration::from_secs(20));
    tokio::time::sleep(Duration::from_secs(1)).await;
    let task = workspace_root()
        .join("config/tasks/circular_cut.yaml")
        .display()
        .to_string();
    fhrc(domain, &["task", "publish", &task, "--id", "e2e-cut"]);

    let mut test = TestNode::start(domain, "e2e_test");
    let plan = plan_with_motions(&mut test, "e2e-cut", 144).await;
    assert!(
        plan.transitions
            .iter()
            .all(|t| !t.trajectory.points.is_empty()),
        "every transition has its motion"
    );
    println!(
        "the plan: {} steps, {} transitions",
        plan.steps.len(),
        plan.transitions.len()
    );
    let client = execute_client::create(test.node_mut(), ServiceMapping::Enhanced).unwrap();
    let prompts = subscribe_with::<OperatorPrompt>(
        test.node_mut(),
        names::OPERATOR_PROMPT,
        fhrc_ros::qos::latched(),
    )
    .unwrap();
    let states = test.subscription::<JointState>("/robot/joint_states");
    let buttons = test.publisher::<OperatorCommand>(names::OPERATOR);
    let measured = Arc::new(Mutex::new(Vec::new()));
    let goal = ExecutePlanGoal {
        plan: plan.clone(),
        skip_operator_prompts: false,
        speed_scale: 1.0,
    };
    let started = Instant::now();
    let operator = async {
        let mut prompted = Vec::new();
        while prompted.len() < plan.steps.len() {
            let (prompt, _) = prompts.async_take().await.unwrap();
            if prompt.task_id != "e2e-cut" {
                continue;
            }
            assert_eq!(
                prompt.step as usize,
                prompted.len(),
                "steps prompted in order"
            );
            prompted.extend(prompt.operation_indices.clone());
            tokio::time::sleep(Duration::from_millis(300)).await;
            let last = prompted.len() == 20;
            let command = if last {
                OperatorCommand::NEXT
            } else {
                OperatorCommand::REGRASP
            };
            buttons
                .publish(OperatorCommand {
                    header: Header::now(""),
                    task_id: "e2e-cut".into(),
                    command,
                })
                .unwrap();
        }
        prompted
    };
    let watcher = async {
        loop {
            if let Ok((state, _)) = states.async_take().await
                && let Some(q) = arm(&state)
            {
                measured.lock().unwrap().push(q);
            }
        }
    };
    // A failed execution fails the test at once: the operator would wait for prompts forever.
    let execution = async {
        execute_client::execute(
            test.node(),
            &client,
            goal,
            Duration::from_secs(60),
            Duration::from_secs(120),
            |_| {},
        )
        .await
        .expect("an execution result")
    };
    let (result, prompted) = tokio::select! {
        pair = async { tokio::join!(execution, operator) } => pair,
        () = watcher => unreachable!("the watcher never ends"),
    };
    let elapsed = started.elapsed();
    assert_eq!(
        result.error_code,
        ExecutePlanResult::ERROR_NONE,
        "{}",
        result.message
    );
    assert_eq!(result.steps_completed as usize, plan.steps.len());
    assert_eq!(
        prompted,
        (0..20).collect::<Vec<u32>>(),
        "every operation prompted, in order"
    );

    let path = planned_path(&plan);
    let measured = measured.lock().unwrap().clone();
    assert!(
        measured.len() > 100,
        "joint states during the run: {}",
        measured.len()
    );
    let worst = measured
        .iter()
        .map(|q| {
            path.iter()
                .map(|p| distance(p, q))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max);
    assert!(
        worst < PATH_TOLERANCE,
        "sim_baxter strayed {worst:.3} rad from the planned path"
    );

    tokio::time::sleep(Duration::from_millis(500)).await;
    assert!(recorder.stop(Duration::from_secs(10)).success());
    let messages = BagReader::open(&bag).unwrap().messages().unwrap();
    let count = |topic: &str| messages.iter().filter(|m| m.topic == topic).count();
    assert_eq!(count(names::TASK), 1, "the task publication");
    assert!(count(names::TASK_STATUS) >= 1);
    assert_eq!(count(names::OPERATOR_PROMPT), plan.steps.len());
    assert_eq!(count(names::OPERATOR), plan.steps.len());
    assert!(
        count("/robot/limb/left/joint_command") as f64 > 80.0 * elapsed.as_secs_f64() * 0.5,
        "commands at 100 Hz"
    );
    let states_span = {
        let stamps: Vec<u64> = messages
            .iter()
            .filter(|m| m.topic == "/robot/joint_states")
            .map(|m| m.log_time)
            .collect();
        (stamps.last().unwrap() - stamps[0]) as f64 * 1e-9
    };
    assert!(
        states_span >= elapsed.as_secs_f64() - 0.5,
        "joint states over the whole run: {states_span} s"
    );

    let output = std::process::Command::new(python())
        .arg(workspace_root().join("tests/bags/read_bag.py"))
        .arg(&bag)
        .output()
        .expect("run the rosbags reader (launch_scripts/setup_python)");
    assert!(
        output.status.success(),
        "rosbags: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        text.contains("\"task_id\": \"e2e-cut\"") && text.contains("fhrc_msgs/msg/OperatorPrompt"),
        "rosbags read the run"
    );
    drop((client, prompts, states, buttons));
    test.close().await;
    assert!(
        suite.stop(Duration::from_secs(15)).success(),
        "the suite stops cleanly"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn committed_bags_drive_the_running_suite_and_a_planner_killed_mid_execution_stops_nothing() {
    require_isolation();
    let _cell = ONE_CELL_AT_A_TIME.lock().await;
    with_one_retry("committed bags", committed_bags_scenario).await;
}

async fn committed_bags_scenario() {
    let domain = fresh_domain();
    let suite = start_suite_with(domain, &["--without", "operation_graph_planner"], 7);
    let planner = NodeProcess::spawn("operation_graph_planner", &[], domain, &[]);
    planner.wait_ready();
    let bags = workspace_root().join("tests/bags");
    let task_bag = bags.join("task_publication").display().to_string();
    let output = fhrc(
        domain,
        &["bag", "play", &task_bag, "--wait-for-subscribers", "30"],
    );
    assert!(output.contains("played 1 messages"), "{output}");
    tokio::time::sleep(Duration::from_millis(500)).await;

    let mut test = TestNode::start(domain, "e2e_bags");
    let plan = plan_with_motions(&mut test, "bag-drill-1", 144).await;
    let client = execute_client::create(test.node_mut(), ServiceMapping::Enhanced).unwrap();
    let prompts = subscribe_with::<OperatorPrompt>(
        test.node_mut(),
        names::OPERATOR_PROMPT,
        fhrc_ros::qos::latched(),
    )
    .unwrap();
    let goal = ExecutePlanGoal {
        plan: plan.clone(),
        skip_operator_prompts: false,
        speed_scale: 1.0,
    };
    let operator_bag = bags.join("operator_commands").display().to_string();
    let operator = async {
        loop {
            let (prompt, _) = prompts.async_take().await.unwrap();
            if prompt.task_id == "bag-drill-1" {
                break;
            }
        }
        let bag = operator_bag.clone();
        tokio::task::spawn_blocking(move || {
            run_to_end(
                "fhrc",
                &["bag", "play", &bag, "--wait-for-subscribers", "30"],
                domain,
                Duration::from_secs(60),
            )
        })
        .await
        .unwrap()
    };
    let execution = execute_client::execute(
        test.node(),
        &client,
        goal,
        Duration::from_secs(60),
        Duration::from_secs(90),
        |_| {},
    );
    let killer = async {
        tokio::time::sleep(Duration::from_millis(800)).await;
        planner.kill();
    };
    let (result, (status, played), ()) = tokio::join!(execution, operator, killer);
    assert!(status.success(), "{played}");
    let result = result.expect("an execution result");
    assert_eq!(
        result.error_code,
        ExecutePlanResult::ERROR_NONE,
        "{}",
        result.message
    );
    assert_eq!(result.steps_completed as usize, plan.steps.len());
    drop((client, prompts));
    test.close().await;
    assert!(suite.stop(Duration::from_secs(15)).success());
}

fn python() -> String {
    std::env::var("FHRC_PYTHON").unwrap_or_else(|_| {
        workspace_root()
            .join(".venv/bin/python")
            .display()
            .to_string()
    })
}
