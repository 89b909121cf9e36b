//! Timed trajectories and gripper events (`fhrc_core::regrasp`) <-> `trajectory_msgs` and
//! `fhrc_msgs/GripperEvent`, and the thinning of a trajectory for a service reply.
use fhrc_core::regrasp::{
    GripperAction, GripperEvent, JointTrajectory, TrajectoryPoint, thin_trajectory,
};
use fhrc_core::robot::ARM_DOF;
use fhrc_core::stability::Side;
use fhrc_msgs::builtin_interfaces::Duration;
use fhrc_msgs::msg::GripperEvent as GripperEventMsg;
use fhrc_msgs::trajectory_msgs::{JointTrajectory as JointTrajectoryMsg, JointTrajectoryPoint};

use super::stability::BaxterArms;
use super::task::{ConversionError, ConversionErrorKind};

/// Both arms' joints, left then right: 14.
pub const BIMANUAL_DOF: usize = 2 * ARM_DOF;

/// A time in seconds as a `builtin_interfaces/Duration` (nanoseconds rounded).
pub fn duration_to_msg(seconds: f64) -> Duration {
    let whole = seconds.floor();
    let nanosec = (((seconds - whole) * 1e9).round() as u32).min(999_999_999);
    Duration {
        sec: whole as i32,
        nanosec,
    }
}

/// A `builtin_interfaces/Duration` in seconds.
pub fn duration_from_msg(d: &Duration) -> f64 {
    f64::from(d.sec) + f64::from(d.nanosec) * 1e-9
}

/// The 14 arm joint names of Baxter, left_s0 .. left_w2, right_s0 .. right_w2.
pub fn bimanual_joint_names(arms: &BaxterArms) -> Vec<String> {
    [Side::Left, Side::Right]
        .iter()
        .flat_map(|s| arms.joint_names(*s).iter().cloned())
        .collect()
}

/// How a reply's trajectory is thinned (see [`thin_trajectory`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thinning {
    /// Least time between kept points, s (0.1).
    pub period: f64,
    /// Most points (the period grows for long trajectories).
    pub max_points: usize,
    /// Whether the points carry accelerations (positions and velocities always).
    pub accelerations: bool,
}

/// `trajectory` as a message on `joint_names`, thinned as `thinning` says and keeping a point at
/// every event of `events`.
pub fn trajectory_to_msg(
    trajectory: &JointTrajectory<BIMANUAL_DOF>,
    events: &[GripperEvent],
    joint_names: &[String],
    thinning: &Thinning,
) -> JointTrajectoryMsg {
    let times: Vec<f64> = events.iter().map(|e| e.time).collect();
    let points = thin_trajectory(trajectory, &times, thinning.period, thinning.max_points);
    JointTrajectoryMsg {
        joint_names: joint_names.to_vec(),
        points: points
            .into_iter()
            .map(|p| point_to_msg(p, thinning.accelerations))
            .collect(),
        ..Default::default()
    }
}

fn point_to_msg(p: &TrajectoryPoint<BIMANUAL_DOF>, accelerations: bool) -> JointTrajectoryPoint {
    JointTrajectoryPoint {
        positions: p.positions.to_vec(),
        velocities: p.velocities.to_vec(),
        accelerations: if accelerations {
            p.accelerations.to_vec()
        } else {
            Vec::new()
        },
        effort: Vec::new(),
        time_from_start: duration_to_msg(p.time_from_start),
    }
}

/// A 14-joint trajectory message (positions required; velocities and accelerations when given)
/// as the core's trajectory. Errors name the point.
pub fn trajectory_from_msg(
    msg: &JointTrajectoryMsg,
    field: &str,
) -> Result<JointTrajectory<BIMANUAL_DOF>, ConversionError> {
    let bad = |k: usize, what: &str| {
        ConversionError::new(
            ConversionErrorKind::NonFinite,
            &format!("{field}.points[{k}]"),
            what.to_owned(),
        )
    };
    let array = |values: &[f64], k: usize| -> Result<[f64; BIMANUAL_DOF], ConversionError> {
        match values.len() {
            0 => Ok([0.0; BIMANUAL_DOF]),
            BIMANUAL_DOF if values.iter().all(|v| v.is_finite()) => {
                Ok(std::array::from_fn(|i| values[i]))
            }
            _ => Err(bad(k, "needs 14 finite values")),
        }
    };
    let points = msg
        .points
        .iter()
        .enumerate()
        .map(|(k, p)| {
            if p.positions.len() != BIMANUAL_DOF {
                return Err(bad(k, "needs 14 positions"));
            }
            Ok(TrajectoryPoint {
                positions: array(&p.positions, k)?,
                velocities: array(&p.velocities, k)?,
                accelerations: array(&p.accelerations, k)?,
                time_from_start: duration_from_msg(&p.time_from_start),
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(JointTrajectory { points })
}

/// The message of a gripper event: open to 100 %, close to 0 %.
pub fn gripper_event_to_msg(event: &GripperEvent) -> GripperEventMsg {
    let (action, position) = match event.action {
        GripperAction::Open => (GripperEventMsg::ACTION_OPEN, 100.0),
        GripperAction::Close => (GripperEventMsg::ACTION_CLOSE, 0.0),
    };
    GripperEventMsg {
        side: match event.side {
            Side::Left => GripperEventMsg::SIDE_LEFT,
            Side::Right => GripperEventMsg::SIDE_RIGHT,
        },
        action,
        time_from_start: duration_to_msg(event.time),
        position,
    }
}

/// A gripper event message as the core's event (no grasp pose: the message has none).
pub fn gripper_event_from_msg(msg: &GripperEventMsg) -> GripperEvent {
    GripperEvent {
        side: if msg.side == GripperEventMsg::SIDE_LEFT {
            Side::Left
        } else {
            Side::Right
        },
        action: if msg.action == GripperEventMsg::ACTION_CLOSE {
            GripperAction::Close
        } else {
            GripperAction::Open
        },
        time: duration_from_msg(&msg.time_from_start),
        grasp: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_round_trip_to_the_nanosecond() {
        for t in [0.0, 0.01, 1.5, 12.345_678_9] {
            assert!((duration_from_msg(&duration_to_msg(t)) - t).abs() < 1e-9);
        }
    }

    #[test]
    fn a_thinned_trajectory_keeps_its_event_points_and_round_trips() {
        let points = (0..=200)
            .map(|i| TrajectoryPoint {
                positions: [i as f64 * 1e-3; BIMANUAL_DOF],
                velocities: [0.1; BIMANUAL_DOF],
                accelerations: [0.0; BIMANUAL_DOF],
                time_from_start: i as f64 * 0.01,
            })
            .collect();
        let trajectory = JointTrajectory { points };
        let event = GripperEvent {
            side: Side::Right,
            action: GripperAction::Close,
            time: trajectory.points[57].time_from_start,
            grasp: None,
        };
        let thinning = Thinning {
            period: 0.1,
            max_points: 150,
            accelerations: false,
        };
        let names: Vec<String> = (0..14).map(|i| format!("j{i}")).collect();
        let msg = trajectory_to_msg(&trajectory, &[event], &names, &thinning);
        assert!(msg.points.len() <= 23);
        let event_msg = gripper_event_to_msg(&event);
        assert!(
            msg.points
                .iter()
                .any(|p| p.time_from_start == event_msg.time_from_start)
        );
        let back = trajectory_from_msg(&msg, "t").unwrap();
        assert_eq!(back.points.len(), msg.points.len());
        assert_eq!(gripper_event_from_msg(&event_msg).side, Side::Right);
    }
}
