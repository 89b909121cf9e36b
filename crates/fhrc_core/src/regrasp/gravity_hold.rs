//! Whether the grippers hold the object against gravity alone (thesis §5.2.3, SampleIntersection
//! line 6, and §5.2.4: the object must stay stable along the motion): the grasp check of Eq. 4.2
//! with no operation wrench.

use nalgebra::{Isometry3, Vector6};

use super::error::RegraspError;
use crate::robot::{ARM_DOF, FixedChain};
use crate::stability::{
    CheckOptions, GraspConfiguration, GripLimits, GripperState, PreparedGrasp, Side,
};
use crate::task::ObjectDescription;

/// The object, the grip limits and the check options of the gravity-only stability check.
#[derive(Debug, Clone, PartialEq)]
pub struct GravityHold {
    object: ObjectDescription,
    limits: GripLimits,
    options: CheckOptions,
}

impl GravityHold {
    /// The check for `object` with `limits` and `options` (`include_gravity` is forced on: the
    /// object's weight is the only load).
    pub fn new(object: ObjectDescription, limits: GripLimits, options: CheckOptions) -> Self {
        let options = CheckOptions {
            include_gravity: true,
            ..options
        };
        Self {
            object,
            limits,
            options,
        }
    }

    /// The check with the thesis' Baxter grip limits and the default options.
    pub fn thesis(object: ObjectDescription) -> Self {
        Self::new(object, GripLimits::thesis(), CheckOptions::default())
    }

    /// The object checked.
    pub fn object(&self) -> &ObjectDescription {
        &self.object
    }

    /// The grip wrench limits `f-`, `f+` of Eq. 4.2.
    pub fn limits(&self) -> &GripLimits {
        &self.limits
    }

    /// The object's weight `m g`, N.
    pub fn weight(&self) -> f64 {
        self.object.mass * self.options.gravity
    }

    /// Whether `grippers` hold the object at `object_pose` (Eq. 4.2 with the weight only).
    ///
    /// Errors: bad input of the stability check (non-finite pose, no gripper, bad object).
    pub fn is_stable(
        &self,
        object_pose: &Isometry3<f64>,
        grippers: Vec<GripperState>,
    ) -> Result<bool, RegraspError> {
        let configuration = GraspConfiguration {
            object_pose: *object_pose,
            grippers,
        };
        let prepared =
            PreparedGrasp::new(&configuration, &self.object, &self.limits, &self.options)?;
        Ok(prepared.check_wrenches(&[Vector6::zeros()])?.is_stable())
    }

    /// [`is_stable`](Self::is_stable) for arms at joint angles `arms` (chain, side, angles).
    pub fn arms_hold(
        &self,
        object_pose: &Isometry3<f64>,
        arms: &[(&FixedChain<ARM_DOF>, Side, &[f64; ARM_DOF])],
    ) -> Result<bool, RegraspError> {
        let grippers = arms
            .iter()
            .map(|(chain, side, q)| GripperState::from_arm(chain, *side, q))
            .collect::<Result<Vec<_>, _>>()?;
        self.is_stable(object_pose, grippers)
    }
}

#[cfg(test)]
pub(super) mod tests {
    use nalgebra::{SMatrix, Translation3, UnitQuaternion, Vector3};

    use super::*;
    use crate::task::ObjectShape;

    fn board() -> ObjectDescription {
        ObjectDescription {
            name: "board".into(),
            shape: ObjectShape::Box {
                size: Vector3::new(0.6, 0.4, 0.02),
            },
            mass: 0.5,
            centre_of_mass: nalgebra::Point3::origin(),
            friction: 0.5,
        }
    }

    /// A left gripper at `pose` whose arm is never the limit (zero Jacobian).
    pub(in crate::regrasp) fn gripper(pose: Isometry3<f64>) -> GripperState {
        GripperState {
            side: Side::Left,
            pose,
            jacobian: SMatrix::zeros(),
            effort_limit: [50.0; ARM_DOF],
            gravity_torque: [0.0; ARM_DOF],
        }
    }

    #[test]
    fn palm_under_the_centre_of_mass_holds_the_board() {
        let hold = GravityHold::thesis(board());
        let pose = Isometry3::translation(0.6, 0.0, 0.2);
        assert!(hold.is_stable(&pose, vec![gripper(pose)]).unwrap());
    }

    #[test]
    fn one_gripper_at_the_short_edge_cannot_hold_a_level_board() {
        // m g x 0.3 m = 1.5 N m about the gripper, beyond the 0.5 / 0.1 N m grip limits.
        let hold = GravityHold::thesis(board());
        let object = Isometry3::translation(0.6, 0.0, 0.2);
        let at_edge = Translation3::new(0.3, 0.0, 0.0);
        let gripper_pose = object * Isometry3::from_parts(at_edge, UnitQuaternion::identity());
        assert!(
            !hold
                .is_stable(&object, vec![gripper(gripper_pose)])
                .unwrap()
        );
    }

    #[test]
    fn no_gripper_is_bad_input() {
        let hold = GravityHold::thesis(board());
        assert!(hold.is_stable(&Isometry3::identity(), Vec::new()).is_err());
    }
}
