//! The one error type of the experiments: bad settings, or bad input met in the modules they build
//! on. An unreachable grasp or an unstable configuration is an outcome, never an error.

use crate::robot::RobotError;
use crate::robot::collision::CollisionError;
use crate::stability::StabilityError;
use crate::task::TaskError;

/// Errors of the experiment code: a setting out of range, or an error of the robot, collision,
/// stability or task module it calls, passed through unchanged.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExperimentError {
    /// A setting is out of range (the message names the field and what it must be).
    #[error("{field}: {reason}")]
    BadSetting {
        /// Name of the offending setting, e.g. `edge.depth`.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
    /// The robot model rejected its input.
    #[error(transparent)]
    Robot(#[from] RobotError),
    /// The collision checker rejected its input.
    #[error(transparent)]
    Collision(#[from] CollisionError),
    /// A stability check rejected its input.
    #[error(transparent)]
    Stability(#[from] StabilityError),
    /// The task module rejected the board or the operations.
    #[error(transparent)]
    Task(#[from] TaskError),
}

impl ExperimentError {
    /// A [`ExperimentError::BadSetting`] for `field`.
    pub(crate) fn bad_setting(field: &str, reason: impl Into<String>) -> Self {
        Self::BadSetting {
            field: field.to_owned(),
            reason: reason.into(),
        }
    }
}

/// `Ok` when `value` is finite and in `[lower, upper)` (`upper` exclusive), else a
/// [`ExperimentError::BadSetting`] for `field`.
pub(crate) fn require_in(
    field: &str,
    value: f64,
    lower: f64,
    upper: f64,
) -> Result<(), ExperimentError> {
    if value.is_finite() && value >= lower && value < upper {
        Ok(())
    } else {
        Err(ExperimentError::bad_setting(
            field,
            format!("{value} is not in [{lower}, {upper})"),
        ))
    }
}
