//! A dense active-set LP solver for the reduced bimanual grasp LP (Eq. 4.2 after eliminating the
//! equilibrium): `min_z max_k |d_k + a_k . z|` over `z in R^6` with 26 residuals.
//!
//! Written as the LP `min s` over `x = (z, s)` subject to the 52 rows
//! `sigma (a_k . z + d_k) <= s` (`sigma = +-1`), it is solved by the primal active-set method for
//! inequality-form LPs (the simplex method on the vertices of the feasible polyhedron, entered from
//! any feasible point): keep a feasible `x` and a working set `W` of active, linearly independent rows;
//! move along the projection of `-c` onto the null space of `W` until a row blocks (add it); when
//! `c` is in the span of `W`, stop if every multiplier is `>= 0`, else drop the most negative one.
//! Every start is feasible (`s = max_k |d_k + a_k . z0|`), so there is no phase 1, and a start at the
//! previous primitive force's optimum (only `d` changes between them) saves most of the iterations.
//! Anti-cycling: Bland's smallest-index rules after [`BLAND_AFTER`] iterations; `None` after
//! [`MAX_ITERATIONS`] (the caller falls back to clarabel).
//!
//! Everything lives on the stack; one iteration costs about `7^3 / 2 + 52 * 7` flops.

/// Number of residuals: 13 limited quantities (6 grip-box components, 7 joint torques) per gripper.
pub(crate) const RESIDUALS: usize = 26;
/// Number of free variables (the internal wrench of a bimanual grasp).
pub(crate) const UNKNOWNS: usize = 6;

const DIM: usize = UNKNOWNS + 1;
const ROWS: usize = 2 * RESIDUALS;
const MAX_ITERATIONS: usize = 400;
const BLAND_AFTER: usize = 100;
const DEPENDENT: f64 = 1e-10;
const STATIONARY: f64 = 1e-11;
const MULTIPLIER_TOLERANCE: f64 = 1e-12;
const RATE_TOLERANCE: f64 = 1e-12;

/// The optimum of `min_z max_k |d_k + a_k . z|`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct MinimaxSolution {
    /// An optimal `z`.
    pub z: [f64; UNKNOWNS],
    /// `max_k |d_k + a_k . z|`, recomputed from `z`.
    pub value: f64,
    /// The residual whose row has the largest multiplier at the optimum (the binding limit).
    pub binding: usize,
    /// Iterations taken.
    pub iterations: usize,
}

/// The problem data: residual `k` is `d[k] + a[k] . z`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Minimax<'a> {
    pub a: &'a [[f64; UNKNOWNS]; RESIDUALS],
    pub d: &'a [f64; RESIDUALS],
}

type Vector = [f64; DIM];

fn dot(u: &Vector, v: &Vector) -> f64 {
    u.iter().zip(v).map(|(a, b)| a * b).sum()
}

impl Minimax<'_> {
    fn residual(&self, k: usize, z: &[f64]) -> f64 {
        self.d[k] + self.a[k].iter().zip(z).map(|(a, b)| a * b).sum::<f64>()
    }

    /// Row `r` as a vector: `(sigma a_k, -1)` with `k = r / 2`, `sigma = +1` for even `r`.
    fn row(&self, r: usize) -> Vector {
        let sigma = sign(r);
        let mut v = [-1.0; DIM];
        for (vi, ai) in v.iter_mut().zip(&self.a[r / 2]) {
            *vi = sigma * ai;
        }
        v
    }

    /// Slack `s - sigma (d_k + a_k . z)` of row `r` at `x`.
    fn slack(&self, r: usize, x: &Vector) -> f64 {
        x[UNKNOWNS] - sign(r) * self.residual(r / 2, &x[..UNKNOWNS])
    }

    /// The largest `|residual|` at `z` and its row.
    fn worst(&self, z: &[f64]) -> (f64, usize) {
        (0..RESIDUALS).fold((-1.0, 0), |(best, row), k| {
            let r = self.residual(k, z);
            if r.abs() > best {
                (r.abs(), 2 * k + usize::from(r < 0.0))
            } else {
                (best, row)
            }
        })
    }
}

fn sign(r: usize) -> f64 {
    if r.is_multiple_of(2) { 1.0 } else { -1.0 }
}

/// The working set with a QR factorisation of its rows (`row_j = sum_i R[i][j] q_i`).
struct Working {
    rows: [usize; DIM],
    len: usize,
    q: [Vector; DIM],
    r: [[f64; DIM]; DIM],
}

impl Working {
    fn new(first: usize) -> Self {
        let mut rows = [0; DIM];
        rows[0] = first;
        Self {
            rows,
            len: 1,
            q: [[0.0; DIM]; DIM],
            r: [[0.0; DIM]; DIM],
        }
    }

    fn contains(&self, row: usize) -> bool {
        self.rows[..self.len].contains(&row)
    }

    fn remove(&mut self, j: usize) {
        self.rows.copy_within(j + 1..self.len, j);
        self.len -= 1;
    }

    /// Modified Gram-Schmidt with one re-orthogonalisation; drops (and reports) a dependent row.
    fn factorise(&mut self, problem: &Minimax) -> bool {
        for j in 0..self.len {
            let original = problem.row(self.rows[j]);
            let mut v = original;
            self.r.iter_mut().for_each(|row| row[j] = 0.0);
            for _ in 0..2 {
                for i in 0..j {
                    let projection = dot(&self.q[i], &v);
                    self.r[i][j] += projection;
                    v.iter_mut()
                        .zip(&self.q[i])
                        .for_each(|(vk, qk)| *vk -= projection * qk);
                }
            }
            let norm = dot(&v, &v).sqrt();
            if norm <= DEPENDENT * dot(&original, &original).sqrt() {
                self.remove(j);
                return false;
            }
            self.r[j][j] = norm;
            self.q[j] = v.map(|vk| vk / norm);
        }
        true
    }

    /// `-c` projected onto the null space of the working rows, `c = e_s`.
    fn descent(&self) -> Vector {
        let mut p = [0.0; DIM];
        p[UNKNOWNS] = -1.0;
        for qi in &self.q[..self.len] {
            let projection = -qi[UNKNOWNS];
            p.iter_mut()
                .zip(qi)
                .for_each(|(pk, qk)| *pk -= projection * qk);
        }
        p
    }

    /// Multipliers `lambda` with `sum_j lambda_j row_j = -c` (back substitution in `R`).
    fn multipliers(&self) -> [f64; DIM] {
        let mut lambda = [0.0; DIM];
        for j in (0..self.len).rev() {
            let tail: f64 = (j + 1..self.len).map(|i| self.r[j][i] * lambda[i]).sum();
            lambda[j] = (-self.q[j][UNKNOWNS] - tail) / self.r[j][j];
        }
        lambda
    }
}

/// Solves `min_z max_k |d_k + a_k . z|` from the feasible start `z0` (see the module documentation).
/// `None` when the iteration limit is hit or the numbers break down.
///
/// # Complexity
/// O(iterations * 400) flops, typically 10-25 iterations.
pub(crate) fn solve_minimax(problem: &Minimax, z0: &[f64; UNKNOWNS]) -> Option<MinimaxSolution> {
    let (start_value, start_row) = problem.worst(z0);
    let mut x = [0.0; DIM];
    x[..UNKNOWNS].copy_from_slice(z0);
    x[UNKNOWNS] = start_value;
    let mut working = Working::new(start_row);
    let norms = row_norms(problem);
    for iteration in 0..MAX_ITERATIONS {
        let bland = iteration >= BLAND_AFTER;
        if !working.factorise(problem) {
            continue;
        }
        let p = working.descent();
        let length = dot(&p, &p).sqrt();
        if length <= STATIONARY {
            let lambda = working.multipliers();
            match leaving(&working, &lambda, bland) {
                Some(j) => working.remove(j),
                None => return Some(finish(problem, &x, &working, &lambda, iteration)),
            }
            continue;
        }
        let p = p.map(|pk| pk / length);
        let (step, entering) = ratio_test(problem, &working, &x, &p, &norms, bland)?;
        x.iter_mut().zip(&p).for_each(|(xk, pk)| *xk += step * pk);
        working.rows[working.len] = entering;
        working.len += 1;
    }
    None
}

fn row_norms(problem: &Minimax) -> [f64; RESIDUALS] {
    let mut norms = [0.0; RESIDUALS];
    for (n, a) in norms.iter_mut().zip(problem.a) {
        *n = (1.0 + a.iter().map(|v| v * v).sum::<f64>()).sqrt();
    }
    norms
}

/// The working-set entry to drop: the most negative multiplier (Bland: the smallest row index
/// among the negative ones), `None` at optimality.
fn leaving(working: &Working, lambda: &[f64; DIM], bland: bool) -> Option<usize> {
    let negative = (0..working.len).filter(|&j| lambda[j] < -MULTIPLIER_TOLERANCE);
    if bland {
        negative.min_by_key(|&j| working.rows[j])
    } else {
        negative.min_by(|&i, &j| lambda[i].total_cmp(&lambda[j]))
    }
}

/// The step to the first blocking row along `p` and that row (ties: the steeper row, or with Bland
/// the smallest index). `None` if nothing blocks (impossible for this LP: `s >= |residual|`).
fn ratio_test(
    problem: &Minimax,
    working: &Working,
    x: &Vector,
    p: &Vector,
    norms: &[f64; RESIDUALS],
    bland: bool,
) -> Option<(f64, usize)> {
    let mut best: Option<(f64, f64, usize)> = None;
    for r in 0..ROWS {
        let rate = dot(&problem.row(r), p);
        if rate <= RATE_TOLERANCE * norms[r / 2] || working.contains(r) {
            continue;
        }
        let step = problem.slack(r, x).max(0.0) / rate;
        let better = match best {
            None => true,
            Some((s, q, _)) => step < s || (step == s && !bland && rate > q),
        };
        if better {
            best = Some((step, rate, r));
        }
    }
    best.map(|(step, _, r)| (step, r))
}

fn finish(
    problem: &Minimax,
    x: &Vector,
    working: &Working,
    lambda: &[f64; DIM],
    iterations: usize,
) -> MinimaxSolution {
    let mut z = [0.0; UNKNOWNS];
    z.copy_from_slice(&x[..UNKNOWNS]);
    let (value, worst_row) = problem.worst(&z);
    let binding_row = (0..working.len)
        .max_by(|&i, &j| lambda[i].total_cmp(&lambda[j]))
        .map_or(worst_row, |j| working.rows[j]);
    MinimaxSolution {
        z,
        value,
        binding: binding_row / 2,
        iterations,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn identity_like() -> ([[f64; UNKNOWNS]; RESIDUALS], [f64; RESIDUALS]) {
        let mut a = [[0.0; UNKNOWNS]; RESIDUALS];
        let mut d = [0.0; RESIDUALS];
        for k in 0..RESIDUALS {
            a[k][k % UNKNOWNS] = 1.0;
            d[k] = (k as f64) * 0.1 - 1.0;
        }
        (a, d)
    }

    #[test]
    fn solves_a_separable_chebyshev_problem() {
        // Residuals z_j + d_k for the k with k % 6 == j: the best z_j centres the d_k's range.
        let (a, d) = identity_like();
        let solution = solve_minimax(&Minimax { a: &a, d: &d }, &[0.0; UNKNOWNS]).unwrap();
        let expected = (0..UNKNOWNS)
            .map(|j| {
                let ds: Vec<f64> = (j..RESIDUALS).step_by(UNKNOWNS).map(|k| d[k]).collect();
                let (lo, hi) = ds
                    .iter()
                    .fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
                (hi - lo) / 2.0
            })
            .fold(0.0, f64::max);
        assert!((solution.value - expected).abs() < 1e-12, "{solution:?}");
    }

    /// The dense solver itself (not its clarabel fallback) solves random problems with row scales
    /// spanning three decades, to clarabel's accuracy, in few iterations.
    #[test]
    fn dense_solver_matches_clarabel_without_falling_back() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let mut worst_iterations = 0;
        for _ in 0..500 {
            let mut a = [[0.0; UNKNOWNS]; RESIDUALS];
            let mut d = [0.0; RESIDUALS];
            for k in 0..RESIDUALS {
                let scale = 10f64.powf(rng.random_range(-2.0..1.0));
                for v in a[k].iter_mut() {
                    *v = scale * rng.random_range(-1.0..1.0);
                }
                d[k] = rng.random_range(-2.0..2.0);
            }
            let ours = solve_minimax(&Minimax { a: &a, d: &d }, &[0.0; UNKNOWNS]).unwrap();
            let theirs = super::super::clarabel_lp::minimax_clarabel(&a, &d).unwrap();
            assert!(
                (ours.value - theirs.value).abs() < 1e-6,
                "{ours:?} {theirs:?}"
            );
            assert!(ours.value <= theirs.value + 1e-12);
            worst_iterations = worst_iterations.max(ours.iterations);
        }
        assert!(worst_iterations < BLAND_AFTER, "{worst_iterations}");
    }

    #[test]
    fn zero_residuals_give_zero() {
        let (a, _) = identity_like();
        let d = [0.0; RESIDUALS];
        let solution = solve_minimax(&Minimax { a: &a, d: &d }, &[0.3; UNKNOWNS]).unwrap();
        assert!(solution.value < 1e-12);
    }
}
