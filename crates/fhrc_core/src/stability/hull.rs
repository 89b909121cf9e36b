//! Whether a wrench lies in the convex (or conic) hull of wrenches a configuration is known to
//! resist: the non-negative least squares of Lawson and Hanson (1974, "Solving Least Squares
//! Problems", ch. 23), then the combination it finds re-checked.

use nalgebra::{DMatrix, DVector, Vector6};

/// Relative residual below which `w` counts as the combination found (of the wrenches' scale).
const IN_HULL: f64 = 1e-9;

/// Weight of the row `sum(alpha) = 1` of a convex combination against the wrench rows.
const SUM_WEIGHT: f64 = 1e3;

/// Whether `w` is a convex combination of `points` (`convex`), or a non-negative combination
/// (`!convex`: the conic hull), within [`IN_HULL`] of their scale. The combination is found by
/// non-negative least squares and re-checked exactly (a convex one is normalised to sum 1 first),
/// so `true` is never answered for a `w` farther than the tolerance from the hull; `false` may be
/// answered for a `w` on its boundary.
///
/// # Complexity
/// Lawson-Hanson: at most `3 points.len()` outer steps, each an O(7 points.len()) gradient and a
/// least-squares solve on at most 7 columns.
pub fn in_hull(points: &[Vector6<f64>], w: &Vector6<f64>, convex: bool) -> bool {
    if points.is_empty() || !w.iter().all(|v| v.is_finite()) {
        return false;
    }
    let scale = points
        .iter()
        .map(|p| p.amax())
        .fold(w.amax(), f64::max)
        .max(1.0);
    let rows = 6 + usize::from(convex);
    let a = DMatrix::from_fn(rows, points.len(), |r, c| match r {
        6 => SUM_WEIGHT * scale,
        r => points[c][r],
    });
    let b = DVector::from_fn(rows, |r, _| match r {
        6 => SUM_WEIGHT * scale,
        r => w[r],
    });
    let Some(mut alpha) = nnls(&a, &b, 3 * points.len()) else {
        return false;
    };
    if convex {
        let total = alpha.sum();
        if total <= 0.0 {
            return false;
        }
        alpha /= total;
    }
    let combination: Vector6<f64> = points.iter().zip(alpha.iter()).map(|(p, x)| p * *x).sum();
    (combination - w).amax() <= IN_HULL * scale
}

/// `argmin ||a x - b||` over `x >= 0` (Lawson-Hanson); `None` if it does not settle within
/// `max_steps` outer steps.
fn nnls(a: &DMatrix<f64>, b: &DVector<f64>, max_steps: usize) -> Option<DVector<f64>> {
    let n = a.ncols();
    let tol = 1e-12 * a.amax().max(1.0) * b.amax().max(1.0);
    let mut x = DVector::zeros(n);
    let mut passive = vec![false; n];
    for _ in 0..max_steps {
        let gradient = a.transpose() * (b - a * &x);
        let entering = (0..n)
            .filter(|&j| !passive[j])
            .max_by(|&i, &j| gradient[i].total_cmp(&gradient[j]));
        let Some(t) = entering.filter(|&t| gradient[t] > tol) else {
            return Some(x);
        };
        passive[t] = true;
        loop {
            let s = least_squares_on(a, b, &passive)?;
            if (0..n).all(|j| !passive[j] || s[j] > 0.0) {
                x = s;
                break;
            }
            let step = (0..n)
                .filter(|&j| passive[j] && s[j] <= 0.0)
                .map(|j| x[j] / (x[j] - s[j]))
                .fold(f64::INFINITY, f64::min);
            x += (&s - &x) * step;
            for j in 0..n {
                if passive[j] && x[j] <= tol {
                    passive[j] = false;
                    x[j] = 0.0;
                }
            }
        }
    }
    None
}

/// The least-squares solution on the `passive` columns (zero elsewhere).
fn least_squares_on(a: &DMatrix<f64>, b: &DVector<f64>, passive: &[bool]) -> Option<DVector<f64>> {
    let columns: Vec<usize> = (0..a.ncols()).filter(|&j| passive[j]).collect();
    if columns.is_empty() {
        return Some(DVector::zeros(a.ncols()));
    }
    let sub = a.select_columns(&columns);
    let solved = sub.svd(true, true).solve(b, 1e-12).ok()?;
    let mut s = DVector::zeros(a.ncols());
    for (k, &j) in columns.iter().enumerate() {
        s[j] = solved[k];
    }
    Some(s)
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;

    fn random_points(rng: &mut ChaCha8Rng, count: usize) -> Vec<Vector6<f64>> {
        (0..count)
            .map(|_| Vector6::from_fn(|_, _| rng.random_range(-10.0..10.0)))
            .collect()
    }

    #[test]
    fn combinations_are_inside_and_points_beyond_are_not() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..200 {
            let count = rng.random_range(1..30);
            let points = random_points(&mut rng, count);
            let weights: Vec<f64> = (0..count).map(|_| rng.random_range(0.0..1.0)).collect();
            let total: f64 = weights.iter().sum();
            let inside: Vector6<f64> = points.iter().zip(&weights).map(|(p, w)| p * *w).sum();
            assert!(in_hull(&points, &inside, false));
            assert!(in_hull(&points, &(inside / total), true));
            let direction = Vector6::from_fn(|_, _| rng.random_range(-1.0..1.0)).normalize();
            let farthest = points
                .iter()
                .map(|p| p.dot(&direction))
                .fold(f64::NEG_INFINITY, f64::max);
            let beyond = direction * (farthest + 1.0);
            assert!(!in_hull(&points, &beyond, true));
        }
    }

    #[test]
    fn the_conic_hull_takes_multiples_and_the_convex_one_does_not() {
        let points = [Vector6::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0)];
        assert!(in_hull(&points, &(points[0] * 3.0), false));
        assert!(!in_hull(&points, &(points[0] * 3.0), true));
        assert!(!in_hull(&points, &(-points[0]), false));
        assert!(!in_hull(&[], &points[0], false));
        assert!(!in_hull(&points, &Vector6::repeat(f64::NAN), false));
    }
}
