rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data: null
  duration:
    nanoseconds: 1500000000
  files:
  - duration:
      nanoseconds: 1500000000
    message_count: 4
    path: operator_commands.mcap
    starting_time:
      nanoseconds_since_epoch: 1765000000000000000
  message_count: 4
  relative_file_paths:
  - operator_commands.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1765000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 4
    topic_metadata:
      name: /fhrc/operator
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 854775807
          sec: 9223372036
        depth: 10
        durability: volatile
        history: keep_last
        lifespan:
          nsec: 854775807
          sec: 9223372036
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 854775807
          sec: 9223372036
        reliability: reliable
      serialization_format: cdr
      type: fhrc_msgs/msg/OperatorCommand
      type_description_hash: 
        RIHS01_0fe332c4e5df1ce13f07e8a24aec8003cb52908d7a87940bf2378ab0ce7a3b9b
  version: 9
