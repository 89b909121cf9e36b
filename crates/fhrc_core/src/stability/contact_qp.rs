//! The contact check of Eq. 4.3 (thesis §4.2.2; ARCHITECTURE §4): `min h^T h` subject to
//! `G h + w_ext = 0` with every point-contact force in its Coulomb friction cone and every robot
//! grasp's wrench in its grip box, solved by clarabel.
//!
//! Everything is in the object frame about the centre of mass. A point contact (environment region
//! point or robot press) at `p` with outward normal `n` carries a force `f` with
//! `f_n = -n . f >= 0` and `||f - f_n (-n)|| <= mu f_n`: a second-order cone (exact) or the
//! `k`-sided pyramid inscribed in it (conservative). A robot grasp is a wrench-box contact: its
//! wrench `g` in the gripper frame satisfies `f- <= g <= f+` ([`GripLimits`]), the same box as in
//! Eq. 4.2. The joints' torque limits are ignored here, as in the thesis (§4.2.2).

use std::f64::consts::PI;
use std::fmt;

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
    SupportedConeT::{NonnegativeConeT, SecondOrderConeT, ZeroConeT},
};
use nalgebra::{Isometry3, Matrix3, Vector3, Vector6};

use super::clarabel_lp::quiet_settings;
use super::configuration::{ContactConfiguration, ContactPoint, checked_pose};
use super::conic_model::{ConicOutcome, first_failure, operation_wrenches};
use super::error::{StabilityError, require_finite};
use super::external_wrench::ExternalWrench;
use super::options::{CheckOptions, FrictionModel, GripLimits};
use super::verdict::{UnstableReason, Verdict};
use crate::task::{ModelledOperation, ObjectDescription};

/// A contact configuration prepared for Eq. 4.3: the QP is set up (and factorised symbolically) once;
/// each wrench only rewrites the equality's right-hand side.
///
/// # Complexity
/// Set-up O(contacts); per wrench one interior-point solve on `3 np + 6 ng` variables.
pub struct PreparedContacts {
    solver: Qp,
    b: Vec<f64>,
    external: ExternalWrench,
    force_model: crate::task::ForceModel,
}

impl fmt::Debug for PreparedContacts {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("PreparedContacts")
            .field("rows", &self.b.len())
            .field("external", &self.external)
            .finish_non_exhaustive()
    }
}

/// The set-up QP.
enum Qp {
    /// No contact at all: stable only under a zero external wrench.
    NoContacts,
    /// clarabel refused the problem (reported as inconclusive).
    Failed,
    /// Ready to solve.
    Ready(Box<DefaultSolver<f64>>),
}

/// The QP's constraint rows, built column by column block.
struct QpRows {
    columns: usize,
    equality: Vec<Vec<(usize, f64)>>,
    nonnegative: Vec<(Vec<(usize, f64)>, f64)>,
    second_order: Vec<Vec<(usize, f64)>>,
}

impl PreparedContacts {
    /// Validates the input and sets up the QP.
    pub fn new(
        config: &ContactConfiguration,
        object: &ObjectDescription,
        limits: &GripLimits,
        options: &CheckOptions,
    ) -> Result<Self, StabilityError> {
        config.validate()?;
        limits.validate().map_err(|e| e.within("limits"))?;
        let external = ExternalWrench::in_object_frame(&config.object_pose, object, options)?;
        let com = object.centre_of_mass.coords;
        let mut rows = QpRows::new();
        let points = config
            .environment
            .iter()
            .flat_map(|r| &r.points)
            .chain(&config.presses);
        for point in points {
            rows.add_point(point, &com, options.friction_model);
        }
        for (g, (_, pose)) in config.grasps.iter().enumerate() {
            let pose = checked_pose(&format!("grasps[{g}]"), pose)?;
            rows.add_grasp(&pose, &com, limits);
        }
        let (solver, b) = rows.into_solver();
        Ok(Self {
            solver,
            b,
            external,
            force_model: options.force_model,
        })
    }

    /// Eq. 4.3 for one operation wrench (object frame, about its origin): `Some(h^T h)` at the optimum
    /// when feasible; `Err(reason)` when infeasible or inconclusive.
    pub fn solve(
        &mut self,
        w_object: &Vector6<f64>,
    ) -> Result<Result<f64, UnstableReason>, StabilityError> {
        require_finite("wrench", w_object.as_slice())?;
        Ok(self.solve_checked(w_object))
    }

    fn solve_checked(&mut self, w_object: &Vector6<f64>) -> Result<f64, UnstableReason> {
        let w_ext = self.external.apply(w_object);
        let solver = match &mut self.solver {
            Qp::Ready(solver) => solver,
            Qp::Failed => return Err(UnstableReason::Inconclusive),
            Qp::NoContacts if w_ext.norm() <= 1e-12 => return Ok(0.0),
            Qp::NoContacts => return Err(UnstableReason::ContactInfeasible),
        };
        for r in 0..6 {
            self.b[r] = -w_ext[r];
        }
        if solver.update_b(&self.b).is_err() {
            return Err(UnstableReason::Inconclusive);
        }
        solver.solve();
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => Ok(2.0 * solver.solution.obj_val),
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                Err(UnstableReason::ContactInfeasible)
            }
            _ => Err(UnstableReason::Inconclusive),
        }
    }

    /// Eq. 4.3 under every wrench of `wrenches`, stopping at the first failure. A stable verdict has
    /// margin 0 (Eq. 4.3 is a feasibility problem; it measures no margin).
    pub fn check_wrenches(&mut self, wrenches: &[Vector6<f64>]) -> Result<Verdict, StabilityError> {
        Ok(self.conic_outcome(wrenches)?.verdict)
    }

    /// Eq. 4.3 for `operation` under the force model the configuration was prepared with.
    pub fn check_operation(
        &mut self,
        operation: &ModelledOperation,
    ) -> Result<Verdict, StabilityError> {
        let wrenches = operation_wrenches(operation, self.force_model);
        self.check_wrenches(&wrenches)
    }

    pub(crate) fn conic_outcome(
        &mut self,
        wrenches: &[Vector6<f64>],
    ) -> Result<ConicOutcome, StabilityError> {
        for (i, w) in wrenches.iter().enumerate() {
            require_finite(&format!("wrenches[{i}]"), w.as_slice())?;
        }
        let mut outcome =
            first_failure(wrenches.len(), |i| match self.solve_checked(&wrenches[i]) {
                Ok(_) => (0.0, UnstableReason::ContactInfeasible),
                Err(reason) => (f64::NEG_INFINITY, reason),
            });
        if let Verdict::Stable { .. } = outcome.verdict {
            outcome.verdict = Verdict::Stable { margin: 0.0 };
        }
        Ok(outcome)
    }
}

/// The contact check of Eq. 4.3 for one configuration and one operation under `options`
/// ([`PreparedContacts::new`] then [`PreparedContacts::check_operation`]).
pub fn check_contacts(
    config: &ContactConfiguration,
    object: &ObjectDescription,
    operation: &ModelledOperation,
    limits: &GripLimits,
    options: &CheckOptions,
) -> Result<Verdict, StabilityError> {
    PreparedContacts::new(config, object, limits, options)?.check_operation(operation)
}

/// Two unit tangents `t1, t2` with `(t1, t2, n)` right-handed.
fn tangents(n: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let helper = if n.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let t1 = n.cross(&helper).normalize();
    (t1, n.cross(&t1))
}

fn sparse(offset: usize, v: &Vector3<f64>) -> Vec<(usize, f64)> {
    (0..3).map(|c| (offset + c, v[c])).collect()
}

impl QpRows {
    fn new() -> Self {
        Self {
            columns: 0,
            equality: vec![Vec::new(); 6],
            nonnegative: Vec::new(),
            second_order: Vec::new(),
        }
    }

    /// Columns `[I; [p - c]x]` and the friction rows of one point contact.
    fn add_point(&mut self, point: &ContactPoint, com: &Vector3<f64>, model: FrictionModel) {
        let c0 = self.columns;
        self.columns += 3;
        let moment = (point.position.coords - com).cross_matrix();
        for c in 0..3 {
            self.equality[c].push((c0 + c, 1.0));
            for r in 0..3 {
                self.equality[3 + r].push((c0 + c, moment[(r, c)]));
            }
        }
        let inward = -point.normal.normalize();
        let (t1, t2) = tangents(&inward);
        let mu = point.friction;
        self.nonnegative.push((sparse(c0, &-inward), 0.0));
        match model {
            FrictionModel::Cone => {
                self.second_order.push(sparse(c0, &(-mu * inward)));
                self.second_order.push(sparse(c0, &-t1));
                self.second_order.push(sparse(c0, &-t2));
            }
            FrictionModel::Pyramid { sides } => {
                let apothem = mu * (PI / sides as f64).cos();
                for j in 0..sides {
                    let phi = (2 * j + 1) as f64 * PI / sides as f64;
                    let facet = phi.cos() * t1 + phi.sin() * t2;
                    self.nonnegative
                        .push((sparse(c0, &(facet - apothem * inward)), 0.0));
                }
            }
        }
    }

    /// Columns `[[R, 0], [[p - c]x R, R]]` and the box rows of one grasp.
    fn add_grasp(&mut self, pose: &Isometry3<f64>, com: &Vector3<f64>, limits: &GripLimits) {
        let c0 = self.columns;
        self.columns += 6;
        let rotation: Matrix3<f64> = pose.rotation.to_rotation_matrix().into_inner();
        let moment = (pose.translation.vector - com).cross_matrix() * rotation;
        for r in 0..3 {
            for c in 0..3 {
                self.equality[r].push((c0 + c, rotation[(r, c)]));
                self.equality[3 + r].push((c0 + c, moment[(r, c)]));
                self.equality[3 + r].push((c0 + 3 + c, rotation[(r, c)]));
            }
        }
        for c in 0..6 {
            self.nonnegative
                .push((vec![(c0 + c, 1.0)], limits.upper[c]));
            self.nonnegative
                .push((vec![(c0 + c, -1.0)], -limits.lower[c]));
        }
    }

    /// The clarabel QP (or why there is none) and the right-hand side `b`.
    fn into_solver(self) -> (Qp, Vec<f64>) {
        let n = self.columns;
        let nonneg = self.nonnegative.len();
        let rows = 6 + nonneg + self.second_order.len();
        let mut b = vec![0.0; rows];
        for (k, (_, bound)) in self.nonnegative.iter().enumerate() {
            b[6 + k] = *bound;
        }
        if n == 0 {
            return (Qp::NoContacts, b);
        }
        let (mut i, mut j, mut v) = (Vec::new(), Vec::new(), Vec::new());
        let all = self
            .equality
            .iter()
            .chain(self.nonnegative.iter().map(|(r, _)| r));
        for (r, entries) in all.chain(&self.second_order).enumerate() {
            for (c, value) in entries {
                i.push(r);
                j.push(*c);
                v.push(*value);
            }
        }
        let mut cones: Vec<SupportedConeT<f64>> = vec![ZeroConeT(6)];
        if nonneg > 0 {
            cones.push(NonnegativeConeT(nonneg));
        }
        cones.extend((0..self.second_order.len() / 3).map(|_| SecondOrderConeT(3)));
        let a = CscMatrix::new_from_triplets(rows, n, i, j, v);
        let p = CscMatrix::identity(n);
        let q = vec![0.0; n];
        match DefaultSolver::new(&p, &q, &a, &b, &cones, quiet_settings()) {
            Ok(solver) => (Qp::Ready(Box::new(solver)), b),
            Err(_) => (Qp::Failed, b),
        }
    }
}
