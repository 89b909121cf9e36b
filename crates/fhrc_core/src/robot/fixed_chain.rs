//! A serial chain whose length is a compile-time constant: forward kinematics, the geometric
//! Jacobian and gravity torques in fixed-size nalgebra types, without allocation.

use nalgebra::{Isometry3, Point3, SMatrix, SVector, Vector3};

use super::chain_kinematics::{
    ChainJoint, GravityScratch, SegmentMass, chain_gravity, chain_jacobian, chain_pose,
};
use super::error::RobotError;
use super::joint_motion::Motion;
use super::model::JointLimits;
use super::serial_chain::SerialChain;

/// A [`SerialChain`] of exactly `N` movable joints (`FixedChain<7>` for a Baxter arm), whose
/// kinematics run on stack arrays and `SMatrix<f64, 6, N>`.
#[derive(Debug, Clone)]
pub struct FixedChain<const N: usize> {
    chain: SerialChain,
    joints: [ChainJoint; N],
    segments: [SegmentMass; N],
    limits: [JointLimits; N],
}

impl<const N: usize> FixedChain<N> {
    /// Fixes the length of `chain`; [`RobotError::WrongJointCount`] unless it has `N` joints.
    pub fn new(chain: SerialChain) -> Result<Self, RobotError> {
        let wrong = || RobotError::WrongJointCount {
            expected: chain.dof(),
            got: N,
        };
        let joints: [ChainJoint; N] = chain.joints.as_slice().try_into().map_err(|_| wrong())?;
        let segments: [SegmentMass; N] =
            chain.segments.as_slice().try_into().map_err(|_| wrong())?;
        let limits: [JointLimits; N] = chain.limits().try_into().map_err(|_| wrong())?;
        Ok(Self {
            chain,
            joints,
            segments,
            limits,
        })
    }

    /// The chain this was made from (names, root, tip, configuration indices).
    pub fn chain(&self) -> &SerialChain {
        &self.chain
    }

    /// Limits of the joints, root first.
    pub fn limits(&self) -> &[JointLimits; N] {
        &self.limits
    }

    /// The region the tip can reach, for rejecting targets before inverse kinematics
    /// ([`ReachBound`]); `None` for a chain of fewer than two joints or with a prismatic one.
    pub fn reach_bound(&self) -> Option<ReachBound> {
        if self.joints.iter().any(|j| j.motion != Motion::Rotation) {
            return None;
        }
        let [first, second, rest @ ..] = self.joints.as_slice() else {
            return None;
        };
        let axis = first.before.rotation * first.axis.into_inner();
        let offset = first.before.rotation * second.before.translation.vector;
        let along = axis * offset.dot(&axis);
        let lengths: f64 = rest
            .iter()
            .map(|j| j.before.translation.vector.norm())
            .sum();
        Some(ReachBound {
            centre: Point3::from(first.before.translation.vector + along),
            axis,
            radius: (offset - along).norm(),
            beyond: lengths + self.chain.tip_offset.translation.vector.norm(),
        })
    }

    /// Checks that every joint value is finite; [`RobotError::NonFinite`] names the joint.
    pub fn check_configuration(&self, q: &[f64; N]) -> Result<(), RobotError> {
        self.chain.check_configuration(q)
    }

    /// Pose of the tip in the root frame (forward kinematics).
    ///
    /// # Complexity
    /// O(N), no allocation.
    pub fn pose(&self, q: &[f64; N]) -> Result<Isometry3<f64>, RobotError> {
        self.check_configuration(q)?;
        Ok(self.pose_unchecked(q))
    }

    /// [`FixedChain::pose`] without the finiteness check.
    #[inline]
    pub(crate) fn pose_unchecked(&self, q: &[f64; N]) -> Isometry3<f64> {
        chain_pose(&self.joints, &self.chain.tip_offset, q)
    }

    /// Pose of the tip and the geometric Jacobian (linear rows first, in the root frame) of the tip
    /// point `point` (tip coordinates; `Point3::origin()` for the frame origin).
    ///
    /// # Complexity
    /// O(N), no allocation.
    pub fn jacobian(
        &self,
        q: &[f64; N],
        point: &Point3<f64>,
    ) -> Result<(Isometry3<f64>, SMatrix<f64, 6, N>), RobotError> {
        self.check_configuration(q)?;
        Ok(self.jacobian_unchecked(q, point))
    }

    /// [`FixedChain::jacobian`] without the finiteness check.
    #[inline]
    pub(crate) fn jacobian_unchecked(
        &self,
        q: &[f64; N],
        point: &Point3<f64>,
    ) -> (Isometry3<f64>, SMatrix<f64, 6, N>) {
        let mut jacobian = SMatrix::<f64, 6, N>::zeros();
        let pose = chain_jacobian(
            &self.joints,
            &self.chain.tip_offset,
            q,
            point,
            &mut jacobian,
        );
        (pose, jacobian)
    }

    /// Gravity torques `g(q)`: the joint torques that hold the chain still against gravity
    /// (`-9.81 z` of the root frame), `g = -sum_k J_com,k^T m_k g_vec` over every link carried by
    /// the chain (joints off the chain held at zero); Pinocchio's `computeGeneralizedGravity`
    /// convention, so `tau = J^T f + g(q)` holds a wrench `f` (ARCHITECTURE §4).
    ///
    /// # Complexity
    /// O(N), no allocation.
    pub fn gravity_torques(&self, q: &[f64; N]) -> Result<SVector<f64, N>, RobotError> {
        self.check_configuration(q)?;
        let (mut axes, mut origins, mut moments) = (
            [Vector3::zeros(); N],
            [Vector3::zeros(); N],
            [Vector3::zeros(); N],
        );
        let mut torques = SVector::<f64, N>::zeros();
        let scratch = GravityScratch {
            axes: &mut axes,
            origins: &mut origins,
            moments: &mut moments,
        };
        chain_gravity(
            &self.joints,
            &self.segments,
            q,
            scratch,
            torques.as_mut_slice(),
        );
        Ok(torques)
    }
}

/// Where the tip of a chain of rotational joints can be, bounded: the second joint's origin
/// turns with the first joint on a circle (centre, axis, radius in the root frame), and the
/// tip stays within `beyond` of it, the sum of the fixed offsets from the second joint on
/// (a rotation keeps every offset's length). A target farther than `beyond` from the circle is
/// out of reach whatever the joint angles, limits aside, so a search can drop it before the
/// inverse kinematics spends its restarts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachBound {
    /// Centre of the second joint's circle.
    pub centre: Point3<f64>,
    /// The first joint's unit axis.
    pub axis: Vector3<f64>,
    /// Radius of the circle, m.
    pub radius: f64,
    /// Farthest the tip gets from the second joint's origin, m.
    pub beyond: f64,
}

impl ReachBound {
    /// Whether `point` (root frame) may be reached: within `beyond` of the circle.
    pub fn may_reach(&self, point: &Point3<f64>) -> bool {
        let d = point - self.centre;
        let height = d.dot(&self.axis);
        let across = (d - self.axis * height).norm() - self.radius;
        across * across + height * height <= self.beyond * self.beyond
    }
}
