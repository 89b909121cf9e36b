//! QoS profiles. ros2-client's own subscription default is best-effort keep-last 1, while ROS 2
//! expects reliable keep-last 10, so every fhrc endpoint sets its profile explicitly on both ends.
use std::time::Duration;

use ros2_client::QosProfile;
use ros2_client::qos::{Durability, History, WhenFull};

/// ROS 2's default topic profile: reliable, volatile, keep-last 10.
pub fn topic() -> QosProfile {
    reliable(Durability::Volatile, 10)
}

/// A latched state topic: reliable, transient-local, keep-last 10, so that a late subscriber
/// receives what was published before it joined. RustDDS may replay more than the depth to a
/// first late joiner; subscribers that want only the newest state keep the newest sample.
pub fn latched() -> QosProfile {
    reliable(Durability::TransientLocal, 10)
}

/// The newest sample only, latched: reliable, transient-local, keep-last 1. tf2's
/// `/tf_static` profile (`StaticBroadcasterQoS`) and robot_state_publisher's `/robot_description`.
pub fn latest_latched() -> QosProfile {
    reliable(Durability::TransientLocal, 1)
}

/// tf2's `/tf` profile (`DynamicBroadcasterQoS`): reliable, volatile, keep-last 100.
pub fn tf() -> QosProfile {
    reliable(Durability::Volatile, 100)
}

/// ROS 2's service profile: reliable, volatile, keep-last 10.
pub fn service() -> QosProfile {
    reliable(Durability::Volatile, 10)
}

fn reliable(durability: Durability, depth: usize) -> QosProfile {
    QosProfile::publisher_default()
        .reliability_reliable(WhenFull::Wait(Duration::from_millis(100)))
        .durability(durability)
        .history(History::KeepLast { depth })
}
