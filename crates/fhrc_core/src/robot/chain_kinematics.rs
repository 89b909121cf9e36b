//! The kernels of serial-chain kinematics, shared by [`super::SerialChain`] (any length) and
//! [`super::FixedChain`] (compile-time length): forward kinematics, the geometric Jacobian and
//! gravity torques. They check nothing and allocate nothing; callers validate `q` first.

use nalgebra::{Dim, Isometry3, Matrix, Point3, StorageMut, U6, Unit, UnitQuaternion, Vector3};

use super::joint_motion::Motion;

/// Standard gravity used for gravity torques, m/s² (Pinocchio's default, along -z of the root).
pub const STANDARD_GRAVITY: f64 = 9.81;

/// One movable joint of a chain, with the fixed transforms before it folded in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ChainJoint {
    /// Pose of this joint's frame in the previous chain joint's child frame (or the chain root):
    /// the product of the fixed joints' origins in between and this joint's origin.
    pub(crate) before: Isometry3<f64>,
    /// Unit axis in the joint frame.
    pub(crate) axis: Unit<Vector3<f64>>,
    /// Rotation or translation.
    pub(crate) motion: Motion,
}

impl ChainJoint {
    /// Moves `pose` (the joint frame) by `value` along or about the axis, in place.
    #[inline]
    fn apply(&self, pose: &mut Isometry3<f64>, value: f64) {
        match self.motion {
            Motion::Rotation => {
                pose.rotation *= UnitQuaternion::from_axis_angle(&self.axis, value);
            }
            Motion::Translation => {
                pose.translation.vector += pose.rotation * (self.axis.into_inner() * value);
            }
        }
    }
}

/// Mass rigidly attached to one chain joint's child frame (its links, the fixed subtrees hanging
/// from them, and branches through non-chain joints held at zero).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SegmentMass {
    /// Total mass, kg.
    pub(crate) mass: f64,
    /// First moment `sum m_i c_i` in the child frame, kg m.
    pub(crate) first_moment: Vector3<f64>,
}

/// Pose of the chain tip for joint values `q` (`q.len() == joints.len()`).
///
/// # Complexity
/// O(n): one isometry product and one quaternion product per joint.
#[inline]
pub(crate) fn chain_pose(joints: &[ChainJoint], tip: &Isometry3<f64>, q: &[f64]) -> Isometry3<f64> {
    let mut pose = Isometry3::identity();
    for (joint, &value) in joints.iter().zip(q) {
        pose *= joint.before;
        joint.apply(&mut pose, value);
    }
    pose * tip
}

/// Pose of the tip and the geometric Jacobian (linear rows first, in the chain root frame) of the
/// tip point `point` (tip coordinates), written into `jacobian` (6 x n).
///
/// The linear rows first hold each joint's origin, then are replaced by `a x (p_e - p)` once the tip
/// is known, so one forward pass suffices.
///
/// # Complexity
/// O(n).
#[inline]
pub(crate) fn chain_jacobian<C: Dim, S: StorageMut<f64, U6, C>>(
    joints: &[ChainJoint],
    tip: &Isometry3<f64>,
    q: &[f64],
    point: &Point3<f64>,
    jacobian: &mut Matrix<f64, U6, C, S>,
) -> Isometry3<f64> {
    let mut pose = Isometry3::identity();
    for (k, (joint, &value)) in joints.iter().zip(q).enumerate() {
        pose *= joint.before;
        let axis = pose.rotation * joint.axis.into_inner();
        let (top, bottom) = match joint.motion {
            Motion::Rotation => (pose.translation.vector, axis),
            Motion::Translation => (axis, Vector3::zeros()),
        };
        jacobian.fixed_view_mut::<3, 1>(0, k).copy_from(&top);
        jacobian.fixed_view_mut::<3, 1>(3, k).copy_from(&bottom);
        joint.apply(&mut pose, value);
    }
    let tip_pose = pose * tip;
    let end = (tip_pose * point).coords;
    for (k, joint) in joints.iter().enumerate() {
        if joint.motion == Motion::Rotation {
            let origin: Vector3<f64> = jacobian.fixed_view::<3, 1>(0, k).into_owned();
            let axis: Vector3<f64> = jacobian.fixed_view::<3, 1>(3, k).into_owned();
            jacobian
                .fixed_view_mut::<3, 1>(0, k)
                .copy_from(&axis.cross(&(end - origin)));
        }
    }
    tip_pose
}

/// Scratch for [`chain_gravity`]: per joint, the world axis, the world origin and the world first
/// moment of its segment.
pub(crate) struct GravityScratch<'a> {
    pub(crate) axes: &'a mut [Vector3<f64>],
    pub(crate) origins: &'a mut [Vector3<f64>],
    pub(crate) moments: &'a mut [Vector3<f64>],
}

/// Gravity torques `g(q)` of the chain's joints (the `g_i(q)` of ARCHITECTURE §4 and thesis
/// Eq. 4.2): the joint torques that hold the chain still against gravity `-STANDARD_GRAVITY z` of
/// the root frame, `g = -sum_k J_com,k^T m_k g_vec` (Pinocchio's `computeGeneralizedGravity`).
///
/// Joint `j` carries every segment `k >= j`: with total mass `M_j` and first moment `S_j`, a
/// rotational joint needs `-a_j . ((S_j - M_j p_j) x g_vec)`, a prismatic one `-a_j . (M_j g_vec)`.
///
/// # Complexity
/// O(n): a forward pass for the frames, a backward pass accumulating mass and first moment.
pub(crate) fn chain_gravity(
    joints: &[ChainJoint],
    segments: &[SegmentMass],
    q: &[f64],
    scratch: GravityScratch<'_>,
    torques: &mut [f64],
) {
    let mut pose = Isometry3::identity();
    for (k, (joint, &value)) in joints.iter().zip(q).enumerate() {
        pose *= joint.before;
        scratch.axes[k] = pose.rotation * joint.axis.into_inner();
        scratch.origins[k] = pose.translation.vector;
        joint.apply(&mut pose, value);
        let segment = &segments[k];
        scratch.moments[k] =
            pose.rotation * segment.first_moment + pose.translation.vector * segment.mass;
    }
    let (mut moment, mut mass) = (Vector3::zeros(), 0.0);
    for k in (0..joints.len()).rev() {
        moment += scratch.moments[k];
        mass += segments[k].mass;
        let axis = &scratch.axes[k];
        torques[k] = match joints[k].motion {
            Motion::Rotation => {
                let arm = moment - scratch.origins[k] * mass;
                STANDARD_GRAVITY * (axis.x * arm.y - axis.y * arm.x)
            }
            Motion::Translation => STANDARD_GRAVITY * mass * axis.z,
        };
    }
}
