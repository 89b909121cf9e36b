//! The thesis' experiments as library code (thesis §4.4, chapter 5): what they sample, what they
//! check and what they report, with explicit seeds and no I/O. The CLI (`fhrc experiment ...`) and
//! the examples print the results.
//!
//! - [`sample_edge_grasp`], [`grasp_frame_for`]: Baxter's parallel-plate grasps on a board's edges
//!   (§5.2.1).
//! - [`sample_grasp_configuration`]: grasp configurations of a board at a fixed
//!   pose by inverse kinematics, and what the grasp check (Eq. 4.2) needs of each arm (§4.2.1).
//! - [`CollisionFilter`]: rejects sampled configurations in collision.
//! - [`conic_vs_ideal`]: the effect of the conic model in the stability check (§4.4.2).
//! - [`planning_time`]: table 5.2, the time of each layer of Algorithm 1 (§5.3.1).
//! - [`motion_peer`]: single-arm MotionPlan queries for a comparison with OMPL's RRTConnect.

mod board_grasps;
mod collision_filter;
pub mod comfort;
pub mod config_changes;
pub mod conic_vs_ideal;
pub mod containment_timing;
mod error;
mod grasp_configurations;
pub mod motion_peer;
pub mod planning_time;
pub mod regrasps;

pub use board_grasps::{
    BoardEdge, EdgeGrasp, EdgeGraspSettings, grasp_frame_for, sample_edge_grasp,
};
pub use collision_filter::CollisionFilter;
pub use error::ExperimentError;
pub use grasp_configurations::{
    ArmGrasp, GraspMode, GraspSampler, GraspSamplingSettings, SampledConfiguration,
    sample_grasp_configuration,
};
