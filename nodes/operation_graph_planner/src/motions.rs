//! plan_motions without ROS: the start a plan leaves from, which planner moves a transition
//! (`/fhrc/plan_regrasp` for in-air regrasps, chapter 5; the in-process contact transitions of
//! `fhrc_core::regrasp::plan_contact_transition` for chapter 6), and the regrasp service's
//! request and reply.
use fhrc_core::graph::{ArmState, Candidate};
use fhrc_core::regrasp::TransitionMotion;
use fhrc_msgs::srv::{
    PlanRegraspRequest, PlanRegraspResponse as Regrasp, PlanTaskResponse as Response,
};
use fhrc_ros::convert::{
    BaxterArms, candidate_to_msg, gripper_event_from_msg, object_to_msg, trajectory_from_msg,
};

use crate::planning::{Failure, PlanInput};

/// The robot at its neutral pose holding nothing (the same `initial_arm` as sim_baxter): where a
/// plan without a start configuration leaves from. Its object pose is the first step's (the
/// person puts the board there, or holds it there until the grippers close).
pub fn neutral_start(object_pose: nalgebra::Isometry3<f64>) -> Candidate {
    Candidate {
        id: "neutral".into(),
        object_pose,
        left: ArmState::FREE,
        right: ArmState::FREE,
        environment: Vec::new(),
    }
}

/// The neutral start as the transition to `to` leaves it: the object where `to` has it, on the
/// same environment contacts.
pub fn neutral_before(to: &Candidate) -> Candidate {
    Candidate {
        environment: to.environment.clone(),
        ..neutral_start(to.object_pose)
    }
}

/// Whether `/fhrc/plan_regrasp` plans the transition: both configurations hold the object in the
/// air by grasps only (thesis chapter 5); every other transition is planned in-process.
pub fn uses_regrasp_service(from: &Candidate, to: &Candidate) -> bool {
    let held = |c: &Candidate| c.is_grasp_only() && c.touching_arms().next().is_some();
    held(from) && held(to)
}

/// The `/fhrc/plan_regrasp` request from `from` to `to`.
pub fn regrasp_request(
    input: &PlanInput,
    (from, to): (&Candidate, &Candidate),
    arms: &BaxterArms,
    timeout: f64,
    seed: u64,
) -> PlanRegraspRequest {
    PlanRegraspRequest {
        object: object_to_msg(&input.object),
        start: candidate_to_msg(from, arms),
        goal: candidate_to_msg(to, arms),
        environment: input.environment.clone().unwrap_or_default(),
        seed,
        timeout,
        ..Default::default()
    }
}

/// The motion of a regrasp reply; `None` when the regrasp planner found none (Algorithm 1, line
/// 7: the link is removed); an error for a reply that says the request was wrong.
pub fn regrasp_outcome(reply: &Regrasp) -> Result<Option<TransitionMotion>, Failure> {
    match reply.error_code {
        Regrasp::ERROR_NONE => {}
        Regrasp::ERROR_BAD_REQUEST | Regrasp::ERROR_INTERNAL => {
            return Err((
                Response::ERROR_INTERNAL,
                format!("/fhrc/plan_regrasp: {}", reply.message),
            ));
        }
        _ => return Ok(None),
    }
    let trajectory = trajectory_from_msg(&reply.trajectory, "plan_regrasp.trajectory")
        .map_err(|e| (Response::ERROR_INTERNAL, format!("/fhrc/plan_regrasp: {e}")))?;
    Ok(Some(TransitionMotion {
        trajectory,
        events: reply
            .gripper_events
            .iter()
            .map(gripper_event_from_msg)
            .collect(),
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_neutral_start_touches_nothing_and_takes_the_next_placement() {
        let pose = nalgebra::Isometry3::translation(0.6, 0.0, -0.19);
        let start = neutral_start(pose);
        assert!(start.touching_arms().next().is_none());
        assert!(!uses_regrasp_service(&start, &start));
        assert_eq!(neutral_before(&start).object_pose, pose);
    }
}
