//! The one error type of the robot model: bad input is an error naming what is wrong, never a panic.

/// What went wrong, without the details: a `Copy` tag the ROS side maps to numeric error codes.
///
/// One kind per [`RobotError`] variant, in the same order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RobotErrorKind {
    /// A joint value is NaN or infinite.
    NonFinite,
    /// A target pose holds a NaN or infinite number, or a zero quaternion.
    NonFiniteTarget,
    /// A configuration has the wrong number of joint values.
    WrongJointCount,
    /// No link (frame) of that name.
    UnknownFrame,
    /// No joint of that name.
    UnknownJoint,
    /// The chain's root is not an ancestor of its tip.
    NotAChain,
    /// A joint value lies outside its position limits.
    OutOfLimit,
    /// Inverse kinematics found no configuration reaching the target.
    Unreachable,
    /// The URDF text is malformed or describes something the model does not support.
    Urdf,
}

/// Errors of the robot model: URDF loading, kinematics, inverse kinematics, gravity.
///
/// Every variant names what is wrong (the joint, the frame, the component) so that a reply can tell
/// the user what to fix.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RobotError {
    /// A joint value is NaN or infinite.
    #[error("joint {joint}: {value} is not a finite joint value")]
    NonFinite {
        /// Name of the joint.
        joint: String,
        /// The offending value.
        value: f64,
    },
    /// A target pose component is NaN or infinite (or its quaternion cannot be normalised).
    #[error("target {component}: {value} is not a finite, usable number")]
    NonFiniteTarget {
        /// Which component, e.g. `translation.x` or `rotation`.
        component: String,
        /// The offending value.
        value: f64,
    },
    /// A configuration has the wrong number of joint values.
    #[error("expected {expected} joint values, got {got}")]
    WrongJointCount {
        /// Number of movable joints of the model or chain.
        expected: usize,
        /// Number of values given.
        got: usize,
    },
    /// No link (frame) of that name in the model.
    #[error("unknown frame `{name}`")]
    UnknownFrame {
        /// The name that was asked for.
        name: String,
    },
    /// No joint of that name in the model.
    #[error("unknown joint `{name}`")]
    UnknownJoint {
        /// The name that was asked for.
        name: String,
    },
    /// A serial chain was asked for between frames where `root` is not an ancestor of `tip`.
    #[error("`{root}` is not an ancestor of `{tip}`: no serial chain joins them")]
    NotAChain {
        /// The requested root frame.
        root: String,
        /// The requested tip frame.
        tip: String,
    },
    /// A joint value lies outside its position limits.
    #[error("joint {joint}: {value} is outside its limits [{lower}, {upper}]")]
    OutOfLimit {
        /// Name of the joint.
        joint: String,
        /// The offending value.
        value: f64,
        /// Lower position limit.
        lower: f64,
        /// Upper position limit.
        upper: f64,
    },
    /// Inverse kinematics found no in-limit configuration reaching the target within its
    /// tolerances; carries the best residual it reached.
    #[error(
        "frame {frame}: target unreachable within tolerance after {attempts} attempts (best: position error {position_error:.3e} m, orientation error {orientation_error:.3e} rad)"
    )]
    Unreachable {
        /// The frame that was to reach the target.
        frame: String,
        /// Position error of the best configuration found, m.
        position_error: f64,
        /// Orientation error of the best configuration found, rad.
        orientation_error: f64,
        /// Number of attempts (restarts included).
        attempts: usize,
    },
    /// The URDF text is malformed or uses something the model does not support.
    #[error("URDF: {reason}")]
    Urdf {
        /// What is wrong, naming the element.
        reason: String,
    },
}

impl RobotError {
    /// The kind of error, for mapping to numeric error codes.
    pub fn kind(&self) -> RobotErrorKind {
        match self {
            Self::NonFinite { .. } => RobotErrorKind::NonFinite,
            Self::NonFiniteTarget { .. } => RobotErrorKind::NonFiniteTarget,
            Self::WrongJointCount { .. } => RobotErrorKind::WrongJointCount,
            Self::UnknownFrame { .. } => RobotErrorKind::UnknownFrame,
            Self::UnknownJoint { .. } => RobotErrorKind::UnknownJoint,
            Self::NotAChain { .. } => RobotErrorKind::NotAChain,
            Self::OutOfLimit { .. } => RobotErrorKind::OutOfLimit,
            Self::Unreachable { .. } => RobotErrorKind::Unreachable,
            Self::Urdf { .. } => RobotErrorKind::Urdf,
        }
    }

    /// A [`RobotError::Urdf`] with `reason`.
    pub(crate) fn urdf(reason: impl Into<String>) -> Self {
        Self::Urdf {
            reason: reason.into(),
        }
    }
}

/// Checks a configuration: `names.len()` values, all finite; the error names the joint.
pub(crate) fn check_configuration<'a>(
    names: impl ExactSizeIterator<Item = &'a str>,
    q: &[f64],
) -> Result<(), RobotError> {
    if names.len() != q.len() {
        return Err(RobotError::WrongJointCount {
            expected: names.len(),
            got: q.len(),
        });
    }
    match names.zip(q).find(|(_, value)| !value.is_finite()) {
        Some((joint, &value)) => Err(RobotError::NonFinite {
            joint: joint.to_owned(),
            value,
        }),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn configuration_check_names_the_non_finite_joint() {
        let error = check_configuration(["a", "b"].into_iter(), &[0.0, f64::NAN]).unwrap_err();
        assert!(matches!(error, RobotError::NonFinite { ref joint, .. } if joint == "b"));
        assert_eq!(error.kind(), RobotErrorKind::NonFinite);
    }

    #[test]
    fn configuration_check_counts_values() {
        let error = check_configuration(["a", "b"].into_iter(), &[0.0]).unwrap_err();
        assert_eq!(
            error,
            RobotError::WrongJointCount {
                expected: 2,
                got: 1
            }
        );
    }
}
