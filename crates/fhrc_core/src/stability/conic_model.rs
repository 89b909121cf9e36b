//! The conic model in the stability checks (thesis §4.1.2, §4.2.1 "Stability Check Using Conic
//! Model"): a configuration is stable for an operation iff it is stable under every primitive force
//! and, with the weight included, under the weight alone (the cone's apex, `CheckOptions::at_rest`);
//! checking stops at the first failure.

use std::borrow::Cow;

use nalgebra::Vector6;

use super::configuration::GraspConfiguration;
use super::error::{StabilityError, require_finite};
use super::grasp_lp::PreparedGrasp;
use super::minimax_lp::UNKNOWNS;
use super::options::{CheckOptions, GripLimits};
use super::verdict::{MARGIN_TOLERANCE, UnstableReason, Verdict};
use crate::task::wrench_to_object_frame;
use crate::task::{ForceModel, ModelledOperation, ObjectDescription, idealized_wrench};

/// The wrenches a configuration must resist for `operation` under `model`, in the object frame about
/// its origin: the `nF` primitive forces (conic, thesis §4.1.2) or the one axis wrench (idealized,
/// §4.1.1), then, when `at_rest`, the zero operation wrench (the cone's apex: the weight alone),
/// at index `nF` (1 for the idealized model).
pub fn operation_wrenches(
    operation: &ModelledOperation,
    model: ForceModel,
    at_rest: bool,
) -> Cow<'_, [Vector6<f64>]> {
    let mut wrenches = match model {
        ForceModel::Conic if !at_rest => return Cow::Borrowed(&operation.primitives_object),
        ForceModel::Conic => operation.primitives_object.clone(),
        ForceModel::Idealized => vec![wrench_to_object_frame(
            &operation.operation.pose,
            &idealized_wrench(&operation.model),
        )],
    };
    if at_rest {
        wrenches.push(Vector6::zeros());
    }
    Cow::Owned(wrenches)
}

/// Whether `w` is the zero operation wrench (the weight alone), whose problem depends only on the
/// configuration, so the prepared configurations solve it once.
pub(crate) fn is_zero(w: &Vector6<f64>) -> bool {
    w.iter().all(|v| *v == 0.0)
}

/// What a conic-model check found, with the numbers the batch reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ConicOutcome {
    pub verdict: Verdict,
    /// The smallest margin over the primitives checked (the failing one's when unstable).
    pub margin: f64,
    /// Primitive-force problems solved.
    pub solved: usize,
}

/// Runs `check` on primitives `0..count` until one fails (margin below `-MARGIN_TOLERANCE`).
///
/// # Complexity
/// At most `count` calls of `check`.
pub(crate) fn first_failure(
    count: usize,
    mut check: impl FnMut(usize) -> (f64, UnstableReason),
) -> ConicOutcome {
    let mut margin = f64::INFINITY;
    for i in 0..count {
        let (m, reason) = check(i);
        margin = margin.min(m);
        if m < -MARGIN_TOLERANCE {
            let verdict = Verdict::Unstable {
                failing_primitive: Some(i),
                reason,
            };
            return ConicOutcome {
                verdict,
                margin,
                solved: i + 1,
            };
        }
    }
    ConicOutcome {
        verdict: Verdict::Stable { margin },
        margin,
        solved: count,
    }
}

impl PreparedGrasp {
    /// Eq. 4.2 under every wrench of `wrenches` (object frame, about its origin), stopping at the
    /// first failure; the bimanual LP is warm-started from one wrench's optimum to the next.
    /// An empty list is stable with margin `+inf`.
    pub fn check_wrenches(&self, wrenches: &[Vector6<f64>]) -> Result<Verdict, StabilityError> {
        Ok(self.conic_outcome(wrenches)?.verdict)
    }

    /// Eq. 4.2 for `operation` under the force model the configuration was prepared with.
    pub fn check_operation(
        &self,
        operation: &ModelledOperation,
    ) -> Result<Verdict, StabilityError> {
        self.check_wrenches(&operation_wrenches(
            operation,
            self.force_model(),
            self.checks_rest(),
        ))
    }

    pub(crate) fn conic_outcome(
        &self,
        wrenches: &[Vector6<f64>],
    ) -> Result<ConicOutcome, StabilityError> {
        for (i, w) in wrenches.iter().enumerate() {
            require_finite(&format!("wrenches[{i}]"), w.as_slice())?;
        }
        let mut start = [0.0; UNKNOWNS];
        let mut reused = 0;
        let mut outcome = first_failure(wrenches.len(), |i| {
            let mut solve = || {
                let m = self.margin_from(&wrenches[i], &mut start);
                (m.margin, m.binding)
            };
            if !is_zero(&wrenches[i]) {
                return solve();
            }
            if let Some(known) = self.rest.get() {
                reused += 1;
                return *known;
            }
            *self.rest.get_or_init(solve)
        });
        outcome.solved -= reused;
        Ok(outcome)
    }
}

/// The grasp check of Eq. 4.2 for one configuration and one operation under `options.force_model`
/// (thesis §4.2.1): [`PreparedGrasp::new`] then [`PreparedGrasp::check_operation`].
///
/// # Complexity
/// O(nF) small problems; prepare once with [`PreparedGrasp`] to check many operations.
pub fn check_grasp(
    config: &GraspConfiguration,
    object: &ObjectDescription,
    operation: &ModelledOperation,
    limits: &GripLimits,
    options: &CheckOptions,
) -> Result<Verdict, StabilityError> {
    PreparedGrasp::new(config, object, limits, options)?.check_operation(operation)
}
