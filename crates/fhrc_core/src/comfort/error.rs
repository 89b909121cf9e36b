//! The one error type of the comfort module: bad input, and problems with no feasible answer.

use crate::robot::RobotError;
use crate::stability::StabilityError;

/// Why a comfort computation could not answer (thesis chapter 7).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ComfortError {
    /// A field of the input is malformed or out of range (a non-finite weight, a zero height ...).
    #[error("{field}: {reason}")]
    Invalid {
        /// Path of the offending field.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
    /// The input is valid but no configuration satisfies the constraints (the person cannot
    /// reach the operation from where they may stand, the robot cannot hold the object stably
    /// anywhere in reach ...).
    #[error("infeasible: {0}")]
    Infeasible(String),
    /// The robot model refused an input.
    #[error("robot model: {0}")]
    Robot(#[from] RobotError),
    /// The stability check refused an input.
    #[error("stability check: {0}")]
    Stability(#[from] StabilityError),
}

impl ComfortError {
    /// An [`ComfortError::Invalid`] for `field`.
    pub fn invalid(field: &str, reason: &str) -> Self {
        Self::Invalid {
            field: field.to_owned(),
            reason: reason.to_owned(),
        }
    }
}

/// `Ok` if `value` is finite, else an [`ComfortError::Invalid`] naming `field`.
pub(crate) fn require_finite(field: &str, value: f64) -> Result<f64, ComfortError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ComfortError::invalid(
            field,
            &format!("{value} is not a finite number"),
        ))
    }
}
