//! The writer and the reader agree: what is written is read back, with rosbag2's layout.
use byteorder::LittleEndian;
use fhrc_bag::metadata::MetadataFile;
use fhrc_bag::{BagReader, BagWriter, QosProfile};
use fhrc_msgs::msg::{ForcefulTask, OperatorCommand};

fn cdr<T: serde::Serialize>(message: &T) -> Vec<u8> {
    let mut data = vec![0x00, 0x01, 0x00, 0x00];
    data.extend(cdr_encoding::to_vec::<T, LittleEndian>(message).unwrap());
    data
}

fn command(task_id: &str, command: u8) -> OperatorCommand {
    OperatorCommand {
        task_id: task_id.into(),
        command,
        ..Default::default()
    }
}

const T0: u64 = 1_700_000_000_000_000_000;

fn write_sample(dir: &std::path::Path) -> Vec<(String, u64, Vec<u8>)> {
    let mut writer = BagWriter::create(dir).unwrap();
    writer
        .add_topic(
            "/fhrc/operator",
            "fhrc_msgs/msg/OperatorCommand",
            &[QosProfile::reliable(10, false)],
        )
        .unwrap();
    writer
        .add_topic(
            "/fhrc/task",
            "fhrc_msgs/msg/ForcefulTask",
            &[QosProfile::reliable(10, true)],
        )
        .unwrap();
    let task = ForcefulTask {
        id: "bag-task".into(),
        ..Default::default()
    };
    let written = vec![
        ("/fhrc/task".to_string(), T0, cdr(&task)),
        (
            "/fhrc/operator".to_string(),
            T0 + 300_000_000,
            cdr(&command("bag-task", OperatorCommand::REGRASP)),
        ),
        (
            "/fhrc/operator".to_string(),
            T0 + 100_000_000,
            cdr(&command("bag-task", OperatorCommand::NEXT)),
        ),
    ];
    for (topic, time, data) in &written {
        writer.write(topic, *time, *time - 1000, data).unwrap();
    }
    writer.finish().unwrap();
    written
}

#[test]
fn messages_are_read_back_in_log_time_order_with_their_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("sample");
    let mut written = write_sample(&dir);
    written.sort_by_key(|(_, time, _)| *time);
    let messages = BagReader::open(&dir).unwrap().messages().unwrap();
    let read: Vec<_> = messages
        .iter()
        .map(|m| (m.topic.clone(), m.log_time, m.data.clone()))
        .collect();
    assert_eq!(read, written);
    assert_eq!(messages[0].type_name, "fhrc_msgs/msg/ForcefulTask");
    assert_eq!(messages[0].publish_time, T0 - 1000);
}

#[test]
fn metadata_yaml_describes_the_bag_like_rosbag2() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("sample");
    write_sample(&dir);
    let text = std::fs::read_to_string(dir.join("metadata.yaml")).unwrap();
    let file: MetadataFile = serde_norway::from_str(&text).unwrap();
    let info = file.rosbag2_bagfile_information;
    assert_eq!(info.version, 9);
    assert_eq!(info.storage_identifier, "mcap");
    assert_eq!(info.message_count, 3);
    assert_eq!(info.starting_time.nanoseconds_since_epoch, T0);
    assert_eq!(info.duration.nanoseconds, 300_000_000);
    assert_eq!(info.relative_file_paths, ["sample_0.mcap"]);
    assert!(dir.join("sample_0.mcap").is_file());
    let counts: Vec<_> = info
        .topics_with_message_count
        .iter()
        .map(|t| (t.topic_metadata.name.as_str(), t.message_count))
        .collect();
    assert_eq!(counts, [("/fhrc/operator", 2), ("/fhrc/task", 1)]);
    assert!(text.contains("durability: transient_local"), "{text}");
}

#[test]
fn storage_has_the_ros2_profile_ros2msg_schemas_and_cdr_channels() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("sample");
    write_sample(&dir);
    let bytes = std::fs::read(dir.join("sample_0.mcap")).unwrap();
    let header = mcap::read::LinearReader::new(&bytes)
        .unwrap()
        .next()
        .unwrap()
        .unwrap();
    let mcap::records::Record::Header(header) = header else {
        panic!("the first record is not the header");
    };
    assert_eq!(header.profile, "ros2");
    let summary = mcap::Summary::read(&bytes).unwrap().unwrap();
    for channel in summary.channels.values() {
        assert_eq!(channel.message_encoding, "cdr");
        let schema = channel.schema.as_ref().unwrap();
        assert_eq!(schema.encoding, "ros2msg");
        assert!(channel.metadata.contains_key("offered_qos_profiles"));
    }
    let names: Vec<_> = summary.metadata_indexes.iter().map(|m| &m.name).collect();
    assert_eq!(names, ["rosbag2"]);
}

#[test]
fn topics_carry_type_qos_definition_and_count() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("sample");
    write_sample(&dir);
    let topics = BagReader::open(&dir).unwrap().topics().unwrap();
    let task = topics.iter().find(|t| t.name == "/fhrc/task").unwrap();
    assert_eq!(task.type_name, "fhrc_msgs/msg/ForcefulTask");
    assert_eq!(task.message_count, 1);
    assert!(task.offered_qos_profiles[0].is_transient_local());
    assert!(
        task.definition
            .as_ref()
            .unwrap()
            .contains("MSG: std_msgs/Header")
    );
}

#[test]
fn an_existing_directory_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let error = BagWriter::create(tmp.path()).unwrap_err();
    assert!(error.to_string().contains("exists already"), "{error}");
}

#[test]
fn writing_to_a_topic_that_was_not_added_is_an_error() {
    let tmp = tempfile::tempdir().unwrap();
    let mut writer = BagWriter::create(&tmp.path().join("b")).unwrap();
    assert!(writer.write("/nowhere", T0, T0, &[0, 1, 0, 0]).is_err());
}
