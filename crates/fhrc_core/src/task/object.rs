//! The target object: geometry, mass, centre of mass and friction (thesis §3.2: "the geometrical
//! models ... the object mass, the centre of gravity and the friction coefficients ... are specified").
//!
//! The object frame is at the shape's geometric centre. Boxes and cylinders have their thickness
//! (height) along z, so a board's top surface is `z = +thickness / 2`.

use nalgebra::{Point3, Vector2, Vector3};
use serde::{Deserialize, Serialize};

use super::convex_hull::{ConvexHull, bounding_box};
use super::error::{TaskError, require_finite, require_finite_components};
use super::limits::TaskLimits;

/// Largest accepted Coulomb friction coefficient.
pub const MAX_FRICTION: f64 = 5.0;

/// The geometry of the object, in the object frame (origin at the geometric centre).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ObjectShape {
    /// A box centred at the origin with edge lengths `size` along x, y, z (a board: thickness along z).
    Box {
        /// Edge lengths, m.
        size: Vector3<f64>,
    },
    /// A cylinder about the z axis centred at the origin (a round board: height = thickness).
    Cylinder {
        /// Radius, m.
        radius: f64,
        /// Height along z, m.
        height: f64,
    },
    /// The convex hull of `vertices` (at least 4, not coplanar).
    Convex {
        /// Vertices in the object frame, m.
        vertices: Vec<Point3<f64>>,
    },
}

/// An [`ObjectShape`] checked and ready for repeated surface queries (the convex hull built once).
#[derive(Debug, Clone, PartialEq)]
pub enum PreparedShape {
    /// Box with half edge lengths.
    Box {
        /// Half edge lengths, m.
        half: Vector3<f64>,
    },
    /// Cylinder about z.
    Cylinder {
        /// Radius, m.
        radius: f64,
        /// Half height, m.
        half_height: f64,
    },
    /// Convex hull.
    Convex(ConvexHull),
}

/// The object the operations are applied to (thesis §3.2, Table 3.1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectDescription {
    /// A human-readable name, e.g. `foam_board`.
    #[serde(default)]
    pub name: String,
    /// Geometry in the object frame.
    pub shape: ObjectShape,
    /// Mass, kg (in (0, `max_mass`]).
    pub mass: f64,
    /// Centre of mass in the object frame, m (inside the shape; the origin when omitted).
    #[serde(default = "Point3::origin")]
    pub centre_of_mass: Point3<f64>,
    /// Coulomb friction coefficient of the object's surface (in [0, 5]).
    pub friction: f64,
}

impl ObjectShape {
    /// Checks the geometry (finite, positive sizes, at most `limits.max_dimension` along any axis,
    /// a non-degenerate hull) and prepares it for surface queries. Field paths are relative (`size.x`).
    pub fn prepare_within(&self, limits: &TaskLimits) -> Result<PreparedShape, TaskError> {
        let max = limits.max_dimension;
        match self {
            Self::Box { size } => {
                for (axis, value) in ["size.x", "size.y", "size.z"].into_iter().zip(size.iter()) {
                    check_length(axis, *value, max)?;
                }
                Ok(PreparedShape::Box { half: size / 2.0 })
            }
            Self::Cylinder { radius, height } => {
                check_length("radius", *radius, max / 2.0)?;
                check_length("height", *height, max)?;
                Ok(PreparedShape::Cylinder {
                    radius: *radius,
                    half_height: height / 2.0,
                })
            }
            Self::Convex { vertices } => prepare_convex(vertices, max),
        }
    }

    /// Checks the geometry against `limits` (see [`ObjectShape::prepare_within`]).
    pub fn validate(&self, limits: &TaskLimits) -> Result<(), TaskError> {
        self.prepare_within(limits).map(|_| ())
    }

    /// Unsigned distance from `p` (object frame) to the surface; exact for every shape.
    /// NaN when the shape is invalid (see [`ObjectShape::validate`]).
    ///
    /// # Complexity
    /// O(1) for boxes and cylinders; a convex shape builds its hull on every call, so prefer
    /// [`ObjectShape::prepare_within`] for repeated queries.
    pub fn surface_distance(&self, p: &Point3<f64>) -> f64 {
        self.prepared()
            .map_or(f64::NAN, |shape| shape.surface_distance(p))
    }

    /// Outward unit normal of the surface nearest to `p` (NaN when the shape is invalid).
    pub fn outward_normal_at(&self, p: &Point3<f64>) -> Vector3<f64> {
        self.prepared().map_or(Vector3::repeat(f64::NAN), |shape| {
            shape.outward_normal_at(p)
        })
    }

    fn prepared(&self) -> Result<PreparedShape, TaskError> {
        let unlimited = TaskLimits {
            max_dimension: f64::INFINITY,
            ..TaskLimits::default()
        };
        self.prepare_within(&unlimited)
    }
}

fn check_length(field: &str, value: f64, max: f64) -> Result<(), TaskError> {
    require_finite(field, value)?;
    if value > 0.0 && value <= max {
        Ok(())
    } else {
        Err(TaskError::BadObject {
            field: field.to_owned(),
            reason: format!("{value} m is not in (0, {max}] m"),
        })
    }
}

fn prepare_convex(
    vertices: &[Point3<f64>],
    max_dimension: f64,
) -> Result<PreparedShape, TaskError> {
    let hull = ConvexHull::from_points(vertices)?;
    let (lo, hi) = bounding_box(vertices);
    let extent = (hi - lo).max();
    if extent > max_dimension {
        let reason = format!("the hull extends {extent} m, more than {max_dimension} m");
        return Err(TaskError::BadObject {
            field: "vertices".to_owned(),
            reason,
        });
    }
    Ok(PreparedShape::Convex(hull))
}

impl PreparedShape {
    /// Signed distance from `p` to the surface: negative inside, positive outside (exact).
    pub fn signed_distance(&self, p: &Point3<f64>) -> f64 {
        match self {
            Self::Box { half } => box_signed_distance(half, p),
            Self::Cylinder {
                radius,
                half_height,
            } => cylinder_signed_distance(*radius, *half_height, p),
            Self::Convex(hull) => hull.signed_distance(p),
        }
    }

    /// Unsigned distance from `p` to the surface (exact).
    pub fn surface_distance(&self, p: &Point3<f64>) -> f64 {
        match self {
            Self::Convex(hull) => hull.surface_distance(p),
            _ => self.signed_distance(p).abs(),
        }
    }

    /// Outward unit normal of the surface nearest to `p`; on a box edge the z face wins, then x, then y.
    pub fn outward_normal_at(&self, p: &Point3<f64>) -> Vector3<f64> {
        match self {
            Self::Box { half } => box_normal(half, p),
            Self::Cylinder {
                radius,
                half_height,
            } => cylinder_normal(*radius, *half_height, p),
            Self::Convex(hull) => hull.outward_normal_at(p),
        }
    }
}

fn box_signed_distance(half: &Vector3<f64>, p: &Point3<f64>) -> f64 {
    let q = p.coords.abs() - half;
    q.sup(&Vector3::zeros()).norm() + q.max().min(0.0)
}

fn box_normal(half: &Vector3<f64>, p: &Point3<f64>) -> Vector3<f64> {
    let q = p.coords.abs() - half;
    let sign = p.coords.map(|c| if c < 0.0 { -1.0 } else { 1.0 });
    if q.max() > 0.0 {
        return q.sup(&Vector3::zeros()).component_mul(&sign).normalize();
    }
    let nearest = [2, 0, 1]
        .into_iter()
        .fold(2, |best, axis| if q[axis] > q[best] { axis } else { best });
    let mut normal = Vector3::zeros();
    normal[nearest] = sign[nearest];
    normal
}

fn cylinder_gaps(radius: f64, half_height: f64, p: &Point3<f64>) -> (f64, f64) {
    (
        Vector2::new(p.x, p.y).norm() - radius,
        p.z.abs() - half_height,
    )
}

fn cylinder_signed_distance(radius: f64, half_height: f64, p: &Point3<f64>) -> f64 {
    let (radial, axial) = cylinder_gaps(radius, half_height, p);
    Vector2::new(radial.max(0.0), axial.max(0.0)).norm() + radial.max(axial).min(0.0)
}

fn cylinder_normal(radius: f64, half_height: f64, p: &Point3<f64>) -> Vector3<f64> {
    let (radial, axial) = cylinder_gaps(radius, half_height, p);
    let rho = Vector2::new(p.x, p.y).norm();
    let radial_dir = if rho > 0.0 {
        Vector3::new(p.x / rho, p.y / rho, 0.0)
    } else {
        Vector3::x()
    };
    let axial_dir = Vector3::z() * if p.z < 0.0 { -1.0 } else { 1.0 };
    if radial > 0.0 || axial > 0.0 {
        (radial.max(0.0) * radial_dir + axial.max(0.0) * axial_dir).normalize()
    } else if axial >= radial {
        axial_dir
    } else {
        radial_dir
    }
}

impl ObjectDescription {
    /// Checks the object: every number finite, positive sizes within `limits.max_dimension`, mass in
    /// (0, `limits.max_mass`], friction in [0, 5], centre of mass inside the shape, a convex shape with
    /// at least 4 non-coplanar vertices. Field paths are relative (`mass`, `shape.size.x`).
    pub fn validate(&self, limits: &TaskLimits) -> Result<(), TaskError> {
        self.prepare_shape(limits).map(|_| ())
    }

    /// [`ObjectDescription::validate`], returning the shape ready for surface queries.
    pub fn prepare_shape(&self, limits: &TaskLimits) -> Result<PreparedShape, TaskError> {
        require_finite("mass", self.mass)?;
        require_in(
            "mass",
            self.mass,
            self.mass > 0.0 && self.mass <= limits.max_mass,
            "(0, max_mass] kg",
        )?;
        require_finite("friction", self.friction)?;
        let friction_ok = (0.0..=MAX_FRICTION).contains(&self.friction);
        require_in("friction", self.friction, friction_ok, "[0, 5]")?;
        let centre = self.centre_of_mass.iter().copied();
        require_finite_components("centre_of_mass", ["x", "y", "z"], centre)?;
        let shape = self
            .shape
            .prepare_within(limits)
            .map_err(|e| e.within("shape"))?;
        self.check_centre_of_mass_inside(&shape)?;
        Ok(shape)
    }

    fn check_centre_of_mass_inside(&self, shape: &PreparedShape) -> Result<(), TaskError> {
        let depth = shape.signed_distance(&self.centre_of_mass);
        if depth <= 1e-9 {
            return Ok(());
        }
        let reason = format!("the centre of mass is {depth} m outside the shape");
        Err(TaskError::BadObject {
            field: "centre_of_mass".to_owned(),
            reason,
        })
    }

    /// Unsigned distance from `p` (object frame) to the object's surface (see
    /// [`ObjectShape::surface_distance`]).
    pub fn surface_distance(&self, p: &Point3<f64>) -> f64 {
        self.shape.surface_distance(p)
    }

    /// Outward unit normal of the object's surface nearest to `p`.
    pub fn outward_normal_at(&self, p: &Point3<f64>) -> Vector3<f64> {
        self.shape.outward_normal_at(p)
    }
}

fn require_in(field: &str, value: f64, ok: bool, range: &str) -> Result<(), TaskError> {
    if ok {
        Ok(())
    } else {
        Err(TaskError::BadObject {
            field: field.to_owned(),
            reason: format!("{value} is not in {range}"),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::TaskErrorKind;

    fn board() -> ObjectDescription {
        ObjectDescription {
            name: "board".into(),
            shape: ObjectShape::Box {
                size: Vector3::new(0.6, 0.4, 0.02),
            },
            mass: 0.5,
            centre_of_mass: Point3::origin(),
            friction: 0.5,
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn box_top_surface_is_at_half_thickness() {
        let b = board();
        assert!(close(b.surface_distance(&Point3::new(0.1, 0.1, 0.01)), 0.0));
        assert_eq!(
            b.outward_normal_at(&Point3::new(0.1, 0.1, 0.01)),
            Vector3::z()
        );
    }

    #[test]
    fn box_distance_inside_and_outside() {
        let b = board();
        assert!(close(b.surface_distance(&Point3::origin()), 0.01));
        assert!(close(
            b.surface_distance(&Point3::new(0.3 + 0.03, 0.2 + 0.04, 0.0)),
            0.05
        ));
    }

    #[test]
    fn box_bottom_normal_points_down() {
        assert_eq!(
            board().outward_normal_at(&Point3::new(0.0, 0.0, -0.01)),
            -Vector3::z()
        );
    }

    #[test]
    fn cylinder_distances_are_exact() {
        let disc = ObjectShape::Cylinder {
            radius: 0.25,
            height: 0.02,
        };
        assert!(close(
            disc.surface_distance(&Point3::new(0.1, 0.0, 0.01)),
            0.0
        ));
        assert!(close(
            disc.surface_distance(&Point3::new(0.28, 0.0, 0.05)),
            0.05
        ));
        assert!(close(
            disc.surface_distance(&Point3::new(0.0, 0.24, 0.0)),
            0.01
        ));
        assert!(
            (disc.outward_normal_at(&Point3::new(0.0, 0.25, 0.0)) - Vector3::y()).norm() < 1e-12
        );
    }

    #[test]
    fn convex_box_matches_analytic_box() {
        let corners: Vec<Point3<f64>> = (0..8)
            .map(|i| {
                Point3::new(
                    if i & 1 == 0 { -0.3 } else { 0.3 },
                    if i & 2 == 0 { -0.2 } else { 0.2 },
                    if i & 4 == 0 { -0.01 } else { 0.01 },
                )
            })
            .collect();
        let convex = ObjectShape::Convex { vertices: corners };
        for p in [
            Point3::new(0.1, 0.05, 0.0),
            Point3::new(0.5, -0.4, 0.2),
            Point3::new(0.0, 0.0, 0.01),
        ] {
            assert!(close(
                convex.surface_distance(&p),
                board().shape.surface_distance(&p)
            ));
        }
    }

    #[test]
    fn valid_board_passes() {
        assert_eq!(board().validate(&TaskLimits::default()), Ok(()));
    }

    #[test]
    fn mass_above_limit_is_rejected() {
        let error = ObjectDescription {
            mass: 25.0,
            ..board()
        }
        .validate(&TaskLimits::default())
        .unwrap_err();
        assert_eq!(
            (error.kind(), error.field()),
            (TaskErrorKind::BadObject, "mass")
        );
    }

    #[test]
    fn friction_above_five_is_rejected() {
        let error = ObjectDescription {
            friction: 5.5,
            ..board()
        }
        .validate(&TaskLimits::default())
        .unwrap_err();
        assert_eq!(error.field(), "friction");
    }

    #[test]
    fn centre_of_mass_outside_is_rejected() {
        let object = ObjectDescription {
            centre_of_mass: Point3::new(0.0, 0.0, 0.05),
            ..board()
        };
        assert_eq!(
            object.validate(&TaskLimits::default()).unwrap_err().field(),
            "centre_of_mass"
        );
    }

    #[test]
    fn non_positive_size_names_the_axis() {
        let object = ObjectDescription {
            shape: ObjectShape::Box {
                size: Vector3::new(0.6, 0.0, 0.02),
            },
            ..board()
        };
        assert_eq!(
            object.validate(&TaskLimits::default()).unwrap_err().field(),
            "shape.size.y"
        );
    }

    #[test]
    fn oversized_cylinder_is_rejected() {
        let object = ObjectDescription {
            shape: ObjectShape::Cylinder {
                radius: 2.0,
                height: 0.02,
            },
            ..board()
        };
        assert_eq!(
            object.validate(&TaskLimits::default()).unwrap_err().field(),
            "shape.radius"
        );
    }

    #[test]
    fn nan_mass_is_non_finite() {
        let error = ObjectDescription {
            mass: f64::NAN,
            ..board()
        }
        .validate(&TaskLimits::default())
        .unwrap_err();
        assert_eq!(
            (error.kind(), error.field()),
            (TaskErrorKind::NonFinite, "mass")
        );
    }

    #[test]
    fn coplanar_convex_is_rejected() {
        let vertices = vec![
            Point3::origin(),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(1.0, 1.0, 0.0),
        ];
        let object = ObjectDescription {
            shape: ObjectShape::Convex { vertices },
            ..board()
        };
        assert_eq!(
            object.validate(&TaskLimits::default()).unwrap_err().field(),
            "shape.vertices"
        );
    }

    #[test]
    fn shape_yaml_is_tagged_by_type() {
        let shape: ObjectShape =
            serde_norway::from_str("{type: cylinder, radius: 0.25, height: 0.02}").unwrap();
        assert_eq!(
            shape,
            ObjectShape::Cylinder {
                radius: 0.25,
                height: 0.02
            }
        );
        assert!(
            serde_norway::from_str::<ObjectShape>(
                "{type: cylinder, radius: 0.25, height: 0.02, r: 1}"
            )
            .is_err()
        );
    }
}
