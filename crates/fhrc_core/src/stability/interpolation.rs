//! Inference across operations (our addition to thesis §6.3): the wrenches a configuration can
//! resist form a convex set (Eq. 4.3's feasible forces are a convex cone and box product, mapped
//! linearly to wrenches, plus the constant weight), so when every primitive wrench of operation `k`
//! lies on the segment between the same primitives of operations `a` and `b`, a configuration stable
//! against `a` and `b` is stable against `k` without solving. Straight cuts, rows of holes and any
//! run of one operation type along a line with a fixed tool orientation have this form (the torque
//! `p x f` is linear in the position `p`).

use std::borrow::Cow;

use nalgebra::Vector6;

/// Relative tolerance of "on the segment".
const ON_SEGMENT: f64 = 1e-9;

/// The order in which to process a task's operations and, for each operation, the two operations
/// processed before it that bracket it (`None`: it must be checked on its own).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InterpolationOrder {
    /// Every operation once: run endpoints first, then the interiors by bisection.
    pub order: Vec<usize>,
    /// `brackets[k] = Some((a, b))`: every primitive of `k` lies between those of `a` and `b`.
    pub brackets: Vec<Option<(usize, usize)>>,
}

/// Whether `w` lies on the segment from `a` to `b` (within [`ON_SEGMENT`] of their scale).
fn on_segment(w: &Vector6<f64>, a: &Vector6<f64>, b: &Vector6<f64>) -> bool {
    let d = b - a;
    let scale = 1.0 + a.amax().max(b.amax());
    let length2 = d.norm_squared();
    if length2 <= (ON_SEGMENT * scale).powi(2) {
        return (w - a).amax() <= ON_SEGMENT * scale;
    }
    let t = (w - a).dot(&d) / length2;
    (0.0..=1.0).contains(&t) && (w - a - d * t).amax() <= ON_SEGMENT * scale
}

/// Whether each primitive of `k` lies between the same primitive of `a` and of `b`.
fn between(wrenches: &[Cow<'_, [Vector6<f64>]>], k: usize, a: usize, b: usize) -> bool {
    let (wk, wa, wb) = (&wrenches[k], &wrenches[a], &wrenches[b]);
    wk.len() == wa.len()
        && wk.len() == wb.len()
        && wk
            .iter()
            .zip(wa.iter())
            .zip(wb.iter())
            .all(|((w, a), b)| on_segment(w, a, b))
}

/// Maximal runs `[start, end]` of consecutive operations whose interiors lie between the ends.
fn runs(wrenches: &[Cow<'_, [Vector6<f64>]>]) -> Vec<(usize, usize)> {
    let mut runs = Vec::new();
    let mut start = 0;
    while start < wrenches.len() {
        let mut end = start;
        while end + 1 < wrenches.len()
            && (start + 1..=end).all(|k| between(wrenches, k, start, end + 1))
        {
            end += 1;
        }
        runs.push((start, end));
        start = end + 1;
    }
    runs
}

/// Endpoints of every run first, then each run's interior by bisection, each bracketed by the two
/// operations of its bisection interval.
///
/// # Complexity
/// O(n^2 nF) segment tests for n operations in the worst case.
pub fn interpolation_order(wrenches: &[Cow<'_, [Vector6<f64>]>]) -> InterpolationOrder {
    let runs = runs(wrenches);
    let mut order: Vec<usize> = Vec::with_capacity(wrenches.len());
    let mut brackets = vec![None; wrenches.len()];
    for &(start, end) in &runs {
        order.push(start);
        if end > start {
            order.push(end);
        }
    }
    for &(start, end) in &runs {
        bisect(start, end, &mut order, &mut brackets);
    }
    InterpolationOrder { order, brackets }
}

fn bisect(a: usize, b: usize, order: &mut Vec<usize>, brackets: &mut [Option<(usize, usize)>]) {
    let mut intervals = vec![(a, b)];
    while let Some((a, b)) = intervals.pop() {
        if b <= a + 1 {
            continue;
        }
        let mid = a + (b - a) / 2;
        order.push(mid);
        brackets[mid] = Some((a, b));
        intervals.push((mid, b));
        intervals.push((a, mid));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn op(x: f64) -> Cow<'static, [Vector6<f64>]> {
        let f = [
            Vector6::new(1.0, 0.0, -10.0, 0.0, 10.0 * x, 0.0),
            Vector6::new(0.0, 1.0, -10.0, -x, 10.0 * x, 0.0),
        ];
        Cow::Owned(f.to_vec())
    }

    #[test]
    fn a_straight_run_is_checked_at_its_ends_then_bisected() {
        let wrenches: Vec<_> = [0.0, 0.1, 0.2, 0.3, 0.4].into_iter().map(op).collect();
        let order = interpolation_order(&wrenches);
        assert_eq!(order.order[..2], [0, 4]);
        let mut sorted = order.order.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, vec![0, 1, 2, 3, 4]);
        assert_eq!(order.brackets[2], Some((0, 4)));
        assert_eq!(order.brackets[1], Some((0, 2)));
        assert_eq!(order.brackets[3], Some((2, 4)));
        for (k, bracket) in order.brackets.iter().enumerate() {
            if let Some((a, b)) = bracket {
                let (pa, pb) = (
                    order.order.iter().position(|o| o == a),
                    order.order.iter().position(|o| o == b),
                );
                let pk = order.order.iter().position(|o| *o == k);
                assert!(pa < pk && pb < pk, "{k} bracketed by later operations");
            }
        }
    }

    #[test]
    fn a_turn_or_a_step_back_ends_the_run() {
        let mut wrenches: Vec<_> = [0.0, 0.1, 0.2].into_iter().map(op).collect();
        wrenches.push(Cow::Owned(vec![
            Vector6::new(0.0, 1.0, -10.0, 0.0, 2.0, 0.0);
            2
        ]));
        wrenches.push(op(0.1));
        let order = interpolation_order(&wrenches);
        assert_eq!(order.brackets[1], Some((0, 2)));
        assert_eq!(order.brackets[3], None);
        assert_eq!(order.brackets[4], None);
        assert!(runs(&wrenches).contains(&(0, 2)));
    }
}
