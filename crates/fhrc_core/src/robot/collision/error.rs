//! The one error type of collision checking: every variant names what is wrong.

use crate::robot::RobotError;

/// Errors of collision checking: bad input or configuration, never a verdict.
///
/// "In collision" is an outcome ([`Ok(false)`](super::CollisionChecker::is_collision_free)); a NaN
/// joint, an unknown link name or a mesh where a primitive is needed is an error. Variants with a
/// `field` name the offending configuration field or argument, e.g. `boxes[2].size.x` or `object_pose`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CollisionError {
    /// Forward kinematics refused the joint vector (wrong joint count, NaN or infinite angle).
    #[error("forward kinematics: {0}")]
    Robot(#[from] RobotError),
    /// A URDF collision element is a mesh: only boxes, cylinders and spheres are supported.
    #[error(
        "link `{link}` collision[{index}]: {kind} geometry is not supported, replace it with boxes, cylinders or spheres"
    )]
    UnsupportedGeometry {
        /// The link that carries the element.
        link: String,
        /// Index of the element among the link's collision elements.
        index: usize,
        /// What it is (`mesh`).
        kind: &'static str,
    },
    /// A shape's dimensions are not positive, finite numbers, or its convex hull is degenerate.
    #[error("{field}: {reason}")]
    BadShape {
        /// Path of the offending field (`link left_hand collision[0]`, `object.shape.size.x`).
        field: String,
        /// Why it is invalid.
        reason: String,
    },
    /// A number is NaN or infinite, or a quaternion cannot be normalised.
    #[error("{field}: {value} is not a finite, usable number")]
    NonFinite {
        /// Path of the offending field or argument.
        field: String,
        /// The offending value.
        value: f64,
    },
    /// A link name is not a link of the robot model.
    #[error("{field}: `{link}` is not a link of the robot model")]
    UnknownLink {
        /// Path of the offending field.
        field: String,
        /// The unknown name.
        link: String,
    },
    /// A joint name is not a movable joint of the robot model.
    #[error("{field}: `{joint}` is not a movable joint of the robot model")]
    UnknownJoint {
        /// Path of the offending field.
        field: String,
        /// The unknown name.
        joint: String,
    },
    /// Two entries share a name that must be unique.
    #[error("{field}: the name `{name}` is used twice")]
    DuplicateName {
        /// Path of the second entry.
        field: String,
        /// The repeated name.
        name: String,
    },
    /// A slice of link poses does not have one pose per link of the model.
    #[error("expected {expected} link poses (one per link), got {actual}")]
    LinkPoseCount {
        /// Number of links of the model.
        expected: usize,
        /// Number of poses given.
        actual: usize,
    },
    /// An object pose was given, but no held object is attached to the checker.
    #[error("object_pose: an object pose was given but no held object is attached")]
    NoHeldObject,
    /// A setting is out of its range.
    #[error("{field}: {value} violates the requirement {requirement}")]
    BadSetting {
        /// Path of the offending setting.
        field: String,
        /// The offending value (counts converted to `f64`).
        value: f64,
        /// The requirement it violates.
        requirement: &'static str,
    },
    /// YAML text could not be parsed into the expected structure.
    #[error("{field}: {message}")]
    Parse {
        /// Path of the offending field as far as the parser located it (`.` for the document).
        field: String,
        /// The parser's message.
        message: String,
        /// 1-based line of the error, when known.
        line: Option<usize>,
    },
}

impl CollisionError {
    /// A [`CollisionError::Parse`] from a YAML error (the parser's path and message, and the line).
    pub fn from_yaml(error: &serde_norway::Error) -> Self {
        let text = error.to_string();
        let (field, message) = match text.split_once(": ") {
            Some((path, rest)) if is_path(path) => (path.to_owned(), rest.to_owned()),
            _ => (".".to_owned(), text.clone()),
        };
        Self::Parse {
            field,
            message,
            line: error.location().map(|l| l.line()),
        }
    }
}

fn is_path(candidate: &str) -> bool {
    !candidate.is_empty()
        && candidate
            .chars()
            .all(|c| c.is_alphanumeric() || matches!(c, '_' | '.' | '[' | ']' | '-'))
}

/// Checks that `value` is finite, naming `field` otherwise.
pub(crate) fn require_finite(field: impl Fn() -> String, value: f64) -> Result<(), CollisionError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(CollisionError::NonFinite {
            field: field(),
            value,
        })
    }
}

/// Checks that `value` is finite and strictly positive (a dimension), naming `field` otherwise.
pub(crate) fn require_positive(
    field: impl Fn() -> String,
    value: f64,
) -> Result<(), CollisionError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(CollisionError::BadShape {
            field: field(),
            reason: format!("{value} is not a positive, finite length"),
        })
    }
}
