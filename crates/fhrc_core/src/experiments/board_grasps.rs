//! Robot grasps on a rectangular board for Baxter's parallel-plate grippers (thesis §5.2.1: grasps
//! sampled uniformly over the object's graspable edges; ARCHITECTURE §3-§4 for the frames).
//!
//! A grasp is the `<side>_gripper` frame in the object frame. The fingers close across the board's
//! thickness (gripper y along ± board z), the palm faces the edge (gripper +z points from outside the
//! edge into the board: +z is the palm pushing the object), and the gripper origin, between the
//! fingertips, lies `depth` inside the edge at mid-thickness.

use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use super::error::{ExperimentError, require_in};
use crate::task::patterns::Board;

/// One of the four edges (side faces) of a rectangular board, named by its outward normal in the
/// object frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoardEdge {
    /// The face at `x = +length / 2`.
    PlusX,
    /// The face at `x = -length / 2`.
    MinusX,
    /// The face at `y = +width / 2`.
    PlusY,
    /// The face at `y = -width / 2`.
    MinusY,
}

impl BoardEdge {
    /// The four edges, in sampling order.
    pub const ALL: [Self; 4] = [Self::PlusX, Self::MinusX, Self::PlusY, Self::MinusY];

    /// The outward unit normal of the edge's face, object frame.
    pub fn outward_normal(self) -> Vector3<f64> {
        match self {
            Self::PlusX => Vector3::x(),
            Self::MinusX => -Vector3::x(),
            Self::PlusY => Vector3::y(),
            Self::MinusY => -Vector3::y(),
        }
    }

    /// The unit direction along the edge, counter-clockwise about board +z (`z x normal`).
    pub fn direction(self) -> Vector3<f64> {
        Vector3::z().cross(&self.outward_normal())
    }

    /// The edge's length on `board`, m.
    pub fn length(self, board: &Board) -> f64 {
        match self {
            Self::PlusX | Self::MinusX => board.width,
            Self::PlusY | Self::MinusY => board.length,
        }
    }

    /// Distance from the board's centre to the edge's face, m.
    fn half_offset(self, board: &Board) -> f64 {
        match self {
            Self::PlusX | Self::MinusX => board.length / 2.0,
            Self::PlusY | Self::MinusY => board.width / 2.0,
        }
    }
}

/// Settings of [`sample_edge_grasp`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EdgeGraspSettings {
    /// How far the gripper origin (between the fingertips) lies inside the edge, m (default 0.02).
    pub depth: f64,
    /// Length at each end of an edge that is not grasped, m (default 0.03, about the half width of
    /// Baxter's narrow fingers plus a clearance), so that the fingers stay on the board.
    pub corner_margin: f64,
}

impl Default for EdgeGraspSettings {
    fn default() -> Self {
        Self {
            depth: 0.02,
            corner_margin: 0.03,
        }
    }
}

impl EdgeGraspSettings {
    /// Checks the settings against `board`: `0 < depth < half the shorter side`, and
    /// `0 <= corner_margin < half the shorter edge`.
    pub fn validate(&self, board: &Board) -> Result<(), ExperimentError> {
        board.check()?;
        let shorter = board.length.min(board.width) / 2.0;
        require_in("edge.depth", self.depth, f64::MIN_POSITIVE, shorter)?;
        require_in("edge.corner_margin", self.corner_margin, 0.0, shorter)
    }
}

/// A sampled edge grasp: where it is on the board and the gripper frame it gives.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EdgeGrasp {
    /// The grasped edge.
    pub edge: BoardEdge,
    /// Position along the edge from its midpoint, along [`BoardEdge::direction`], m.
    pub along: f64,
    /// Whether the gripper is turned by pi about its z (gripper y = -board z instead of +board z).
    pub flipped: bool,
    /// The `<side>_gripper` frame in the object frame ([`grasp_frame_for`]).
    pub pose: Isometry3<f64>,
}

/// The `<side>_gripper` frame in the object frame for a grasp of `edge` at `along` (m from the
/// edge's midpoint, along [`BoardEdge::direction`]) with the origin `depth` inside the edge at
/// mid-thickness (thesis §5.2.1; ARCHITECTURE §4).
///
/// Axes: z = -outward normal (the palm pushes into the board), y = +board z (-board z when
/// `flipped`, a turn by pi about z), x = y x z.
///
/// Errors: [`ExperimentError::BadSetting`] when `depth` is not in `(0, half the shorter side)` or
/// `|along|` exceeds half the edge's length; a [`TaskError`](crate::task::TaskError) for a bad board.
pub fn grasp_frame_for(
    board: &Board,
    edge: BoardEdge,
    along: f64,
    depth: f64,
    flipped: bool,
) -> Result<Isometry3<f64>, ExperimentError> {
    board.check()?;
    let shorter = board.length.min(board.width) / 2.0;
    require_in("depth", depth, f64::MIN_POSITIVE, shorter)?;
    let half = edge.length(board) / 2.0;
    if !(along.is_finite() && along.abs() <= half) {
        let reason = format!("{along} is not within the edge, [-{half}, {half}]");
        return Err(ExperimentError::bad_setting("along", reason));
    }
    let normal = edge.outward_normal();
    let origin = normal * (edge.half_offset(board) - depth) + edge.direction() * along;
    let z = -normal;
    let y = if flipped { -Vector3::z() } else { Vector3::z() };
    let rotation = Rotation3::from_basis_unchecked(&[y.cross(&z), y, z]);
    Ok(Isometry3::from_parts(
        Translation3::from(origin),
        UnitQuaternion::from_rotation_matrix(&rotation),
    ))
}

/// A grasp drawn uniformly over the graspable length of the board's four edges (each edge less
/// `corner_margin` at both ends; thesis §5.2.1), flipped about the gripper z with probability 1/2.
///
/// # Complexity
/// O(1).
pub fn sample_edge_grasp(
    board: &Board,
    settings: &EdgeGraspSettings,
    rng: &mut impl Rng,
) -> Result<EdgeGrasp, ExperimentError> {
    settings.validate(board)?;
    let graspable = |edge: BoardEdge| edge.length(board) - 2.0 * settings.corner_margin;
    let total: f64 = BoardEdge::ALL.iter().map(|e| graspable(*e)).sum();
    let mut u = rng.random_range(0.0..total);
    let mut edge = BoardEdge::MinusY;
    for candidate in BoardEdge::ALL {
        if u < graspable(candidate) {
            edge = candidate;
            break;
        }
        u -= graspable(candidate);
    }
    let along = (u.min(graspable(edge)) - graspable(edge) / 2.0)
        .clamp(-edge.length(board) / 2.0, edge.length(board) / 2.0);
    let flipped = rng.random_bool(0.5);
    let pose = grasp_frame_for(board, edge, along, settings.depth, flipped)?;
    Ok(EdgeGrasp {
        edge,
        along,
        flipped,
        pose,
    })
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;

    fn samples(n: usize) -> Vec<EdgeGrasp> {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let (board, settings) = (Board::default(), EdgeGraspSettings::default());
        (0..n)
            .map(|_| sample_edge_grasp(&board, &settings, &mut rng).unwrap())
            .collect()
    }

    #[test]
    fn gripper_origin_lies_inside_the_board_depth_from_its_edge() {
        let board = Board::default();
        for grasp in samples(200) {
            let p = grasp.pose.translation.vector;
            assert!(p.x.abs() < board.length / 2.0 && p.y.abs() < board.width / 2.0);
            assert!(p.z.abs() < 1e-12);
            let face = grasp.edge.half_offset(&board);
            let inside = face - p.dot(&grasp.edge.outward_normal());
            assert!((inside - EdgeGraspSettings::default().depth).abs() < 1e-12);
        }
    }

    #[test]
    fn gripper_y_is_plus_or_minus_board_z() {
        for grasp in samples(200) {
            let y = grasp.pose.rotation * Vector3::y();
            let sign: f64 = if grasp.flipped { -1.0 } else { 1.0 };
            assert!((y - sign * Vector3::z()).norm() < 1e-12);
        }
    }

    #[test]
    fn gripper_z_points_from_the_edge_into_the_board() {
        for grasp in samples(200) {
            let z = grasp.pose.rotation * Vector3::z();
            assert!((z + grasp.edge.outward_normal()).norm() < 1e-12);
            let deeper = grasp.pose.translation.vector + 0.01 * z;
            assert!(deeper.norm() < grasp.pose.translation.vector.norm());
        }
    }

    #[test]
    fn samples_cover_all_four_edges_and_both_flips() {
        let grasps = samples(400);
        for edge in BoardEdge::ALL {
            assert!(grasps.iter().any(|g| g.edge == edge));
        }
        assert!(grasps.iter().any(|g| g.flipped) && grasps.iter().any(|g| !g.flipped));
    }

    #[test]
    fn samples_keep_the_corner_margin() {
        let (board, margin) = (Board::default(), EdgeGraspSettings::default().corner_margin);
        for grasp in samples(400) {
            assert!(grasp.along.abs() <= grasp.edge.length(&board) / 2.0 - margin + 1e-12);
        }
    }

    #[test]
    fn depth_beyond_half_the_board_is_rejected() {
        let error = grasp_frame_for(&Board::default(), BoardEdge::PlusX, 0.0, 0.5, false);
        assert!(
            matches!(error, Err(ExperimentError::BadSetting { field, .. }) if field == "depth")
        );
    }

    #[test]
    fn point_beyond_the_edge_is_rejected() {
        let error = grasp_frame_for(&Board::default(), BoardEdge::PlusX, 0.3, 0.02, false);
        assert!(
            matches!(error, Err(ExperimentError::BadSetting { field, .. }) if field == "along")
        );
    }
}
