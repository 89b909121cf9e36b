//! The boundary between fhrc's nalgebra types and parry's glam-based math, and the convex
//! primitives every collision body is made of.
//!
//! parry 0.31 uses `glamx` poses (`parry3d_f64::math::Pose`, a unit quaternion and a translation);
//! the rest of fhrc uses `nalgebra::Isometry3<f64>`. Conversions happen only here.
//!
//! URDF cylinders and fhrc object cylinders have their axis along z; parry's along y. The cylinder
//! shape therefore carries a fixed local rotation (+90° about x, which maps y to z).

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Pose, Rotation, Vector};
use parry3d_f64::shape::SharedShape;

use super::error::{CollisionError, require_finite, require_positive};
use crate::task::ObjectShape;

/// A convex primitive in its own frame (boxes centred, cylinders about z, as in URDF).
#[derive(Debug, Clone, PartialEq)]
pub enum Primitive {
    /// A box centred at the origin with edge lengths `size`.
    Box {
        /// Edge lengths along x, y, z, m.
        size: Vector3<f64>,
    },
    /// A cylinder about z centred at the origin.
    Cylinder {
        /// Radius, m.
        radius: f64,
        /// Length along z, m.
        length: f64,
    },
    /// A sphere centred at the origin.
    Sphere {
        /// Radius, m.
        radius: f64,
    },
    /// The convex hull of points (at least 4, not coplanar).
    Convex {
        /// The points, m.
        points: Vec<Point3<f64>>,
    },
}

/// A primitive made ready for parry: the shape, its fixed local pose and its local bounding box.
#[derive(Clone)]
pub(crate) struct ParryShape {
    /// The parry shape.
    pub shape: SharedShape,
    /// Pose of the parry shape in the body frame (origin and, for cylinders, the y-to-z turn).
    pub local: Pose,
    /// Axis-aligned box of the shape in the parry shape's own frame.
    pub local_aabb: Aabb,
}

impl std::fmt::Debug for ParryShape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ParryShape")
            .field("shape", &self.shape.shape_type())
            .field("local", &self.local)
            .finish()
    }
}

/// The parry pose of an isometry. Costs a handful of copies.
#[inline]
pub(crate) fn to_pose(iso: &Isometry3<f64>) -> Pose {
    let q = iso.rotation.quaternion();
    let t = &iso.translation.vector;
    Pose::from_parts(
        Vector::new(t.x, t.y, t.z),
        Rotation::from_xyzw(q.i, q.j, q.k, q.w),
    )
}

/// Checks that an isometry is finite and its quaternion normalisable, naming `field` otherwise.
pub(crate) fn check_isometry(field: &str, iso: &Isometry3<f64>) -> Result<(), CollisionError> {
    let q = iso.rotation.quaternion();
    let values = iso.translation.vector.iter().chain(q.coords.iter());
    for (value, name) in values.zip(["x", "y", "z", "qx", "qy", "qz", "qw"]) {
        require_finite(|| format!("{field}.{name}"), *value)?;
    }
    if q.norm() < 1e-9 {
        return Err(CollisionError::NonFinite {
            field: format!("{field}.rotation"),
            value: q.norm(),
        });
    }
    Ok(())
}

impl Primitive {
    /// The primitive of an object shape (same frame conventions: centred, cylinders about z).
    pub fn from_object_shape(shape: &ObjectShape) -> Self {
        match shape {
            ObjectShape::Box { size } => Self::Box { size: *size },
            ObjectShape::Cylinder { radius, height } => Self::Cylinder {
                radius: *radius,
                length: *height,
            },
            ObjectShape::Convex { vertices } => Self::Convex {
                points: vertices.clone(),
            },
        }
    }

    /// Checks the dimensions (positive, finite) and builds the parry shape placed at `origin` in
    /// the body frame. `field` names the primitive in errors.
    pub(crate) fn to_parry(
        &self,
        field: &str,
        origin: &Isometry3<f64>,
    ) -> Result<ParryShape, CollisionError> {
        check_isometry(&format!("{field}.origin"), origin)?;
        let (shape, turn) = self.parry_shape(field)?;
        let local = to_pose(origin) * turn;
        let local_aabb = shape.compute_local_aabb();
        Ok(ParryShape {
            shape,
            local,
            local_aabb,
        })
    }

    fn parry_shape(&self, field: &str) -> Result<(SharedShape, Pose), CollisionError> {
        match self {
            Self::Box { size } => {
                for (value, name) in size.iter().zip(["size.x", "size.y", "size.z"]) {
                    require_positive(named(field, name), *value)?;
                }
                let half = size / 2.0;
                Ok((SharedShape::cuboid(half.x, half.y, half.z), Pose::IDENTITY))
            }
            Self::Cylinder { radius, length } => {
                require_positive(named(field, "radius"), *radius)?;
                require_positive(named(field, "length"), *length)?;
                let turn = Rotation::from_rotation_x(std::f64::consts::FRAC_PI_2);
                let shape = SharedShape::cylinder(length / 2.0, *radius);
                Ok((shape, Pose::from_rotation(turn)))
            }
            Self::Sphere { radius } => {
                require_positive(named(field, "radius"), *radius)?;
                Ok((SharedShape::ball(*radius), Pose::IDENTITY))
            }
            Self::Convex { points } => Ok((convex_hull(field, points)?, Pose::IDENTITY)),
        }
    }
}

/// A closure naming `field.name`, formatted only when an error needs it.
fn named<'a>(field: &'a str, name: &'a str) -> impl Fn() -> String + 'a {
    move || format!("{field}.{name}")
}

fn convex_hull(field: &str, points: &[Point3<f64>]) -> Result<SharedShape, CollisionError> {
    for (index, p) in points.iter().enumerate() {
        for (value, name) in p.coords.iter().zip(["x", "y", "z"]) {
            require_finite(|| format!("{field}.vertices[{index}].{name}"), *value)?;
        }
    }
    let bad = |reason: &str| CollisionError::BadShape {
        field: format!("{field}.vertices"),
        reason: reason.to_owned(),
    };
    if points.len() < 4 {
        return Err(bad("a convex shape needs at least 4 vertices"));
    }
    let vertices: Vec<Vector> = points.iter().map(|p| Vector::new(p.x, p.y, p.z)).collect();
    let shape = SharedShape::convex_hull(&vertices)
        .ok_or_else(|| bad("the vertices are coplanar or degenerate"))?;
    if shape.compute_local_aabb().volume() <= 0.0 {
        return Err(bad("the vertices are coplanar or degenerate"));
    }
    Ok(shape)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion};

    #[test]
    fn pose_conversion_moves_points_like_nalgebra() {
        let iso = Isometry3::from_parts(
            Translation3::new(0.1, -0.2, 0.3),
            UnitQuaternion::from_euler_angles(0.3, -0.7, 1.1),
        );
        let p = iso * Point3::new(0.4, 0.5, -0.6);
        let q = to_pose(&iso) * Vector::new(0.4, 0.5, -0.6);
        assert!((p.x - q.x).abs() + (p.y - q.y).abs() + (p.z - q.z).abs() < 1e-12);
    }

    #[test]
    fn cylinder_axis_is_turned_to_z() {
        let cylinder = Primitive::Cylinder {
            radius: 0.05,
            length: 1.0,
        };
        let shape = cylinder.to_parry("c", &Isometry3::identity()).unwrap();
        let aabb = shape.local_aabb.transform_by(&shape.local);
        assert!((aabb.maxs.z - 0.5).abs() < 1e-12 && (aabb.maxs.y - 0.05).abs() < 1e-12);
    }

    #[test]
    fn negative_box_size_is_an_error_naming_the_field() {
        let bad = Primitive::Box {
            size: Vector3::new(0.1, -0.2, 0.3),
        };
        let error = bad
            .to_parry("boxes[0]", &Isometry3::identity())
            .unwrap_err();
        assert!(
            matches!(error, CollisionError::BadShape { field, .. } if field == "boxes[0].size.y")
        );
    }

    #[test]
    fn coplanar_convex_points_are_an_error() {
        let flat = Primitive::Convex {
            points: vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(1.0, 0.0, 0.0),
                Point3::new(0.0, 1.0, 0.0),
                Point3::new(1.0, 1.0, 0.0),
            ],
        };
        assert!(flat.to_parry("object", &Isometry3::identity()).is_err());
    }
}
