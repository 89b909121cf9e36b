//! Baxter's robot model (`urdf/baxter.urdf`, ARCHITECTURE §3) and the names of its frames.

use super::error::RobotError;
use super::fixed_chain::FixedChain;
use super::model::RobotModel;

/// The text of `urdf/baxter.urdf`, built into the crate: Baxter with electric grippers (extended
/// narrow fingers), kinematics and inertials of Rethink's `baxter_description` (BSD-3-Clause notice
/// inside), primitive collision shapes only.
pub const BAXTER_URDF: &str = include_str!("../../../../urdf/baxter.urdf");

/// Baxter's root frame (z up).
pub const BASE_FRAME: &str = "base";
/// Baxter's left gripper frame (between the finger tips; y along the closing axis, z to the tips).
pub const LEFT_GRIPPER: &str = "left_gripper";
/// Baxter's right gripper frame.
pub const RIGHT_GRIPPER: &str = "right_gripper";
/// Joints of one Baxter arm (s0, s1, e0, e1, w0, w1, w2).
pub const ARM_DOF: usize = 7;

/// One of Baxter's arms.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Arm {
    /// The left arm.
    Left,
    /// The right arm.
    Right,
}

impl Arm {
    /// Both arms, left first.
    pub const BOTH: [Arm; 2] = [Arm::Left, Arm::Right];

    /// The arm's gripper frame, `left_gripper` or `right_gripper`.
    pub fn gripper_frame(self) -> &'static str {
        match self {
            Self::Left => LEFT_GRIPPER,
            Self::Right => RIGHT_GRIPPER,
        }
    }

    /// `left` or `right`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Left => "left",
            Self::Right => "right",
        }
    }

    /// The arm's chain `base` -> `<side>_gripper` of `model`.
    pub fn chain(self, model: &RobotModel) -> Result<FixedChain<ARM_DOF>, RobotError> {
        model.chain(BASE_FRAME, self.gripper_frame())?.fixed()
    }
}

impl RobotModel {
    /// Baxter's model from the built-in [`BAXTER_URDF`].
    pub fn baxter() -> Result<Self, RobotError> {
        Self::from_urdf_str(BAXTER_URDF)
    }
}
