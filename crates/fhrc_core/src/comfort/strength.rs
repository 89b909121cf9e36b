//! Configuration- and direction-dependent torque limits of the human arm, `Pi(q, qdot)` of thesis
//! Eq. 7.8-7.10, from `config/human_strength.yaml`.

use serde::{Deserialize, Serialize};

use super::error::ComfortError;
use super::human::HUMAN_ARM_DOF;

/// Smallest torque limit, as a fraction of `tau_iso`: beyond the ends of a strength curve the limit
/// is clamped here so that `Pi^-1` stays finite (the activation then exceeds 1: infeasible).
const MIN_LIMIT_FRACTION: f64 = 1e-3;

/// The torque-angle-velocity model of one muscle group (one direction of one joint).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StrengthCurve {
    /// Anatomical name, e.g. `flexion`.
    pub name: String,
    /// Maximum isometric torque, N m.
    pub tau_iso: f64,
    /// Maximum shortening speed, rad/s.
    pub omega_max: f64,
    /// Angle of the strongest isometric torque, rad.
    pub theta_0: f64,
    /// Width of the torque-angle curve (where it falls to `exp(-1/2)`), rad.
    pub sigma: f64,
    /// Torque factor when lengthening at `omega_max` (eccentric plateau).
    pub tv_ecc: f64,
    /// Torque factor when shortening at half of `omega_max`.
    pub tv_half: f64,
    /// Angle where the passive elastic torque starts, rad.
    pub theta_p0: f64,
    /// Angle where the passive torque reaches `tau_iso`, rad.
    pub theta_p1: f64,
}

impl StrengthCurve {
    fn validate(&self, field: &str) -> Result<(), ComfortError> {
        let values = [
            self.tau_iso,
            self.omega_max,
            self.theta_0,
            self.sigma,
            self.tv_ecc,
            self.tv_half,
            self.theta_p0,
            self.theta_p1,
        ];
        if values.iter().any(|v| !v.is_finite()) {
            return Err(ComfortError::invalid(field, "every value must be finite"));
        }
        if self.tau_iso <= 0.0 || self.omega_max <= 0.0 || self.sigma <= 0.0 {
            return Err(ComfortError::invalid(
                field,
                "tau_iso, omega_max and sigma must be positive",
            ));
        }
        if !(0.0 < self.tv_half && self.tv_half < 0.5) || self.tv_ecc <= 1.0 {
            return Err(ComfortError::invalid(
                field,
                "tv_half must lie in (0, 0.5) and tv_ecc above 1",
            ));
        }
        if self.theta_p0 == self.theta_p1 {
            return Err(ComfortError::invalid(
                field,
                "theta_p0 and theta_p1 must differ",
            ));
        }
        Ok(())
    }

    /// Active torque-angle factor `tA(theta)` (Gaussian).
    pub fn angle_factor(&self, theta: f64) -> f64 {
        let d = (theta - self.theta_0) / self.sigma;
        (-0.5 * d * d).exp()
    }

    /// Torque-velocity factor `tV(omega / omega_max)`; `omega > 0` shortens the group.
    pub fn velocity_factor(&self, omega: f64) -> f64 {
        let x = omega / self.omega_max;
        let c = 0.5 / (0.5 / self.tv_half - 1.0);
        if x >= 0.0 {
            ((1.0 - x) / (1.0 + x / c)).max(0.0)
        } else {
            let k = (1.0 + 1.0 / c) / (self.tv_ecc - 1.0);
            self.tv_ecc - (self.tv_ecc - 1.0) * (k * x).exp()
        }
    }

    /// The group's maximum active torque at `theta` shortening at `omega` (scaled), N m, at least
    /// a thousandth of `tau_iso`.
    pub fn limit(&self, theta: f64, omega: f64, scale: f64) -> f64 {
        let factor = self.angle_factor(theta) * self.velocity_factor(omega);
        scale * self.tau_iso * factor.max(MIN_LIMIT_FRACTION)
    }

    /// The group's passive elastic torque at `theta` (scaled, >= 0, in the group's direction), N m.
    pub fn passive(&self, theta: f64, scale: f64) -> f64 {
        let x = (theta - self.theta_p0) / (self.theta_p1 - self.theta_p0);
        if x > 0.0 {
            scale * self.tau_iso * x * x
        } else {
            0.0
        }
    }
}

/// The two muscle groups of one arm joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointStrength {
    /// Joint name (documentation only; joints are in arm order).
    pub name: String,
    /// The group producing positive torque (e.g. flexion).
    pub positive: StrengthCurve,
    /// The group producing negative torque (e.g. extension).
    pub negative: StrengthCurve,
}

/// Human arm strength: a strength curve per direction of each of the 7 joints (thesis Eq. 7.8:
/// `Pi(q, qdot) = diag(tau_max_i(q, qdot))`), and the scaling to an operator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HumanStrength {
    /// Body mass of the measured subject, kg.
    pub reference_mass: f64,
    /// Height of the measured subject, m.
    pub reference_height: f64,
    /// Factor from the measured subject to the modelled population.
    pub population_factor: f64,
    /// The 7 joints in arm order.
    pub joints: Vec<JointStrength>,
}

/// The strength of one person: the curves and their scale.
#[derive(Debug, Clone, PartialEq)]
pub struct ScaledStrength {
    joints: Vec<JointStrength>,
    scale: f64,
}

impl HumanStrength {
    /// Parses and validates `config/human_strength.yaml`.
    pub fn from_yaml_str(text: &str) -> Result<Self, ComfortError> {
        let strength: Self = serde_norway::from_str(text)
            .map_err(|e| ComfortError::invalid("human_strength", &e.to_string()))?;
        strength.validate()?;
        Ok(strength)
    }

    /// The repository's `config/human_strength.yaml`.
    pub fn bundled() -> Result<Self, ComfortError> {
        Self::from_yaml_str(include_str!("../../../../config/human_strength.yaml"))
    }

    /// Checks the values: 7 joints, finite positive parameters.
    pub fn validate(&self) -> Result<(), ComfortError> {
        let scalars = [
            self.reference_mass,
            self.reference_height,
            self.population_factor,
        ];
        if scalars.iter().any(|v| !v.is_finite() || *v <= 0.0) {
            return Err(ComfortError::invalid(
                "human_strength",
                "reference_mass, reference_height and population_factor must be finite and positive",
            ));
        }
        if self.joints.len() != HUMAN_ARM_DOF {
            return Err(ComfortError::invalid(
                "human_strength.joints",
                &format!("needs {HUMAN_ARM_DOF} joints, got {}", self.joints.len()),
            ));
        }
        for (i, joint) in self.joints.iter().enumerate() {
            joint.positive.validate(&format!("joints[{i}].positive"))?;
            joint.negative.validate(&format!("joints[{i}].negative"))?;
        }
        Ok(())
    }

    /// The strength of a person of `mass` (kg) and `height` (m): every torque scaled by
    /// `population_factor * mass * height / (reference_mass * reference_height)`.
    pub fn scaled_for(&self, mass: f64, height: f64) -> ScaledStrength {
        let size = (mass * height) / (self.reference_mass * self.reference_height);
        ScaledStrength {
            joints: self.joints.clone(),
            scale: self.population_factor * size,
        }
    }
}

impl ScaledStrength {
    /// The factor applied to the measured torques.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// Activation levels `alpha = Pi^-1(q, qdot) tau` (thesis Eq. 7.8, 7.10) for the joint torques
    /// `tau` the arm must produce at angles `q` turning at `qdot`.
    ///
    /// Per joint, the passive torques of both groups are subtracted first; the sign of the
    /// remaining active torque picks the group, and the joint speed in that group's direction
    /// (positive: shortening) its torque-velocity factor. `|alpha_i| > 1` means the person cannot
    /// produce the torque.
    pub fn activation(
        &self,
        q: &[f64; HUMAN_ARM_DOF],
        qdot: &[f64; HUMAN_ARM_DOF],
        tau: &[f64; HUMAN_ARM_DOF],
    ) -> [f64; HUMAN_ARM_DOF] {
        std::array::from_fn(|i| self.joint_activation(i, q[i], qdot[i], tau[i]))
    }

    fn joint_activation(&self, joint: usize, theta: f64, omega: f64, tau: f64) -> f64 {
        let groups = &self.joints[joint];
        let passive =
            groups.positive.passive(theta, self.scale) - groups.negative.passive(theta, self.scale);
        let active = tau - passive;
        if active >= 0.0 {
            active / groups.positive.limit(theta, omega, self.scale)
        } else {
            active / groups.negative.limit(theta, -omega, self.scale)
        }
    }

    /// The maximum active torque of joint `joint` in the direction of `sign` at `theta`, isometric.
    pub fn isometric_limit(&self, joint: usize, theta: f64, sign: f64) -> f64 {
        let groups = &self.joints[joint];
        let group = if sign >= 0.0 {
            &groups.positive
        } else {
            &groups.negative
        };
        group.limit(theta, 0.0, self.scale)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bundled() -> HumanStrength {
        HumanStrength::bundled().unwrap()
    }

    #[test]
    fn bundled_curves_reproduce_the_gaussian_table_of_the_note() {
        // human-arm-strength.md §1.2.3: elbow flexion 95.6 N m at 90 deg, wrist flexion 39.1 at 45.
        let s = bundled().scaled_for(69.6, 1.732);
        let unscaled =
            |joint, deg: f64, sign| s.isometric_limit(joint, deg.to_radians(), sign) / s.scale();
        assert!((unscaled(3, 90.0, 1.0) - 95.6).abs() < 0.2);
        assert!((unscaled(5, 45.0, 1.0) - 39.1).abs() < 0.2);
        assert!((unscaled(3, 45.0, -1.0) - 56.4).abs() < 0.2);
    }

    #[test]
    fn velocity_factor_is_one_at_rest_and_follows_hill_and_eccentric_sides() {
        let curve = &bundled().joints[3].positive;
        assert!((curve.velocity_factor(0.0) - 1.0).abs() < 1e-12);
        assert!((curve.velocity_factor(0.5 * curve.omega_max) - curve.tv_half).abs() < 1e-12);
        assert_eq!(curve.velocity_factor(curve.omega_max), 0.0);
        let eccentric = curve.velocity_factor(-curve.omega_max);
        assert!(eccentric > 1.0 && eccentric <= curve.tv_ecc);
        let slope_left = (1.0 - curve.velocity_factor(-1e-6)) / 1e-6;
        let slope_right = (curve.velocity_factor(1e-6) - 1.0) / 1e-6;
        assert!((slope_left - slope_right).abs() < 1e-3);
    }

    #[test]
    fn activation_picks_the_group_by_torque_sign_and_scales_with_size() {
        let strength = bundled();
        let average = strength.scaled_for(75.0, 1.75);
        let small = strength.scaled_for(50.0, 1.55);
        let q = [0.3, 0.8, 0.0, 1.2, 0.0, 0.1, 0.1];
        let tau = [0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0];
        let flex = average.activation(&q, &[0.0; 7], &tau);
        let ext = average.activation(&q, &[0.0; 7], &tau.map(|t| -t));
        assert!(flex[3] > 0.0 && ext[3] < 0.0);
        assert!((flex[3] - 10.0 / average.isometric_limit(3, 1.2, 1.0)).abs() < 1e-12);
        assert!(small.activation(&q, &[0.0; 7], &tau)[3] > flex[3]);
    }

    #[test]
    fn passive_torque_of_a_stretched_group_adds_to_the_opposite_demand() {
        let s = bundled().scaled_for(75.0, 1.75);
        // Elbow flexed to 145 deg: the extensors are stretched and pull towards extension, so a
        // flexion demand needs more than its active share.
        let theta = 145f64.to_radians();
        let mut q = [0.0; 7];
        q[3] = theta;
        let mut tau = [0.0; 7];
        tau[3] = 5.0;
        let alpha = s.activation(&q, &[0.0; 7], &tau)[3];
        assert!(alpha > 5.0 / s.isometric_limit(3, theta, 1.0));
    }

    #[test]
    fn bad_files_are_refused() {
        let text = include_str!("../../../../config/human_strength.yaml");
        let broken = text.replace("tau_iso: 101.384", "tau_iso: -1.0");
        assert!(HumanStrength::from_yaml_str(&broken).is_err());
        assert!(HumanStrength::from_yaml_str("joints: []").is_err());
        let mut strength = bundled();
        strength.joints.pop();
        assert!(strength.validate().is_err());
    }
}
