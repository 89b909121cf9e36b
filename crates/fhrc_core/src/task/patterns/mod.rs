//! Generators of the thesis' forceful tasks (thesis §3.1 Fig. 3.1-3.2, §5.3.1, §6.4) on foam boards.

mod assembly;
mod board;
mod cutting;
mod drilling;
mod paths;
mod puncturing;
mod sketch;
mod task_pattern;

pub use assembly::{ChairAssembly, MIN_HOLE_SPACING, StoolFabrication, TableAssembly};
pub use board::{
    Board, EDGE_MARGIN, MAX_GENERATED_OPERATIONS, RoundBoard, cutting_pose, pose_into_surface,
};
pub use cutting::{CircularCut, CrossCut, RectangularCut, SquareCut, WaveCut};
pub use drilling::{DrillingAndCutting, DrillingGrid};
pub use puncturing::{CircularPuncturing, MAX_PLACEMENT_ATTEMPTS, RandomPuncturing, VPuncturing};
pub use sketch::{MIN_SKETCH_LENGTH, PointTool, Sketch, SketchBoard, SketchIssue, SketchShape};
pub use task_pattern::TaskPattern;
