//! Inverse kinematics of a serial chain with joint limits: Levenberg-Marquardt with error-dependent
//! damping (Sugihara 2011), a damped null-space term that keeps away from the limits (Liégeois
//! 1977), clamping to the limits, and random restarts; several distinct solutions on request.

use nalgebra::{Isometry3, Point3, SMatrix, SVector, UnitQuaternion, Vector3, Vector6};
use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use super::error::RobotError;
use super::fixed_chain::FixedChain;
use super::model::RobotModel;

/// Below this weighted pose error `|W e|` (m) the null-space limit avoidance fades out linearly.
const LIMIT_AVOIDANCE_FADE: f64 = 0.05;

/// Settings of [`IkSolver`]. Serde type with defaults; unknown keys are errors.
///
/// The default tolerances, 1e-5 m and 1e-4 rad, are TRAC-IK's default 1e-5 for position and a
/// tenth of a milliradian (0.1 mm of tip motion per metre of lever) for orientation; once the
/// descent is close, Levenberg-Marquardt converges quadratically, so the tight tolerance costs about
/// one iteration. The other defaults were tuned on random reachable Baxter poses (FK of uniform
/// in-limit configurations): with them `benches/robot_ik.rs` measures 100 % success over 1000 poses
/// per arm, a median of 8 us, a p99 of 0.3 ms and a mean of 30 us per solve on the 2-core
/// development machine (issue 3 asks for >= 99 % and a median <= 100 us; TRAC-IK reports
/// 0.18-0.46 ms on average).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct IkSettings {
    /// A solution's tip position is within this distance of the target, m.
    pub position_tolerance: f64,
    /// A solution's tip orientation is within this angle of the target, rad.
    pub orientation_tolerance: f64,
    /// Iteration cap of one attempt (one start configuration).
    pub max_iterations: usize,
    /// Cap on attempts: the seed (or the middle of the limits), then random restarts.
    pub max_attempts: usize,
    /// An attempt is abandoned after this many iterations without a 5 % drop of its best error.
    pub stall_iterations: usize,
    /// The constant part `lambda_bar` of the damping `lambda = E + lambda_bar` (Sugihara 2011).
    pub damping: f64,
    /// Length that turns an orientation error (rad) into a position error (m) in the cost
    /// `E = (|e_p|^2 + (w |e_o|)^2) / 2`.
    pub orientation_weight: f64,
    /// Gain `k` of the null-space motion towards the middle of the limits (Liégeois 1977). On
    /// Baxter 0.2 raises first-attempt convergence from about 74 % to 77 %; gains of 1 and more
    /// start to cost success.
    pub limit_avoidance_gain: f64,
    /// Two solutions are distinct when some joint differs by more than this, rad or m.
    pub distinct_tolerance: f64,
}

impl Default for IkSettings {
    fn default() -> Self {
        Self {
            position_tolerance: 1e-5,
            orientation_tolerance: 1e-4,
            max_iterations: 60,
            max_attempts: 200,
            stall_iterations: 10,
            damping: 1e-4,
            orientation_weight: 0.5,
            limit_avoidance_gain: 0.2,
            distinct_tolerance: 0.1,
        }
    }
}

/// A configuration reaching the target, with how it was found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkSolution<const N: usize> {
    /// Joint values, root first, within the position limits.
    pub q: [f64; N],
    /// Distance from the tip to the target position, m.
    pub position_error: f64,
    /// Angle between the tip and target orientations, rad.
    pub orientation_error: f64,
    /// Iterations spent, over all attempts.
    pub iterations: usize,
    /// Attempts spent (1 = the first start converged).
    pub attempts: usize,
}

/// Inverse kinematics of an `N`-joint chain (7 for a Baxter arm) to a tip pose in the chain root.
///
/// Each iteration takes the Levenberg-Marquardt step of Sugihara (2011, "Solvability-unconcerned
/// inverse kinematics by the Levenberg-Marquardt method"),
/// `dq = (J^T W J + lambda I)^-1 J^T W e` with `lambda = E + lambda_bar` and
/// `E = e^T W e / 2`, where `e` is the pose error (position; rotation vector; both in the root) and
/// `W` weights the orientation rows. The joint-limit gradient of Liégeois (1977),
/// `z = -k (q - q_mid) / half_range^2`, enters the right-hand side as `lambda z`: since
/// `lambda (J^T W J + lambda I)^-1` tends to the projector onto the null space of `J` as `lambda`
/// shrinks, this is a damped gradient projection that moves the arm towards the middle of its
/// limits without moving the tip to first order, at no extra solve. It fades out once the weighted
/// error is below 5 cm, so that the last iterations converge quadratically.
/// The new configuration is clamped to the limits. An attempt that exhausts its iterations or
/// stalls is restarted from a configuration drawn uniformly within the limits.
///
/// # Complexity
/// O(N^3) per iteration (an N x N Cholesky), at most `max_iterations x max_attempts` iterations.
#[derive(Debug, Clone)]
pub struct IkSolver<const N: usize> {
    chain: FixedChain<N>,
    settings: IkSettings,
    lower: [f64; N],
    upper: [f64; N],
    middle: [f64; N],
    limit_weight: [f64; N],
}

/// The outcome of one attempt.
#[derive(Debug, Clone, Copy)]
struct Attempt<const N: usize> {
    q: [f64; N],
    cost: f64,
    position_error: f64,
    orientation_error: f64,
    iterations: usize,
    converged: bool,
}

impl<const N: usize> IkSolver<N> {
    /// A solver for `chain` with `settings`.
    pub fn new(chain: FixedChain<N>, settings: IkSettings) -> Self {
        let limits = *chain.limits();
        let range = limits.map(|l| l.sampling_range());
        let limit_weight = limits.map(|l| {
            let half = 0.5 * (l.upper - l.lower);
            if half.is_finite() && half > 0.0 {
                1.0 / (half * half)
            } else {
                0.0
            }
        });
        Self {
            settings,
            lower: limits.map(|l| l.lower),
            upper: limits.map(|l| l.upper),
            middle: range.map(|(lo, hi)| 0.5 * (lo + hi)),
            limit_weight,
            chain,
        }
    }

    /// A solver for the chain `root` -> `tip` of `model`; [`RobotError::WrongJointCount`] unless it
    /// has `N` movable joints.
    pub fn from_model(
        model: &RobotModel,
        root: &str,
        tip: &str,
        settings: IkSettings,
    ) -> Result<Self, RobotError> {
        Ok(Self::new(model.chain(root, tip)?.fixed::<N>()?, settings))
    }

    /// The chain it solves for.
    pub fn chain(&self) -> &FixedChain<N> {
        &self.chain
    }

    /// Its settings.
    pub fn settings(&self) -> &IkSettings {
        &self.settings
    }

    /// A configuration within the limits that puts the tip at `target` (in the chain root), starting
    /// from `seed` (clamped into the limits; the middle of the limits when `None`) and restarting
    /// from random configurations drawn from `rng`.
    ///
    /// Errors: [`RobotError::NonFiniteTarget`], [`RobotError::NonFinite`] for a bad seed, and
    /// [`RobotError::Unreachable`] (with the best residual) when every attempt fails.
    pub fn solve(
        &self,
        target: &Isometry3<f64>,
        seed: Option<&[f64; N]>,
        rng: &mut impl Rng,
    ) -> Result<IkSolution<N>, RobotError> {
        let target = checked_target(target)?;
        if let Some(seed) = seed {
            self.chain.check_configuration(seed)?;
        }
        let first = seed.map_or(self.middle, |s| self.clamped(*s));
        let mut best: Option<Attempt<N>> = None;
        let mut iterations = 0;
        for attempt in 0..self.settings.max_attempts.max(1) {
            let start = if attempt == 0 {
                first
            } else {
                self.random_configuration(rng)
            };
            let outcome = self.descend(&target, start);
            iterations += outcome.iterations;
            if outcome.converged {
                return Ok(self.solution(&outcome, iterations, attempt + 1));
            }
            if best.is_none_or(|b| outcome.cost < b.cost) {
                best = Some(outcome);
            }
        }
        Err(self.unreachable(best, self.settings.max_attempts.max(1)))
    }

    /// Up to `n_solutions` pairwise distinct configurations reaching `target` (no two closer than
    /// `distinct_tolerance` in every joint), from random starts drawn from `rng`; the attempts of
    /// `max_attempts` are shared, so fewer may come back. [`RobotError::Unreachable`] if none does.
    pub fn solve_many(
        &self,
        target: &Isometry3<f64>,
        n_solutions: usize,
        rng: &mut impl Rng,
    ) -> Result<Vec<IkSolution<N>>, RobotError> {
        let target = checked_target(target)?;
        let mut solutions: Vec<IkSolution<N>> = Vec::with_capacity(n_solutions);
        let mut best: Option<Attempt<N>> = None;
        let mut iterations = 0;
        let attempts = self.settings.max_attempts.max(1);
        for attempt in 0..attempts {
            if solutions.len() >= n_solutions {
                break;
            }
            let outcome = self.descend(&target, self.random_configuration(rng));
            iterations += outcome.iterations;
            if outcome.converged && self.is_new(&solutions, &outcome.q) {
                solutions.push(self.solution(&outcome, iterations, attempt + 1));
            }
            if best.is_none_or(|b| outcome.cost < b.cost) {
                best = Some(outcome);
            }
        }
        if solutions.is_empty() && n_solutions > 0 {
            return Err(self.unreachable(best, attempts));
        }
        Ok(solutions)
    }

    /// A configuration drawn uniformly within the limits (`[-pi, pi]` for continuous joints).
    pub fn random_configuration(&self, rng: &mut impl Rng) -> [f64; N] {
        std::array::from_fn(|i| {
            let (lo, hi) = self.chain.limits()[i].sampling_range();
            if hi > lo {
                rng.random_range(lo..=hi)
            } else {
                lo
            }
        })
    }

    fn is_new(&self, solutions: &[IkSolution<N>], q: &[f64; N]) -> bool {
        let tolerance = self.settings.distinct_tolerance;
        solutions
            .iter()
            .all(|s| s.q.iter().zip(q).any(|(a, b)| (a - b).abs() > tolerance))
    }

    fn clamped(&self, mut q: [f64; N]) -> [f64; N] {
        for (i, value) in q.iter_mut().enumerate() {
            *value = value.clamp(self.lower[i], self.upper[i]);
        }
        q
    }

    /// One Levenberg-Marquardt descent from `start`.
    fn descend(&self, target: &Isometry3<f64>, start: [f64; N]) -> Attempt<N> {
        let s = &self.settings;
        let mut q = start;
        let mut best_cost = f64::INFINITY;
        let mut since_best = 0;
        let mut outcome = Attempt {
            q,
            cost: f64::INFINITY,
            position_error: f64::INFINITY,
            orientation_error: f64::INFINITY,
            iterations: 0,
            converged: false,
        };
        for iteration in 0..s.max_iterations.max(1) {
            let (pose, jacobian) = self.chain.jacobian_unchecked(&q, &Point3::origin());
            let error = pose_error(target, &pose);
            let position_error = error.fixed_rows::<3>(0).norm();
            let orientation_error = error.fixed_rows::<3>(3).norm();
            let weighted = self.weighted(error);
            let cost = 0.5 * weighted.norm_squared();
            if cost < outcome.cost {
                outcome = Attempt {
                    q,
                    cost,
                    position_error,
                    orientation_error,
                    iterations: iteration + 1,
                    converged: false,
                };
            }
            outcome.iterations = iteration + 1;
            if position_error <= s.position_tolerance
                && orientation_error <= s.orientation_tolerance
            {
                outcome.converged = true;
                outcome.q = q;
                return self.normalised(outcome);
            }
            if cost < 0.95 * best_cost {
                best_cost = cost;
                since_best = 0;
            } else {
                since_best += 1;
                if since_best >= s.stall_iterations {
                    break;
                }
            }
            match self.step(&q, &jacobian, &weighted, cost) {
                Some(next) => q = next,
                None => break,
            }
        }
        outcome
    }

    /// The error with its orientation rows scaled by the orientation weight.
    #[inline]
    fn weighted(&self, mut error: Vector6<f64>) -> Vector6<f64> {
        error
            .fixed_rows_mut::<3>(3)
            .scale_mut(self.settings.orientation_weight);
        error
    }

    /// The damped, limit-avoiding, clamped step; `None` if the linear system cannot be solved.
    #[inline]
    fn step(
        &self,
        q: &[f64; N],
        jacobian: &SMatrix<f64, 6, N>,
        weighted_error: &Vector6<f64>,
        cost: f64,
    ) -> Option<[f64; N]> {
        let mut weighted_jacobian = *jacobian;
        weighted_jacobian
            .fixed_rows_mut::<3>(3)
            .scale_mut(self.settings.orientation_weight);
        let lambda = cost + self.settings.damping;
        let mut normal = weighted_jacobian.tr_mul(&weighted_jacobian);
        for i in 0..N {
            normal[(i, i)] += lambda;
        }
        let mut gradient: SVector<f64, N> = weighted_jacobian.tr_mul(weighted_error);
        if self.settings.limit_avoidance_gain > 0.0 {
            // lambda (J^T W J + lambda I)^-1 z is the damped null-space projection of z; it joins
            // the right-hand side, so it costs no extra solve. Fades out near the target.
            let fade = ((2.0 * cost).sqrt() / LIMIT_AVOIDANCE_FADE).min(1.0);
            gradient += self.limit_gradient(q) * (lambda * fade);
        }
        let step = normal.cholesky()?.solve(&gradient);
        Some(std::array::from_fn(|i| {
            (q[i] + step[i]).clamp(self.lower[i], self.upper[i])
        }))
    }

    /// The joint-limit gradient step of Liégeois (1977), `z = -k (q - q_mid) / half_range^2`.
    #[inline]
    fn limit_gradient(&self, q: &[f64; N]) -> SVector<f64, N> {
        let gain = self.settings.limit_avoidance_gain;
        SVector::<f64, N>::from_fn(|i, _| -gain * (q[i] - self.middle[i]) * self.limit_weight[i])
    }

    /// Wraps unbounded (continuous) joints into `(-pi, pi]`; the pose is unchanged.
    fn normalised(&self, mut attempt: Attempt<N>) -> Attempt<N> {
        use std::f64::consts::{PI, TAU};
        for (i, value) in attempt.q.iter_mut().enumerate() {
            if !(self.lower[i].is_finite() && self.upper[i].is_finite()) {
                *value = PI - (PI - *value).rem_euclid(TAU);
            }
        }
        attempt
    }

    fn solution(&self, attempt: &Attempt<N>, iterations: usize, attempts: usize) -> IkSolution<N> {
        IkSolution {
            q: attempt.q,
            position_error: attempt.position_error,
            orientation_error: attempt.orientation_error,
            iterations,
            attempts,
        }
    }

    fn unreachable(&self, best: Option<Attempt<N>>, attempts: usize) -> RobotError {
        let best = best.unwrap_or(Attempt {
            q: self.middle,
            cost: f64::INFINITY,
            position_error: f64::INFINITY,
            orientation_error: f64::INFINITY,
            iterations: 0,
            converged: false,
        });
        RobotError::Unreachable {
            frame: self.chain.chain().tip().to_owned(),
            position_error: best.position_error,
            orientation_error: best.orientation_error,
            attempts,
        }
    }
}

/// The pose error `[p* - p; log(R* R^T)]` of `current` relative to `target`, both in the root frame:
/// the position difference and the rotation vector that turns `current` into `target`.
#[inline]
pub fn pose_error(target: &Isometry3<f64>, current: &Isometry3<f64>) -> Vector6<f64> {
    let position = target.translation.vector - current.translation.vector;
    let rotation = rotation_vector(&(target.rotation * current.rotation.inverse()));
    Vector6::new(
        position.x, position.y, position.z, rotation.x, rotation.y, rotation.z,
    )
}

/// The rotation vector (axis times angle in `[0, pi]`) of a unit quaternion.
#[inline]
fn rotation_vector(rotation: &UnitQuaternion<f64>) -> Vector3<f64> {
    let (w, v) = if rotation.w < 0.0 {
        (-rotation.w, -rotation.imag())
    } else {
        (rotation.w, rotation.imag())
    };
    let sine = v.norm();
    if sine < 1e-12 {
        return v * 2.0;
    }
    v * (2.0 * sine.atan2(w) / sine)
}

/// `target` with its quaternion renormalised; [`RobotError::NonFiniteTarget`] for NaN, infinite or
/// zero components.
pub(crate) fn checked_target(target: &Isometry3<f64>) -> Result<Isometry3<f64>, RobotError> {
    let names = ["translation.x", "translation.y", "translation.z"];
    for (name, value) in names.iter().zip(target.translation.vector.iter()) {
        if !value.is_finite() {
            return Err(RobotError::NonFiniteTarget {
                component: (*name).to_owned(),
                value: *value,
            });
        }
    }
    let quaternion = target.rotation.into_inner();
    let norm = quaternion.norm();
    if !(norm.is_finite() && norm > 1e-9) {
        return Err(RobotError::NonFiniteTarget {
            component: "rotation".to_owned(),
            value: norm,
        });
    }
    Ok(Isometry3::from_parts(
        target.translation,
        UnitQuaternion::from_quaternion(quaternion),
    ))
}

#[cfg(test)]
mod tests {
    use nalgebra::Translation3;

    use super::*;

    #[test]
    fn rotation_vector_is_axis_times_angle() {
        let axis = Vector3::new(1.0, 2.0, -2.0).normalize();
        for angle in [1e-9, 0.3, 3.0, std::f64::consts::PI - 1e-9] {
            let rotation = UnitQuaternion::from_scaled_axis(axis * angle);
            assert!((rotation_vector(&rotation) - axis * angle).norm() < 1e-12);
        }
    }

    #[test]
    fn rotation_vector_takes_the_short_way_round() {
        let rotation =
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 1.5 * std::f64::consts::PI);
        let expected = Vector3::new(0.0, 0.0, -0.5 * std::f64::consts::PI);
        assert!((rotation_vector(&rotation) - expected).norm() < 1e-12);
    }

    #[test]
    fn pose_error_moves_current_onto_target() {
        let current = Isometry3::new(Vector3::new(0.1, 0.2, 0.3), Vector3::new(0.2, -0.1, 0.4));
        let target = Isometry3::new(Vector3::new(0.3, 0.1, 0.2), Vector3::new(-0.3, 0.2, 0.1));
        let error = pose_error(&target, &current);
        let step = UnitQuaternion::from_scaled_axis(error.fixed_rows::<3>(3).into_owned());
        assert!((step * current.rotation).angle_to(&target.rotation) < 1e-12);
        assert!(pose_error(&target, &target).norm() < 1e-15);
    }

    #[test]
    fn target_with_a_zero_quaternion_is_rejected() {
        let zero = Isometry3::from_parts(
            Translation3::identity(),
            UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(0.0, 0.0, 0.0, 0.0)),
        );
        assert!(matches!(
            checked_target(&zero),
            Err(RobotError::NonFiniteTarget { ref component, .. }) if component == "rotation"
        ));
    }
}
