//! Fabrication and assembly task patterns: table assembly (thesis §3.1, Fig. 3.2), chair assembly
//! (§6.4 Task 3, Fig. 6.1) and stool fabrication (§6.4 Task 2, Fig. 6.6).
//!
//! Layout on the board (object frame, top surface): legs are cut from a strip of width
//! `leg_strip_width` along the board's -y edge by one continuous straight cut along the strip's inner
//! edge (towards +x); the rest of the board is the top, whose holes sit `hole_inset` inside its
//! corners (and, for the table, at the middles of its sides).

use nalgebra::{Point2, Vector2};
use serde::{Deserialize, Serialize};

use super::board::{
    Board, EDGE_MARGIN, bad_pattern, board_task, cuts_on_top, pushes_on_top, require_count,
    require_positive, require_separated,
};
use super::paths::segment_samples;
use crate::task::error::TaskError;
use crate::task::forceful_task::ForcefulTask;
use crate::task::operation::{ForcefulOperation, OperationType};

/// Closest two holes may be, m.
pub const MIN_HOLE_SPACING: f64 = 0.02;

/// Table assembly (thesis §3.1, Fig. 3.2): drill 8 holes (4 leg holes, then 4 peg holes), cut the 4
/// legs as a continuous subsequence of `leg_cut_count` cuts, insert 4 fixture pegs, insert 4 legs
/// (16 + `leg_cut_count` operations, 36 by default).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TableAssembly {
    /// The board.
    pub board: Board,
    /// Width of the strip the legs are cut from, m (default 0.08).
    pub leg_strip_width: f64,
    /// Cuts in the leg-cutting subsequence (default 20; the thesis does not give the number).
    pub leg_cut_count: usize,
    /// Distance of the holes from the table top's edges, m (default 0.05).
    pub hole_inset: f64,
}

impl Default for TableAssembly {
    fn default() -> Self {
        Self {
            board: Board::default(),
            leg_strip_width: 0.08,
            leg_cut_count: 20,
            hole_inset: 0.05,
        }
    }
}

impl TableAssembly {
    /// The task: drillings, leg cuts, peg insertions, leg insertions, in that order.
    pub fn generate(&self) -> Result<ForcefulTask, TaskError> {
        let layout = StripLayout::new(
            &self.board,
            self.leg_strip_width,
            self.hole_inset,
            self.leg_cut_count,
        )?;
        let leg_holes = layout.corner_holes();
        let peg_holes = layout.side_middle_holes();
        let all_holes: Vec<Point2<f64>> = leg_holes.iter().chain(&peg_holes).copied().collect();
        require_separated(&all_holes, MIN_HOLE_SPACING, "hole_inset")?;
        let top = self.board.top_z();
        let mut operations =
            pushes_on_top(OperationType::Drilling, top, &leg_holes, "drill_leg_hole");
        operations.extend(pushes_on_top(
            OperationType::Drilling,
            top,
            &peg_holes,
            "drill_peg_hole",
        ));
        operations.extend(layout.leg_cuts());
        operations.extend(pushes_on_top(
            OperationType::Inserting,
            top,
            &peg_holes,
            "insert_peg",
        ));
        operations.extend(pushes_on_top(
            OperationType::Inserting,
            top,
            &leg_holes,
            "insert_leg",
        ));
        let description = format!(
            "Table assembly: drill 8 holes, cut 4 legs ({} cuts), insert 4 pegs and 4 legs (thesis Fig. 3.2)",
            self.leg_cut_count
        );
        Ok(board_task(
            "table_assembly",
            description,
            self.board.object(),
            operations,
        ))
    }
}

/// Chair assembly (thesis §6.4 Task 3, Fig. 6.1): drill 4 leg holes, insert 4 pegs into them, insert
/// 4 legs onto the pegs, drill 4 holes for the chair back, insert 4 pegs into those (20 operations).
/// The whole board is the seat; the back holes are evenly spaced along its +y edge.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ChairAssembly {
    /// The board (the seat).
    pub board: Board,
    /// Distance of the leg holes from the seat's edges, m (default 0.05).
    pub leg_hole_inset: f64,
    /// Distance of the back holes from the seat's +y edge, m (default 0.02).
    pub back_hole_inset: f64,
    /// Distance between the outermost back holes, m (default 0.30).
    pub back_hole_span: f64,
}

impl Default for ChairAssembly {
    fn default() -> Self {
        Self {
            board: Board::default(),
            leg_hole_inset: 0.05,
            back_hole_inset: 0.02,
            back_hole_span: 0.30,
        }
    }
}

impl ChairAssembly {
    /// The task: the five subsequences of four operations, in the thesis' order.
    pub fn generate(&self) -> Result<ForcefulTask, TaskError> {
        self.board.check()?;
        let seat = Rectangle {
            centre: Point2::origin(),
            half: Vector2::new(self.board.length, self.board.width) / 2.0,
        };
        require_inset("leg_hole_inset", self.leg_hole_inset, seat.half.min())?;
        let leg_holes = seat.inset_points(self.leg_hole_inset, CORNERS);
        let back_holes = self.back_holes(&seat)?;
        let all_holes: Vec<Point2<f64>> = leg_holes.iter().chain(&back_holes).copied().collect();
        require_separated(&all_holes, MIN_HOLE_SPACING, "back_hole_span")?;
        let top = self.board.top_z();
        let mut operations =
            pushes_on_top(OperationType::Drilling, top, &leg_holes, "drill_leg_hole");
        operations.extend(pushes_on_top(
            OperationType::Inserting,
            top,
            &leg_holes,
            "insert_leg_peg",
        ));
        operations.extend(pushes_on_top(
            OperationType::Inserting,
            top,
            &leg_holes,
            "insert_leg",
        ));
        operations.extend(pushes_on_top(
            OperationType::Drilling,
            top,
            &back_holes,
            "drill_back_hole",
        ));
        operations.extend(pushes_on_top(
            OperationType::Inserting,
            top,
            &back_holes,
            "insert_back_peg",
        ));
        let description = "Chair assembly: 4 drillings, 4 peg insertions, 4 leg insertions, 4 drillings, \
                           4 peg insertions (thesis §6.4, Task 3)";
        Ok(board_task(
            "chair_assembly",
            description.to_owned(),
            self.board.object(),
            operations,
        ))
    }

    fn back_holes(&self, seat: &Rectangle) -> Result<[Point2<f64>; 4], TaskError> {
        require_positive("back_hole_span", self.back_hole_span)?;
        require_inset("back_hole_inset", self.back_hole_inset, seat.half.y)?;
        if self.back_hole_span / 2.0 > seat.half.x - EDGE_MARGIN {
            return Err(bad_pattern(
                "back_hole_span",
                "the back holes do not fit along the seat's edge",
            ));
        }
        let y = seat.half.y - self.back_hole_inset;
        Ok([0.0, 1.0, 2.0, 3.0].map(|k| {
            Point2::new(
                -self.back_hole_span / 2.0 + k * self.back_hole_span / 3.0,
                y,
            )
        }))
    }
}

/// Stool fabrication (thesis §6.4 Task 2, Fig. 6.6): cut 4 legs as `leg_cut_count` cuts, drill 4
/// holes, insert the 4 legs (8 + `leg_cut_count` operations, 28 by default).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StoolFabrication {
    /// The board.
    pub board: Board,
    /// Width of the strip the legs are cut from, m (default 0.08).
    pub leg_strip_width: f64,
    /// Cuts for the four legs (default 20, thesis §6.4).
    pub leg_cut_count: usize,
    /// Distance of the leg holes from the stool top's edges, m (default 0.05).
    pub hole_inset: f64,
}

impl Default for StoolFabrication {
    fn default() -> Self {
        Self {
            board: Board::default(),
            leg_strip_width: 0.08,
            leg_cut_count: 20,
            hole_inset: 0.05,
        }
    }
}

impl StoolFabrication {
    /// The task: leg cuts, drillings, leg insertions, in that order.
    pub fn generate(&self) -> Result<ForcefulTask, TaskError> {
        let layout = StripLayout::new(
            &self.board,
            self.leg_strip_width,
            self.hole_inset,
            self.leg_cut_count,
        )?;
        let leg_holes = layout.corner_holes();
        require_separated(&leg_holes, MIN_HOLE_SPACING, "hole_inset")?;
        let top = self.board.top_z();
        let mut operations = layout.leg_cuts();
        operations.extend(pushes_on_top(
            OperationType::Drilling,
            top,
            &leg_holes,
            "drill_leg_hole",
        ));
        operations.extend(pushes_on_top(
            OperationType::Inserting,
            top,
            &leg_holes,
            "insert_leg",
        ));
        let description = format!(
            "Stool fabrication: cut 4 legs ({} cuts), drill 4 holes, insert 4 legs (thesis §6.4, Task 2)",
            self.leg_cut_count
        );
        Ok(board_task(
            "stool_fabrication",
            description,
            self.board.object(),
            operations,
        ))
    }
}

/// An axis-aligned rectangle of the top surface.
#[derive(Debug, Clone, Copy)]
struct Rectangle {
    centre: Point2<f64>,
    half: Vector2<f64>,
}

impl Rectangle {
    /// The points `signs * (half - inset)` about the centre.
    fn inset_points(&self, inset: f64, signs: [(f64, f64); 4]) -> [Point2<f64>; 4] {
        let h = self.half.add_scalar(-inset);
        signs.map(|(sx, sy)| self.centre + Vector2::new(sx * h.x, sy * h.y))
    }
}

/// Corner directions, counter-clockwise from (-x, -y).
const CORNERS: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];

/// Side-middle directions, counter-clockwise from -y.
const SIDE_MIDDLES: [(f64, f64); 4] = [(0.0, -1.0), (1.0, 0.0), (0.0, 1.0), (-1.0, 0.0)];

/// `inset` must keep a hole at least [`EDGE_MARGIN`] from the edge and inside the half extent.
fn require_inset(field: &str, inset: f64, half_extent: f64) -> Result<(), TaskError> {
    if inset.is_finite() && inset >= EDGE_MARGIN && inset < half_extent {
        Ok(())
    } else {
        Err(bad_pattern(
            field,
            &format!("{inset} m is not in [{EDGE_MARGIN}, {half_extent}) m"),
        ))
    }
}

/// A board split into a leg strip along its -y edge and the top.
#[derive(Debug, Clone, Copy)]
struct StripLayout {
    board: Board,
    top: Rectangle,
    inset: f64,
    leg_cut_count: usize,
}

impl StripLayout {
    fn new(
        board: &Board,
        strip_width: f64,
        inset: f64,
        leg_cut_count: usize,
    ) -> Result<Self, TaskError> {
        board.check()?;
        require_positive("leg_strip_width", strip_width)?;
        require_count("leg_cut_count", leg_cut_count, 1)?;
        if strip_width < EDGE_MARGIN || strip_width > board.width - 2.0 * EDGE_MARGIN {
            return Err(bad_pattern(
                "leg_strip_width",
                "the leg strip leaves no room for the top",
            ));
        }
        let half = Vector2::new(board.length, board.width - strip_width) / 2.0;
        let top = Rectangle {
            centre: Point2::new(0.0, strip_width / 2.0),
            half,
        };
        require_inset("hole_inset", inset, half.min())?;
        Ok(Self {
            board: *board,
            top,
            inset,
            leg_cut_count,
        })
    }

    fn corner_holes(&self) -> [Point2<f64>; 4] {
        self.top.inset_points(self.inset, CORNERS)
    }

    fn side_middle_holes(&self) -> [Point2<f64>; 4] {
        self.top.inset_points(self.inset, SIDE_MIDDLES)
    }

    /// The continuous cut along the strip's inner edge, towards +x.
    fn leg_cuts(&self) -> Vec<ForcefulOperation> {
        let y = self.top.centre.y - self.top.half.y;
        let x = self.board.length / 2.0 - EDGE_MARGIN;
        let samples = segment_samples(&Point2::new(-x, y), &Point2::new(x, y), self.leg_cut_count);
        cuts_on_top(self.board.top_z(), &samples, "cut_legs")
    }
}
