//! The one error type of the stability module: bad input only. "Unstable" is a
//! [`Verdict`](super::Verdict), never an error (STYLE: outcome is a value, bad input is an error).

use super::configuration::Side;

/// Bad input to a stability check (thesis §4.2; ARCHITECTURE §4). Every variant names the offending
/// field with a path such as `grippers[1].jacobian[3,4]` or `environment[0].points[2].friction`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StabilityError {
    /// A number is NaN or infinite (or a quaternion cannot be normalised).
    #[error("{field}: {value} is not a finite number")]
    NonFinite {
        /// Path of the offending field.
        field: String,
        /// The offending value.
        value: f64,
    },
    /// A grasp configuration has no gripper or more than two (Baxter has two arms).
    #[error("{field}: a grasp configuration needs one or two grippers, got {count}")]
    GripperCount {
        /// Path of the offending field (`grippers`).
        field: String,
        /// Number of grippers given.
        count: usize,
    },
    /// Both grippers of a bimanual grasp claim the same arm.
    #[error("{field}: both grippers are on the {side} side")]
    DuplicateSide {
        /// Path of the offending field (`grippers[1].side`).
        field: String,
        /// The repeated side.
        side: Side,
    },
    /// A number is finite but outside its valid range (a non-positive effort limit or mass, a
    /// negative friction coefficient, grip limits with `lower >= upper`, a zero normal ...).
    #[error("{field}: {value} violates the requirement {requirement}")]
    OutOfRange {
        /// Path of the offending field.
        field: String,
        /// The offending value (counts are converted to `f64`).
        value: f64,
        /// The requirement it violates, e.g. `effort_limit > 0`.
        requirement: String,
    },
    /// A list has the wrong length for what it is paired with.
    #[error("{field}: expected {expected} entries, got {actual}")]
    WrongSize {
        /// Path of the offending field.
        field: String,
        /// The expected length.
        expected: usize,
        /// The length given.
        actual: usize,
    },
}

impl StabilityError {
    /// The path of the offending field.
    pub fn field(&self) -> &str {
        match self {
            Self::NonFinite { field, .. }
            | Self::GripperCount { field, .. }
            | Self::DuplicateSide { field, .. }
            | Self::OutOfRange { field, .. }
            | Self::WrongSize { field, .. } => field,
        }
    }

    /// The same error with its field path placed under `parent` (`side` within `grippers[1]`
    /// becomes `grippers[1].side`).
    pub fn within(mut self, parent: &str) -> Self {
        let field = match &mut self {
            Self::NonFinite { field, .. }
            | Self::GripperCount { field, .. }
            | Self::DuplicateSide { field, .. }
            | Self::OutOfRange { field, .. }
            | Self::WrongSize { field, .. } => field,
        };
        *field = if field.is_empty() {
            parent.to_owned()
        } else if field.starts_with('[') {
            format!("{parent}{field}")
        } else {
            format!("{parent}.{field}")
        };
        self
    }
}

/// Checks that every value is finite; the error names `{field}[i]` (or `field` for one value).
pub(crate) fn require_finite(field: &str, values: &[f64]) -> Result<(), StabilityError> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(StabilityError::NonFinite {
            field: if values.len() == 1 {
                field.to_owned()
            } else {
                format!("{field}[{i}]")
            },
            value: values[i],
        }),
    }
}

/// An [`StabilityError::OutOfRange`] unless `ok`; the requirement is formatted only on failure.
pub(crate) fn require(
    ok: bool,
    field: impl FnOnce() -> String,
    value: f64,
    requirement: &str,
) -> Result<(), StabilityError> {
    if ok {
        Ok(())
    } else {
        Err(StabilityError::OutOfRange {
            field: field(),
            value,
            requirement: requirement.to_owned(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn within_joins_paths() {
        let error = StabilityError::NonFinite {
            field: "jacobian[3]".into(),
            value: f64::NAN,
        }
        .within("grippers[1]");
        assert_eq!(error.field(), "grippers[1].jacobian[3]");
    }

    #[test]
    fn require_finite_names_the_index() {
        let error = require_finite("x", &[1.0, f64::INFINITY]).unwrap_err();
        assert_eq!(error.field(), "x[1]");
    }
}
