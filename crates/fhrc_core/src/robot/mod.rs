//! The robot model (thesis §3.2, ARCHITECTURE §1, §3): a kinematic tree loaded from any URDF, serial
//! chains cut from it, forward kinematics of every link, geometric Jacobians, gravity torques, joint
//! limits, inverse kinematics with joint limits (one arm, or both arms to a bimanual grasp), and each
//! link's collision geometry.
//!
//! # Conventions
//! - SI units, angles in radians; poses are `Isometry3<f64>` in the root frame (`base` for Baxter,
//!   z up); Jacobians are 6 x n with linear rows first, both parts in the root frame, columns in
//!   joint order.
//! - A model configuration has one value per movable joint in URDF document order
//!   ([`RobotModel::movable_joints`]); a chain configuration one per chain joint, root first.
//! - Gravity torques are the torques that hold the robot still: `tau = J^T f + g(q)`.
//!
//! Typical use: [`RobotModel::baxter`], then [`Arm::chain`] or [`IkSolver::from_model`].

mod baxter;
mod bimanual;
mod chain_kinematics;
pub mod collision;
mod error;
mod fixed_chain;
mod gravity;
mod ik;
mod joint_motion;
mod model;
mod serial_chain;
mod tree_kinematics;
mod urdf_import;

pub use baxter::{ARM_DOF, Arm, BASE_FRAME, BAXTER_URDF, LEFT_GRIPPER, RIGHT_GRIPPER};
pub use bimanual::{BimanualGrasp, BimanualIk, BimanualSolution};
pub use chain_kinematics::STANDARD_GRAVITY;
pub use error::{RobotError, RobotErrorKind};
pub use fixed_chain::{FixedChain, ReachBound};
pub use ik::{IkSettings, IkSolution, IkSolver, pose_error};
pub use model::{
    CollisionGeometry, CollisionShape, Inertial, Joint, JointKind, JointLimits, Link, Mimic,
    RobotModel,
};
pub use serial_chain::SerialChain;
