//! The one error type of the task module: every variant names the offending field.

use super::operation::OperationType;

/// What went wrong, without the details: a `Copy` tag the ROS side maps to numeric error codes.
///
/// One kind per [`TaskError`] variant, in the same order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TaskErrorKind {
    /// A number is NaN or infinite (or, for a quaternion, cannot be normalised).
    NonFinite,
    /// The task has no operations.
    NoOperations,
    /// The task has more operations than [`TaskLimits::max_operations`](super::TaskLimits).
    TooManyOperations,
    /// An operation pose's origin is not on the object's surface.
    OffSurface,
    /// An operation type name or code is not one of [`OperationType`].
    UnknownOperationType,
    /// No model for an operation: a custom operation without an inline model, or a library gap.
    MissingModel,
    /// An operation model violates its constraints (thesis §4.1.2: `fz > 0`, `fx, fy >= 0`, `nF >= 3`).
    BadModel,
    /// The object description is invalid (size, mass, friction, centre of mass, hull).
    BadObject,
    /// A task pattern's parameters do not fit its board.
    BadPattern,
    /// YAML text could not be parsed into the expected structure.
    Parse,
}

/// Errors of the task module (operations, objects, models, patterns, configuration).
///
/// Every variant carries `field`, a path such as `operations[3].model.fz` or `object.mass` naming the
/// offending field (`.` for the whole document), so that a reply can tell the user what to fix.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TaskError {
    /// A number is NaN or infinite, or a quaternion has zero norm and cannot be normalised.
    #[error("{field}: {value} is not a finite, usable number")]
    NonFinite {
        /// Path of the offending field.
        field: String,
        /// The offending value.
        value: f64,
    },
    /// The task has no operations (thesis Eq. 3.2 needs m >= 1).
    #[error("{field}: a forceful task needs at least one operation")]
    NoOperations {
        /// Path of the offending field (`operations`).
        field: String,
    },
    /// The task has more operations than the configured limit.
    #[error("{field}: {count} operations exceed the limit of {max}")]
    TooManyOperations {
        /// Path of the offending field (`operations`).
        field: String,
        /// Number of operations in the task.
        count: usize,
        /// The configured maximum.
        max: usize,
    },
    /// An operation pose's origin is farther from the object's surface than the tolerance.
    #[error(
        "{field}: the operation is {distance} m from the object surface (tolerance {tolerance} m)"
    )]
    OffSurface {
        /// Path of the offending field (`operations[i].pose.translation`).
        field: String,
        /// Unsigned distance from the pose origin to the surface, m.
        distance: f64,
        /// The configured tolerance, m.
        tolerance: f64,
    },
    /// An operation type name or numeric code is unknown.
    #[error(
        "{field}: unknown operation type `{value}` (expected cutting, drilling, puncturing, inserting or custom, codes 0..=4)"
    )]
    UnknownOperationType {
        /// Path of the offending field.
        field: String,
        /// The name or code that was given.
        value: String,
    },
    /// No model is available for an operation.
    #[error(
        "{field}: no model for a {kind} operation: give one inline or add it to the operation library"
    )]
    MissingModel {
        /// Path of the offending field (`operations[i].model`).
        field: String,
        /// The operation's type.
        kind: OperationType,
    },
    /// An operation model violates a constraint.
    #[error("{field}: {value} violates the requirement {requirement}")]
    BadModel {
        /// Path of the offending field (e.g. `operations[2].model.n_primitives`).
        field: String,
        /// The offending value (counts are converted to `f64`).
        value: f64,
        /// The requirement it violates, e.g. `fz > 0`.
        requirement: String,
    },
    /// The object description is invalid.
    #[error("{field}: {reason}")]
    BadObject {
        /// Path of the offending field (e.g. `object.shape.vertices`).
        field: String,
        /// Why it is invalid.
        reason: String,
    },
    /// A task pattern's parameters do not fit.
    #[error("{field}: {reason}")]
    BadPattern {
        /// Path of the offending parameter (e.g. `radius`).
        field: String,
        /// Why it does not fit.
        reason: String,
    },
    /// YAML text could not be parsed.
    #[error("{field}: {message}")]
    Parse {
        /// Path of the offending field as far as the parser located it (`.` for the whole document).
        field: String,
        /// The parser's message.
        message: String,
        /// 1-based line of the error, when known.
        line: Option<usize>,
        /// 1-based column of the error, when known.
        column: Option<usize>,
    },
}

impl TaskError {
    /// The path of the offending field, e.g. `operations[3].model.fz`.
    pub fn field(&self) -> &str {
        match self {
            Self::NonFinite { field, .. }
            | Self::NoOperations { field }
            | Self::TooManyOperations { field, .. }
            | Self::OffSurface { field, .. }
            | Self::UnknownOperationType { field, .. }
            | Self::MissingModel { field, .. }
            | Self::BadModel { field, .. }
            | Self::BadObject { field, .. }
            | Self::BadPattern { field, .. }
            | Self::Parse { field, .. } => field,
        }
    }

    /// The kind of error, for mapping to numeric error codes.
    pub fn kind(&self) -> TaskErrorKind {
        match self {
            Self::NonFinite { .. } => TaskErrorKind::NonFinite,
            Self::NoOperations { .. } => TaskErrorKind::NoOperations,
            Self::TooManyOperations { .. } => TaskErrorKind::TooManyOperations,
            Self::OffSurface { .. } => TaskErrorKind::OffSurface,
            Self::UnknownOperationType { .. } => TaskErrorKind::UnknownOperationType,
            Self::MissingModel { .. } => TaskErrorKind::MissingModel,
            Self::BadModel { .. } => TaskErrorKind::BadModel,
            Self::BadObject { .. } => TaskErrorKind::BadObject,
            Self::BadPattern { .. } => TaskErrorKind::BadPattern,
            Self::Parse { .. } => TaskErrorKind::Parse,
        }
    }

    /// The same error with its field path placed under `parent`
    /// (`fz` within `operations[3].model` becomes `operations[3].model.fz`).
    pub fn within(mut self, parent: &str) -> Self {
        let field = self.field_mut();
        *field = join_path(parent, field);
        self
    }

    fn field_mut(&mut self) -> &mut String {
        match self {
            Self::NonFinite { field, .. }
            | Self::NoOperations { field }
            | Self::TooManyOperations { field, .. }
            | Self::OffSurface { field, .. }
            | Self::UnknownOperationType { field, .. }
            | Self::MissingModel { field, .. }
            | Self::BadModel { field, .. }
            | Self::BadObject { field, .. }
            | Self::BadPattern { field, .. }
            | Self::Parse { field, .. } => field,
        }
    }

    /// A [`TaskError::Parse`] from a YAML error, with the field path the parser reports
    /// (`models.cutting.fq` for an unknown key `fq` under `models.cutting`).
    pub fn from_yaml(error: &serde_norway::Error) -> Self {
        let location = error.location();
        let text = error.to_string();
        let (field, message) = split_yaml_message(&text);
        Self::Parse {
            field,
            message,
            line: location.as_ref().map(|l| l.line()),
            column: location.as_ref().map(|l| l.column()),
        }
    }
}

/// Checks that `value` is finite, naming `field` otherwise.
pub(crate) fn require_finite(field: &str, value: f64) -> Result<(), TaskError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(TaskError::NonFinite {
            field: field.to_owned(),
            value,
        })
    }
}

/// Checks that every named component is finite; the error names `{parent}.{name}`. Formats the
/// path only on failure (this runs for every operation).
pub(crate) fn require_finite_components<const N: usize>(
    parent: &str,
    names: [&str; N],
    values: impl IntoIterator<Item = f64>,
) -> Result<(), TaskError> {
    for (name, value) in names.into_iter().zip(values) {
        if !value.is_finite() {
            return Err(TaskError::NonFinite {
                field: join_path(parent, name),
                value,
            });
        }
    }
    Ok(())
}

/// `parent.child`, `parent[i]` for index children, and `parent` alone for an empty or root child.
fn join_path(parent: &str, child: &str) -> String {
    if parent.is_empty() || parent == "." {
        child.to_owned()
    } else if child.is_empty() || child == "." {
        parent.to_owned()
    } else if child.starts_with('[') {
        format!("{parent}{child}")
    } else {
        format!("{parent}.{child}")
    }
}

/// serde_norway prints `path: message at line L column C`; splits the path off and, for unknown
/// keys, appends the key to it.
fn split_yaml_message(text: &str) -> (String, String) {
    let (path, message) = match text.split_once(": ") {
        Some((path, rest)) if is_yaml_path(path) => (path.to_owned(), rest.to_owned()),
        _ => (".".to_owned(), text.to_owned()),
    };
    match unknown_key(&message) {
        Some(key) => (join_path(&path, key), message),
        None => (path, message),
    }
}

fn is_yaml_path(candidate: &str) -> bool {
    !candidate.is_empty()
        && candidate
            .chars()
            .all(|c| c.is_alphanumeric() || matches!(c, '_' | '.' | '[' | ']' | '-'))
}

fn unknown_key(message: &str) -> Option<&str> {
    let rest = message.strip_prefix("unknown field `")?;
    rest.split_once('`').map(|(key, _)| key)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn within_joins_field_paths() {
        let error = TaskError::BadModel {
            field: "fz".into(),
            value: -1.0,
            requirement: "fz > 0".into(),
        };
        let nested = error.within("model").within("operations[3]");
        assert_eq!(nested.field(), "operations[3].model.fz");
    }

    #[test]
    fn within_appends_index_without_dot() {
        let error = TaskError::NoOperations {
            field: "[2]".into(),
        }
        .within("operations");
        assert_eq!(error.field(), "operations[2]");
    }

    #[test]
    fn kind_matches_variant() {
        let error = TaskError::OffSurface {
            field: "x".into(),
            distance: 1.0,
            tolerance: 0.1,
        };
        assert_eq!(error.kind(), TaskErrorKind::OffSurface);
    }

    #[test]
    fn yaml_unknown_key_names_the_key() {
        let (field, _) = split_yaml_message(
            "models.cutting: unknown field `fq`, expected one of `fz` at line 3",
        );
        assert_eq!(field, "models.cutting.fq");
    }

    #[test]
    fn yaml_message_without_path_is_the_document() {
        let (field, message) =
            split_yaml_message("invalid type: string \"x\", expected a map at line 1");
        assert_eq!(field, ".");
        assert!(message.starts_with("invalid type"));
    }
}
