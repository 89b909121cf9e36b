//! In-air regrasp motion planning (thesis §5.2.2–5.2.4, Algorithm 1): MotionPlan, the motion
//! within one grasp manifold.
//!
//! - [`rrt_connect`]: RRT-Connect (BiRRT) in the joint space of one arm or both, generic over a
//!   validity closure, bounded in iterations and time.
//! - [`motion_is_valid`], [`path_is_valid`]: straight motions checked by edge subdivision;
//!   [`shortcut`] and [`simplify`] shorten and smooth a path.
//! - [`time_parameterise`]: trapezoidal profiles synchronised across the joints within the
//!   velocity and acceleration limits, sampled for a 100 Hz follower, stopping at each waypoint;
//!   [`time_parameterise_smooth`] for dense paths on a smooth curve, without stops.
//! - [`object_pose_path`] and [`follow_object_path`]: closed-chain motion of an object held by
//!   both grippers, followed by bimanual IK; [`GravityHold`] keeps it stable under gravity;
//!   [`search_closed_chain`] searches for one (RRT-Connect projected onto the closed chain) where
//!   the straight object path fails.
//! - [`BaxterScene`], [`plan_arm_motion`], [`plan_bimanual_motion`], [`plan_object_motion`]: the
//!   above for Baxter, searched against padded obstacles ([`padded_environment`],
//!   [`BaxterScene::with_search_checker`]) and the timed trajectory verified against the exact ones.
//! - [`validate_trajectory`]: an independent checker of the planner's trajectories.
//! - [`plan_contact_transition`] (Algorithm 2's PlanTransition, chapter 6): the motion between two
//!   configurations of an object resting on the environment, gripper by gripper, or carried.
//! - [`thin_trajectory`]: a reply's points, every 0.1 s and at each gripper event.
//! - [`HangingLoad`], [`hanging_rotation`]: object poses where one gripper holds a heavy object
//!   alone (Fig. 5.11), aimed at by SampleIntersection.
//! - [`GraspGraph`] (Fig. 5.6), [`sample_intersection`] (SampleIntersection), Connect and
//!   [`plan_regrasp`] (PlanRegrasp): the whole regrasp of Algorithm 1 in [`RegraspScene`], from
//!   one [`RegraspState`] to another, as one 14-joint trajectory with [`GripperEvent`]s.
//!
//! Every random procedure takes an explicit RNG.

mod baxter_scene;
mod closed_chain;
mod closed_chain_search;
mod connect;
mod contact_transition;
mod error;
mod grasp_graph;
mod gravity_hold;
mod hanging_pose;
mod joint_path;
mod motion_plan;
mod plan_regrasp;
mod regrasp_scene;
mod rrt_connect;
mod sample_intersection;
mod shortcut;
mod smooth_timing;
mod thinning;
mod time_parameterisation;
mod validate_trajectory;

#[cfg(test)]
mod baxter_tests;
#[cfg(test)]
mod regrasp_tests;

pub use baxter_scene::{
    BaxterScene, BimanualConfiguration, ObjectPlacement, concat, padded_environment, side_of, split,
};
pub use closed_chain::{ClosedChainSettings, follow_object_path, object_pose_path};
pub use closed_chain_search::{ClosedChainSearchSettings, search_closed_chain};
pub use connect::GripperAction;
pub use contact_transition::{
    ContactTransitionScene, ContactTransitionSettings, NEUTRAL_ARM, TransitionMotion,
    TransitionOutcome, full_joints, plan_contact_transition,
};
pub use error::RegraspError;
pub use grasp_graph::{GraspGraph, GraspNode, SAME_PLACEMENT_TOLERANCE, same_placement};
pub use gravity_hold::GravityHold;
pub use hanging_pose::{HangingLoad, hanging_rotation};
pub use joint_path::{
    JointPath, densify, distance, interpolate, max_joint_step, motion_is_valid, path_is_valid,
    path_length, subdivisions,
};
pub use motion_plan::{
    ArmMotion, GOAL_JOINTS_TOLERANCE, GoalJoints, JointSpace, MotionSettings, ObjectMotion,
    PlannedMotion, plan_arm_motion, plan_bimanual_motion, plan_joint_motion, plan_object_motion,
};
pub use plan_regrasp::{
    GripperEvent, HeldGrasps, MAX_INTERMEDIATE_GRASPS, RegraspPhase, RegraspPlan, RegraspSettings,
    RegraspTimes, plan_regrasp,
};
pub use regrasp_scene::{RegraspScene, RegraspState};
pub use rrt_connect::{JointBounds, RrtPath, RrtSettings, rrt_connect};
pub use sample_intersection::{
    HangingPivot, IntersectionSettings, IntersectionTally, sample_intersection, sample_object_pose,
};
pub use shortcut::{ShortcutSettings, shortcut, simplify};
pub use smooth_timing::time_parameterise_smooth;
pub use thinning::{MAX_FOLLOW_DEVIATION, hermite, thin_indices, thin_trajectory};
pub use time_parameterisation::{
    DEFAULT_ACCELERATION_LIMIT, JointTrajectory, TimingSettings, TrajectoryPoint, time_parameterise,
};
pub use validate_trajectory::{
    HeldObjectCheck, TrajectorySpec, TrajectoryViolation, ValidationSettings, validate_trajectory,
    validate_trajectory_around,
};
