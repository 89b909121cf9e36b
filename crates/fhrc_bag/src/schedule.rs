//! The timing of `ros2 bag play` (rosbag2_transport `Player` with its `TimeControllerClock`):
//! the playback clock starts at the first message's receive time and runs at `rate` times wall
//! time, so a message is published `(log_time - first_log_time) / rate` after the start.
use std::time::Duration;

/// The wall-clock offset from the start of playback at which a message with `log_time` is
/// published, when the bag's first message has `first_log_time`.
///
/// `rate` must be positive and finite (`ros2 bag play -r`); times before the first message
/// (impossible in a log-time-ordered bag) play at once.
pub fn publish_offset(first_log_time: u64, log_time: u64, rate: f64) -> Duration {
    let bag_offset = log_time.saturating_sub(first_log_time) as f64 * 1e-9;
    Duration::from_secs_f64(bag_offset / rate)
}

/// [`publish_offset`] for every message of a log-time-ordered list.
pub fn publish_offsets(log_times: &[u64], rate: f64) -> Vec<Duration> {
    let Some(&first) = log_times.first() else {
        return Vec::new();
    };
    log_times
        .iter()
        .map(|&t| publish_offset(first, t, rate))
        .collect()
}

/// Whether `rate` is a valid playback rate (positive and finite).
pub fn valid_rate(rate: f64) -> bool {
    rate.is_finite() && rate > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_are_relative_to_the_first_message_and_scaled_by_the_rate() {
        let t0 = 1_700_000_000_000_000_000;
        let times = [t0, t0 + 50_000_000, t0 + 1_000_000_000];
        let offsets = publish_offsets(&times, 2.0);
        assert_eq!(offsets[0], Duration::ZERO);
        assert_eq!(offsets[1], Duration::from_millis(25));
        assert_eq!(offsets[2], Duration::from_millis(500));
    }

    #[test]
    fn slow_rates_stretch_the_schedule() {
        let offset = publish_offset(10, 10 + 100_000_000, 0.5);
        assert_eq!(offset, Duration::from_millis(200));
    }

    #[test]
    fn rates_must_be_positive_and_finite() {
        assert!(valid_rate(1.0));
        assert!(!valid_rate(0.0));
        assert!(!valid_rate(-1.0));
        assert!(!valid_rate(f64::NAN));
        assert!(!valid_rate(f64::INFINITY));
    }
}
