//! The operation graph and the stable-sequence planners (thesis §5.2.1, §6.2, Algorithms 1 and 2):
//! candidate configurations ([`Candidate`]) sampled as grasps on the object (chapter 5) or as
//! environment and robot contacts (chapter 6), the operation graph with a column per operation and
//! links weighted by gripper moves or contact changes, Dijkstra for the min-change plan, and the
//! greedy, random and first-stable baselines of tables 5.1 and 6.1.

mod candidate;
pub mod contact_candidates;
mod error;
mod grasp_candidates;
mod keys;
mod operation_graph;
pub mod picture;
mod plan_picture;
mod planners;
mod sequence;
mod stability_table;

pub use candidate::{
    ArmContact, ArmState, Candidate, SAME_CONTACT_TOLERANCE, contact_changes, environment_changes,
    gripper_moves, press_point, same_configuration,
};
pub use error::GraphError;
pub use grasp_candidates::{
    ArmChains, GraspCandidateSettings, candidate_from_sample, grasp_candidates,
};
pub use keys::{ContactKeys, LinkWeight};
pub use operation_graph::{GraphNode, OperationGraph};
pub use plan_picture::plan_picture;
pub use planners::{
    PlannedSequence, PlannerKind, PlannerOutcome, TransitionLoopError, TransitionNeed,
    first_stable_plan, greedy_plan, min_changes_plan, next_transitions, plan_with_transitions,
    random_plan,
};
pub use sequence::{SequenceStep, StableSequence, StableTable};
pub use stability_table::{TableChecks, TableCounts, stability_table};

#[cfg(test)]
mod planner_tests;
