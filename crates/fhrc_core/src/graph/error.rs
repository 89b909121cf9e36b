//! Errors of the operation-graph planners.

use thiserror::Error;

/// Why a stable sequence could not be planned.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GraphError {
    /// The stability table's size does not match its dimensions.
    #[error("a stability table of {candidates} candidates x {operations} operations needs {} entries, not {entries}", candidates * operations)]
    BadTable {
        /// Rows.
        candidates: usize,
        /// Columns.
        operations: usize,
        /// Entries given.
        entries: usize,
    },
    /// The task has no operation.
    #[error("the task has no operations")]
    NoOperations,
    /// No candidate is stable against this operation: more samples, another environment or a
    /// lighter force are needed.
    #[error("no candidate configuration is stable against operation {operation}")]
    NoStableConfiguration {
        /// The operation's index.
        operation: usize,
    },
    /// Every sequence in the operation graph needs a transition that could not be planned.
    #[error(
        "no sequence of stable configurations has transitions that can all be planned ({removed} links removed)"
    )]
    NoTransition {
        /// Links removed before giving up.
        removed: usize,
    },
    /// The random planner drew this many samples for one operation without finding a stable one.
    #[error(
        "the random planner found no stable configuration for operation {operation} in {samples} samples"
    )]
    SamplesExhausted {
        /// The operation's index.
        operation: usize,
        /// Samples drawn.
        samples: usize,
    },
    /// Sampling candidates failed on bad input (settings, robot model, collision model).
    #[error(transparent)]
    Candidates(#[from] crate::experiments::ExperimentError),
    /// The robot model rejected joint angles.
    #[error(transparent)]
    Robot(#[from] crate::robot::RobotError),
    /// The collision checker rejected its input.
    #[error(transparent)]
    Collision(#[from] crate::robot::collision::CollisionError),
    /// A stability check rejected its input.
    #[error(transparent)]
    Stability(#[from] crate::stability::StabilityError),
    /// Bad settings.
    #[error("{field}: {reason}")]
    BadSetting {
        /// The setting.
        field: String,
        /// What is wrong.
        reason: String,
    },
}
