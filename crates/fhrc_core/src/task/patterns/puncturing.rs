//! Puncturing task patterns (thesis §5.3.1): V-puncturing (Fig. 5.8, 5.9), random puncturing
//! (Fig. 5.7) and circular puncturing on a round board (Fig. 5.10).

use nalgebra::Point2;
use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use super::board::{
    Board, EDGE_MARGIN, RoundBoard, bad_pattern, board_task, pushes_on_top, require_count,
    require_positive,
};
use super::paths::{
    MIN_V_OPENING, circle_samples, random_angle, random_point, random_segment_end, uniform,
};
use crate::task::error::TaskError;
use crate::task::forceful_task::ForcefulTask;
use crate::task::operation::OperationType;

/// Random draws before a random pattern gives up on a board too small for its parameters.
pub const MAX_PLACEMENT_ATTEMPTS: usize = 1000;

/// V-puncturing: `count` punctures along two random line segments meeting at a common point
/// (thesis §5.3.1: 40 punctures).
///
/// The apex is uniform on the usable top surface, the first arm's direction uniform, the opening
/// angle uniform in `[pi/6, 5 pi/6]` to either side, each arm's length uniform between
/// `min_segment_length` and the room left to the margin. The punctures run from the first arm's
/// end to the apex (`ceil(count/2)` of them, apex included) and on to the second arm's end.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VPuncturing {
    /// The board.
    pub board: Board,
    /// Number of puncturing operations (default 40, at least 3).
    pub count: usize,
    /// Shortest arm, m (default 0.10).
    pub min_segment_length: f64,
}

impl Default for VPuncturing {
    fn default() -> Self {
        Self {
            board: Board::default(),
            count: 40,
            min_segment_length: 0.10,
        }
    }
}

impl VPuncturing {
    /// A random V-puncturing task drawn from `rng`.
    pub fn generate(&self, rng: &mut impl Rng) -> Result<ForcefulTask, TaskError> {
        self.board.check()?;
        require_count("count", self.count, 3)?;
        require_positive("min_segment_length", self.min_segment_length)?;
        let points = self.random_v(rng)?.points(self.count);
        let operations = pushes_on_top(
            OperationType::Puncturing,
            self.board.top_z(),
            &points,
            "puncture",
        );
        let description = format!(
            "V-puncturing: {} punctures along two line segments meeting at a point (thesis §5.3.1)",
            self.count
        );
        Ok(board_task(
            "v_puncturing",
            description,
            self.board.object(),
            operations,
        ))
    }

    fn random_v(&self, rng: &mut impl Rng) -> Result<VShape, TaskError> {
        let half = self.board.usable_half_extents();
        for _ in 0..MAX_PLACEMENT_ATTEMPTS {
            let apex = random_point(rng, &half);
            let first = random_angle(rng);
            let side = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
            let second =
                first + side * uniform(rng, MIN_V_OPENING, std::f64::consts::PI - MIN_V_OPENING);
            let first_end = random_segment_end(rng, &apex, first, self.min_segment_length, &half);
            let second_end = random_segment_end(rng, &apex, second, self.min_segment_length, &half);
            if let (Some(first_end), Some(second_end)) = (first_end, second_end) {
                return Ok(VShape {
                    first_end,
                    apex,
                    second_end,
                });
            }
        }
        Err(bad_pattern(
            "min_segment_length",
            "no V with arms this long fits on the board",
        ))
    }
}

/// Two segments meeting at `apex`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct VShape {
    first_end: Point2<f64>,
    apex: Point2<f64>,
    second_end: Point2<f64>,
}

impl VShape {
    /// `count` (>= 3) points from the first end to the apex (`ceil(count/2)`, apex included) and on to
    /// the second end.
    fn points(&self, count: usize) -> Vec<Point2<f64>> {
        let (a, apex, b) = (self.first_end, self.apex, self.second_end);
        let on_first = count.div_ceil(2);
        let on_second = count - on_first;
        let first = (0..on_first).map(|k| a + (apex - a) * (k as f64 / (on_first - 1) as f64));
        let second = (1..=on_second).map(|k| apex + (b - apex) * (k as f64 / on_second as f64));
        first.chain(second).collect()
    }
}

/// Random puncturing: `count` punctures uniform on the usable top surface (thesis §5.3.1: 10).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RandomPuncturing {
    /// The board.
    pub board: Board,
    /// Number of puncturing operations (default 10).
    pub count: usize,
}

impl Default for RandomPuncturing {
    fn default() -> Self {
        Self {
            board: Board::default(),
            count: 10,
        }
    }
}

impl RandomPuncturing {
    /// A random puncturing task drawn from `rng`.
    pub fn generate(&self, rng: &mut impl Rng) -> Result<ForcefulTask, TaskError> {
        self.board.check()?;
        require_count("count", self.count, 1)?;
        let half = self.board.usable_half_extents();
        let points: Vec<Point2<f64>> = (0..self.count).map(|_| random_point(rng, &half)).collect();
        let operations = pushes_on_top(
            OperationType::Puncturing,
            self.board.top_z(),
            &points,
            "puncture",
        );
        let description = format!(
            "Random puncturing: {} punctures at random points (thesis §5.3.1)",
            self.count
        );
        Ok(board_task(
            "random_puncturing",
            description,
            self.board.object(),
            operations,
        ))
    }
}

/// Circular puncturing: `count` punctures evenly on a circle on a round board (thesis §5.3.1,
/// Fig. 5.10: 40 punctures).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CircularPuncturing {
    /// The round board.
    pub board: RoundBoard,
    /// Radius of the circle of punctures, m (default 0.15).
    pub radius: f64,
    /// Number of puncturing operations (default 40).
    pub count: usize,
}

impl Default for CircularPuncturing {
    fn default() -> Self {
        Self {
            board: RoundBoard::default(),
            radius: 0.15,
            count: 40,
        }
    }
}

impl CircularPuncturing {
    /// The task: punctures at angles `2 pi k / count` about the board's centre.
    pub fn generate(&self) -> Result<ForcefulTask, TaskError> {
        self.board.check()?;
        require_positive("radius", self.radius)?;
        require_count("count", self.count, 1)?;
        if self.radius > self.board.radius - EDGE_MARGIN {
            let reason = format!(
                "the circle leaves the {} m board less its {EDGE_MARGIN} m margin",
                self.board.radius
            );
            return Err(bad_pattern("radius", &reason));
        }
        let points: Vec<Point2<f64>> = circle_samples(&Point2::origin(), self.radius, self.count)
            .iter()
            .map(|s| s.point)
            .collect();
        let operations = pushes_on_top(
            OperationType::Puncturing,
            self.board.top_z(),
            &points,
            "puncture",
        );
        let description = format!(
            "Circular puncturing: {} punctures on a round board (thesis §5.3.1, Fig. 5.10)",
            self.count
        );
        Ok(board_task(
            "circular_puncturing",
            description,
            self.board.object(),
            operations,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn v_points_include_apex_once_and_both_ends() {
        let (a, apex, b) = (
            Point2::new(-0.1, 0.1),
            Point2::origin(),
            Point2::new(0.1, 0.1),
        );
        let points = VShape {
            first_end: a,
            apex,
            second_end: b,
        }
        .points(5);
        assert_eq!(
            points,
            vec![
                a,
                Point2::new(-0.05, 0.05),
                apex,
                Point2::new(0.05, 0.05),
                b
            ]
        );
    }
}
