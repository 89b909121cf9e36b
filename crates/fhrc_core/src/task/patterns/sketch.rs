//! A task drawn on a board by the person (thesis §4.3, Fig. 4.6: the person picks an object and a
//! tool and marks the cuts and holes on the board): each drawn shape becomes forceful operations,
//! cuts discretised along their path (thesis §3.1: a continuous task "via discretization").
//!
//! The task console sends a [`Sketch`]; [`Sketch::task`] checks every shape and either returns
//! the [`ForcefulTask`] or every problem at once, each naming its shape, so that a page can show
//! each message next to the shape it concerns.

use nalgebra::{Point2, Vector2};
use serde::{Deserialize, Serialize};

use super::board::{Board, EDGE_MARGIN, RoundBoard, board_task, cuts_on_top, pushes_on_top};
use super::paths::{PathSample, circle_samples, open_polyline_samples};
use crate::task::forceful_task::ForcefulTask;
use crate::task::object::ObjectDescription;
use crate::task::operation::{ForcefulOperation, OperationType};

/// Shortest cut, hole spacing or circle radius a sketch accepts, m: below it a shape is a slip
/// of the mouse, not an intended cut.
pub const MIN_SKETCH_LENGTH: f64 = 0.005;

/// The board the robot holds: rectangular or round (thesis §5.3.1, Fig. 5.10).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum SketchBoard {
    /// A rectangular board ([`Board`]).
    Rectangle(Board),
    /// A round board ([`RoundBoard`]).
    Round(RoundBoard),
}

impl Default for SketchBoard {
    fn default() -> Self {
        Self::Rectangle(Board::default())
    }
}

/// The tool the person applies at a point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PointTool {
    /// A drill: a drilling operation.
    Drill,
    /// A punch or awl: a puncturing operation.
    Punch,
    /// A peg pushed into a hole: an inserting operation.
    Peg,
}

impl PointTool {
    /// The operation the tool applies.
    pub fn operation(self) -> OperationType {
        match self {
            Self::Drill => OperationType::Drilling,
            Self::Punch => OperationType::Puncturing,
            Self::Peg => OperationType::Inserting,
        }
    }
}

/// One shape drawn on the board's top surface, in the object frame (x, y), m. Cuts are applied
/// with the cutter; `count: None` spaces their operations by [`Sketch::cut_spacing`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum SketchShape {
    /// A hole, puncture or insertion at `at`.
    Point {
        /// The tool.
        tool: PointTool,
        /// Where, m.
        at: [f64; 2],
    },
    /// A straight cut from `from` to `to`.
    Line {
        /// Start, m.
        from: [f64; 2],
        /// End, m.
        to: [f64; 2],
        /// Cutting operations along it.
        #[serde(default)]
        count: Option<usize>,
    },
    /// A cut along a polyline, closed back to its first point when `closed`.
    Polyline {
        /// Corners, m.
        points: Vec<[f64; 2]>,
        /// Whether the cut returns to the first point.
        #[serde(default)]
        closed: bool,
        /// Cutting operations along it.
        #[serde(default)]
        count: Option<usize>,
    },
    /// A circular cut, counter-clockwise from angle 0 (thesis Fig. 3.1).
    Circle {
        /// Centre, m.
        centre: [f64; 2],
        /// Radius, m.
        radius: f64,
        /// Cutting operations along it.
        #[serde(default)]
        count: Option<usize>,
    },
}

/// A task as drawn: the board, the shapes in the order the person applies them, and how densely
/// cuts are discretised.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Sketch {
    /// Task id; empty lets task_intake assign one.
    pub id: String,
    /// Free text for the person.
    pub description: String,
    /// The board.
    pub board: SketchBoard,
    /// The shapes, in order.
    pub shapes: Vec<SketchShape>,
    /// Arc length between the cutting operations of a cut without a `count`, m (default 0.04:
    /// 19 cuts on the thesis' 0.12 m circle, which used 20).
    pub cut_spacing: f64,
    /// Most operations the whole sketch may produce (default 200; the thesis' largest task has 40).
    pub max_operations: usize,
}

impl Default for Sketch {
    fn default() -> Self {
        Self {
            id: String::new(),
            description: String::new(),
            board: SketchBoard::default(),
            shapes: Vec::new(),
            cut_spacing: 0.04,
            max_operations: 200,
        }
    }
}

/// One problem of a sketch, for the page to show next to its shape.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SketchIssue {
    /// The shape's index, `None` for the board or the whole sketch.
    pub shape: Option<usize>,
    /// What is wrong and what to do.
    pub message: String,
}

impl SketchIssue {
    fn of_shape(shape: usize, message: impl Into<String>) -> Self {
        Self {
            shape: Some(shape),
            message: message.into(),
        }
    }

    fn of_sketch(message: impl Into<String>) -> Self {
        Self {
            shape: None,
            message: message.into(),
        }
    }
}

impl std::fmt::Display for SketchIssue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.shape {
            Some(k) => write!(f, "shape {}: {}", k + 1, self.message),
            None => f.write_str(&self.message),
        }
    }
}

/// The region of the top surface an operation may be applied in: the board less [`EDGE_MARGIN`].
#[derive(Debug, Clone, Copy)]
enum Usable {
    Rectangle(Vector2<f64>),
    Disc(f64),
}

impl Usable {
    fn contains(&self, p: &Point2<f64>) -> bool {
        match self {
            Self::Rectangle(half) => p.x.abs() <= half.x && p.y.abs() <= half.y,
            Self::Disc(radius) => p.coords.norm() <= *radius,
        }
    }

    /// Whether the whole circle lies inside (both regions are convex and symmetric).
    fn contains_circle(&self, centre: &Point2<f64>, radius: f64) -> bool {
        match self {
            Self::Rectangle(half) => {
                centre.x.abs() + radius <= half.x && centre.y.abs() + radius <= half.y
            }
            Self::Disc(r) => centre.coords.norm() + radius <= *r,
        }
    }
}

impl Sketch {
    /// The forceful task of the sketch, or every issue found. Points become pushes into the top
    /// surface (tool x along board x, `pushes_on_top`); cuts become cutting operations tangent to
    /// their path (`cuts_on_top`), `count` of them or one per [`Self::cut_spacing`] of length.
    pub fn task(&self) -> Result<ForcefulTask, Vec<SketchIssue>> {
        let (object, top_z, usable) = self.board_parts().map_err(|issue| vec![issue])?;
        let mut issues = self.settings_issues();
        let mut operations = Vec::new();
        for (k, shape) in self.shapes.iter().enumerate() {
            match self.shape_operations(k, shape, top_z, &usable) {
                Ok(ops) => operations.extend(ops),
                Err(message) => issues.push(SketchIssue::of_shape(k, message)),
            }
        }
        if self.shapes.is_empty() {
            issues.push(SketchIssue::of_sketch(
                "draw at least one cut or hole on the board",
            ));
        }
        if operations.len() > self.max_operations {
            issues.push(SketchIssue::of_sketch(format!(
                "{} operations are more than the {} allowed: use fewer shapes or fewer cuts per shape",
                operations.len(),
                self.max_operations
            )));
        }
        if !issues.is_empty() {
            return Err(issues);
        }
        let description = if self.description.is_empty() {
            format!("Drawn task: {} operations", operations.len())
        } else {
            self.description.clone()
        };
        Ok(board_task(&self.id, description, object, operations))
    }

    fn board_parts(&self) -> Result<(ObjectDescription, f64, Usable), SketchIssue> {
        let board_issue = |e: crate::task::TaskError| SketchIssue::of_sketch(e.to_string());
        match &self.board {
            SketchBoard::Rectangle(board) => {
                board.check().map_err(board_issue)?;
                let usable = Usable::Rectangle(board.usable_half_extents());
                Ok((board.object(), board.top_z(), usable))
            }
            SketchBoard::Round(board) => {
                board.check().map_err(board_issue)?;
                let usable = Usable::Disc(board.radius - EDGE_MARGIN);
                Ok((board.object(), board.top_z(), usable))
            }
        }
    }

    fn settings_issues(&self) -> Vec<SketchIssue> {
        let mut issues = Vec::new();
        if !(self.cut_spacing.is_finite() && self.cut_spacing >= MIN_SKETCH_LENGTH) {
            issues.push(SketchIssue::of_sketch(format!(
                "the cut spacing {} m must be at least {MIN_SKETCH_LENGTH} m",
                self.cut_spacing
            )));
        }
        issues
    }

    fn shape_operations(
        &self,
        k: usize,
        shape: &SketchShape,
        top_z: f64,
        usable: &Usable,
    ) -> Result<Vec<ForcefulOperation>, String> {
        let prefix = format!("{}{}", shape_label(shape), k + 1);
        match shape {
            SketchShape::Point { tool, at } => {
                let at = point_on_board(at, usable, "the point")?;
                Ok(pushes_on_top(tool.operation(), top_z, &[at], &prefix))
            }
            SketchShape::Line { from, to, count } => {
                let path = [*from, *to];
                self.path_cuts(&path, *count, top_z, usable, &prefix)
            }
            SketchShape::Polyline {
                points,
                closed,
                count,
            } => {
                let mut path = points.clone();
                if *closed && points.len() > 2 {
                    path.push(points[0]);
                }
                self.path_cuts(&path, *count, top_z, usable, &prefix)
            }
            SketchShape::Circle {
                centre,
                radius,
                count,
            } => {
                let samples = circle_cut(centre, *radius, usable)
                    .and_then(|length| self.cut_count(*count, length))
                    .map(|n| circle_samples(&Point2::from(*centre), *radius, n))?;
                Ok(cuts_on_top(top_z, &samples, &prefix))
            }
        }
    }

    fn path_cuts(
        &self,
        path: &[[f64; 2]],
        count: Option<usize>,
        top_z: f64,
        usable: &Usable,
        prefix: &str,
    ) -> Result<Vec<ForcefulOperation>, String> {
        let points = path_on_board(path, usable)?;
        let length = path_length(&points);
        if length < MIN_SKETCH_LENGTH {
            return Err(format!(
                "the cut is {:.1} mm long: a cut must be at least {} mm",
                length * 1e3,
                MIN_SKETCH_LENGTH * 1e3
            ));
        }
        let n = self.cut_count(count, length)?;
        let samples: Vec<PathSample> = open_polyline_samples(&points, n);
        Ok(cuts_on_top(top_z, &samples, prefix))
    }

    /// The number of cutting operations along a cut of `length`.
    fn cut_count(&self, count: Option<usize>, length: f64) -> Result<usize, String> {
        let n = match count {
            Some(n) => n,
            None => (length / self.cut_spacing.max(MIN_SKETCH_LENGTH)).round() as usize,
        };
        match n {
            0 => Err("a cut needs at least one cutting operation".into()),
            n if n > self.max_operations => Err(format!(
                "{n} cutting operations are more than the {} allowed",
                self.max_operations
            )),
            n => Ok(n),
        }
    }
}

fn shape_label(shape: &SketchShape) -> &'static str {
    match shape {
        SketchShape::Point { tool, .. } => match tool {
            PointTool::Drill => "hole",
            PointTool::Punch => "puncture",
            PointTool::Peg => "peg",
        },
        SketchShape::Line { .. } => "line",
        SketchShape::Polyline { .. } => "polyline",
        SketchShape::Circle { .. } => "circle",
    }
}

fn point_on_board(at: &[f64; 2], usable: &Usable, what: &str) -> Result<Point2<f64>, String> {
    if !at.iter().all(|v| v.is_finite()) {
        return Err(format!("{what} has a coordinate that is not a number"));
    }
    let p = Point2::from(*at);
    if !usable.contains(&p) {
        return Err(format!(
            "{what} ({:.3}, {:.3}) m is off the board (or within {} mm of its edge)",
            p.x,
            p.y,
            EDGE_MARGIN * 1e3
        ));
    }
    Ok(p)
}

fn path_on_board(path: &[[f64; 2]], usable: &Usable) -> Result<Vec<Point2<f64>>, String> {
    if path.len() < 2 {
        return Err("a cut needs at least two points".into());
    }
    let points = path.iter().enumerate();
    points
        .map(|(i, p)| point_on_board(p, usable, &format!("point {}", i + 1)))
        .collect()
}

fn path_length(points: &[Point2<f64>]) -> f64 {
    points.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

/// Checks a circular cut and returns its length.
fn circle_cut(centre: &[f64; 2], radius: f64, usable: &Usable) -> Result<f64, String> {
    let centre = point_on_board(centre, usable, "the centre")?;
    if !(radius.is_finite() && radius >= MIN_SKETCH_LENGTH) {
        return Err(format!(
            "the radius {radius} m must be at least {} mm",
            MIN_SKETCH_LENGTH * 1e3
        ));
    }
    if !usable.contains_circle(&centre, radius) {
        return Err(format!(
            "the circle of radius {radius:.3} m leaves the board (or comes within {} mm of its edge)",
            EDGE_MARGIN * 1e3
        ));
    }
    Ok(std::f64::consts::TAU * radius)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::{OperationLibrary, TaskLimits, validate_task};

    fn sketch(shapes: Vec<SketchShape>) -> Sketch {
        Sketch {
            shapes,
            ..Sketch::default()
        }
    }

    fn circle(count: Option<usize>) -> SketchShape {
        SketchShape::Circle {
            centre: [0.0, 0.0],
            radius: 0.12,
            count,
        }
    }

    #[test]
    fn circle_gives_the_thesis_circular_cut() {
        let drawn = sketch(vec![circle(Some(20))]).task().unwrap();
        let pattern = super::super::CircularCut::default().generate().unwrap();
        assert_eq!(drawn.operations.len(), 20);
        for (a, b) in drawn.operations.iter().zip(&pattern.operations) {
            assert!((a.pose.translation.vector - b.pose.translation.vector).norm() < 1e-12);
            assert!(a.pose.rotation.angle_to(&b.pose.rotation) < 1e-12);
        }
    }

    #[test]
    fn cut_count_follows_the_spacing() {
        let task = sketch(vec![circle(None)]).task().unwrap();
        assert_eq!(task.operations.len(), 19);
        let line = SketchShape::Line {
            from: [-0.2, 0.0],
            to: [0.2, 0.0],
            count: None,
        };
        assert_eq!(sketch(vec![line]).task().unwrap().operations.len(), 10);
    }

    #[test]
    fn drawn_task_passes_task_validation() {
        let shapes = vec![
            circle(None),
            SketchShape::Point {
                tool: PointTool::Drill,
                at: [0.2, 0.1],
            },
            SketchShape::Polyline {
                points: vec![[-0.2, -0.1], [0.0, -0.15], [0.2, -0.1]],
                closed: false,
                count: Some(7),
            },
        ];
        let task = sketch(shapes).task().unwrap();
        assert_eq!(
            validate_task(&task, &OperationLibrary::thesis(), &TaskLimits::default()),
            Ok(())
        );
        assert_eq!(task.operations[19].kind, OperationType::Drilling);
        assert_eq!(task.operations[19].name, "hole2_1");
    }

    #[test]
    fn cuts_point_along_their_segment() {
        let line = SketchShape::Polyline {
            points: vec![[0.0, 0.0], [0.1, 0.0], [0.1, 0.1]],
            closed: false,
            count: Some(4),
        };
        let task = sketch(vec![line]).task().unwrap();
        let axis = |k: usize| task.operations[k].pose.rotation * nalgebra::Vector3::z();
        assert!((axis(0) - nalgebra::Vector3::x()).norm() < 1e-12);
        assert!((axis(3) - nalgebra::Vector3::y()).norm() < 1e-12);
    }

    #[test]
    fn every_bad_shape_is_named() {
        let shapes = vec![
            SketchShape::Point {
                tool: PointTool::Punch,
                at: [0.5, 0.0],
            },
            SketchShape::Line {
                from: [0.1, 0.1],
                to: [0.1, 0.1],
                count: None,
            },
            circle(Some(20)),
            SketchShape::Circle {
                centre: [0.0, 0.0],
                radius: 0.25,
                count: None,
            },
            SketchShape::Point {
                tool: PointTool::Drill,
                at: [f64::NAN, 0.0],
            },
        ];
        let issues = sketch(shapes).task().unwrap_err();
        let shapes: Vec<Option<usize>> = issues.iter().map(|i| i.shape).collect();
        assert_eq!(shapes, vec![Some(0), Some(1), Some(3), Some(4)]);
        assert!(issues[0].message.contains("off the board"));
        assert!(issues[1].message.contains("0.0 mm long"));
        assert!(issues[2].message.contains("leaves the board"));
        assert!(issues[3].message.contains("not a number"));
    }

    #[test]
    fn too_many_operations_are_refused() {
        let huge = sketch(vec![circle(Some(1_000_000))]).task().unwrap_err();
        assert_eq!(huge[0].shape, Some(0));
        let many = sketch(vec![circle(Some(150)), circle(Some(150))])
            .task()
            .unwrap_err();
        assert_eq!(many.len(), 1);
        assert_eq!(many[0].shape, None);
        assert!(many[0].message.contains("300 operations"));
    }

    #[test]
    fn empty_sketch_and_bad_board_are_refused() {
        assert!(
            sketch(vec![]).task().unwrap_err()[0]
                .message
                .contains("at least one")
        );
        let bad = Sketch {
            board: SketchBoard::Round(RoundBoard {
                radius: -1.0,
                ..RoundBoard::default()
            }),
            shapes: vec![circle(None)],
            ..Sketch::default()
        };
        assert!(bad.task().unwrap_err()[0].message.contains("radius"));
    }

    #[test]
    fn round_board_holds_points_inside_its_disc() {
        let round = |at| Sketch {
            board: SketchBoard::Round(RoundBoard::default()),
            shapes: vec![SketchShape::Point {
                tool: PointTool::Peg,
                at,
            }],
            ..Sketch::default()
        };
        assert!(round([0.2, 0.0]).task().is_ok());
        assert!(round([0.2, 0.2]).task().is_err());
    }

    #[test]
    fn sketch_reads_from_json() {
        let text = r#"{"board": {"shape": "round", "radius": 0.3},
            "shapes": [{"kind": "point", "tool": "drill", "at": [0.0, 0.1]},
                       {"kind": "circle", "centre": [0, 0], "radius": 0.1, "count": 8}]}"#;
        let sketch: Sketch = serde_json::from_str(text).unwrap();
        assert_eq!(sketch.task().unwrap().operations.len(), 9);
    }
}
