//! Drilling task patterns: a drilling grid and drilling & cutting (thesis §5.3.1, Fig. 5.12).

use nalgebra::{Point2, Vector2};
use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use super::board::{
    Board, bad_pattern, board_task, cuts_on_top, pushes_on_top, require_count, require_positive,
};
use super::paths::{random_point, random_segment_end, segment_samples};
use super::puncturing::MAX_PLACEMENT_ATTEMPTS;
use crate::task::error::TaskError;
use crate::task::forceful_task::ForcefulTask;
use crate::task::operation::OperationType;

/// A drilling grid: `rows x columns` holes centred on the board (default 3 x 3 = 9, cf. the 20
/// drillings "evenly distributed on the object surface" of thesis §4.4.2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DrillingGrid {
    /// The board.
    pub board: Board,
    /// Rows (along y), default 3.
    pub rows: usize,
    /// Columns (along x), default 3.
    pub columns: usize,
    /// Hole spacing along x and y, m (default 0.15, 0.10).
    pub spacing: [f64; 2],
}

impl Default for DrillingGrid {
    fn default() -> Self {
        Self {
            board: Board::default(),
            rows: 3,
            columns: 3,
            spacing: [0.15, 0.10],
        }
    }
}

impl DrillingGrid {
    /// The task: holes row by row (along +x within a row, rows along +y).
    pub fn generate(&self) -> Result<ForcefulTask, TaskError> {
        self.board.check()?;
        require_count("rows", self.rows, 1)?;
        require_count("columns", self.columns, 1)?;
        require_count("rows", self.rows * self.columns, 1)?;
        require_positive("spacing[0]", self.spacing[0])?;
        require_positive("spacing[1]", self.spacing[1])?;
        let span = Vector2::new(
            self.spacing[0] * (self.columns - 1) as f64,
            self.spacing[1] * (self.rows - 1) as f64,
        );
        self.board
            .require_within(&Point2::origin(), &(span / 2.0), "spacing")?;
        let holes: Vec<Point2<f64>> = (0..self.rows)
            .flat_map(|row| (0..self.columns).map(move |column| (row, column)))
            .map(|(row, column)| {
                Point2::new(
                    self.spacing[0] * column as f64,
                    self.spacing[1] * row as f64,
                ) - span / 2.0
            })
            .collect();
        let operations =
            pushes_on_top(OperationType::Drilling, self.board.top_z(), &holes, "drill");
        let description = format!("Drilling grid: {} x {} holes", self.rows, self.columns);
        Ok(board_task(
            "drilling_grid",
            description,
            self.board.object(),
            operations,
        ))
    }
}

/// Drilling & cutting: `drill_count` drillings, then a straight cutting subsequence of `cut_count`
/// cuts along a random segment (thesis §5.3.1, Fig. 5.12: four drillings and a subsequence of
/// cuttings). The first `drill_count - drills_on_cut` drillings are at random points; the last
/// `drills_on_cut` lie on the cut's segment, evenly from its start to its end (the holes a cut runs
/// between).
///
/// Fig. 5.12 holds drillings 3 and 4 and every cut with one grasp configuration (q2). Under the
/// thesis' grip limits (§5.3: 0.15 N m about each gripper's z, so 0.3 N m about the line between two
/// grippers) a 19 N drilling is held only within about 1.6 cm of the grasp line, and a 45 N cut
/// only when the grasp line is the cut's line; so the figure's drillings 3 and 4 lie on the cut's
/// line, which is what `drills_on_cut = 2` (the default) draws. `drills_on_cut = 0` gives uniformly
/// random drillings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DrillingAndCutting {
    /// The board.
    pub board: Board,
    /// Number of drilling operations (default 4).
    pub drill_count: usize,
    /// Number of cutting operations (default 10; the thesis does not give the number).
    pub cut_count: usize,
    /// Shortest cut, m (default 0.15).
    pub min_cut_length: f64,
    /// Largest angle between the cut and the board's x axis (its length), rad (default pi/12; pi:
    /// any direction). The thesis does not give the cut's direction (Fig. 5.12 shows one along the
    /// board). With its grip limits (13 N along an edge, 100 N palm push) a 45 N cut is held only by
    /// palms pushing along it, and at the task pose Baxter reaches the board's short edges, so a cut
    /// across the board has no stable grasp configuration.
    pub max_cut_angle: f64,
    /// How many of the drillings (the last ones) lie on the cut's segment (default 2, Fig. 5.12;
    /// at most `drill_count`).
    pub drills_on_cut: usize,
    /// Whether the cut's line must cross the board's usable region from its -x side to its +x side
    /// (the default board's short edges; default true). Only grasps on both those edges push along
    /// such a cut, and a line that leaves through a long edge has no grasp that holds it: its tasks
    /// could not be planned.
    pub cut_spans_board: bool,
}

impl Default for DrillingAndCutting {
    fn default() -> Self {
        Self {
            board: Board::default(),
            drill_count: 4,
            cut_count: 10,
            min_cut_length: 0.15,
            max_cut_angle: std::f64::consts::PI / 12.0,
            drills_on_cut: 2,
            cut_spans_board: true,
        }
    }
}

impl DrillingAndCutting {
    /// A random drilling & cutting task drawn from `rng`.
    pub fn generate(&self, rng: &mut impl Rng) -> Result<ForcefulTask, TaskError> {
        self.board.check()?;
        require_count("drill_count", self.drill_count, 1)?;
        require_count("cut_count", self.cut_count, 1)?;
        require_positive("min_cut_length", self.min_cut_length)?;
        require_positive("max_cut_angle", self.max_cut_angle)?;
        if self.drills_on_cut > self.drill_count {
            return Err(bad_pattern("drills_on_cut", "is more than drill_count"));
        }
        let half = self.board.usable_half_extents();
        let mut holes: Vec<Point2<f64>> = (0..self.drill_count - self.drills_on_cut)
            .map(|_| random_point(rng, &half))
            .collect();
        let (start, end) = self.random_cut(rng, &half)?;
        holes.extend(points_along(&start, &end, self.drills_on_cut));
        let top = self.board.top_z();
        let mut operations = pushes_on_top(OperationType::Drilling, top, &holes, "drill");
        operations.extend(cuts_on_top(
            top,
            &segment_samples(&start, &end, self.cut_count),
            "cut",
        ));
        let description = format!(
            "Drilling and cutting: {} drillings then {} cuts along a straight line (thesis §5.3.1, Fig. 5.12)",
            self.drill_count, self.cut_count
        );
        Ok(board_task(
            "drilling_and_cutting",
            description,
            self.board.object(),
            operations,
        ))
    }

    fn random_cut(
        &self,
        rng: &mut impl Rng,
        half: &Vector2<f64>,
    ) -> Result<(Point2<f64>, Point2<f64>), TaskError> {
        for _ in 0..MAX_PLACEMENT_ATTEMPTS {
            let start = random_point(rng, half);
            let spread = self.max_cut_angle.min(std::f64::consts::PI);
            let reverse = if rng.random_bool(0.5) {
                std::f64::consts::PI
            } else {
                0.0
            };
            let angle = reverse + spread * (2.0 * rng.random::<f64>() - 1.0);
            if self.cut_spans_board && !spans_short_sides(&start, angle, half) {
                continue;
            }
            if let Some(end) = random_segment_end(rng, &start, angle, self.min_cut_length, half) {
                return Ok((start, end));
            }
        }
        let reason = if self.cut_spans_board {
            "no cut this long fits on the board with its line from the -x to the +x side"
        } else {
            "no cut this long fits on the board"
        };
        Err(bad_pattern("min_cut_length", reason))
    }
}

/// Whether the line through `point` at `angle` crosses the rectangle `+- half` from the side
/// `x = -half.x` to the side `x = half.x`.
fn spans_short_sides(point: &Point2<f64>, angle: f64, half: &Vector2<f64>) -> bool {
    let (sin, cos) = angle.sin_cos();
    if cos.abs() < f64::EPSILON {
        return false;
    }
    let y_at = |x: f64| point.y + (x - point.x) * sin / cos;
    y_at(-half.x).abs() <= half.y && y_at(half.x).abs() <= half.y
}

/// `count` points evenly from `start` to `end` (the midpoint for one).
fn points_along(start: &Point2<f64>, end: &Point2<f64>, count: usize) -> Vec<Point2<f64>> {
    if count == 1 {
        return vec![nalgebra::center(start, end)];
    }
    (0..count)
        .map(|i| start + (end - start) * (i as f64 / (count - 1) as f64))
        .collect()
}
