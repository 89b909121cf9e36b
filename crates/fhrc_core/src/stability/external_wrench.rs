//! The external wrench on the object (ARCHITECTURE §4; thesis Eq. 4.2 `R(p) f`, Eq. 4.3
//! `h_mg + R(p) f`): the operation wrench moved from the object frame to the centre of mass, plus the
//! object's weight.

use nalgebra::{Isometry3, Matrix3, Matrix6, Point3, Vector3, Vector6};

use super::configuration::checked_pose;
use super::error::{StabilityError, require, require_finite};
use super::options::CheckOptions;
use crate::task::ObjectDescription;

/// The affine map `w_ext = map * w_object + weight` from an operation wrench `w_object` (about the
/// object-frame origin, in the object frame: `ModelledOperation::primitives_object`) to the external
/// wrench about the object's centre of mass, in `base` ([`ExternalWrench::in_base`], Eq. 4.2) or in the
/// object frame ([`ExternalWrench::in_object_frame`], Eq. 4.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExternalWrench {
    /// Moves and rotates the operation wrench.
    pub map: Matrix6<f64>,
    /// The object's weight `[0, 0, -m g]` (rotated) with no moment about the centre of mass; zero
    /// without `include_gravity`.
    pub weight: Vector6<f64>,
}

impl ExternalWrench {
    /// The map to `base` about the centre of mass `c = T_o * com`: force `R_o f_o`, moment
    /// `R_o (tau_o - com x f_o)`; the weight is `[0, 0, -m g, 0, 0, 0]`.
    pub fn in_base(
        object_pose: &Isometry3<f64>,
        object: &ObjectDescription,
        options: &CheckOptions,
    ) -> Result<Self, StabilityError> {
        let pose = checked_pose("object_pose", object_pose)?;
        let rotation = pose.rotation.to_rotation_matrix().into_inner();
        let about_com = Self::in_object_frame_unchecked(&Matrix3::identity(), object, options)?;
        let weight = Vector6::new(0.0, 0.0, -weight_force(object, options), 0.0, 0.0, 0.0);
        Ok(Self {
            map: block_rotation(&rotation) * about_com.map,
            weight,
        })
    }

    /// The map to the object frame about the centre of mass: force `f_o`, moment `tau_o - com x f_o`;
    /// the weight is `R_o^T [0, 0, -m g]`.
    pub fn in_object_frame(
        object_pose: &Isometry3<f64>,
        object: &ObjectDescription,
        options: &CheckOptions,
    ) -> Result<Self, StabilityError> {
        let pose = checked_pose("object_pose", object_pose)?;
        let rotation = pose.rotation.to_rotation_matrix().into_inner();
        Self::in_object_frame_unchecked(&rotation, object, options)
    }

    fn in_object_frame_unchecked(
        rotation: &Matrix3<f64>,
        object: &ObjectDescription,
        options: &CheckOptions,
    ) -> Result<Self, StabilityError> {
        check_object(object)?;
        options.validate()?;
        let mut map = Matrix6::identity();
        let com: Vector3<f64> = object.centre_of_mass.coords;
        map.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(-com).cross_matrix());
        let down = rotation.transpose() * Vector3::new(0.0, 0.0, -weight_force(object, options));
        let weight = Vector6::new(down.x, down.y, down.z, 0.0, 0.0, 0.0);
        Ok(Self { map, weight })
    }

    /// `map * w_object + weight`.
    pub fn apply(&self, w_object: &Vector6<f64>) -> Vector6<f64> {
        self.map * w_object + self.weight
    }
}

/// The centre of mass in `base`.
pub(crate) fn com_in_base(object_pose: &Isometry3<f64>, object: &ObjectDescription) -> Point3<f64> {
    object_pose * object.centre_of_mass
}

fn weight_force(object: &ObjectDescription, options: &CheckOptions) -> f64 {
    if options.include_gravity {
        object.mass * options.gravity
    } else {
        0.0
    }
}

fn block_rotation(rotation: &Matrix3<f64>) -> Matrix6<f64> {
    let mut block = Matrix6::zeros();
    block.fixed_view_mut::<3, 3>(0, 0).copy_from(rotation);
    block.fixed_view_mut::<3, 3>(3, 3).copy_from(rotation);
    block
}

/// Checks the object's mass (finite, > 0) and centre of mass (finite).
pub(crate) fn check_object(object: &ObjectDescription) -> Result<(), StabilityError> {
    require_finite("object.mass", &[object.mass])?;
    require_finite(
        "object.centre_of_mass",
        object.centre_of_mass.coords.as_slice(),
    )?;
    require(
        object.mass > 0.0,
        || "object.mass".to_owned(),
        object.mass,
        "mass > 0",
    )
}

#[cfg(test)]
mod tests {
    use nalgebra::{Translation3, UnitQuaternion};

    use super::*;
    use crate::task::ObjectShape;

    fn object(com: Point3<f64>) -> ObjectDescription {
        ObjectDescription {
            name: "board".into(),
            shape: ObjectShape::Box {
                size: Vector3::new(0.4, 0.3, 0.02),
            },
            mass: 2.0,
            centre_of_mass: com,
            friction: 0.5,
        }
    }

    #[test]
    fn weight_points_down_in_base_whatever_the_pose() {
        let pose = Isometry3::from_parts(
            Translation3::new(0.5, 0.1, 0.2),
            UnitQuaternion::from_euler_angles(0.4, -0.3, 1.0),
        );
        let w = ExternalWrench::in_base(&pose, &object(Point3::origin()), &CheckOptions::default())
            .unwrap();
        let expected = Vector6::new(0.0, 0.0, -2.0 * 9.81, 0.0, 0.0, 0.0);
        assert!((w.apply(&Vector6::zeros()) - expected).norm() < 1e-12);
    }

    #[test]
    fn force_at_origin_has_moment_about_an_offset_com() {
        // Object frame = base; COM at +x 0.1; a +z force at the origin: moment about the COM is
        // (origin - com) x f = (-0.1, 0, 0) x (0, 0, 10) = (0, 1, 0).
        let options = CheckOptions {
            include_gravity: false,
            ..CheckOptions::default()
        };
        let w = ExternalWrench::in_base(
            &Isometry3::identity(),
            &object(Point3::new(0.1, 0.0, 0.0)),
            &options,
        )
        .unwrap();
        let got = w.apply(&Vector6::new(0.0, 0.0, 10.0, 0.0, 0.0, 0.0));
        assert!((got - Vector6::new(0.0, 0.0, 10.0, 0.0, 1.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn object_frame_weight_is_rotated() {
        // Object rotated 90 deg about x: base -z is object +y... R^T (0,0,-1) = (0,-1,0)? For
        // R = Rx(90): R^T e_z = (0, 1, 0), so the weight is (0, -m g, 0).
        let pose = Isometry3::rotation(Vector3::new(std::f64::consts::FRAC_PI_2, 0.0, 0.0));
        let w = ExternalWrench::in_object_frame(
            &pose,
            &object(Point3::origin()),
            &CheckOptions::default(),
        )
        .unwrap();
        assert!((w.weight - Vector6::new(0.0, -2.0 * 9.81, 0.0, 0.0, 0.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn zero_mass_is_rejected() {
        let mut o = object(Point3::origin());
        o.mass = 0.0;
        let error = ExternalWrench::in_base(&Isometry3::identity(), &o, &CheckOptions::default())
            .unwrap_err();
        assert_eq!(error.field(), "object.mass");
    }
}
