//! The grasp check of Eq. 4.2 (thesis §4.2.1; ARCHITECTURE §4), prepared once per configuration and
//! solved per wrench.
//!
//! # Formulation and signs
//! `f_g,i` is the wrench applied BY gripper `i` ON the object, `[f; tau]` in `base` about the gripper
//! origin `p_i`. `G_i = [[I, 0], [[p_i - c]x, I]]` moves it to the centre of mass `c`, and equilibrium
//! is `sum_i G_i f_g,i = -w_ext` with `w_ext` from [`ExternalWrench::in_base`]. The arm must produce
//! `tau_i = J_i^T f_g,i (+ g_i)` within `[-tau_max, tau_max]` (the torque equalities of Eq. 4.2
//! substituted), and the grip must hold `f- <= blockdiag(R_i^T, R_i^T) f_g,i <= f+` (gripper frame).
//! For example, a gripper at the centre of mass with its z axis up must push with `+m g` along its z
//! (the palm carries the weight), within `f+_z = 100 N`; with z down the fingers must pull with
//! `-m g` along z, within `f-_z = -13 N`.
//!
//! # Reduction
//! Write `u_i = G_i f_g,i` (gripper i's wrench about the centre of mass). Each gripper has 13 limited
//! quantities `x = M_i u_i + o_i`, `M_i = [blockdiag(R_i^T, R_i^T); J_i^T] G_i^{-1}`, in intervals
//! `[lo, hi]`; normalised, `r = (x - (lo + hi) / 2) / h` must satisfy `|r| <= 1`, and the margin is
//! `1 - max |r|`. Unimanual: `u_1 = -w_ext` is unique (G_1 is invertible), so the check is 13 dot
//! products and no LP at all. Bimanual: `u_1 = -w/2 + z`, `u_2 = -w/2 - z` parametrise the
//! equilibrium exactly (the null space of `[G_1, G_2]`), and the margin LP becomes
//! `1 - min_z max_k |d_k + a_k . z|` with 26 residuals whose `a_k` are fixed per configuration and
//! `d = D w + d0` changes with the wrench ([`super::minimax_lp`]).

use nalgebra::{Matrix6, Point3, SMatrix, SVector, Vector6};

use super::clarabel_lp::minimax_clarabel;
use super::configuration::{ARM_JOINTS, GraspConfiguration, GripperState, checked_pose};
use super::error::{StabilityError, require_finite};
use super::external_wrench::{ExternalWrench, com_in_base};
use super::minimax_lp::{Minimax, RESIDUALS, UNKNOWNS, solve_minimax};
use super::options::{CheckOptions, GripLimits};
use super::verdict::{Bound, UnstableReason};
use crate::task::{ForceModel, ObjectDescription};

/// Limited quantities per gripper: 6 grip-box components, then 7 joint torques.
pub const QUANTITIES: usize = 6 + ARM_JOINTS;

type Rows = SMatrix<f64, QUANTITIES, 6>;
type Column = SVector<f64, QUANTITIES>;

/// The margin of one wrench and the binding limit (see [`PreparedGrasp::margin`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WrenchMargin {
    /// The margin-LP optimum (see [`Verdict`](super::Verdict)); stable iff `>= -MARGIN_TOLERANCE`.
    pub margin: f64,
    /// The limit that binds at the optimum (for an unstable wrench: the violated one).
    pub binding: UnstableReason,
}

/// A grasp configuration prepared for Eq. 4.2: everything that does not depend on the operation
/// wrench, computed once (the reduced constraint rows, the external-wrench map), so that each
/// primitive force costs one 26x6 (13x6 unimanual) product plus, bimanual, one small dense LP.
///
/// # Complexity
/// Preparation O(1) (a few 13x6x6 products). Per wrench: unimanual about 160 flops; bimanual
/// O(iterations * 400) flops, warm-started from the previous wrench's optimum.
#[derive(Debug, Clone)]
pub struct PreparedGrasp {
    kind: Kind,
    force_model: ForceModel,
    at_rest: bool,
    /// The margin and binding limit under a zero operation wrench (the weight alone), solved
    /// once: it does not depend on the operation.
    pub(crate) rest: std::sync::OnceLock<(f64, UnstableReason)>,
}

#[derive(Debug, Clone)]
enum Kind {
    Unimanual(Box<Unimanual>),
    Bimanual(Box<Bimanual>),
}

/// `r = map * w_object + offset` (13 residuals).
#[derive(Debug, Clone)]
struct Unimanual {
    map: Rows,
    offset: Column,
}

/// `d = map * w_object + offset`, residuals `d + a z`.
#[derive(Debug, Clone)]
struct Bimanual {
    a: [[f64; UNKNOWNS]; RESIDUALS],
    map: SMatrix<f64, RESIDUALS, 6>,
    offset: SVector<f64, RESIDUALS>,
}

/// One gripper's normalised rows: `r = scaled * u - centre`.
struct GripperRows {
    scaled: Rows,
    centre: Column,
}

impl PreparedGrasp {
    /// Validates the input and prepares the configuration (see the module documentation).
    pub fn new(
        config: &GraspConfiguration,
        object: &ObjectDescription,
        limits: &GripLimits,
        options: &CheckOptions,
    ) -> Result<Self, StabilityError> {
        config.validate()?;
        limits.validate().map_err(|e| e.within("limits"))?;
        let external = ExternalWrench::in_base(&config.object_pose, object, options)?;
        let com = com_in_base(&checked_pose("object_pose", &config.object_pose)?, object);
        let rows: Vec<GripperRows> = config
            .grippers
            .iter()
            .map(|g| gripper_rows(g, &com, limits, options))
            .collect();
        let kind = match rows.as_slice() {
            [one] => unimanual(one, &external),
            [first, second] => bimanual(first, second, &external),
            _ => unreachable!("validate() allows one or two grippers"),
        };
        Ok(Self {
            kind,
            force_model: options.force_model,
            at_rest: options.checks_rest(),
            rest: std::sync::OnceLock::new(),
        })
    }

    /// Number of grippers (1 or 2).
    pub fn gripper_count(&self) -> usize {
        match self.kind {
            Kind::Unimanual(_) => 1,
            Kind::Bimanual(_) => 2,
        }
    }

    /// The force model the configuration was prepared with.
    pub fn force_model(&self) -> ForceModel {
        self.force_model
    }

    /// Whether [`check_operation`](Self::check_operation) also checks the weight alone (the force
    /// cone's apex, [`CheckOptions::checks_rest`]).
    pub fn checks_rest(&self) -> bool {
        self.at_rest
    }

    /// The margin of Eq. 4.2 for one operation wrench `w_object` (about the object-frame origin, in
    /// the object frame, e.g. one of `ModelledOperation::primitives_object`).
    pub fn margin(&self, w_object: &Vector6<f64>) -> Result<WrenchMargin, StabilityError> {
        require_finite("wrench", w_object.as_slice())?;
        Ok(self.margin_from(w_object, &mut [0.0; UNKNOWNS]))
    }

    /// [`PreparedGrasp::margin`] for a checked wrench, warm-starting the bimanual LP at `start` and
    /// leaving its optimum there.
    pub(crate) fn margin_from(
        &self,
        w_object: &Vector6<f64>,
        start: &mut [f64; UNKNOWNS],
    ) -> WrenchMargin {
        match &self.kind {
            Kind::Unimanual(u) => unimanual_margin(&(u.map * w_object + u.offset)),
            Kind::Bimanual(b) => {
                let d: [f64; RESIDUALS] = (b.map * w_object + b.offset).into();
                bimanual_margin(&b.a, &d, start)
            }
        }
    }
}

fn gripper_rows(
    gripper: &GripperState,
    com: &Point3<f64>,
    limits: &GripLimits,
    options: &CheckOptions,
) -> GripperRows {
    let mut pose = gripper.pose;
    pose.rotation.renormalize();
    let rt = pose.rotation.to_rotation_matrix().into_inner().transpose();
    let lever = pose.translation.vector - com.coords;
    let mut g_inverse = Matrix6::identity();
    g_inverse
        .fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(-lever.cross_matrix()));
    let mut quantities = Rows::zeros();
    quantities.fixed_view_mut::<3, 3>(0, 0).copy_from(&rt);
    quantities.fixed_view_mut::<3, 3>(3, 3).copy_from(&rt);
    quantities
        .fixed_view_mut::<ARM_JOINTS, 6>(6, 0)
        .copy_from(&gripper.jacobian.transpose());
    let map = quantities * g_inverse;
    let (lo, hi) = intervals(gripper, limits, options);
    let half = (hi - lo) / 2.0;
    let mut scaled = map;
    for (k, mut row) in scaled.row_iter_mut().enumerate() {
        row /= half[k];
    }
    let centre = ((hi + lo) / 2.0).component_div(&half);
    GripperRows { scaled, centre }
}

/// The quantities' intervals, with the arm's gravity torques moved to the bounds
/// (`lo <= J^T f + g <= hi` iff `lo - g <= J^T f <= hi - g`).
fn intervals(
    gripper: &GripperState,
    limits: &GripLimits,
    options: &CheckOptions,
) -> (Column, Column) {
    let mut lo = Column::zeros();
    let mut hi = Column::zeros();
    for k in 0..6 {
        lo[k] = limits.lower[k];
        hi[k] = limits.upper[k];
    }
    for j in 0..ARM_JOINTS {
        let g = if options.arm_gravity {
            gripper.gravity_torque[j]
        } else {
            0.0
        };
        lo[6 + j] = -gripper.effort_limit[j] - g;
        hi[6 + j] = gripper.effort_limit[j] - g;
    }
    (lo, hi)
}

/// `u = -(T w + w_g)`, so `r = -S T w - (S w_g + e)`.
fn unimanual(rows: &GripperRows, external: &ExternalWrench) -> Kind {
    let map = -(rows.scaled * external.map);
    let offset = -(rows.scaled * external.weight + rows.centre);
    Kind::Unimanual(Box::new(Unimanual { map, offset }))
}

/// `u_1 = -w/2 + z`, `u_2 = -w/2 - z`: `a = [S_1; -S_2]`, `d = -[S_1; S_2] w / 2 - [e_1; e_2]`.
fn bimanual(first: &GripperRows, second: &GripperRows, external: &ExternalWrench) -> Kind {
    let mut a = [[0.0; UNKNOWNS]; RESIDUALS];
    let mut stacked = SMatrix::<f64, RESIDUALS, 6>::zeros();
    let mut centres = SVector::<f64, RESIDUALS>::zeros();
    for (g, (rows, sign)) in [(first, 1.0), (second, -1.0)].into_iter().enumerate() {
        for q in 0..QUANTITIES {
            let k = g * QUANTITIES + q;
            for c in 0..UNKNOWNS {
                a[k][c] = sign * rows.scaled[(q, c)];
                stacked[(k, c)] = rows.scaled[(q, c)];
            }
            centres[k] = rows.centre[q];
        }
    }
    let map = -0.5 * stacked * external.map;
    let offset = -0.5 * stacked * external.weight - centres;
    Kind::Bimanual(Box::new(Bimanual { a, map, offset }))
}

fn unimanual_margin(r: &Column) -> WrenchMargin {
    let (k, value) = r.iter().enumerate().fold((0, -1.0), |best, (k, v)| {
        if v.abs() > best.1 { (k, v.abs()) } else { best }
    });
    WrenchMargin {
        margin: 1.0 - value,
        binding: reason(k, r[k]),
    }
}

fn bimanual_margin(
    a: &[[f64; UNKNOWNS]; RESIDUALS],
    d: &[f64; RESIDUALS],
    start: &mut [f64; UNKNOWNS],
) -> WrenchMargin {
    let problem = Minimax { a, d };
    let solution = solve_minimax(&problem, start).or_else(|| minimax_clarabel(a, d));
    match solution {
        Some(solution) => {
            *start = solution.z;
            let k = solution.binding;
            let r = d[k]
                + a[k]
                    .iter()
                    .zip(&solution.z)
                    .map(|(x, y)| x * y)
                    .sum::<f64>();
            WrenchMargin {
                margin: 1.0 - solution.value,
                binding: reason(k, r),
            }
        }
        None => WrenchMargin {
            margin: f64::NEG_INFINITY,
            binding: UnstableReason::Inconclusive,
        },
    }
}

/// The limit of residual `k` (gripper `k / 13`, quantity `k % 13`), on the side of `residual`'s sign.
fn reason(k: usize, residual: f64) -> UnstableReason {
    let gripper = k / QUANTITIES;
    let quantity = k % QUANTITIES;
    let bound = if residual >= 0.0 {
        Bound::Upper
    } else {
        Bound::Lower
    };
    if quantity < 6 {
        UnstableReason::GripLimit {
            gripper,
            component: quantity,
            bound,
        }
    } else {
        UnstableReason::JointEffort {
            gripper,
            joint: quantity - 6,
            bound,
        }
    }
}
