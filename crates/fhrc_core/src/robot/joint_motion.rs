//! The motion of one joint: the transform from its joint frame to its child link frame for a joint
//! value (rotation about the axis, or translation along it).

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

use super::model::{Joint, JointKind};

/// How a movable joint moves its child: about or along its unit axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Motion {
    /// Revolute or continuous: rotation by the joint value (rad).
    Rotation,
    /// Prismatic: translation by the joint value (m).
    Translation,
}

impl Motion {
    /// The motion of a movable joint kind, `None` for fixed joints.
    pub(crate) fn of(kind: JointKind) -> Option<Self> {
        match kind {
            JointKind::Revolute | JointKind::Continuous => Some(Self::Rotation),
            JointKind::Prismatic => Some(Self::Translation),
            JointKind::Fixed => None,
        }
    }

    /// The transform from the joint frame to the child frame at `value`.
    #[inline]
    pub(crate) fn transform(self, axis: &Unit<Vector3<f64>>, value: f64) -> Isometry3<f64> {
        match self {
            Self::Rotation => Isometry3::from_parts(
                Translation3::identity(),
                UnitQuaternion::from_axis_angle(axis, value),
            ),
            Self::Translation => Isometry3::from_parts(
                Translation3::from(axis.into_inner() * value),
                UnitQuaternion::identity(),
            ),
        }
    }
}

/// The pose of `joint`'s child link in its parent link frame at `value` (ignored for fixed
/// joints): `origin * motion(value)`.
#[inline]
pub(crate) fn child_in_parent(joint: &Joint, value: f64) -> Isometry3<f64> {
    match Motion::of(joint.kind) {
        Some(motion) => joint.origin * motion.transform(&joint.axis, value),
        None => joint.origin,
    }
}
