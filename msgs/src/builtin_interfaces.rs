//! `builtin_interfaces` (ROS 2 Jazzy).
use crate::ros_interface;

ros_interface! {
    /// A point in time: seconds and nanoseconds since the epoch.
    #[derive(Default, Copy, Eq, PartialOrd, Ord, Hash)]
    pub struct Time("builtin_interfaces", "msg", "Time") {
        pub sec: i32,
        pub nanosec: u32,
    }
}

ros_interface! {
    /// A span of time.
    #[derive(Default, Copy, Eq, PartialOrd, Ord, Hash)]
    pub struct Duration("builtin_interfaces", "msg", "Duration") {
        pub sec: i32,
        pub nanosec: u32,
    }
}

impl Time {
    /// The wall-clock time now.
    pub fn now() -> Self {
        let since_epoch = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap_or_default();
        Self::from_nanos(since_epoch.as_nanos() as i64)
    }

    /// From nanoseconds since the epoch.
    pub fn from_nanos(nanos: i64) -> Self {
        Self {
            sec: nanos.div_euclid(1_000_000_000) as i32,
            nanosec: nanos.rem_euclid(1_000_000_000) as u32,
        }
    }

    /// Nanoseconds since the epoch.
    pub fn to_nanos(self) -> i64 {
        i64::from(self.sec) * 1_000_000_000 + i64::from(self.nanosec)
    }
}

impl Duration {
    /// From seconds (negative spans allowed).
    pub fn from_secs_f64(secs: f64) -> Self {
        let nanos = (secs * 1e9).round() as i64;
        Self {
            sec: nanos.div_euclid(1_000_000_000) as i32,
            nanosec: nanos.rem_euclid(1_000_000_000) as u32,
        }
    }

    /// In seconds.
    pub fn as_secs_f64(self) -> f64 {
        f64::from(self.sec) + f64::from(self.nanosec) * 1e-9
    }
}
