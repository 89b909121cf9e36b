//! Cutting task patterns on a rectangular board: circular (thesis Fig. 3.1, 5.3), rectangular
//! (Task 1 of §6.4, Fig. 6.5), square, cross and wave (Task 4 of §6.4, Fig. 6.2) cuts.

use nalgebra::{Point2, Vector2};
use serde::{Deserialize, Serialize};

use super::board::{Board, board_task, cuts_on_top, require_count, require_positive};
use super::paths::{
    circle_samples, closed_polyline_samples, rectangle_corners, segment_samples, wave_samples,
};
use crate::task::error::TaskError;
use crate::task::forceful_task::ForcefulTask;
use crate::task::operation::ForcefulOperation;

/// A circular cut: `count` cutting operations tangential to a circle (thesis §3.1, Fig. 3.1: 20 cuts).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CircularCut {
    /// The board.
    pub board: Board,
    /// Circle centre on the top surface (x, y), m.
    pub centre: [f64; 2],
    /// Circle radius, m (default 0.12).
    pub radius: f64,
    /// Number of cutting operations (default 20).
    pub count: usize,
}

impl Default for CircularCut {
    fn default() -> Self {
        Self {
            board: Board::default(),
            centre: [0.0, 0.0],
            radius: 0.12,
            count: 20,
        }
    }
}

impl CircularCut {
    /// The task: cuts at angles `2 pi k / count`, counter-clockwise, tool +z along the tangent.
    pub fn generate(&self) -> Result<ForcefulTask, TaskError> {
        self.board.check()?;
        require_positive("radius", self.radius)?;
        require_count("count", self.count, 1)?;
        let centre = Point2::from(self.centre);
        self.board
            .require_within(&centre, &Vector2::repeat(self.radius), "radius")?;
        let samples = circle_samples(&centre, self.radius, self.count);
        let description = format!(
            "Circular cut: {} cutting operations tangential to a circle of radius {} m (thesis Fig. 3.1)",
            self.count, self.radius
        );
        Ok(board_task(
            "circular_cut",
            description,
            self.board.object(),
            cuts_on_top(self.board.top_z(), &samples, "cut"),
        ))
    }
}

/// A rectangular cut: `count` cuts evenly spaced along a rectangle's outline (thesis §6.4 Task 1,
/// Fig. 6.5: 20 cuts "to cut a rectangular piece off from a board").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RectangularCut {
    /// The board.
    pub board: Board,
    /// Rectangle centre (x, y), m.
    pub centre: [f64; 2],
    /// Rectangle edge lengths along x and y, m (default 0.30 x 0.20).
    pub size: [f64; 2],
    /// Number of cutting operations (default 20).
    pub count: usize,
}

impl Default for RectangularCut {
    fn default() -> Self {
        Self {
            board: Board::default(),
            centre: [0.0, 0.0],
            size: [0.30, 0.20],
            count: 20,
        }
    }
}

impl RectangularCut {
    /// The task: cuts counter-clockwise along the outline at arc lengths `(k + 1/2) P / count`.
    pub fn generate(&self) -> Result<ForcefulTask, TaskError> {
        let description = format!(
            "Rectangular cut: {} cutting operations along a {} x {} m rectangle (thesis §6.4, Task 1)",
            self.count, self.size[0], self.size[1]
        );
        outline_cut(&self.board, self.centre, self.size, self.count, "size")
            .map(|ops| board_task("rectangular_cut", description, self.board.object(), ops))
    }
}

fn outline_cut(
    board: &Board,
    centre: [f64; 2],
    size: [f64; 2],
    count: usize,
    size_field: &str,
) -> Result<Vec<ForcefulOperation>, TaskError> {
    board.check()?;
    require_positive(&format!("{size_field}[0]"), size[0])?;
    require_positive(&format!("{size_field}[1]"), size[1])?;
    require_count("count", count, 1)?;
    let (centre, half) = (Point2::from(centre), Vector2::from(size) / 2.0);
    board.require_within(&centre, &half, size_field)?;
    let samples = closed_polyline_samples(&rectangle_corners(&centre, &half), count);
    Ok(cuts_on_top(board.top_z(), &samples, "cut"))
}

/// A square cut: `count` cuts along a square's outline (a rectangular cut with equal sides).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SquareCut {
    /// The board.
    pub board: Board,
    /// Square centre (x, y), m.
    pub centre: [f64; 2],
    /// Side length, m (default 0.20).
    pub side: f64,
    /// Number of cutting operations (default 20).
    pub count: usize,
}

impl Default for SquareCut {
    fn default() -> Self {
        Self {
            board: Board::default(),
            centre: [0.0, 0.0],
            side: 0.20,
            count: 20,
        }
    }
}

impl SquareCut {
    /// The task: cuts counter-clockwise along the outline at arc lengths `(k + 1/2) P / count`.
    pub fn generate(&self) -> Result<ForcefulTask, TaskError> {
        require_positive("side", self.side)?;
        let description = format!(
            "Square cut: {} cutting operations along a {} m square (cf. thesis §6.4, Task 1)",
            self.count, self.side
        );
        outline_cut(&self.board, self.centre, [self.side; 2], self.count, "side")
            .map(|ops| board_task("square_cut", description, self.board.object(), ops))
    }
}

/// A cross cut: two straight cuts crossing at `centre`, first along x then along y, with
/// `ceil(count / 2)` and `floor(count / 2)` operations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CrossCut {
    /// The board.
    pub board: Board,
    /// Crossing point (x, y), m.
    pub centre: [f64; 2],
    /// Length of each of the two cuts, m (default 0.30).
    pub arm_length: f64,
    /// Number of cutting operations (default 20, at least 2).
    pub count: usize,
}

impl Default for CrossCut {
    fn default() -> Self {
        Self {
            board: Board::default(),
            centre: [0.0, 0.0],
            arm_length: 0.30,
            count: 20,
        }
    }
}

impl CrossCut {
    /// The task: the x cut towards +x, then the y cut towards +y, samples at `(k + 1/2) / n`.
    pub fn generate(&self) -> Result<ForcefulTask, TaskError> {
        self.board.check()?;
        require_positive("arm_length", self.arm_length)?;
        require_count("count", self.count, 2)?;
        let (centre, half) = (Point2::from(self.centre), self.arm_length / 2.0);
        self.board
            .require_within(&centre, &Vector2::repeat(half), "arm_length")?;
        let (along_x, along_y) = (Vector2::new(half, 0.0), Vector2::new(0.0, half));
        let mut samples = segment_samples(
            &(centre - along_x),
            &(centre + along_x),
            self.count.div_ceil(2),
        );
        samples.extend(segment_samples(
            &(centre - along_y),
            &(centre + along_y),
            self.count / 2,
        ));
        let description = format!(
            "Cross cut: {} cutting operations along two crossing {} m cuts",
            self.count, self.arm_length
        );
        Ok(board_task(
            "cross_cut",
            description,
            self.board.object(),
            cuts_on_top(self.board.top_z(), &samples, "cut"),
        ))
    }
}

/// A wave cut: `count` cuts along a sine wave (thesis §6.4 Task 4, Fig. 6.2: 20 cuts).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WaveCut {
    /// The board.
    pub board: Board,
    /// Centre of the wave (x, y), m.
    pub centre: [f64; 2],
    /// Extent of the wave along x, m (default 0.48).
    pub length: f64,
    /// Amplitude along y, m (default 0.06).
    pub amplitude: f64,
    /// Wavelength along x, m (default 0.24: two periods).
    pub wavelength: f64,
    /// Number of cutting operations (default 20).
    pub count: usize,
}

impl Default for WaveCut {
    fn default() -> Self {
        Self {
            board: Board::default(),
            centre: [0.0, 0.0],
            length: 0.48,
            amplitude: 0.06,
            wavelength: 0.24,
            count: 20,
        }
    }
}

impl WaveCut {
    /// The task: cuts at `x = -length/2 + (k + 1/2) length / count`, moving towards +x.
    pub fn generate(&self) -> Result<ForcefulTask, TaskError> {
        self.board.check()?;
        require_positive("length", self.length)?;
        require_positive("amplitude", self.amplitude)?;
        require_positive("wavelength", self.wavelength)?;
        require_count("count", self.count, 1)?;
        let centre = Point2::from(self.centre);
        self.board
            .require_within(&centre, &Vector2::new(self.length / 2.0, 0.0), "length")?;
        self.board
            .require_within(&centre, &Vector2::new(0.0, self.amplitude), "amplitude")?;
        let samples = wave_samples(
            &centre,
            self.length,
            self.amplitude,
            self.wavelength,
            self.count,
        );
        let description = format!(
            "Wave cut: {} cutting operations along a sine wave (thesis §6.4, Task 4)",
            self.count
        );
        Ok(board_task(
            "wave_cut",
            description,
            self.board.object(),
            cuts_on_top(self.board.top_z(), &samples, "cut"),
        ))
    }
}
