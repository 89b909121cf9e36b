rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data: null
  duration:
    nanoseconds: 0
  files:
  - duration:
      nanoseconds: 0
    message_count: 1
    path: task_publication.mcap
    starting_time:
      nanoseconds_since_epoch: 1765000000000000000
  message_count: 1
  relative_file_paths:
  - task_publication.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1765000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 1
    topic_metadata:
      name: /fhrc/task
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
      type: fhrc_msgs/msg/ForcefulTask
      type_description_hash: 
        RIHS01_1abb4b23dcdea8bf710018a3fedea5ae5819e5f0c6b8046181190e50c1b747fc
  version: 9
