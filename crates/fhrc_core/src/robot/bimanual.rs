//! Bimanual inverse kinematics: both arms to a bimanual grasp of an object at a given pose
//! (thesis §3.2: a composite configuration `q = (q_l, q_r, p_o)` and a grasp `(g_l, g_r)`).

use nalgebra::Isometry3;
use rand::Rng;

use super::baxter::{BASE_FRAME, LEFT_GRIPPER, RIGHT_GRIPPER};
use super::error::RobotError;
use super::ik::{IkSettings, IkSolution, IkSolver, checked_target};
use super::model::RobotModel;

/// A bimanual grasp `(g_l, g_r)` (thesis §3.2, ARCHITECTURE §3): the poses of the left and right
/// gripper frames in the object frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BimanualGrasp {
    /// Pose of the left gripper frame in the object frame.
    pub left: Isometry3<f64>,
    /// Pose of the right gripper frame in the object frame.
    pub right: Isometry3<f64>,
}

impl BimanualGrasp {
    /// The gripper poses in the root frame when the object is at `object_pose` (in the root):
    /// `p_o * g_l` and `p_o * g_r`.
    pub fn gripper_targets(
        &self,
        object_pose: &Isometry3<f64>,
    ) -> (Isometry3<f64>, Isometry3<f64>) {
        (object_pose * self.left, object_pose * self.right)
    }
}

/// Both arms' configurations for one object pose and bimanual grasp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BimanualSolution<const N: usize> {
    /// The left arm.
    pub left: IkSolution<N>,
    /// The right arm.
    pub right: IkSolution<N>,
}

/// Inverse kinematics of two independent arms sharing a root (Baxter's torso does not move).
#[derive(Debug, Clone)]
pub struct BimanualIk<const N: usize> {
    left: IkSolver<N>,
    right: IkSolver<N>,
}

impl BimanualIk<7> {
    /// Baxter's arms: `base` -> `left_gripper` and `base` -> `right_gripper`.
    pub fn baxter(model: &RobotModel, settings: IkSettings) -> Result<Self, RobotError> {
        Ok(Self::new(
            IkSolver::from_model(model, BASE_FRAME, LEFT_GRIPPER, settings)?,
            IkSolver::from_model(model, BASE_FRAME, RIGHT_GRIPPER, settings)?,
        ))
    }
}

impl<const N: usize> BimanualIk<N> {
    /// From the two arms' solvers (their chains must share the root frame the object pose is in).
    pub fn new(left: IkSolver<N>, right: IkSolver<N>) -> Self {
        Self { left, right }
    }

    /// The left arm's solver.
    pub fn left(&self) -> &IkSolver<N> {
        &self.left
    }

    /// The right arm's solver.
    pub fn right(&self) -> &IkSolver<N> {
        &self.right
    }

    /// Configurations of both arms that put the grippers at `grasp` with the object at
    /// `object_pose` (in the root). Seeds, when given, are `(left, right)` start configurations.
    ///
    /// Errors: [`RobotError::NonFiniteTarget`] for a bad pose, and [`RobotError::Unreachable`]
    /// naming the gripper frame of the arm that cannot reach (the left arm is tried first).
    pub fn solve(
        &self,
        object_pose: &Isometry3<f64>,
        grasp: &BimanualGrasp,
        seeds: Option<(&[f64; N], &[f64; N])>,
        rng: &mut impl Rng,
    ) -> Result<BimanualSolution<N>, RobotError> {
        let object_pose = checked_target(object_pose)?;
        let grasp = BimanualGrasp {
            left: checked_target(&grasp.left)?,
            right: checked_target(&grasp.right)?,
        };
        let (left_target, right_target) = grasp.gripper_targets(&object_pose);
        let (left_seed, right_seed) = seeds.unzip();
        Ok(BimanualSolution {
            left: self.left.solve(&left_target, left_seed, rng)?,
            right: self.right.solve(&right_target, right_seed, rng)?,
        })
    }
}
