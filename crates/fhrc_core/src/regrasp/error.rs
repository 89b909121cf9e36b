//! Errors of the regrasp motion planner (thesis Algorithm 1, MotionPlan).

use std::time::Duration;

use thiserror::Error;

/// Why a motion could not be planned, or why the input was refused.
///
/// The planner's failures (`StartInvalid` to `WaypointRejected`) tell Algorithm 1 to try another
/// sample or remove a grasp-graph link; the others are bad input.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RegraspError {
    /// The start configuration fails the validity check (collision, limits, the object held).
    #[error(
        "the start configuration is invalid (in collision, out of limits, or, holding the object, its grippers do not hold it against gravity)"
    )]
    StartInvalid,
    /// The goal configuration fails the validity check.
    #[error(
        "the goal configuration is invalid (in collision, out of limits, or, holding the object, its grippers do not hold it against gravity)"
    )]
    GoalInvalid,
    /// RRT-Connect drew its whole iteration budget without connecting the trees.
    #[error("no path found in {iterations} iterations ({nodes} tree nodes)")]
    IterationsExhausted {
        /// Iterations spent.
        iterations: usize,
        /// Nodes in both trees.
        nodes: usize,
    },
    /// RRT-Connect ran out of its time budget without connecting the trees.
    #[error("no path found within {budget:?} ({iterations} iterations, {nodes} tree nodes)")]
    TimeExhausted {
        /// The time budget.
        budget: Duration,
        /// Iterations spent.
        iterations: usize,
        /// Nodes in both trees.
        nodes: usize,
    },
    /// Closed-chain motion: no bimanual IK solution at an object waypoint.
    #[error("object waypoint {waypoint}: no bimanual IK solution ({reason})")]
    Unreachable {
        /// Index of the object waypoint.
        waypoint: usize,
        /// The IK solver's message.
        reason: String,
    },
    /// Closed-chain motion: the IK solution jumps away from the previous one.
    #[error(
        "object waypoint {waypoint}: joint {joint} jumps by {jump:.3} rad (at most {limit:.3})"
    )]
    JointJump {
        /// Index of the object waypoint.
        waypoint: usize,
        /// Index of the joint (0..7 left, 7..14 right).
        joint: usize,
        /// The jump, rad.
        jump: f64,
        /// The largest jump allowed, rad.
        limit: f64,
    },
    /// Closed-chain motion: the caller's check (collision, stability) rejected a waypoint or the
    /// motion towards it.
    #[error("object waypoint {waypoint} rejected by the check (collision or unstable object)")]
    WaypointRejected {
        /// Index of the object waypoint.
        waypoint: usize,
    },
    /// Closed-chain motion: the timed motion between the IK waypoints fails the check (or leaves
    /// the closed chain).
    #[error("the closed-chain trajectory fails the check at {time:.2} s")]
    TrajectoryRejected {
        /// Time from the start, s.
        time: f64,
    },
    /// Closed-chain motion: the start configuration does not hold the object at the start pose.
    #[error(
        "the start configuration puts the grippers {error:.4} m away from the grasp at the start pose"
    )]
    StartMismatch {
        /// The larger of the two grippers' position errors, m.
        error: f64,
    },
    /// Closed-chain motion: the object path reaches the goal pose in other joints than the goal's.
    #[error("the closed chain reaches the goal pose {off:.3} rad from the goal's joints")]
    OtherGoalJoints {
        /// The largest difference of a joint, rad.
        off: f64,
    },
    /// Closed-chain motion: the straight object path failed, and so did the search around it.
    #[error(
        "the straight object path failed ({straight}), and the closed-chain search: {searched}"
    )]
    ClosedChainSearch {
        /// Why the straight path failed.
        straight: String,
        /// Why the search failed.
        searched: String,
    },
    /// PlanRegrasp: the grasp graph has no sequence from the start grasp to the goal grasp (left,
    /// or left after removing failing links).
    #[error("no grasp sequence from the start grasp to the goal grasp")]
    NoGraspSequence,
    /// PlanRegrasp: every attempt's Connect failed (Algorithm 1, line 6).
    #[error("no regrasp in {attempts} attempts: {reason}")]
    NoRegrasp {
        /// Attempts spent.
        attempts: usize,
        /// The last failure.
        reason: String,
    },
    /// PlanRegrasp: the time budget ran out.
    #[error("no regrasp within the {budget:?} budget")]
    Timeout {
        /// The budget.
        budget: Duration,
    },
    /// A path or configuration was empty, or not finite.
    #[error("{what}: {reason}")]
    BadInput {
        /// What was wrong.
        what: String,
        /// Why.
        reason: String,
    },
    /// Bad settings.
    #[error("setting {field} = {value}: must be {requirement}")]
    BadSetting {
        /// The setting.
        field: String,
        /// Its value.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// The robot model rejected its input.
    #[error(transparent)]
    Robot(#[from] crate::robot::RobotError),
    /// The collision checker rejected its input.
    #[error(transparent)]
    Collision(#[from] crate::robot::collision::CollisionError),
    /// A stability check rejected its input.
    #[error(transparent)]
    Stability(#[from] crate::stability::StabilityError),
}

/// `Ok` when `ok`, else [`RegraspError::BadSetting`].
pub(crate) fn require_setting(
    ok: bool,
    field: &str,
    value: f64,
    requirement: &'static str,
) -> Result<(), RegraspError> {
    if ok {
        Ok(())
    } else {
        Err(RegraspError::BadSetting {
            field: field.to_owned(),
            value,
            requirement,
        })
    }
}
