//! System tests of `fhrc bag play` and `fhrc bag record`: committed bags written by an
//! independent writer (rosbags, tests/bags/generate_bags.py) replayed into real node processes,
//! and a recording read back by our reader and by rosbags.
use std::time::{Duration, Instant};

use byteorder::LittleEndian;
use fhrc_bag::BagReader;
use fhrc_msgs::msg::{OperatorCommand, TaskStatus};
use fhrc_ros::topics::{advertise, subscribe, wait_for_subscription};
use fhrc_ros::{RosNode, names};
use fhrc_system_tests::ros::{TaskClient, node_args};
use fhrc_system_tests::{NodeProcess, fresh_domain, require_isolation, run_to_end, workspace_root};

const STOP: Duration = Duration::from_secs(10);

fn committed_bag(name: &str) -> String {
    workspace_root()
        .join("tests/bags")
        .join(name)
        .display()
        .to_string()
}

/// `fhrc bag play <bag> <extra>` on `domain`, to the end, off the async runtime.
async fn play(domain: u16, bag: String, extra: &'static [&'static str]) -> String {
    tokio::task::spawn_blocking(move || {
        let mut args = vec!["bag", "play", bag.as_str(), "--wait-for-subscribers", "30"];
        args.extend_from_slice(extra);
        let (status, output) = run_to_end("fhrc", &args, domain, Duration::from_secs(60));
        assert!(status.success(), "fhrc bag play failed: {output}");
        output
    })
    .await
    .unwrap()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn task_bag_played_into_task_intake_is_accepted() {
    require_isolation();
    let domain = fresh_domain();
    let store = tempfile::tempdir().unwrap();
    let store_arg = format!("store_dir={}", store.path().display());
    let intake = NodeProcess::spawn("task_intake", &["--set", &store_arg], domain, &[]);
    intake.wait_ready();
    let client = TaskClient::connect(domain).await;
    let output = play(domain, committed_bag("task_publication"), &[]).await;
    assert!(output.contains("played 1 messages"), "{output}");
    let status = client.status_for("bag-drill-1").await;
    assert_eq!(status.state, TaskStatus::STATE_ACCEPTED, "{status:?}");
    client.close().await;
    let (status, listing) = tokio::task::spawn_blocking(move || {
        run_to_end(
            "fhrc",
            &["task", "list", "--id", "bag-drill-1"],
            domain,
            Duration::from_secs(30),
        )
    })
    .await
    .unwrap();
    assert!(status.success(), "{listing}");
    assert!(listing.contains("1 operations"), "{listing}");
    assert!(intake.stop(STOP).success());
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn operator_bag_plays_in_order_with_its_timing_scaled_by_the_rate() {
    require_isolation();
    let domain = fresh_domain();
    let mut ros = RosNode::start(&node_args(domain), "bag_test_operator").unwrap();
    let commands = subscribe::<OperatorCommand>(&mut ros.node, names::OPERATOR).unwrap();
    let player = tokio::spawn(play(
        domain,
        committed_bag("operator_commands"),
        &["--rate", "2"],
    ));
    let mut received = Vec::new();
    tokio::time::timeout(Duration::from_secs(60), async {
        while received.len() < 4 {
            let (command, _) = commands.async_take().await.unwrap();
            received.push((command.command, Instant::now()));
        }
    })
    .await
    .expect("4 operator commands within 60 s");
    let output = player.await.unwrap();
    assert!(output.contains("played 4 messages"), "{output}");
    let sequence: Vec<u8> = received.iter().map(|(c, _)| *c).collect();
    assert_eq!(
        sequence,
        [
            OperatorCommand::NEXT,
            OperatorCommand::REGRASP,
            OperatorCommand::NEXT,
            OperatorCommand::NEXT
        ]
    );
    // 0.5 s apart in the bag, played at rate 2: 0.25 s apart.
    for pair in received.windows(2) {
        let gap = pair[1].1 - pair[0].1;
        assert!(
            gap > Duration::from_millis(150) && gap < Duration::from_millis(400),
            "gap {gap:?}"
        );
    }
    let total = received[3].1 - received[0].1;
    assert!(
        total > Duration::from_millis(650) && total < Duration::from_millis(900),
        "total {total:?}"
    );
    drop(commands);
    ros.shutdown().await;
}

/// The Python with `rosbags`: `$FHRC_PYTHON`, else the project's `.venv`.
fn python() -> String {
    std::env::var("FHRC_PYTHON").unwrap_or_else(|_| {
        workspace_root()
            .join(".venv/bin/python")
            .display()
            .to_string()
    })
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn recorded_commands_are_read_back_by_our_reader_and_by_rosbags() {
    require_isolation();
    let domain = fresh_domain();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("recorded");
    let dir_arg = dir.display().to_string();
    let recorder = NodeProcess::spawn(
        "fhrc",
        &[
            "bag",
            "record",
            names::OPERATOR,
            names::TASK,
            "-o",
            &dir_arg,
        ],
        domain,
        &[],
    );
    recorder.wait_for_line("recording 2 topics", Duration::from_secs(20));
    let mut ros = RosNode::start(&node_args(domain), "bag_test_publisher").unwrap();
    let publisher = advertise::<OperatorCommand>(&mut ros.node, names::OPERATOR).unwrap();
    tokio::time::timeout(
        Duration::from_secs(30),
        wait_for_subscription(&ros.node, &publisher),
    )
    .await
    .expect("the recorder subscribes within 30 s");
    tokio::time::sleep(Duration::from_millis(300)).await;
    for (k, command) in [
        OperatorCommand::NEXT,
        OperatorCommand::REGRASP,
        OperatorCommand::ABORT,
    ]
    .into_iter()
    .enumerate()
    {
        let message = OperatorCommand {
            task_id: format!("recorded-{k}"),
            command,
            ..Default::default()
        };
        publisher.publish(message).unwrap();
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    tokio::time::sleep(Duration::from_millis(500)).await;
    let exit = recorder.stop(STOP);
    assert!(
        exit.success(),
        "the recorder did not exit cleanly: {exit:?}"
    );
    drop(publisher);
    ros.shutdown().await;

    let messages = BagReader::open(&dir).unwrap().messages().unwrap();
    let decoded: Vec<(String, u8)> = messages
        .iter()
        .map(|m| {
            assert_eq!(m.topic, names::OPERATOR);
            let (command, _) =
                cdr_encoding::from_bytes::<OperatorCommand, LittleEndian>(&m.data[4..]).unwrap();
            (command.task_id, command.command)
        })
        .collect();
    assert_eq!(
        decoded,
        [
            ("recorded-0".to_string(), OperatorCommand::NEXT),
            ("recorded-1".to_string(), OperatorCommand::REGRASP),
            ("recorded-2".to_string(), OperatorCommand::ABORT),
        ]
    );
    assert!(messages.windows(2).all(|w| w[0].log_time <= w[1].log_time));

    let output = std::process::Command::new(python())
        .arg(workspace_root().join("tests/bags/read_bag.py"))
        .arg(&dir)
        .output()
        .expect("run the rosbags reader (launch_scripts/setup_python)");
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "rosbags: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(text.contains("\"message_count\": 3"), "{text}");
    assert!(text.contains("\"task_id\": \"recorded-2\""), "{text}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_played_bag_recorded_again_keeps_every_message_byte_in_order() {
    require_isolation();
    let domain = fresh_domain();
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("replayed");
    let dir_arg = dir.display().to_string();
    let recorder = NodeProcess::spawn(
        "fhrc",
        &["bag", "record", names::OPERATOR, "-o", &dir_arg],
        domain,
        &[],
    );
    recorder.wait_for_line("recording 1 topics", Duration::from_secs(20));
    let output = play(domain, committed_bag("operator_commands"), &["--rate", "4"]).await;
    assert!(output.contains("played 4 messages"), "{output}");
    assert!(recorder.stop(STOP).success());
    let original = BagReader::open(std::path::Path::new(&committed_bag("operator_commands")))
        .unwrap()
        .messages()
        .unwrap();
    let replayed = BagReader::open(&dir).unwrap().messages().unwrap();
    assert_eq!(replayed.len(), original.len());
    // RTPS pads each sample to a multiple of 4 bytes and the receiver cannot tell padding from
    // data (RustDDS sends representation options 0), so a recording may carry up to 3 zero
    // bytes after the message, as rosbag2 recordings from other RMWs can.
    for (replayed, original) in replayed.iter().zip(&original) {
        let (message, padding) = replayed.data.split_at(original.data.len());
        assert_eq!(message, original.data, "the message bytes are untouched");
        assert!(padding.len() < 4 && padding.iter().all(|&b| b == 0));
        assert_eq!(replayed.data.len() % 4, 0);
    }
    let topics = BagReader::open(&dir).unwrap().topics().unwrap();
    assert_eq!(topics[0].type_name, "fhrc_msgs/msg/OperatorCommand");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_looping_player_repeats_the_bag_until_stopped_and_exits_cleanly() {
    require_isolation();
    let domain = fresh_domain();
    let mut ros = RosNode::start(&node_args(domain), "bag_test_loop").unwrap();
    let commands = subscribe::<OperatorCommand>(&mut ros.node, names::OPERATOR).unwrap();
    let bag = committed_bag("operator_commands");
    let player = NodeProcess::spawn(
        "fhrc",
        &[
            "bag",
            "play",
            &bag,
            "--loop",
            "--rate",
            "8",
            "--wait-for-subscribers",
            "30",
        ],
        domain,
        &[],
    );
    let mut sequence = Vec::new();
    tokio::time::timeout(Duration::from_secs(60), async {
        while sequence.len() < 10 {
            let (command, _) = commands.async_take().await.unwrap();
            sequence.push(command.command);
        }
    })
    .await
    .expect("10 operator commands within 60 s");
    let once = [
        OperatorCommand::NEXT,
        OperatorCommand::REGRASP,
        OperatorCommand::NEXT,
        OperatorCommand::NEXT,
    ];
    let expected: Vec<u8> = once.iter().cycle().take(10).copied().collect();
    assert_eq!(sequence, expected);
    let exit = player.stop(STOP);
    assert!(exit.success(), "the player exited with {exit:?}");
    drop(commands);
    ros.shutdown().await;
}

#[test]
fn bag_info_lists_the_topics_of_a_committed_bag() {
    let bag = committed_bag("operator_commands");
    let (status, output) = run_to_end("fhrc", &["bag", "info", &bag], 0, Duration::from_secs(20));
    assert!(status.success(), "{output}");
    assert!(output.contains("4 messages over 1.500 s"), "{output}");
    assert!(
        output.contains("/fhrc/operator [fhrc_msgs/msg/OperatorCommand] 4 messages"),
        "{output}"
    );
}
