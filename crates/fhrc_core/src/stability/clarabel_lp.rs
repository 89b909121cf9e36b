//! Eq. 4.2 solved by clarabel, the interior-point conic solver: the plain, unreduced margin LP (the
//! baseline the benchmark and the tests compare the reduced solver with) and the fallback for the
//! dense solver of [`super::minimax_lp`].

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
    SupportedConeT::{NonnegativeConeT, ZeroConeT},
};
use nalgebra::{Matrix6, Vector6};

use super::configuration::{ARM_JOINTS, GraspConfiguration, checked_pose};
use super::error::{StabilityError, require_finite};
use super::external_wrench::{ExternalWrench, com_in_base};
use super::grasp_lp::QUANTITIES;
use super::minimax_lp::{MinimaxSolution, RESIDUALS, UNKNOWNS};
use super::options::{CheckOptions, GripLimits};
use crate::task::ObjectDescription;

/// A column-compressed copy of the dense row-major `rows x cols` matrix `dense`, without zeros.
pub(crate) fn csc_from_dense(rows: usize, cols: usize, dense: &[f64]) -> CscMatrix<f64> {
    let mut colptr = Vec::with_capacity(cols + 1);
    let mut rowval = Vec::new();
    let mut nzval = Vec::new();
    colptr.push(0);
    for c in 0..cols {
        for r in 0..rows {
            let v = dense[r * cols + c];
            if v != 0.0 {
                rowval.push(r);
                nzval.push(v);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(rows, cols, colptr, rowval, nzval)
}

/// Quiet settings with data updates allowed (no presolve, no zero dropping).
pub(crate) fn quiet_settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        presolve_enable: false,
        ..DefaultSettings::default()
    }
}

/// Solves the LP `min q^T x` s.t. `A x + s = b`, `s` in `cones`; the solution if clarabel reports
/// (almost) solved.
pub(crate) fn solve_lp(
    q: &[f64],
    a: &CscMatrix<f64>,
    b: &[f64],
    cones: &[SupportedConeT<f64>],
) -> Option<Vec<f64>> {
    let n = q.len();
    let p = CscMatrix::zeros((n, n));
    let mut solver = DefaultSolver::new(&p, q, a, b, cones, quiet_settings()).ok()?;
    solver.solve();
    match solver.solution.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => Some(solver.solution.x.clone()),
        _ => None,
    }
}

/// `min_z max_k |d_k + a_k . z|` as a clarabel LP in `(z, s)`: the fallback of the dense solver.
pub(crate) fn minimax_clarabel(
    a: &[[f64; UNKNOWNS]; RESIDUALS],
    d: &[f64; RESIDUALS],
) -> Option<MinimaxSolution> {
    let cols = UNKNOWNS + 1;
    let mut dense = Vec::with_capacity(2 * RESIDUALS * cols);
    let mut b = Vec::with_capacity(2 * RESIDUALS);
    for (ak, dk) in a.iter().zip(d) {
        for sign in [1.0, -1.0] {
            dense.extend(ak.iter().map(|v| sign * v));
            dense.push(-1.0);
            b.push(-sign * dk);
        }
    }
    let mut q = vec![0.0; cols];
    q[UNKNOWNS] = 1.0;
    let matrix = csc_from_dense(2 * RESIDUALS, cols, &dense);
    let x = solve_lp(&q, &matrix, &b, &[NonnegativeConeT(2 * RESIDUALS)])?;
    let mut z = [0.0; UNKNOWNS];
    z.copy_from_slice(&x[..UNKNOWNS]);
    let residual = |k: usize| d[k] + a[k].iter().zip(&z).map(|(x, y)| x * y).sum::<f64>();
    let binding =
        (0..RESIDUALS).max_by(|&i, &j| residual(i).abs().total_cmp(&residual(j).abs()))?;
    Some(MinimaxSolution {
        z,
        value: residual(binding).abs(),
        binding,
        iterations: 0,
    })
}

/// The margin of Eq. 4.2 (as defined on [`Verdict`](super::Verdict)) for one operation wrench
/// `w_object` (object frame, about its origin), computed by clarabel on the plain formulation: the
/// variables are the grip wrenches `f_g,i` (6 per gripper, in `base`) and the margin `t`; the rows
/// are the 6 equalities `sum_i G_i f_g,i = -w_ext` and, for each of the 13 limited quantities
/// `x = A f_g,i (+ g_i)` of each gripper, `(hi - x) / h >= t` and `(x - lo) / h >= t`. Maximises `t`.
///
/// This is the baseline for [`PreparedGrasp`](super::PreparedGrasp): everything is set up from
/// scratch for every call. `None` if clarabel does not solve it.
///
/// # Complexity
/// One sparse interior-point solve, about 0.1-0.3 ms.
pub fn grasp_margin_clarabel(
    config: &GraspConfiguration,
    object: &ObjectDescription,
    w_object: &Vector6<f64>,
    limits: &GripLimits,
    options: &CheckOptions,
) -> Result<Option<f64>, StabilityError> {
    config.validate()?;
    limits.validate().map_err(|e| e.within("limits"))?;
    require_finite("wrench", w_object.as_slice())?;
    let pose = checked_pose("object_pose", &config.object_pose)?;
    let external = ExternalWrench::in_base(&pose, object, options)?;
    let w_ext = external.apply(w_object);
    let com = com_in_base(&pose, object);
    let n = config.grippers.len();
    let cols = 6 * n + 1;
    let rows = 6 + 2 * QUANTITIES * n;
    let mut lp = DenseLp {
        cols,
        dense: vec![0.0; rows * cols],
        b: vec![0.0; rows],
    };
    for (i, gripper) in config.grippers.iter().enumerate() {
        lp.add_gripper(i, gripper, &com.coords, limits, options);
    }
    let DenseLp { dense, mut b, .. } = lp;
    for r in 0..6 {
        b[r] = -w_ext[r];
    }
    let mut q = vec![0.0; cols];
    q[cols - 1] = -1.0;
    let matrix = csc_from_dense(rows, cols, &dense);
    let cones = [ZeroConeT(6), NonnegativeConeT(rows - 6)];
    Ok(solve_lp(&q, &matrix, &b, &cones).map(|x| x[cols - 1]))
}

/// The plain margin LP in `(f_g,1 .. f_g,n, t)`, dense row-major.
struct DenseLp {
    cols: usize,
    dense: Vec<f64>,
    b: Vec<f64>,
}

impl DenseLp {
    /// Gripper `i`'s block `G_i` of the equilibrium rows and its 26 normalised limit rows.
    fn add_gripper(
        &mut self,
        i: usize,
        gripper: &super::GripperState,
        com: &nalgebra::Vector3<f64>,
        limits: &GripLimits,
        options: &CheckOptions,
    ) {
        let cols = self.cols;
        let mut pose = gripper.pose;
        pose.rotation.renormalize();
        let mut grasp = Matrix6::identity();
        grasp
            .fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(pose.translation.vector - com).cross_matrix());
        for r in 0..6 {
            for c in 0..6 {
                self.dense[r * cols + 6 * i + c] = grasp[(r, c)];
            }
        }
        let rt = pose.rotation.to_rotation_matrix().into_inner().transpose();
        for q in 0..QUANTITIES {
            let (row, lo, hi) = quantity_row(gripper, &rt, limits, options, q);
            let h = (hi - lo) / 2.0;
            for (k, sign, bound) in [(0, 1.0, hi / h), (1, -1.0, -lo / h)] {
                let r = 6 + 2 * (QUANTITIES * i + q) + k;
                for (c, value) in row.iter().enumerate() {
                    self.dense[r * cols + 6 * i + c] = sign * value / h;
                }
                self.dense[r * cols + cols - 1] = 1.0;
                self.b[r] = bound;
            }
        }
    }
}

/// Row `q` of `[blockdiag(R^T, R^T); J^T]` and its interval (gravity torques moved to the bounds).
fn quantity_row(
    gripper: &super::GripperState,
    rt: &nalgebra::Matrix3<f64>,
    limits: &GripLimits,
    options: &CheckOptions,
    q: usize,
) -> ([f64; 6], f64, f64) {
    let mut row = [0.0; 6];
    if q < 6 {
        let offset = if q < 3 { 0 } else { 3 };
        for c in 0..3 {
            row[offset + c] = rt[(q % 3, c)];
        }
        return (row, limits.lower[q], limits.upper[q]);
    }
    let joint = q - 6;
    debug_assert!(joint < ARM_JOINTS);
    for (c, value) in row.iter_mut().enumerate() {
        *value = gripper.jacobian[(c, joint)];
    }
    let g = if options.arm_gravity {
        gripper.gravity_torque[joint]
    } else {
        0.0
    };
    let limit = gripper.effort_limit[joint];
    (row, -limit - g, limit - g)
}
