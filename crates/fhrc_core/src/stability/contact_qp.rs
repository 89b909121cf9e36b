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
use super::conic_model::{ConicOutcome, first_failure, is_zero, operation_wrenches};
use super::error::{StabilityError, require_finite};
use super::external_wrench::ExternalWrench;
use super::hull::in_hull;
use super::options::{CheckOptions, FrictionModel, GripLimits};
use super::verdict::{UnstableReason, Verdict};
use crate::task::{ModelledOperation, ObjectDescription};

/// A contact configuration prepared for Eq. 4.3: the QP is set up (and factorised symbolically) once;
/// each wrench only rewrites the equality's right-hand side. The environment points are first
/// reduced exactly to the vertices of their coplanar groups' convex hulls
/// ([`reduce_coplanar_points`]), so a board on a table costs 4 point contacts however finely its
/// region is discretised.
///
/// # Complexity
/// Set-up O(contacts); per wrench one interior-point solve on `3 np + 6 ng` variables.
pub struct PreparedContacts {
    solver: Qp,
    b: Vec<f64>,
    external: ExternalWrench,
    force_model: crate::task::ForceModel,
    /// Whether operations are also checked under the weight alone (`CheckOptions::checks_rest`).
    at_rest: bool,
    /// The QP's verdict under a zero operation wrench (the weight alone), solved once.
    rest: Option<Result<(), UnstableReason>>,
    /// Infeasibility certificates of the solves found infeasible so far (at most
    /// `MAX_CERTIFICATES`).
    certificates: Vec<Certificate>,
    /// External wrenches (with the weight) the configuration is known to resist (at most
    /// `MAX_HELD`).
    held: Vec<Vector6<f64>>,
    /// Whether the configuration has no grasp: then the wrenches it resists form a convex cone.
    conic: bool,
}

/// Resisted wrenches kept per configuration (the first ones).
const MAX_HELD: usize = 64;

/// A Farkas certificate of one infeasible solve of Eq. 4.3: clarabel's dual `z` of the equality rows
/// `G h = -w_ext` (`lambda`), and `lambda . w_ext` of that solve.
///
/// clarabel solves `A x + s = b`, `s` in the cone `K`, and reports primal infeasibility with a `z`
/// such that `A^T z = 0`, `z` in the dual cone and `b^T z < 0`. The wrench enters only `b`'s first
/// six entries, `-w_ext`; so for another wrench `w'`, `b'^T z = b^T z + lambda . (w_ext - w'_ext)`,
/// and when `lambda . w'_ext >= lambda . w_ext` the same `z` proves `w'` infeasible, at least as
/// strongly as it proved `w_ext` (the same `A^T z`, a `b^T z` as negative or more).
#[derive(Debug, Clone, Copy)]
struct Certificate {
    lambda: Vector6<f64>,
    reached: f64,
}

/// Certificates kept per configuration (one per infeasible solve, the first ones).
const MAX_CERTIFICATES: usize = 32;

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
    /// Validates the input and sets up the QP (environment points reduced by
    /// [`reduce_coplanar_points`]).
    pub fn new(
        config: &ContactConfiguration,
        object: &ObjectDescription,
        limits: &GripLimits,
        options: &CheckOptions,
    ) -> Result<Self, StabilityError> {
        Self::build(config, object, limits, options, true)
    }

    fn build(
        config: &ContactConfiguration,
        object: &ObjectDescription,
        limits: &GripLimits,
        options: &CheckOptions,
        reduce: bool,
    ) -> Result<Self, StabilityError> {
        config.validate()?;
        limits.validate().map_err(|e| e.within("limits"))?;
        let external = ExternalWrench::in_object_frame(&config.object_pose, object, options)?;
        let com = object.centre_of_mass.coords;
        let mut rows = QpRows::new();
        let mut environment: Vec<ContactPoint> = config
            .environment
            .iter()
            .flat_map(|r| r.points.iter().copied())
            .collect();
        if reduce {
            environment = reduce_coplanar_points(&environment);
        }
        for point in environment.iter().chain(&config.presses) {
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
            at_rest: options.checks_rest(),
            rest: None,
            certificates: Vec::new(),
            held: Vec::new(),
            conic: config.grasps.is_empty(),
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
            SolverStatus::PrimalInfeasible => {
                let certificate = certificate_of(&solver.solution.z, &self.b, &w_ext);
                if self.certificates.len() < MAX_CERTIFICATES {
                    self.certificates.extend(certificate);
                }
                Err(UnstableReason::ContactInfeasible)
            }
            SolverStatus::AlmostPrimalInfeasible => Err(UnstableReason::ContactInfeasible),
            _ => Err(UnstableReason::Inconclusive),
        }
    }

    /// A wrench of `wrenches` (object frame, about its origin) that a certificate of an earlier
    /// infeasible solve of this configuration proves infeasible too ([`Certificate`]), without
    /// solving: the first such index, or `None`.
    ///
    /// # Complexity
    /// O(wrenches x certificates) dot products.
    pub(crate) fn certified_failure(&self, wrenches: &[Vector6<f64>]) -> Option<usize> {
        if self.certificates.is_empty() {
            return None;
        }
        wrenches.iter().position(|w| {
            let w_ext = self.external.apply(w);
            self.certificates
                .iter()
                .any(|c| c.lambda.dot(&w_ext) >= c.reached)
        })
    }

    /// Records that the configuration resists every wrench of `wrenches` (object frame, about its
    /// origin), solved or inferred, for [`Self::holds_by_hull`].
    pub(crate) fn record_held(&mut self, wrenches: &[Vector6<f64>]) {
        for w in wrenches {
            if self.held.len() < MAX_HELD {
                self.held.push(self.external.apply(w));
            }
        }
    }

    /// Whether every wrench of `wrenches` (object frame, about its origin), with the weight, is a
    /// convex combination of wrenches the configuration is known to resist ([`Self::record_held`]),
    /// or a non-negative one when it has no grasp: then it resists them too, without solving. The
    /// forces Eq. 4.3 allows form a convex set (a convex cone without grip boxes), mapped linearly
    /// to the wrenches they balance, so the balanced wrenches form one too.
    ///
    /// # Complexity
    /// One non-negative least squares ([`in_hull`]) per wrench until one fails.
    pub(crate) fn holds_by_hull(&self, wrenches: &[Vector6<f64>]) -> bool {
        !self.held.is_empty()
            && wrenches
                .iter()
                .all(|w| in_hull(&self.held, &self.external.apply(w), !self.conic))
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
        let wrenches = operation_wrenches(operation, self.force_model, self.at_rest);
        self.check_wrenches(&wrenches)
    }

    pub(crate) fn conic_outcome(
        &mut self,
        wrenches: &[Vector6<f64>],
    ) -> Result<ConicOutcome, StabilityError> {
        for (i, w) in wrenches.iter().enumerate() {
            require_finite(&format!("wrenches[{i}]"), w.as_slice())?;
        }
        let mut reused = 0;
        let mut outcome = first_failure(wrenches.len(), |i| {
            let verdict = if !is_zero(&wrenches[i]) {
                self.solve_checked(&wrenches[i]).map(|_| ())
            } else if let Some(known) = self.rest {
                reused += 1;
                known
            } else {
                let solved = self.solve_checked(&wrenches[i]).map(|_| ());
                *self.rest.insert(solved)
            };
            match verdict {
                Ok(()) => (0.0, UnstableReason::ContactInfeasible),
                Err(reason) => (f64::NEG_INFINITY, reason),
            }
        });
        outcome.solved -= reused;
        if let Verdict::Stable { .. } = outcome.verdict {
            outcome.verdict = Verdict::Stable { margin: 0.0 };
        }
        Ok(outcome)
    }
}

/// The certificate of an infeasible solve from clarabel's dual `z` and right-hand side `b`; `None`
/// unless it is finite and `b^T z < 0` (so a sign convention other than [`Certificate`]'s is never
/// trusted).
fn certificate_of(z: &[f64], b: &[f64], w_ext: &Vector6<f64>) -> Option<Certificate> {
    if z.len() < 6 {
        return None;
    }
    let lambda = Vector6::from_iterator(z.iter().take(6).copied());
    let farkas: f64 = z.iter().zip(b).map(|(z, b)| z * b).sum();
    (farkas.is_finite() && farkas < 0.0 && lambda.norm() > 0.0).then(|| Certificate {
        lambda,
        reached: lambda.dot(w_ext),
    })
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

/// Two points are in the same coplanar group when their unit normals, friction coefficients and
/// plane offsets `n . p` agree within this (m or dimensionless).
const COPLANAR_TOLERANCE: f64 = 1e-12;

/// The point contacts with the same resultant wrench set as `points`: each group of points with the
/// same unit normal `n`, friction `mu` and plane `n . p = d` is replaced by the vertices of its 2-D
/// convex hull (points inside it or on its edges dropped); other points are kept. Order is kept
/// within the kept points of a group, groups in order of their first point.
///
/// Exactness (the verdict of Eq. 4.3 is unchanged, thesis §4.2.2): every friction cone of a group is
/// the same convex cone `K` (same `n`, `mu`, hence the same inscribed pyramid too). A force `f` in `K`
/// at a point `p = sum_k l_k v_k` (`l_k >= 0`, `sum_k l_k = 1`, `v_k` hull vertices) is replaced by
/// the forces `l_k f` (in `K`, a cone) at the `v_k`: their resultant force is `sum_k l_k f = f` and
/// their moment about any centre `c` is `sum_k (v_k - c) x l_k f = (p - c) x f`. So every wrench the
/// full group can apply the vertices can apply too, and conversely (the vertices are among the
/// points); the set of feasible `G h` is the same, hence feasibility for every external wrench.
/// Only the optimal `h^T h` (not part of the verdict) can change.
///
/// # Complexity
/// O(n g) to group `n` points into `g` groups, O(m log m) per group of `m` points.
pub fn reduce_coplanar_points(points: &[ContactPoint]) -> Vec<ContactPoint> {
    let mut groups: Vec<Vec<ContactPoint>> = Vec::new();
    for point in points {
        match groups.iter_mut().find(|g| coplanar_alike(&g[0], point)) {
            Some(group) => group.push(*point),
            None => groups.push(vec![*point]),
        }
    }
    groups.iter().flat_map(|g| hull_vertices(g)).collect()
}

fn coplanar_alike(a: &ContactPoint, b: &ContactPoint) -> bool {
    let (na, nb) = (a.normal.normalize(), b.normal.normalize());
    (na - nb).norm() <= COPLANAR_TOLERANCE
        && (a.friction - b.friction).abs() <= COPLANAR_TOLERANCE
        && (na.dot(&a.position.coords) - na.dot(&b.position.coords)).abs() <= COPLANAR_TOLERANCE
}

/// The vertices of the 2-D convex hull of a coplanar group (Andrew's monotone chain in the plane's
/// tangent coordinates), in input order; the group itself when it has fewer than 3 points.
fn hull_vertices(group: &[ContactPoint]) -> Vec<ContactPoint> {
    if group.len() < 3 {
        return group.to_vec();
    }
    let (t1, t2) = tangents(&group[0].normal.normalize());
    let uv: Vec<(f64, f64)> = group
        .iter()
        .map(|p| (t1.dot(&p.position.coords), t2.dot(&p.position.coords)))
        .collect();
    let mut order: Vec<usize> = (0..group.len()).collect();
    // `partial_cmp`, not `total_cmp`: -0.0 and +0.0 must sort as equal (finite, validated input).
    let cmp = |x: f64, y: f64| x.partial_cmp(&y).unwrap_or(std::cmp::Ordering::Equal);
    order.sort_by(|&a, &b| cmp(uv[a].0, uv[b].0).then(cmp(uv[a].1, uv[b].1)));
    let mut keep = vec![false; group.len()];
    for chain in [half_hull(&order, &uv), half_hull(&reversed(&order), &uv)] {
        for k in chain {
            keep[k] = true;
        }
    }
    (0..group.len())
        .filter(|&k| keep[k])
        .map(|k| group[k])
        .collect()
}

fn reversed(order: &[usize]) -> Vec<usize> {
    order.iter().rev().copied().collect()
}

/// One monotone chain: the indices of `order` on the hull, turning strictly left (collinear points
/// dropped; of equal points one per chain, so a vertex may be kept twice, which is harmless).
fn half_hull(order: &[usize], uv: &[(f64, f64)]) -> Vec<usize> {
    let cross = |o: usize, a: usize, b: usize| {
        (uv[a].0 - uv[o].0) * (uv[b].1 - uv[o].1) - (uv[a].1 - uv[o].1) * (uv[b].0 - uv[o].0)
    };
    let mut chain: Vec<usize> = Vec::new();
    for &k in order {
        if chain.last().is_some_and(|&last| uv[last] == uv[k]) {
            continue;
        }
        while chain.len() >= 2 && cross(chain[chain.len() - 2], chain[chain.len() - 1], k) <= 0.0 {
            chain.pop();
        }
        chain.push(k);
    }
    chain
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

#[cfg(test)]
mod tests {
    use nalgebra::{Point3, UnitQuaternion};
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::stability::ContactRegion;
    use crate::task::patterns::Board;

    fn grid_point(x: f64, y: f64) -> ContactPoint {
        ContactPoint {
            position: Point3::new(x, y, -0.01),
            normal: -Vector3::z(),
            friction: 0.5,
        }
    }

    #[test]
    fn a_grid_reduces_to_its_corners() {
        let points: Vec<_> = (0..5)
            .flat_map(|i| (0..4).map(move |j| grid_point(0.1 * i as f64, 0.1 * j as f64)))
            .collect();
        let reduced = reduce_coplanar_points(&points);
        assert_eq!(reduced.len(), 4);
        for corner in [(0.0, 0.0), (0.4, 0.0), (0.0, 0.3), (0.4, 0.3)] {
            let c = grid_point(corner.0, corner.1).position;
            assert!(reduced.iter().any(|p| (p.position - c).norm() < 1e-12));
        }
    }

    #[test]
    fn signed_zeros_do_not_break_the_hull() {
        let mut points = Vec::new();
        for x in [-0.2, -0.1, -0.0, 0.0, 0.1, 0.2] {
            for y in [-0.1, -0.0, 0.0] {
                points.push(grid_point(x, y));
            }
        }
        let reduced = reduce_coplanar_points(&points);
        let mut corners: Vec<(f64, f64)> = reduced
            .iter()
            .map(|p| (p.position.x + 0.0, p.position.y + 0.0))
            .collect();
        corners.sort_by(|a, b| a.partial_cmp(b).unwrap());
        corners.dedup();
        assert_eq!(
            corners,
            [(-0.2, -0.1), (-0.2, 0.0), (0.2, -0.1), (0.2, 0.0)]
        );
    }

    #[test]
    fn other_normals_or_planes_are_kept_apart() {
        let mut side = grid_point(0.3, 0.0);
        side.normal = Vector3::x();
        let mut higher = grid_point(0.1, 0.1);
        higher.position.z = 0.01;
        let points = [
            grid_point(0.0, 0.0),
            grid_point(0.2, 0.0),
            grid_point(0.1, 0.0),
            side,
            higher,
        ];
        let reduced = reduce_coplanar_points(&points);
        assert_eq!(
            reduced.len(),
            4,
            "the collinear middle point goes, the others stay"
        );
    }

    /// A random region on the board's bottom face, a press maybe, the board tilted at random.
    fn random_config(rng: &mut ChaCha8Rng) -> ContactConfiguration {
        let count = rng.random_range(3..25);
        let points = (0..count)
            .map(|_| grid_point(rng.random_range(-0.3..0.3), rng.random_range(-0.2..0.2)))
            .collect();
        let presses = if rng.random_bool(0.5) {
            vec![ContactPoint {
                position: Point3::new(rng.random_range(-0.3..0.3), 0.0, 0.01),
                normal: Vector3::z(),
                friction: 0.5,
            }]
        } else {
            vec![]
        };
        let tilt = UnitQuaternion::from_euler_angles(rng.random_range(-0.6..0.6), 0.0, 0.0);
        ContactConfiguration {
            object_pose: Isometry3::from_parts(Default::default(), tilt),
            environment: vec![ContactRegion {
                surface: "table_top".into(),
                points,
            }],
            presses,
            grasps: vec![],
        }
    }

    #[test]
    fn reduction_keeps_every_verdict_on_random_sets() {
        let mut rng = ChaCha8Rng::seed_from_u64(17);
        let (object, limits) = (Board::default().object(), GripLimits::thesis());
        let (mut stable, mut total) = (0, 0);
        for _ in 0..150 {
            let config = random_config(&mut rng);
            for model in [FrictionModel::Cone, FrictionModel::pyramid()] {
                let options = CheckOptions {
                    friction_model: model,
                    ..CheckOptions::default()
                };
                let build = |reduce| {
                    PreparedContacts::build(&config, &object, &limits, &options, reduce).unwrap()
                };
                let (mut full, mut reduced) = (build(false), build(true));
                for _ in 0..4 {
                    let w = Vector6::from_fn(|_, _| rng.random_range(-8.0..8.0));
                    let (a, b) = (full.solve(&w).unwrap(), reduced.solve(&w).unwrap());
                    assert_eq!(a.is_ok(), b.is_ok(), "{config:?} {w:?}");
                    stable += usize::from(a.is_ok());
                    total += 1;
                }
            }
        }
        assert!(
            stable > total / 10 && stable < total * 9 / 10,
            "{stable} of {total}"
        );
    }

    /// A [`random_config`], with a grasp at the board's +x end when `grasped`, prepared with the
    /// default options.
    fn prepared_random(
        rng: &mut ChaCha8Rng,
        grasped: bool,
    ) -> (ContactConfiguration, PreparedContacts) {
        let mut config = random_config(rng);
        if grasped {
            let grasp = Isometry3::translation(0.3, 0.0, 0.0);
            config.grasps.push((crate::stability::Side::Left, grasp));
        }
        let (object, limits) = (Board::default().object(), GripLimits::thesis());
        let options = CheckOptions::default();
        let prepared = PreparedContacts::new(&config, &object, &limits, &options).unwrap();
        (config, prepared)
    }

    /// A certificate proves only infeasible wrenches infeasible (checked by solving each), on
    /// random sets with and without a grasp, and it proves some.
    #[test]
    fn certified_failures_are_infeasible_when_solved() {
        let mut rng = ChaCha8Rng::seed_from_u64(23);
        let (mut certified, mut infeasible) = (0, 0);
        for k in 0..60 {
            let (config, mut prepared) = prepared_random(&mut rng, k % 2 == 0);
            let random_wrench = |rng: &mut ChaCha8Rng| {
                Vector6::from_fn(|r, _| rng.random_range(-8.0..8.0) * if r < 3 { 4.0 } else { 1.0 })
            };
            for _ in 0..6 {
                let _ = prepared.solve(&random_wrench(&mut rng)).unwrap();
            }
            for _ in 0..30 {
                let w = random_wrench(&mut rng);
                let proved = prepared.certified_failure(&[w]).is_some();
                let solved = prepared.solve(&w).unwrap();
                infeasible += usize::from(solved.is_err());
                if proved {
                    certified += 1;
                    assert!(solved.is_err(), "{config:?} {w:?}: certified but feasible");
                }
            }
        }
        assert!(
            certified > infeasible / 10,
            "{certified} certified of {infeasible} infeasible"
        );
    }

    /// Combinations of resisted wrenches are inferred held, and are feasible when solved; with a
    /// grasp only convex ones are.
    #[test]
    fn wrenches_in_the_hull_of_held_ones_are_feasible_when_solved() {
        let mut rng = ChaCha8Rng::seed_from_u64(29);
        let mut inferred = 0;
        for k in 0..60 {
            let (config, mut prepared) = prepared_random(&mut rng, k % 2 == 0);
            let mut held = Vec::new();
            for _ in 0..12 {
                let w = Vector6::from_fn(|_, _| rng.random_range(-3.0..3.0));
                if prepared.solve(&w).unwrap().is_ok() {
                    prepared.record_held(&[w]);
                    held.push(w);
                }
            }
            for _ in 0..10 {
                let weights: Vec<f64> = held.iter().map(|_| rng.random_range(0.0..1.0)).collect();
                let total = weights.iter().sum::<f64>().max(1e-9);
                let scale = if rng.random_bool(0.5) { 1.0 } else { 1.5 };
                let w: Vector6<f64> = held
                    .iter()
                    .zip(&weights)
                    .map(|(h, x)| h * (*x * scale / total))
                    .sum();
                if prepared.holds_by_hull(&[w]) {
                    inferred += 1;
                    assert!(prepared.solve(&w).unwrap().is_ok(), "{config:?} {w:?}");
                }
            }
        }
        assert!(inferred > 50, "{inferred} inferred");
    }
}
