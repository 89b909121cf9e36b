//! Forceful operations (thesis §3.1, Eq. 3.1) and their operation models (thesis §4.1, §4.4.1).

use std::fmt;
use std::str::FromStr;

use nalgebra::Isometry3;
use serde::{Deserialize, Serialize};

use super::error::{TaskError, require_finite_components};

/// The thesis' number of primitive forces `nF` (thesis §4.4.2: "we set nF = 4").
pub const DEFAULT_PRIMITIVES: usize = 4;

/// Smallest number of pyramid edges that spans a 3-D cone.
pub const MIN_PRIMITIVES: usize = 3;

/// Largest accepted number of pyramid edges (each edge costs one stability check, thesis §4.4.2).
pub const MAX_PRIMITIVES: usize = 64;

/// The category of a forceful operation (thesis §3.1, Fig. 4.1).
///
/// Numeric codes (for messages) are 0..=4 in declaration order; names are snake_case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OperationType {
    /// Cutting along a path (thesis Fig. 4.1(a)); code 0.
    Cutting,
    /// Drilling a hole perpendicular to the surface (thesis Fig. 4.1(c)); code 1.
    Drilling,
    /// Puncturing perpendicular to the surface (thesis Fig. 4.1(b)); code 2.
    Puncturing,
    /// Inserting a peg or leg into a hole (thesis Fig. 4.1(d)); code 3.
    Inserting,
    /// Any other operation; needs an inline model; code 4.
    Custom,
}

impl OperationType {
    /// All operation types, in code order.
    pub const ALL: [Self; 5] = [
        Self::Cutting,
        Self::Drilling,
        Self::Puncturing,
        Self::Inserting,
        Self::Custom,
    ];

    /// The numeric code used in messages: 0 cutting, 1 drilling, 2 puncturing, 3 inserting, 4 custom.
    pub fn code(self) -> u8 {
        match self {
            Self::Cutting => 0,
            Self::Drilling => 1,
            Self::Puncturing => 2,
            Self::Inserting => 3,
            Self::Custom => 4,
        }
    }

    /// The operation type of a numeric code, `None` for codes above 4.
    pub fn from_code(code: u8) -> Option<Self> {
        Self::ALL.get(usize::from(code)).copied()
    }

    /// The snake_case name (`cutting`, `drilling`, ...), as in YAML.
    pub fn name(self) -> &'static str {
        match self {
            Self::Cutting => "cutting",
            Self::Drilling => "drilling",
            Self::Puncturing => "puncturing",
            Self::Inserting => "inserting",
            Self::Custom => "custom",
        }
    }
}

impl fmt::Display for OperationType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for OperationType {
    type Err = TaskError;

    /// Parses a snake_case name; the error names the field `kind`.
    fn from_str(name: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|kind| kind.name() == name)
            .ok_or_else(|| TaskError::UnknownOperationType {
                field: "kind".to_owned(),
                value: name.to_owned(),
            })
    }
}

impl TryFrom<u8> for OperationType {
    type Error = TaskError;

    /// Converts a numeric code; the error names the field `kind`.
    fn try_from(code: u8) -> Result<Self, Self::Error> {
        Self::from_code(code).ok_or_else(|| TaskError::UnknownOperationType {
            field: "kind".to_owned(),
            value: code.to_string(),
        })
    }
}

/// The conic operation model of one operation (thesis §4.1.2, Fig. 4.3; values in §4.4.1).
///
/// In the tool frame: `fz` is the maximum force along the operation axis (+z), `fx` and `fy` the
/// deviations, i.e. the semi-axes of the force ellipse at the cone's tip (N), `tz` the torque about
/// the axis (N m, drilling; the thesis neglects it), and `n_primitives` the number `nF` of pyramid
/// edges (primitive forces).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperationModel {
    /// Axis force, N (> 0).
    pub fz: f64,
    /// Deviation along tool x, N (>= 0).
    pub fx: f64,
    /// Deviation along tool y, N (>= 0).
    pub fy: f64,
    /// Torque about the axis, N m (finite, any sign); 0 when omitted.
    #[serde(default)]
    pub tz: f64,
    /// Number of primitive forces `nF` (3..=64); [`DEFAULT_PRIMITIVES`] when omitted.
    #[serde(default = "default_primitive_count")]
    pub n_primitives: usize,
}

fn default_primitive_count() -> usize {
    DEFAULT_PRIMITIVES
}

impl OperationModel {
    /// A model with the thesis' `nF` = 4 and no axis torque.
    pub fn new(fz: f64, fx: f64, fy: f64) -> Self {
        Self {
            fz,
            fx,
            fy,
            tz: 0.0,
            n_primitives: DEFAULT_PRIMITIVES,
        }
    }

    /// Checks the model: every number finite, `fz > 0`, `fx, fy >= 0`, `3 <= nF <= 64`.
    ///
    /// Field paths are relative (`fz`); callers place them with [`TaskError::within`].
    pub fn validate(&self) -> Result<(), TaskError> {
        let values = [self.fz, self.fx, self.fy, self.tz];
        require_finite_components("", ["fz", "fx", "fy", "tz"], values)?;
        require(self.fz > 0.0, "fz", self.fz, || "fz > 0".to_owned())?;
        require(self.fx >= 0.0, "fx", self.fx, || "fx >= 0".to_owned())?;
        require(self.fy >= 0.0, "fy", self.fy, || "fy >= 0".to_owned())?;
        let n = self.n_primitives;
        let in_range = (MIN_PRIMITIVES..=MAX_PRIMITIVES).contains(&n);
        require(in_range, "n_primitives", n as f64, || {
            format!("{MIN_PRIMITIVES} <= n_primitives <= {MAX_PRIMITIVES}")
        })
    }

    /// Checks that no force component exceeds `max_force` (N).
    pub fn validate_force_limit(&self, max_force: f64) -> Result<(), TaskError> {
        for (field, value) in [("fz", self.fz), ("fx", self.fx), ("fy", self.fy)] {
            require(value <= max_force, field, value, || {
                format!("<= max_force ({max_force} N)")
            })?;
        }
        Ok(())
    }
}

/// A `BadModel` error unless `ok`; the requirement text is built only on failure.
fn require(
    ok: bool,
    field: &str,
    value: f64,
    requirement: impl FnOnce() -> String,
) -> Result<(), TaskError> {
    if ok {
        Ok(())
    } else {
        Err(TaskError::BadModel {
            field: field.to_owned(),
            value,
            requirement: requirement(),
        })
    }
}

/// One forceful operation `F: (f, p)` (thesis Eq. 3.1, Fig. 3.3).
///
/// `pose` is the tool frame in the object frame, +z along the operation axis, i.e. the direction in
/// which the tool pushes on the object (thesis §4.1.2, Fig. 4.3). `model` is `None` to use the
/// operation library's model for `kind`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForcefulOperation {
    /// The operation's category.
    pub kind: OperationType,
    /// A human-readable name, e.g. `drill_leg_hole_2`.
    #[serde(default)]
    pub name: String,
    /// Tool frame in the object frame.
    pub pose: Isometry3<f64>,
    /// Inline model; `None` = library default for `kind`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model: Option<OperationModel>,
}

impl ForcefulOperation {
    /// An operation that uses the library model of its kind.
    pub fn new(kind: OperationType, name: impl Into<String>, pose: Isometry3<f64>) -> Self {
        Self {
            kind,
            name: name.into(),
            pose,
            model: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip_in_declaration_order() {
        for (code, kind) in OperationType::ALL.into_iter().enumerate() {
            assert_eq!(usize::from(kind.code()), code);
            assert_eq!(OperationType::from_code(kind.code()), Some(kind));
        }
        assert_eq!(OperationType::from_code(5), None);
    }

    #[test]
    fn names_round_trip_through_display_and_from_str() {
        for kind in OperationType::ALL {
            assert_eq!(kind.to_string().parse::<OperationType>(), Ok(kind));
        }
    }

    #[test]
    fn unknown_name_is_an_unknown_operation_type() {
        let error = "sawing".parse::<OperationType>().unwrap_err();
        assert_eq!(
            error.kind(),
            super::super::TaskErrorKind::UnknownOperationType
        );
        assert_eq!(error.field(), "kind");
    }

    #[test]
    fn serde_uses_snake_case_names() {
        let yaml = serde_norway::to_string(&OperationType::Puncturing).unwrap();
        assert_eq!(yaml.trim(), "puncturing");
        let kind: OperationType = serde_norway::from_str("inserting").unwrap();
        assert_eq!(kind, OperationType::Inserting);
    }

    #[test]
    fn thesis_like_model_is_valid() {
        assert_eq!(OperationModel::new(45.0, 4.0, 6.0).validate(), Ok(()));
    }

    #[test]
    fn non_positive_axis_force_is_rejected() {
        let error = OperationModel::new(0.0, 1.0, 1.0).validate().unwrap_err();
        assert_eq!(error.field(), "fz");
    }

    #[test]
    fn negative_deviation_is_rejected() {
        let error = OperationModel::new(10.0, 1.0, -1.0).validate().unwrap_err();
        assert_eq!(error.field(), "fy");
    }

    #[test]
    fn nan_torque_is_non_finite() {
        let model = OperationModel {
            tz: f64::NAN,
            ..OperationModel::new(10.0, 1.0, 1.0)
        };
        let error = model.validate().unwrap_err();
        assert_eq!(
            (error.kind(), error.field()),
            (super::super::TaskErrorKind::NonFinite, "tz")
        );
    }

    #[test]
    fn primitive_count_outside_3_to_64_is_rejected() {
        for n in [0, 2, 65] {
            let model = OperationModel {
                n_primitives: n,
                ..OperationModel::new(10.0, 1.0, 1.0)
            };
            assert_eq!(model.validate().unwrap_err().field(), "n_primitives");
        }
    }

    #[test]
    fn omitted_torque_and_primitives_take_defaults() {
        let model: OperationModel = serde_norway::from_str("{fz: 10, fx: 1, fy: 2}").unwrap();
        assert_eq!(model, OperationModel::new(10.0, 1.0, 2.0));
    }

    #[test]
    fn unknown_model_key_is_rejected() {
        assert!(serde_norway::from_str::<OperationModel>("{fz: 10, fx: 1, fy: 2, fq: 3}").is_err());
    }
}
