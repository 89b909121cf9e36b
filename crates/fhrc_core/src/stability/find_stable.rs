//! FindStableConfigs (thesis §6.3): the naive stability check of every configuration (Algorithm 3)
//! and the containment-based one (Algorithm 4), which infers verdicts through the containment graph.

use rand::{Rng, RngExt};

use super::containment::ContainmentGraph;

/// The stable configurations found, with how each verdict was obtained.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct FoundStable {
    /// `stable[i]`: configuration `i` is stable against the operation.
    pub stable: Vec<bool>,
    /// `checked[i]`: the verdict of `i` came from solving its problem (not inferred).
    pub checked: Vec<bool>,
    /// Number of configurations whose problem was solved.
    pub solved: usize,
    /// Number of configurations found stable through a stable configuration they contain
    /// (Property 1, activating).
    pub activated: usize,
    /// Number of configurations found unstable through an unstable configuration that contains
    /// them (Property 2, blocking).
    pub blocked: usize,
}

/// Algorithm 3 (Naive Stability Check): `check(i)` for every configuration `i` in `0..count`.
///
/// # Complexity
/// `count` checks.
pub fn find_stable_configs_naive<E>(
    count: usize,
    mut check: impl FnMut(usize) -> Result<bool, E>,
) -> Result<FoundStable, E> {
    let stable = (0..count).map(&mut check).collect::<Result<Vec<_>, E>>()?;
    Ok(FoundStable {
        stable,
        checked: vec![true; count],
        solved: count,
        activated: 0,
        blocked: 0,
    })
}

/// The configurations not yet decided, with O(1) random picking and removal.
struct Remaining {
    items: Vec<usize>,
    position: Vec<Option<usize>>,
}

impl Remaining {
    fn new(count: usize) -> Self {
        Self {
            items: (0..count).collect(),
            position: (0..count).map(Some).collect(),
        }
    }

    fn remove(&mut self, i: usize) -> bool {
        let Some(at) = self.position[i].take() else {
            return false;
        };
        self.items.swap_remove(at);
        if let Some(&moved) = self.items.get(at) {
            self.position[moved] = Some(at);
        }
        true
    }
}

/// Algorithm 4 (Containment-Based Stability Check): pick a remaining configuration at random and
/// solve it; if stable, it and every remaining configuration containing it (its predecessors in
/// `graph`) are stable; if not, it and every remaining configuration it contains (its successors) are
/// unstable; repeat until none remains. Gives exactly the result of Algorithm 3 when `check` is
/// monotone under containment (adding contacts never makes a stable configuration unstable).
///
/// # Complexity
/// At most `graph.len()` checks (at least one per independent set of the relation), plus
/// O(edges) bookkeeping.
pub fn find_stable_configs_containment<E>(
    graph: &ContainmentGraph,
    rng: &mut impl Rng,
    mut check: impl FnMut(usize) -> Result<bool, E>,
) -> Result<FoundStable, E> {
    let count = graph.len();
    let mut found = FoundStable {
        stable: vec![false; count],
        checked: vec![false; count],
        ..FoundStable::default()
    };
    let mut remaining = Remaining::new(count);
    while !remaining.items.is_empty() {
        let q = remaining.items[rng.random_range(0..remaining.items.len())];
        remaining.remove(q);
        found.solved += 1;
        found.checked[q] = true;
        if check(q)? {
            found.stable[q] = true;
            for &p in graph.predecessors(q) {
                if remaining.remove(p) {
                    found.stable[p] = true;
                    found.activated += 1;
                }
            }
        } else {
            let blocked = graph.successors(q).iter().filter(|&&s| remaining.remove(s));
            found.blocked += blocked.count();
        }
    }
    Ok(found)
}
