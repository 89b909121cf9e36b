//! The reply's ManipulationPlan (its RViz markers: [`crate::markers`]).
use fhrc_core::graph::{Candidate, ContactKeys, LinkWeight, StableSequence};
use fhrc_core::regrasp::TransitionMotion;
use fhrc_core::stability::Side;
use fhrc_core::task::ModelledOperation;
use fhrc_msgs::builtin_interfaces::Duration;
use fhrc_msgs::msg::{GripperEvent, ManipulationPlan, PlanStep, Transition};
use fhrc_msgs::std_msgs::Header;
use fhrc_ros::convert::{
    BaxterArms, Thinning, bimanual_joint_names, candidate_to_msg, gripper_event_to_msg,
    trajectory_to_msg,
};

/// A planned transition: its motion for both arms with the gripper events, when motions are
/// planned.
#[derive(Debug, Clone, Default)]
pub struct PlannedTransition {
    /// The trajectory and its gripper events, timed at 100 Hz (thinned for the reply).
    pub motion: Option<TransitionMotion>,
}

/// What goes into the plan message besides the sequence.
pub struct PlanParts<'a> {
    /// The task's id.
    pub task_id: &'a str,
    /// Candidates (and the start, last, when given).
    pub candidates: &'a [Candidate],
    /// Their keys.
    pub keys: &'a ContactKeys,
    /// The start configuration's index in `candidates`, when given.
    pub start: Option<usize>,
    /// The operations, for the instructions.
    pub operations: &'a [ModelledOperation],
    /// Transitions in execution order (from the start first when `from_start`).
    pub transitions: &'a [PlannedTransition],
    /// How their trajectories are thinned for the reply.
    pub thinning: Thinning,
    /// Whether the first transition leaves the start configuration.
    pub from_start: bool,
    /// Planning layers and their times, s.
    pub layers: Vec<(String, f64)>,
}

/// The ManipulationPlan of `sequence`: the configurations of its steps in order, the steps with
/// their operations and instructions, a transition between every two steps (gripper moves and
/// contact changes, and the planned motion when there is one), the counts and the layer times.
pub fn plan_to_msg(
    sequence: &StableSequence,
    parts: PlanParts<'_>,
    arms: &BaxterArms,
) -> ManipulationPlan {
    let steps = &sequence.steps;
    let mut plan = ManipulationPlan {
        header: Header::default(),
        task_id: parts.task_id.to_owned(),
        configurations: steps
            .iter()
            .map(|s| candidate_to_msg(&parts.candidates[s.candidate], arms))
            .collect(),
        regrasp_count: sequence.regrasps,
        configuration_changes: sequence.configuration_changes,
        layer_names: parts.layers.iter().map(|(n, _)| n.clone()).collect(),
        layer_times: parts.layers.iter().map(|(_, t)| *t).collect(),
        ..Default::default()
    };
    for (k, step) in steps.iter().enumerate() {
        plan.steps.push(PlanStep {
            configuration_index: k as u32,
            operation_indices: step.operations.clone().map(|o| o as u32).collect(),
            instruction: instruction(
                parts.operations,
                step.operations.clone(),
                k + 1 == steps.len(),
            ),
            ..Default::default()
        });
    }
    let mut planned = parts.transitions.iter();
    let names = bimanual_joint_names(arms);
    let mut pairs: Vec<(Option<usize>, usize, usize, usize)> = Vec::new();
    if let (Some(start), true) = (parts.start, parts.from_start) {
        pairs.push((None, 0, start, steps[0].candidate));
    }
    for k in 1..steps.len() {
        pairs.push((Some(k - 1), k, steps[k - 1].candidate, steps[k].candidate));
    }
    for (from_step, to_step, a, b) in pairs {
        let motion = planned.next().and_then(|p| p.motion.as_ref());
        let (trajectory, gripper_events) = match motion {
            Some(m) => (
                trajectory_to_msg(&m.trajectory, &m.events, &names, &parts.thinning),
                m.events.iter().map(gripper_event_to_msg).collect(),
            ),
            None => (
                Default::default(),
                gripper_events(&parts.candidates[a], &parts.candidates[b]),
            ),
        };
        plan.transitions.push(Transition {
            from_step: from_step.map_or(to_step as u32, |s| s as u32),
            to_step: to_step as u32,
            from_start: from_step.is_none(),
            gripper_moves: parts.keys.changes(LinkWeight::GripperMoves, a, b),
            contact_changes: parts.keys.changes(LinkWeight::ContactChanges, a, b),
            trajectory,
            gripper_events,
        });
    }
    plan
}

/// What the person is told at a step, e.g. "Apply cut_1 .. cut_8 (8 operations), then press
/// Regrasp."
fn instruction(
    operations: &[ModelledOperation],
    range: std::ops::Range<usize>,
    last: bool,
) -> String {
    let names: Vec<&str> = range
        .clone()
        .filter_map(|o| operations.get(o))
        .map(|o| o.operation.name.as_str())
        .collect();
    let what = match names.as_slice() {
        [] => "nothing".to_owned(),
        [one] => (*one).to_owned(),
        [first, .., last_name] => format!("{first} .. {last_name} ({} operations)", names.len()),
    };
    let then = if last {
        "then press Next: the task is done"
    } else {
        "then press Regrasp"
    };
    format!("Apply {what}, {then}.")
}

/// Open each gripper that leaves or changes its contact, close each that makes a new one (times
/// at 0 s and 1 s: the regrasp planner replaces them with the planned times).
fn gripper_events(a: &Candidate, b: &Candidate) -> Vec<GripperEvent> {
    let mut events = Vec::new();
    for (side, code) in [
        (Side::Left, GripperEvent::SIDE_LEFT),
        (Side::Right, GripperEvent::SIDE_RIGHT),
    ] {
        let (before, after) = (a.arm(side).contact, b.arm(side).contact);
        if before.same_as(&after) {
            continue;
        }
        if before.touches() {
            events.push(GripperEvent {
                side: code,
                action: GripperEvent::ACTION_OPEN,
                time_from_start: Duration::default(),
                position: 100.0,
            });
        }
        if after.touches() {
            events.push(GripperEvent {
                side: code,
                action: GripperEvent::ACTION_CLOSE,
                time_from_start: Duration { sec: 1, nanosec: 0 },
                position: 0.0,
            });
        }
    }
    events
}
