//! The grasp check's input from an arm's joint angles (thesis Eq. 4.1-4.2, ARCHITECTURE §4).

use nalgebra::Point3;

use super::configuration::{GripperState, Side};
use crate::robot::{ARM_DOF, FixedChain, RobotError};

impl GripperState {
    /// What the grasp check needs of one arm at joint angles `q`: the gripper pose in `base`, the
    /// geometric Jacobian at the gripper origin in `base` (linear rows first), the URDF effort
    /// limits and the gravity torques `g(q)`.
    ///
    /// `chain` must be the `base` -> `<side>_gripper` chain of the arm on `side` (e.g.
    /// [`Arm::chain`](crate::robot::Arm::chain)); the tip is not checked against `side`.
    ///
    /// Errors: [`RobotError::NonFinite`] or [`RobotError::OutOfLimit`] naming the joint.
    ///
    /// # Complexity
    /// O(7), no allocation.
    pub fn from_arm(
        chain: &FixedChain<ARM_DOF>,
        side: Side,
        q: &[f64; ARM_DOF],
    ) -> Result<Self, RobotError> {
        chain.chain().check_limits(q)?;
        let (pose, jacobian) = chain.jacobian(q, &Point3::origin())?;
        let gravity = chain.gravity_torques(q)?;
        Ok(Self {
            side,
            pose,
            jacobian,
            effort_limit: chain.limits().map(|l| l.effort),
            gravity_torque: std::array::from_fn(|i| gravity[i]),
        })
    }
}
