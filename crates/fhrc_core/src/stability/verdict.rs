//! Outcomes of the stability checks as values (STYLE: outcome is a value, bad input is an error).

use serde::{Deserialize, Serialize};

/// Which side of an interval a constraint hits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Bound {
    /// The lower limit (`f-`, `-tau_max`).
    Lower,
    /// The upper limit (`f+`, `+tau_max`).
    Upper,
}

/// Why a configuration cannot resist a wrench.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum UnstableReason {
    /// A grip wrench component (gripper frame, `[Px, Py, Pz, Rx, Ry, Rz]`) leaves its box (Eq. 4.2).
    GripLimit {
        /// Index of the gripper in the configuration.
        gripper: usize,
        /// Component 0..6.
        component: usize,
        /// Which limit.
        bound: Bound,
    },
    /// A joint torque leaves its effort limits (Eq. 4.2).
    JointEffort {
        /// Index of the gripper (arm) in the configuration.
        gripper: usize,
        /// Joint 0..7 of that arm.
        joint: usize,
        /// Which limit.
        bound: Bound,
    },
    /// No contact forces in the friction cones (and grip boxes) balance the wrench (Eq. 4.3).
    ContactInfeasible,
    /// The solver stopped without a verdict (iteration limit, numerical trouble); reported as
    /// unstable so that the planner never relies on an unproven configuration.
    Inconclusive,
}

/// The outcome of a stability check (thesis §4.2).
///
/// For the grasp check (Eq. 4.2) `margin` is the optimum of the margin LP: the largest `t` for
/// which some grip wrenches satisfying the equilibrium keep every limit with slack `t`, each slack
/// measured as a fraction of its interval's half-width (`(upper - x) / h >= t` and
/// `(x - lower) / h >= t`, `h = (upper - lower) / 2`). So `margin` is in `(-inf, 1]`: 1 when every
/// quantity can sit at its interval's centre, 0 on the boundary, negative when some limit must be
/// exceeded by that fraction. Stable iff `margin >= -MARGIN_TOLERANCE`. Under the conic model the
/// margin is the smallest over the primitive forces. For the contact check (Eq. 4.3, a feasibility
/// problem with a force-minimising objective) the margin is reported as 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "verdict", rename_all = "snake_case")]
pub enum Verdict {
    /// The configuration resists every checked wrench.
    Stable {
        /// The stability margin (see the type's documentation).
        margin: f64,
    },
    /// The configuration fails for at least one wrench.
    Unstable {
        /// Index of the first failing primitive force (`None` when no single primitive applies);
        /// one past the last primitive for the weight alone (`CheckOptions::at_rest`).
        failing_primitive: Option<usize>,
        /// Why it fails (for the grasp check: the binding limit at the margin LP's optimum).
        reason: UnstableReason,
    },
}

/// Stable iff the margin is at least `-MARGIN_TOLERANCE` (rounding of the LP solution).
pub const MARGIN_TOLERANCE: f64 = 1e-9;

impl Verdict {
    /// Whether the verdict is [`Verdict::Stable`].
    pub fn is_stable(&self) -> bool {
        matches!(self, Self::Stable { .. })
    }

    /// The margin of a stable verdict.
    pub fn margin(&self) -> Option<f64> {
        match self {
            Self::Stable { margin } => Some(*margin),
            Self::Unstable { .. } => None,
        }
    }
}
