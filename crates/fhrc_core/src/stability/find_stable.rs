//! FindStableConfigs (thesis §6.3): the naive stability check of every configuration (Algorithm 3)
//! and the containment-based one (Algorithm 4), which infers verdicts through the containment graph,
//! with the thesis' random pick order or our guided one ([`find_stable_configs_guided`]).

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
    /// Number of configurations whose instability was known before the search (not solved; see
    /// [`find_stable_configs_guided_known`]).
    pub known: usize,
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
        known: 0,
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

/// The fewest configurations any pick order of Algorithm 4 must solve for one operation whose
/// verdicts are `stable` (by configuration): a stable configuration is shown stable only by solving
/// it or one it contains, so every minimal stable one (containing no other stable configuration)
/// must be solved, and likewise every maximal unstable one (contained in no other unstable
/// configuration); configurations equal to each other count once. An oracle pick order reaches the
/// bound, so it measures how much the containment relation of a set allows (thesis §6.3.2), apart
/// from our inference across operations ([`interpolation_order`](super::interpolation_order)).
///
/// # Complexity
/// O(links log degree).
pub fn fewest_containment_solves(graph: &ContainmentGraph, stable: &[bool]) -> usize {
    let first_of_its_equals = |c: usize| {
        !graph
            .predecessors(c)
            .iter()
            .any(|&e| e < c && graph.equal(c, e))
    };
    let decided_only_by_itself = |c: usize| {
        let others = if stable[c] {
            graph.successors(c)
        } else {
            graph.predecessors(c)
        };
        !others
            .iter()
            .any(|&o| stable[o] == stable[c] && !graph.equal(c, o))
    };
    (0..graph.len())
        .filter(|&c| decided_only_by_itself(c) && first_of_its_equals(c))
        .count()
}

/// Remaining-neighbour counts for the guided pick order.
struct Counts {
    predecessors: Vec<usize>,
    successors: Vec<usize>,
}

impl Counts {
    fn new(graph: &ContainmentGraph) -> Self {
        let n = graph.len();
        Self {
            predecessors: (0..n).map(|i| graph.predecessors(i).len()).collect(),
            successors: (0..n).map(|i| graph.successors(i).len()).collect(),
        }
    }

    /// Bookkeeping when `i` leaves the remaining set.
    fn remove(&mut self, graph: &ContainmentGraph, i: usize) {
        for &p in graph.predecessors(i) {
            self.successors[p] -= 1;
        }
        for &s in graph.successors(i) {
            self.predecessors[s] -= 1;
        }
    }
}

/// The probability given to a configuration predicted stable (or `1 -` it, unstable) by the prior
/// before any of its predictions has been tested.
const PRIOR_CONFIDENCE: f64 = 0.9;

/// The weight, in solved configurations, of `PRIOR_CONFIDENCE` against the prior's observed hit
/// rate in the current search.
const PRIOR_WEIGHT: f64 = 10.0;

/// How often the prior has predicted the solved verdicts so far: its confidence is
/// `PRIOR_CONFIDENCE` at first, then tends to its hit rate.
#[derive(Debug, Clone, Copy, Default)]
struct PriorRecord {
    hits: usize,
    tested: usize,
}

impl PriorRecord {
    fn confidence(&self) -> f64 {
        (self.hits as f64 + PRIOR_CONFIDENCE * PRIOR_WEIGHT) / (self.tested as f64 + PRIOR_WEIGHT)
    }
}

/// Algorithm 4 with a guided pick order (our improvement of the thesis' uniformly random choice,
/// §6.3.2): each step solves the remaining configuration that decides the most others in
/// expectation, `p_i r_pred(i) + (1 - p_i) r_succ(i)`, where `r_pred` / `r_succ` count its remaining
/// predecessors (decided stable if it is stable) and successors (decided unstable if it is not),
/// and `p_i` is its chance of being stable: the prior's confidence (or `1 -` it) when `prior`
/// predicts it (e.g. its verdict for a similar operation of the task), else the stable fraction
/// of the configurations solved so far (Laplace-smoothed). The prior's confidence starts at
/// `PRIOR_CONFIDENCE` and tends to the fraction of solved verdicts it predicted, so a misleading
/// prior is soon discounted. Ties go to the lowest index, so the result is deterministic.
///
/// Exactness: the order only changes which configurations are solved, never how a verdict is
/// inferred: a configuration is decided either by solving it, or as a predecessor of a solved
/// stable one (Property 1), or as a successor of a solved unstable one (Property 2), exactly as in
/// [`find_stable_configs_containment`]. So, with a `check` monotone under containment, the result
/// equals Algorithm 3's for every order.
///
/// # Complexity
/// At most `graph.len()` checks, O(graph.len()) per pick and O(edges) bookkeeping.
pub fn find_stable_configs_guided<E>(
    graph: &ContainmentGraph,
    prior: Option<&[bool]>,
    mut check: impl FnMut(usize) -> Result<bool, E>,
) -> Result<FoundStable, E> {
    find_stable_configs_guided_batch(graph, prior, 1, |picks| {
        picks.iter().map(|&q| check(q)).collect()
    })
}

/// [`find_stable_configs_guided`] solving up to `width` configurations per step with one call of
/// `check_many` (e.g. in parallel): the step's first pick is the guided one, each further pick the
/// best remaining configuration that no earlier pick of the step contains or is contained by (so no
/// pick's verdict could have been inferred from another's). [`find_stable_configs_guided`] is this
/// search with `width` 1.
///
/// Exactness: as for [`find_stable_configs_guided`], every verdict is solved or inferred by
/// Property 1 or 2 from a solved one, so with a `check_many` monotone under containment the result
/// equals Algorithm 3's for every `width`.
///
/// # Complexity
/// At most `graph.len()` checks, O(width graph.len()) per step and O(edges) bookkeeping.
pub fn find_stable_configs_guided_batch<E>(
    graph: &ContainmentGraph,
    prior: Option<&[bool]>,
    width: usize,
    check_many: impl FnMut(&[usize]) -> Result<Vec<bool>, E>,
) -> Result<FoundStable, E> {
    let unknown = vec![false; graph.len()];
    find_stable_configs_guided_known(graph, prior, &unknown, width, check_many)
}

/// [`find_stable_configs_guided_batch`] when some configurations are known to be unstable before
/// the search (`known_unstable[i]`, e.g. proved by another operation's infeasibility certificate):
/// they are decided first, with every remaining configuration they contain (Property 2, counted
/// as blocked), and the guided search decides the rest.
///
/// Exactness: with a `known_unstable` that marks only unstable configurations and a `check_many`
/// monotone under containment, the result equals Algorithm 3's.
///
/// # Complexity
/// As [`find_stable_configs_guided_batch`], plus O(edges) for the known ones.
pub fn find_stable_configs_guided_known<E>(
    graph: &ContainmentGraph,
    prior: Option<&[bool]>,
    known_unstable: &[bool],
    width: usize,
    mut check_many: impl FnMut(&[usize]) -> Result<Vec<bool>, E>,
) -> Result<FoundStable, E> {
    let count = graph.len();
    let width = width.max(1);
    let mut found = FoundStable {
        stable: vec![false; count],
        checked: vec![false; count],
        ..FoundStable::default()
    };
    let mut remaining = Remaining::new(count);
    let mut counts = Counts::new(graph);
    for q in (0..count).filter(|&q| known_unstable.get(q) == Some(&true)) {
        if take(&mut remaining, &mut counts, graph, q) {
            found.known += 1;
            for &s in graph.successors(q) {
                found.blocked += usize::from(take(&mut remaining, &mut counts, graph, s));
            }
        }
    }
    let mut excluded = vec![false; count];
    let mut stable_solved = 0;
    let mut record = PriorRecord::default();
    let mut picks: Vec<usize> = Vec::with_capacity(width);
    while !remaining.items.is_empty() {
        let rate = (stable_solved as f64 + 1.0) / (found.solved as f64 + 2.0);
        let belief = Belief {
            prior,
            confidence: record.confidence(),
            rate,
        };
        picks.clear();
        while picks.len() < width {
            let q = best_pick(&remaining, &counts, &belief, &excluded);
            if q == usize::MAX {
                break;
            }
            picks.push(q);
            excluded[q] = true;
            for &n in graph.predecessors(q).iter().chain(graph.successors(q)) {
                excluded[n] = true;
            }
        }
        for &q in &picks {
            excluded[q] = false;
            for &n in graph.predecessors(q).iter().chain(graph.successors(q)) {
                excluded[n] = false;
            }
        }
        for &q in &picks {
            take(&mut remaining, &mut counts, graph, q);
        }
        let verdicts = check_many(&picks)?;
        for (&q, &stable) in picks.iter().zip(&verdicts) {
            found.solved += 1;
            found.checked[q] = true;
            if let Some(prior) = prior {
                record.tested += 1;
                record.hits += usize::from(prior[q] == stable);
            }
            if stable {
                stable_solved += 1;
                found.stable[q] = true;
                for &p in graph.predecessors(q) {
                    if take(&mut remaining, &mut counts, graph, p) {
                        found.stable[p] = true;
                        found.activated += 1;
                    }
                }
            } else {
                for &s in graph.successors(q) {
                    found.blocked += usize::from(take(&mut remaining, &mut counts, graph, s));
                }
            }
        }
    }
    Ok(found)
}

fn take(
    remaining: &mut Remaining,
    counts: &mut Counts,
    graph: &ContainmentGraph,
    i: usize,
) -> bool {
    let removed = remaining.remove(i);
    if removed {
        counts.remove(graph, i);
    }
    removed
}

/// What the guided search believes of a configuration's verdict before solving it.
struct Belief<'a> {
    prior: Option<&'a [bool]>,
    /// The chance that the prior is right.
    confidence: f64,
    /// The chance of being stable without a prior.
    rate: f64,
}

impl Belief<'_> {
    fn chance_stable(&self, i: usize) -> f64 {
        match self.prior {
            Some(prior) if prior[i] => self.confidence,
            Some(_) => 1.0 - self.confidence,
            None => self.rate,
        }
    }
}

/// The remaining configuration, not `excluded`, of the largest expected number of decided others
/// (lowest index on ties; `usize::MAX` if none).
fn best_pick(
    remaining: &Remaining,
    counts: &Counts,
    belief: &Belief<'_>,
    excluded: &[bool],
) -> usize {
    let score = |i: usize| {
        let p = belief.chance_stable(i);
        p * counts.predecessors[i] as f64 + (1.0 - p) * counts.successors[i] as f64
    };
    let mut best = (f64::NEG_INFINITY, usize::MAX);
    for &i in remaining.items.iter().filter(|&&i| !excluded[i]) {
        let s = score(i);
        if s > best.0 || (s == best.0 && i < best.1) {
            best = (s, i);
        }
    }
    best.1
}

#[cfg(test)]
mod guided_tests {
    use nalgebra::{Isometry3, Point3, Vector3};
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::stability::{
        ContactConfiguration, ContactPoint, ContactRegion, ContainmentTolerance,
    };

    /// Configurations on random subsets of 6 points, and a monotone verdict: stable iff the subset
    /// holds at least `need` of the first 4 points.
    fn instance(rng: &mut ChaCha8Rng) -> (Vec<ContactConfiguration>, Vec<bool>) {
        let need = rng.random_range(1..4);
        let (configs, stable) = (0..60)
            .map(|_| {
                let mask: u32 = rng.random_range(0..64);
                let points = (0..6)
                    .filter(|k| mask & (1 << k) != 0)
                    .map(|k| ContactPoint {
                        position: Point3::new(0.1 * k as f64, 0.0, 0.0),
                        normal: -Vector3::z(),
                        friction: 0.5,
                    })
                    .collect();
                let config = ContactConfiguration {
                    object_pose: Isometry3::identity(),
                    environment: vec![ContactRegion {
                        surface: "table".into(),
                        points,
                    }],
                    presses: vec![],
                    grasps: vec![],
                };
                (config, (mask & 0b1111).count_ones() >= need)
            })
            .unzip();
        (configs, stable)
    }

    #[test]
    fn guided_order_gives_the_naive_result_with_or_without_a_prior() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        for _ in 0..50 {
            let (configs, truth) = instance(&mut rng);
            let graph = ContainmentGraph::build(&configs, &ContainmentTolerance::default());
            let check = |i: usize| Ok::<bool, ()>(truth[i]);
            let naive = find_stable_configs_naive(configs.len(), check).unwrap();
            let prior: Vec<bool> = (0..configs.len()).map(|_| rng.random_bool(0.5)).collect();
            for prior in [None, Some(prior.as_slice())] {
                let guided = find_stable_configs_guided(&graph, prior, check).unwrap();
                assert_eq!(guided.stable, naive.stable);
                assert_eq!(
                    guided.solved + guided.activated + guided.blocked,
                    configs.len()
                );
                for width in [1, 2, 3, 8] {
                    let batch = find_stable_configs_guided_batch(&graph, prior, width, |picks| {
                        Ok::<_, ()>(picks.iter().map(|&i| truth[i]).collect())
                    })
                    .unwrap();
                    assert_eq!(batch.stable, naive.stable, "width {width}");
                    assert_eq!(
                        batch.solved + batch.activated + batch.blocked,
                        configs.len()
                    );
                    if width == 1 {
                        assert_eq!(batch, guided, "width 1 is the guided order");
                    }
                }
            }
        }
    }

    #[test]
    fn known_unstable_configurations_are_decided_first_and_block_what_they_contain() {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let mut known_total = 0;
        for _ in 0..50 {
            let (configs, truth) = instance(&mut rng);
            let graph = ContainmentGraph::build(&configs, &ContainmentTolerance::default());
            let known: Vec<bool> = truth.iter().map(|s| !s && rng.random_bool(0.3)).collect();
            let mut asked = Vec::new();
            let found = find_stable_configs_guided_known(&graph, None, &known, 2, |picks| {
                asked.extend_from_slice(picks);
                Ok::<_, ()>(picks.iter().map(|&i| truth[i]).collect())
            })
            .unwrap();
            assert_eq!(found.stable, truth);
            assert_eq!(
                found.solved + found.activated + found.blocked + found.known,
                configs.len()
            );
            for (i, _) in known.iter().enumerate().filter(|(_, k)| **k) {
                assert!(!asked.contains(&i), "known {i} was solved");
                for &s in graph.successors(i) {
                    assert!(
                        !asked.contains(&s),
                        "{s}, contained in known {i}, was solved"
                    );
                }
            }
            known_total += found.known;
        }
        assert!(known_total > 0);
    }

    #[test]
    fn no_pick_order_solves_fewer_than_the_bound() {
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        for _ in 0..50 {
            let (configs, truth) = instance(&mut rng);
            let graph = ContainmentGraph::build(&configs, &ContainmentTolerance::default());
            let bound = fewest_containment_solves(&graph, &truth);
            let check = |i: usize| Ok::<bool, ()>(truth[i]);
            let blind = find_stable_configs_guided(&graph, None, check).unwrap();
            assert!(blind.solved >= bound, "{} < {bound}", blind.solved);
            let oracle = find_stable_configs_guided(&graph, Some(&truth), check).unwrap();
            assert!(oracle.solved >= bound);
            let mut random = ChaCha8Rng::seed_from_u64(1);
            let thesis = find_stable_configs_containment(&graph, &mut random, check).unwrap();
            assert!(thesis.solved >= bound);
        }
    }

    #[test]
    fn the_bound_counts_minimal_stable_and_maximal_unstable_configurations_once() {
        let point = |x: f64| ContactPoint {
            position: Point3::new(x, 0.0, 0.0),
            normal: -Vector3::z(),
            friction: 0.5,
        };
        let config = |xs: &[f64]| ContactConfiguration {
            object_pose: Isometry3::identity(),
            environment: vec![ContactRegion {
                surface: "table".into(),
                points: xs.iter().map(|x| point(*x)).collect(),
            }],
            presses: vec![],
            grasps: vec![],
        };
        // {0} ⊆ {0, 1} = {0, 1} ⊆ {0, 1, 2}; {3} apart.
        let configs = [
            config(&[0.0]),
            config(&[0.0, 0.1]),
            config(&[0.0, 0.1]),
            config(&[0.0, 0.1, 0.2]),
            config(&[0.3]),
        ];
        let graph = ContainmentGraph::build(&configs, &ContainmentTolerance::default());
        // Stable from {0, 1} up: the two equal minimal ones count once, the unstable {0} and {3}
        // are each maximal among the unstable.
        let stable = [false, true, true, true, false];
        assert_eq!(fewest_containment_solves(&graph, &stable), 3);
        assert_eq!(fewest_containment_solves(&graph, &[true; 5]), 2);
        assert_eq!(fewest_containment_solves(&graph, &[false; 5]), 2);
    }
}
