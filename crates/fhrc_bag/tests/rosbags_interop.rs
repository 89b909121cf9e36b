//! Cross-checks with an independent implementation, `rosbags` (Python): our reader reads the
//! committed bags rosbags wrote (tests/bags, generator beside them), and rosbags reads a bag our
//! writer wrote, decoding it with the types it parses from our embedded `ros2msg` schemas.
use std::path::PathBuf;

use byteorder::LittleEndian;
use fhrc_bag::{BagMessage, BagReader, BagWriter, QosProfile};
use fhrc_msgs::builtin_interfaces::Time;
use fhrc_msgs::msg::{ForcefulOperation, ForcefulTask, OperatorCommand};
use fhrc_msgs::sensor_msgs::JointState;
use fhrc_msgs::std_msgs::Header;
use serde_json::Value;

const T0: u64 = 1_765_000_000_000_000_000;

fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap()
}

fn committed_bag(name: &str) -> PathBuf {
    workspace_root().join("tests/bags").join(name)
}

/// The Python with `rosbags`: `$FHRC_PYTHON`, else the project's `.venv`.
fn python() -> PathBuf {
    std::env::var_os("FHRC_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join(".venv/bin/python"))
}

fn decode<T: serde::de::DeserializeOwned>(message: &BagMessage) -> T {
    assert_eq!(&message.data[..2], &[0x00, 0x01], "CDR little-endian");
    cdr_encoding::from_bytes::<T, LittleEndian>(&message.data[4..])
        .unwrap()
        .0
}

fn encode<T: serde::Serialize>(message: &T) -> Vec<u8> {
    let mut data = vec![0x00, 0x01, 0x00, 0x00];
    data.extend(cdr_encoding::to_vec::<T, LittleEndian>(message).unwrap());
    data
}

#[test]
fn rosbags_task_bag_holds_the_drilling_task() {
    let reader = BagReader::open(&committed_bag("task_publication")).unwrap();
    let messages = reader.messages().unwrap();
    assert_eq!(messages.len(), 1);
    let message = &messages[0];
    assert_eq!(message.topic, "/fhrc/task");
    assert_eq!(message.type_name, "fhrc_msgs/msg/ForcefulTask");
    assert_eq!(message.log_time, T0);
    let task: ForcefulTask = decode(message);
    assert_eq!(task.id, "bag-drill-1");
    assert_eq!(task.object.dimensions, [0.6, 0.4, 0.02]);
    assert_eq!(task.operations.len(), 1);
    assert_eq!(task.operations[0].r#type, ForcefulOperation::TYPE_DRILLING);
    assert_eq!(task.operations[0].pose.position.x, 0.1);
    assert_eq!(
        encode(&task),
        message.data,
        "re-encoding gives rosbags' bytes"
    );
}

#[test]
fn rosbags_operator_bag_holds_the_command_sequence_half_a_second_apart() {
    let reader = BagReader::open(&committed_bag("operator_commands")).unwrap();
    let messages = reader.messages().unwrap();
    let commands: Vec<u8> = messages
        .iter()
        .map(|m| decode::<OperatorCommand>(m).command)
        .collect();
    assert_eq!(
        commands,
        [
            OperatorCommand::NEXT,
            OperatorCommand::REGRASP,
            OperatorCommand::NEXT,
            OperatorCommand::NEXT
        ]
    );
    let times: Vec<u64> = messages.iter().map(|m| m.log_time - T0).collect();
    assert_eq!(times, [0, 500_000_000, 1_000_000_000, 1_500_000_000]);
    let topics = reader.topics().unwrap();
    assert_eq!(topics.len(), 1);
    assert_eq!(topics[0].message_count, 4);
    assert!(topics[0].offered_qos_profiles[0].is_reliable());
    assert!(!topics[0].offered_qos_profiles[0].is_transient_local());
    assert!(topics[0].definition.is_some());
}

fn header(ns: u64) -> Header {
    Header {
        stamp: Time::from_nanos(ns as i64),
        frame_id: "base".into(),
    }
}

/// Writes a bag with a task, a joint state and an operator command.
fn write_bag(dir: &std::path::Path) -> (ForcefulTask, JointState, OperatorCommand) {
    let reader = BagReader::open(&committed_bag("task_publication")).unwrap();
    let mut task: ForcefulTask = decode(&reader.messages().unwrap()[0]);
    task.header = header(T0);
    let joints = JointState {
        header: header(T0 + 10),
        name: vec!["left_s0".into(), "left_s1".into()],
        position: vec![0.25, -0.5],
        velocity: vec![],
        effort: vec![1.5, 2.5],
    };
    let command = OperatorCommand {
        header: header(T0 + 20),
        task_id: "bag-drill-1".into(),
        command: OperatorCommand::REGRASP,
    };
    let mut writer = BagWriter::create(dir).unwrap();
    let qos = [QosProfile::reliable(10, false)];
    writer
        .add_topic("/fhrc/task", "fhrc_msgs/msg/ForcefulTask", &qos)
        .unwrap();
    writer
        .add_topic("/robot/joint_states", "sensor_msgs/msg/JointState", &qos)
        .unwrap();
    writer
        .add_topic(
            "/fhrc/operator",
            "fhrc_msgs/msg/OperatorCommand",
            &[QosProfile::reliable(10, true)],
        )
        .unwrap();
    writer.write("/fhrc/task", T0, T0, &encode(&task)).unwrap();
    writer
        .write("/robot/joint_states", T0 + 10, T0 + 5, &encode(&joints))
        .unwrap();
    writer
        .write("/fhrc/operator", T0 + 20, T0 + 15, &encode(&command))
        .unwrap();
    writer.finish().unwrap();
    (task, joints, command)
}

fn read_with_rosbags(dir: &std::path::Path) -> Value {
    let script = workspace_root().join("tests/bags/read_bag.py");
    let output = std::process::Command::new(python())
        .arg(&script)
        .arg(dir)
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "cannot run {} (launch_scripts/setup_python installs rosbags): {e}",
                python().display()
            )
        });
    assert!(
        output.status.success(),
        "rosbags could not read our bag:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).unwrap()
}

#[test]
fn rosbags_reads_a_bag_our_writer_wrote() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("ours");
    let (task, joints, command) = write_bag(&dir);
    let bag = read_with_rosbags(&dir);
    assert_eq!(bag["ros_distro"], "jazzy");
    assert_eq!(bag["message_count"], 3);
    let connections = bag["connections"].as_array().unwrap();
    let operator = connections
        .iter()
        .find(|c| c["topic"] == "/fhrc/operator")
        .unwrap();
    assert_eq!(operator["durability"][0], "TRANSIENT_LOCAL");
    assert_eq!(operator["reliability"][0], "RELIABLE");

    let messages = bag["messages"].as_array().unwrap();
    let topics: Vec<&str> = messages
        .iter()
        .map(|m| m["topic"].as_str().unwrap())
        .collect();
    assert_eq!(
        topics,
        ["/fhrc/task", "/robot/joint_states", "/fhrc/operator"]
    );
    let timestamps: Vec<u64> = messages
        .iter()
        .map(|m| m["timestamp"].as_u64().unwrap())
        .collect();
    assert_eq!(timestamps, [T0, T0 + 10, T0 + 20]);

    let task_value = &messages[0]["value"];
    assert_eq!(task_value["id"], task.id.as_str());
    assert_eq!(
        task_value["object"]["dimensions"],
        serde_json::json!([0.6, 0.4, 0.02])
    );
    let operation = &task_value["operations"][0];
    assert_eq!(operation["type"], u64::from(task.operations[0].r#type));
    assert_eq!(operation["pose"]["orientation"]["x"], 1.0);
    assert_eq!(task_value["header"]["frame_id"], "base");

    let joints_value = &messages[1]["value"];
    assert_eq!(joints_value["name"], serde_json::json!(joints.name));
    assert_eq!(joints_value["position"], serde_json::json!(joints.position));
    assert_eq!(joints_value["effort"], serde_json::json!(joints.effort));

    let command_value = &messages[2]["value"];
    assert_eq!(command_value["command"], u64::from(command.command));
    assert_eq!(command_value["task_id"], command.task_id.as_str());
}
