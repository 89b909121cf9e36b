//! Grip limits and check options (thesis §4.2; ARCHITECTURE §4).

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use super::error::{StabilityError, require, require_finite};
use crate::task::ForceModel;

/// The grasp wrench space of one parallel-plate grip, approximated by an axis-aligned box in the
/// gripper frame (thesis §4.2.1, Fig. 4.4-Right): `lower <= R^T f_g <= upper` componentwise,
/// `[Px, Py, Pz, Rx, Ry, Rz]` (N, N m). +z is the palm pushing the object, y the finger axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GripLimits {
    /// `f+`, the largest resistible wrench components.
    pub upper: Vector6<f64>,
    /// `f-`, the most negative resistible wrench components.
    pub lower: Vector6<f64>,
}

impl GripLimits {
    /// The thesis' Baxter grip limits (ARCHITECTURE §4): `f+ = [13, 40, 100, 0.5, 0.1, 0.15]`,
    /// `f- = [-13, -40, -13, -0.5, -0.1, -0.15]`.
    pub fn thesis() -> Self {
        Self {
            upper: Vector6::new(13.0, 40.0, 100.0, 0.5, 0.1, 0.15),
            lower: Vector6::new(-13.0, -40.0, -13.0, -0.5, -0.1, -0.15),
        }
    }

    /// Checks that every limit is finite and `lower < upper` componentwise.
    pub fn validate(&self) -> Result<(), StabilityError> {
        require_finite("upper", self.upper.as_slice())?;
        require_finite("lower", self.lower.as_slice())?;
        for i in 0..6 {
            let (lo, hi) = (self.lower[i], self.upper[i]);
            require(lo < hi, || format!("lower[{i}]"), lo, "lower < upper")?;
        }
        Ok(())
    }
}

impl Default for GripLimits {
    fn default() -> Self {
        Self::thesis()
    }
}

/// How the contact check (Eq. 4.3) models Coulomb friction at a point contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum FrictionModel {
    /// The exact cone `||f_t|| <= mu f_n`, a second-order cone constraint.
    #[default]
    Cone,
    /// The `sides`-sided pyramid inscribed in the cone (its edges lie on the cone), so it is
    /// conservative: pyramid-stable implies cone-stable.
    Pyramid {
        /// Number of sides (>= 3; 8 by default).
        #[serde(default = "default_pyramid_sides")]
        sides: usize,
    },
}

/// The default number of sides of the friction pyramid.
pub const DEFAULT_PYRAMID_SIDES: usize = 8;

fn default_pyramid_sides() -> usize {
    DEFAULT_PYRAMID_SIDES
}

impl FrictionModel {
    /// The inscribed pyramid with [`DEFAULT_PYRAMID_SIDES`] sides.
    pub fn pyramid() -> Self {
        Self::Pyramid {
            sides: DEFAULT_PYRAMID_SIDES,
        }
    }
}

/// Options of the stability checks (ARCHITECTURE §4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CheckOptions {
    /// Idealized (one wrench) or conic (the `nF` primitive forces) operation model (thesis §4.1).
    pub force_model: ForceModel,
    /// Add the object's weight to the external wrench (default true).
    pub include_gravity: bool,
    /// Add the arms' gravity torques `g(q)` to `J^T f_g` in the grasp check (default false).
    pub arm_gravity: bool,
    /// Gravitational acceleration along `base` -z, m/s^2 (default 9.81).
    pub gravity: f64,
    /// Friction model of the contact check (default: the exact cone).
    pub friction_model: FrictionModel,
    /// Also check the object under its weight alone, the apex of the operation's force cone
    /// (default true; only with `include_gravity`). The operation's force grows from zero when
    /// the tool touches and falls to zero when it leaves, and the object is held between
    /// operations: a configuration stable only while the force pushes back against the weight
    /// would drop the object then. The primitives alone bound the cone's far face only.
    pub at_rest: bool,
}

impl Default for CheckOptions {
    fn default() -> Self {
        Self {
            force_model: ForceModel::Conic,
            include_gravity: true,
            arm_gravity: false,
            gravity: 9.81,
            friction_model: FrictionModel::Cone,
            at_rest: true,
        }
    }
}

impl CheckOptions {
    /// Whether the checks add the cone's apex, the weight alone (`at_rest` and `include_gravity`).
    pub fn checks_rest(&self) -> bool {
        self.at_rest && self.include_gravity
    }

    /// Checks `gravity` (finite, >= 0) and the pyramid's side count (>= 3).
    pub fn validate(&self) -> Result<(), StabilityError> {
        require_finite("gravity", &[self.gravity])?;
        require(
            self.gravity >= 0.0,
            || "gravity".to_owned(),
            self.gravity,
            "gravity >= 0",
        )?;
        if let FrictionModel::Pyramid { sides } = self.friction_model {
            require(
                sides >= 3,
                || "friction_model.sides".to_owned(),
                sides as f64,
                "sides >= 3",
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thesis_limits_are_valid_and_default() {
        assert_eq!(GripLimits::default(), GripLimits::thesis());
        assert_eq!(GripLimits::thesis().validate(), Ok(()));
    }

    #[test]
    fn inverted_limits_are_rejected() {
        let mut limits = GripLimits::thesis();
        limits.lower[2] = 200.0;
        assert_eq!(limits.validate().unwrap_err().field(), "lower[2]");
    }

    #[test]
    fn options_default_to_conic_with_object_gravity() {
        let options: CheckOptions = serde_norway::from_str("{}").unwrap();
        assert_eq!(options, CheckOptions::default());
        assert!(options.include_gravity && !options.arm_gravity);
    }

    #[test]
    fn pyramid_sides_default_to_eight() {
        let model: FrictionModel = serde_norway::from_str("type: pyramid").unwrap();
        assert_eq!(model, FrictionModel::pyramid());
    }

    #[test]
    fn two_sided_pyramid_is_rejected() {
        let options = CheckOptions {
            friction_model: FrictionModel::Pyramid { sides: 2 },
            ..CheckOptions::default()
        };
        assert_eq!(
            options.validate().unwrap_err().field(),
            "friction_model.sides"
        );
    }
}
