//! The foam boards the thesis' tasks are applied to (thesis §4.4.1 "rigid foam boards", §5.3.1),
//! and the tool frames of operations on their top surface.

use nalgebra::{
    Isometry3, Point2, Point3, Rotation3, Translation3, UnitQuaternion, Vector2, Vector3,
};
use serde::{Deserialize, Serialize};

use super::paths::PathSample;
use crate::task::error::TaskError;
use crate::task::forceful_task::ForcefulTask;
use crate::task::object::{ObjectDescription, ObjectShape};
use crate::task::operation::{ForcefulOperation, OperationType};

/// Smallest distance of a generated operation from the board's edge, m (keeps the tool on the board).
pub const EDGE_MARGIN: f64 = 0.01;

/// Most operations a pattern generates (a sanity bound on `count` parameters).
pub const MAX_GENERATED_OPERATIONS: usize = 100_000;

/// A rectangular foam board: a box with `length` along x, `width` along y, `thickness` along z,
/// centred at the object origin, top surface at `z = thickness / 2`.
///
/// Defaults (the thesis gives no dimensions): 0.60 x 0.40 x 0.02 m, 0.5 kg (rigid polyurethane foam
/// of about 100 kg/m^3), friction 0.5.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Board {
    /// Extent along x, m.
    pub length: f64,
    /// Extent along y, m.
    pub width: f64,
    /// Extent along z, m.
    pub thickness: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Coulomb friction coefficient.
    pub friction: f64,
}

impl Default for Board {
    fn default() -> Self {
        Self {
            length: 0.60,
            width: 0.40,
            thickness: 0.02,
            mass: 0.5,
            friction: 0.5,
        }
    }
}

/// A round foam board (thesis §5.3.1, Fig. 5.10): a cylinder about z, top surface at
/// `z = thickness / 2`. Defaults: radius 0.25 m, 0.02 m thick, 0.4 kg, friction 0.5.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RoundBoard {
    /// Radius, m.
    pub radius: f64,
    /// Extent along z, m.
    pub thickness: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Coulomb friction coefficient.
    pub friction: f64,
}

impl Default for RoundBoard {
    fn default() -> Self {
        Self {
            radius: 0.25,
            thickness: 0.02,
            mass: 0.4,
            friction: 0.5,
        }
    }
}

impl Board {
    /// The board of a box object (its size, mass and friction), checked; a
    /// [`TaskError`] for a shape that is not a box or a bad size.
    pub fn from_object(object: &ObjectDescription) -> Result<Self, TaskError> {
        let ObjectShape::Box { size } = object.shape else {
            return Err(TaskError::BadObject {
                field: "object.shape".into(),
                reason: "a board must be a box (SHAPE_BOX)".into(),
            });
        };
        let board = Board {
            length: size.x,
            width: size.y,
            thickness: size.z,
            mass: object.mass,
            friction: object.friction,
        };
        board.check()?;
        Ok(board)
    }

    /// The board as a task object (centre of mass at the geometric centre).
    pub fn object(&self) -> ObjectDescription {
        ObjectDescription {
            name: "foam_board".to_owned(),
            shape: ObjectShape::Box {
                size: Vector3::new(self.length, self.width, self.thickness),
            },
            mass: self.mass,
            centre_of_mass: Point3::origin(),
            friction: self.friction,
        }
    }

    /// Height of the top surface, m.
    pub fn top_z(&self) -> f64 {
        self.thickness / 2.0
    }

    /// Half extents of the region of the top surface at least [`EDGE_MARGIN`] from the edges.
    pub fn usable_half_extents(&self) -> Vector2<f64> {
        Vector2::new(
            self.length / 2.0 - EDGE_MARGIN,
            self.width / 2.0 - EDGE_MARGIN,
        )
    }

    pub(crate) fn check(&self) -> Result<(), TaskError> {
        let sizes = [
            ("board.length", self.length),
            ("board.width", self.width),
            ("board.thickness", self.thickness),
        ];
        for (field, value) in sizes {
            require_positive(field, value)?;
        }
        require_positive("board.mass", self.mass)?;
        require_non_negative("board.friction", self.friction)?;
        let usable = self.usable_half_extents();
        if usable.min() <= 0.0 {
            return Err(bad_pattern(
                "board",
                "the board is too small for the edge margin",
            ));
        }
        Ok(())
    }

    /// Checks that the rectangle `centre +- half_extent` lies in the usable region.
    pub(crate) fn require_within(
        &self,
        centre: &Point2<f64>,
        half_extent: &Vector2<f64>,
        field: &str,
    ) -> Result<(), TaskError> {
        let usable = self.usable_half_extents();
        let reach = centre.coords.abs() + half_extent;
        if reach.x <= usable.x && reach.y <= usable.y {
            return Ok(());
        }
        let reason = format!(
            "the pattern reaches ({:.3}, {:.3}) m from the centre, beyond the {} x {} m board less its {EDGE_MARGIN} m margin",
            reach.x, reach.y, self.length, self.width
        );
        Err(bad_pattern(field, &reason))
    }
}

impl RoundBoard {
    /// The board as a task object (centre of mass at the geometric centre).
    pub fn object(&self) -> ObjectDescription {
        ObjectDescription {
            name: "round_foam_board".to_owned(),
            shape: ObjectShape::Cylinder {
                radius: self.radius,
                height: self.thickness,
            },
            mass: self.mass,
            centre_of_mass: Point3::origin(),
            friction: self.friction,
        }
    }

    /// Height of the top surface, m.
    pub fn top_z(&self) -> f64 {
        self.thickness / 2.0
    }

    pub(crate) fn check(&self) -> Result<(), TaskError> {
        require_positive("board.radius", self.radius)?;
        require_positive("board.thickness", self.thickness)?;
        require_positive("board.mass", self.mass)?;
        require_non_negative("board.friction", self.friction)?;
        if self.radius <= EDGE_MARGIN {
            return Err(bad_pattern(
                "board.radius",
                "the board is too small for the edge margin",
            ));
        }
        Ok(())
    }
}

/// Cutting operations along `samples` on the top surface at height `top_z`, named `{prefix}_{k}`
/// (k from 1); tool frames by [`cutting_pose`].
pub fn cuts_on_top(top_z: f64, samples: &[PathSample], prefix: &str) -> Vec<ForcefulOperation> {
    let samples = samples.iter().enumerate();
    samples
        .map(|(k, s)| {
            let point = Point3::new(s.point.x, s.point.y, top_z);
            let pose = cutting_pose(
                &point,
                &Vector3::new(s.tangent.x, s.tangent.y, 0.0),
                &Vector3::z(),
            );
            ForcefulOperation::new(OperationType::Cutting, format!("{prefix}_{}", k + 1), pose)
        })
        .collect()
}

/// Operations of `kind` pushing into the top surface at height `top_z` at `points`, named
/// `{prefix}_{k}` (k from 1); tool frames by [`pose_into_surface`] with tool x along board x.
pub fn pushes_on_top(
    kind: OperationType,
    top_z: f64,
    points: &[Point2<f64>],
    prefix: &str,
) -> Vec<ForcefulOperation> {
    let points = points.iter().enumerate();
    points
        .map(|(k, p)| {
            let pose =
                pose_into_surface(&Point3::new(p.x, p.y, top_z), &Vector3::z(), &Vector3::x());
            ForcefulOperation::new(kind, format!("{prefix}_{}", k + 1), pose)
        })
        .collect()
}

/// The tool frame of an operation pushing into the surface at `point` (drilling, puncturing,
/// inserting): +z = -`outward_normal`, +x = `reference_x` made perpendicular to z, y = z x x.
pub fn pose_into_surface(
    point: &Point3<f64>,
    outward_normal: &Vector3<f64>,
    reference_x: &Vector3<f64>,
) -> Isometry3<f64> {
    let z = -outward_normal.normalize();
    let x = perpendicular_part(reference_x, &z).unwrap_or_else(|| any_perpendicular(&z));
    frame_at(point, x, z.cross(&x), z)
}

/// The tool frame of a cutting operation at `point`: +z along the cutting direction `tangent` (made
/// tangential to the surface), +y into the object (-`outward_normal`), x = y x z.
pub fn cutting_pose(
    point: &Point3<f64>,
    tangent: &Vector3<f64>,
    outward_normal: &Vector3<f64>,
) -> Isometry3<f64> {
    let y = -outward_normal.normalize();
    let z = perpendicular_part(tangent, &y).unwrap_or_else(|| any_perpendicular(&y));
    frame_at(point, y.cross(&z), y, z)
}

fn perpendicular_part(v: &Vector3<f64>, axis: &Vector3<f64>) -> Option<Vector3<f64>> {
    (v - axis * axis.dot(v)).try_normalize(1e-12)
}

fn any_perpendicular(axis: &Vector3<f64>) -> Vector3<f64> {
    let helper = if axis.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    axis.cross(&helper).normalize()
}

fn frame_at(
    point: &Point3<f64>,
    x: Vector3<f64>,
    y: Vector3<f64>,
    z: Vector3<f64>,
) -> Isometry3<f64> {
    let rotation =
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_basis_unchecked(&[x, y, z]));
    Isometry3::from_parts(Translation3::from(point.coords), rotation)
}

/// A generated task; its id is the pattern name (random patterns append the seed).
pub(crate) fn board_task(
    id: &str,
    description: String,
    object: ObjectDescription,
    operations: Vec<ForcefulOperation>,
) -> ForcefulTask {
    ForcefulTask {
        id: id.to_owned(),
        description,
        object,
        operations,
    }
}

pub(crate) fn bad_pattern(field: &str, reason: &str) -> TaskError {
    TaskError::BadPattern {
        field: field.to_owned(),
        reason: reason.to_owned(),
    }
}

pub(crate) fn require_positive(field: &str, value: f64) -> Result<(), TaskError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(bad_pattern(
            field,
            &format!("{value} must be positive and finite"),
        ))
    }
}

pub(crate) fn require_non_negative(field: &str, value: f64) -> Result<(), TaskError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(bad_pattern(
            field,
            &format!("{value} must be non-negative and finite"),
        ))
    }
}

/// Checks a count parameter: at least `min`, at most [`MAX_GENERATED_OPERATIONS`].
pub(crate) fn require_count(field: &str, count: usize, min: usize) -> Result<(), TaskError> {
    if (min..=MAX_GENERATED_OPERATIONS).contains(&count) {
        Ok(())
    } else {
        Err(bad_pattern(
            field,
            &format!("{count} is not in {min}..={MAX_GENERATED_OPERATIONS}"),
        ))
    }
}

/// Checks that holes are at least `min_spacing` apart.
pub(crate) fn require_separated(
    holes: &[Point2<f64>],
    min_spacing: f64,
    field: &str,
) -> Result<(), TaskError> {
    for (i, a) in holes.iter().enumerate() {
        if holes[i + 1..].iter().any(|b| (a - b).norm() < min_spacing) {
            return Err(bad_pattern(
                field,
                &format!("holes closer than {min_spacing} m to each other"),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn into_surface_pose_points_down_on_top() {
        let pose = pose_into_surface(&Point3::new(0.1, 0.0, 0.01), &Vector3::z(), &Vector3::x());
        assert!((pose.rotation * Vector3::z() + Vector3::z()).norm() < 1e-12);
        assert!((pose.rotation * Vector3::x() - Vector3::x()).norm() < 1e-12);
    }

    #[test]
    fn cutting_pose_has_z_along_path_and_y_into_board() {
        let pose = cutting_pose(
            &Point3::origin(),
            &Vector3::new(0.0, 2.0, 0.0),
            &Vector3::z(),
        );
        assert!((pose.rotation * Vector3::z() - Vector3::y()).norm() < 1e-12);
        assert!((pose.rotation * Vector3::y() + Vector3::z()).norm() < 1e-12);
        assert!((pose.rotation * Vector3::x() - Vector3::x()).norm() < 1e-12);
    }

    #[test]
    fn default_board_is_valid() {
        assert_eq!(Board::default().check(), Ok(()));
        assert_eq!(RoundBoard::default().check(), Ok(()));
    }

    #[test]
    fn rectangle_beyond_margin_is_rejected() {
        let error = Board::default()
            .require_within(&Point2::new(0.1, 0.0), &Vector2::new(0.2, 0.1), "size")
            .unwrap_err();
        assert_eq!(error.field(), "size");
    }
}
