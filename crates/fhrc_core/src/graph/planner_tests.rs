//! Tests of the operation graph and the planners on small hand-made candidate sets.

use nalgebra::{Isometry3, Translation3, UnitQuaternion};
use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::*;
use crate::robot::ARM_DOF;

fn grasp_at(x: f64) -> ArmState {
    ArmState {
        contact: ArmContact::Grasp(Isometry3::from_parts(
            Translation3::new(x, 0.2, 0.0),
            UnitQuaternion::identity(),
        )),
        joints: Some([x; ARM_DOF]),
    }
}

/// Candidate `i` grasps with the left gripper at position `l` and the right at `r`.
fn candidates(grasps: &[(u8, u8)]) -> Vec<Candidate> {
    grasps
        .iter()
        .enumerate()
        .map(|(i, &(l, r))| Candidate {
            id: format!("c{i}"),
            object_pose: Isometry3::identity(),
            left: grasp_at(f64::from(l) * 0.1),
            right: grasp_at(-f64::from(r) * 0.1),
            environment: vec![],
        })
        .collect()
}

fn table(rows: &[&str]) -> StableTable {
    let operations = rows[0].len();
    let stable = rows
        .iter()
        .flat_map(|r| r.chars().map(|c| c == '1'))
        .collect();
    StableTable::new(rows.len(), operations, stable).unwrap()
}

#[test]
fn min_changes_uses_the_intersections_of_stable_regions() {
    // c0 covers 0-1, c1 covers 1-3 and shares c0's left grasp, c2 covers 2-4, c3 covers 0-4 poorly.
    let cands = candidates(&[(1, 1), (1, 2), (3, 3), (4, 4)]);
    let t = table(&["11000", "01110", "00111", "10001"]);
    let keys = ContactKeys::new(&cands, None);
    let plan = min_changes_plan(&t, &keys, LinkWeight::GripperMoves, None).unwrap();
    // Two regrasps straight from c0 to c2 beat 1 + 2 through c1.
    assert_eq!(plan.choices(), vec![0, 0, 2, 2, 2]);
    assert_eq!(plan.regrasps, 2);
    assert_eq!(plan.steps.len(), 2);
    assert_eq!(plan.steps[1].operations, 2..5);
}

#[test]
fn greedy_keeps_the_current_configuration_while_it_is_stable() {
    let cands = candidates(&[(1, 1), (1, 2), (3, 3), (4, 4)]);
    let t = table(&["11000", "01110", "00111", "10001"]);
    let keys = ContactKeys::new(&cands, None);
    let greedy = greedy_plan(&t, &keys, LinkWeight::GripperMoves, None).unwrap();
    assert_eq!(greedy.choices(), vec![0, 0, 1, 1, 2]);
    assert_eq!(greedy.regrasps, 1 + 2);
    let first = first_stable_plan(&t, &keys, None).unwrap();
    assert_eq!(first.choices(), vec![0, 0, 1, 1, 2]);
}

#[test]
fn the_start_configuration_counts_and_is_kept_when_stable() {
    let mut cands = candidates(&[(1, 1), (2, 2), (5, 5)]);
    let start = cands.pop().unwrap();
    let t = table(&["111", "111"]);
    let keys = ContactKeys::new(&cands, Some(&start));
    let plan = min_changes_plan(&t, &keys, LinkWeight::GripperMoves, Some(2)).unwrap();
    assert_eq!(plan.steps.len(), 1);
    assert_eq!(plan.regrasps, 2);
}

#[test]
fn an_operation_nothing_holds_is_named() {
    let cands = candidates(&[(1, 1)]);
    let keys = ContactKeys::new(&cands, None);
    let error = min_changes_plan(&table(&["101"]), &keys, LinkWeight::GripperMoves, None);
    assert_eq!(
        error,
        Err(GraphError::NoStableConfiguration { operation: 1 })
    );
    assert!(StableTable::new(2, 2, vec![true]).is_err());
}

#[test]
fn a_failing_transition_is_removed_and_the_graph_searched_again() {
    let cands = candidates(&[(1, 1), (1, 2), (3, 3)]);
    let t = table(&["1100", "0111", "0011"]);
    let keys = ContactKeys::new(&cands, None);
    let mut graph = OperationGraph::build(&t, &keys, LinkWeight::GripperMoves, None).unwrap();
    let mut attempts = Vec::new();
    let planned = plan_with_transitions(&mut graph, &keys, 10, |from, to| {
        attempts.push((from, to));
        Ok::<_, ()>(((from, to) != (0, 1)).then_some((from, to)))
    })
    .unwrap();
    assert_eq!(attempts[0], (0, 1));
    assert_eq!(planned.sequence.choices(), vec![0, 0, 2, 2]);
    assert_eq!(planned.transitions, vec![(0, 2)]);
    assert_eq!(planned.searches, 2);
    assert!(planned.removed_links >= 1);
}

/// Drives [`next_transitions`] as the plan service does: up to `batch` of the unplanned
/// transitions of the best sequence are planned together by `feasible`, until it is complete.
fn plan_in_batches(
    graph: &mut OperationGraph,
    keys: &ContactKeys,
    batch: usize,
    feasible: impl Fn(usize, usize) -> bool,
) -> Result<PlannedSequence<(usize, usize)>, GraphError> {
    let mut known = std::collections::HashMap::new();
    loop {
        match next_transitions(graph, keys, 1000, |a, b| known.get(&(a, b)).cloned())? {
            TransitionNeed::Planned(planned) => return Ok(planned),
            TransitionNeed::Unplanned { pairs, .. } => {
                assert!(
                    !pairs.is_empty(),
                    "an unplanned sequence names what to plan"
                );
                for &(a, b) in pairs.iter().take(batch) {
                    assert!(
                        known
                            .insert((a, b), feasible(a, b).then_some((a, b)))
                            .is_none()
                    );
                }
            }
        }
    }
}

/// A table of `grasps.len()` candidates x 6 operations from `bits`, every operation held by at
/// least one candidate.
fn covered_table(candidates: usize, bits: &[bool]) -> StableTable {
    let operations = 6;
    let stable = (0..candidates * operations)
        .map(|k| bits[k % bits.len()] || k / operations == (k % operations) % candidates)
        .collect();
    StableTable::new(candidates, operations, stable).unwrap()
}

proptest! {
    /// Planning the transitions a sequence needs together, in batches of any size, gives the
    /// sequence, the transitions and the removed links of planning them one by one.
    #[test]
    fn transitions_planned_in_batches_give_the_one_by_one_plan(
        grasps in prop::collection::vec((1u8..=4, 1u8..=4), 3..8),
        bits in prop::collection::vec(prop::bool::weighted(0.3), 48),
        failing in prop::collection::vec(prop::bool::weighted(0.35), 64),
        batch in 1usize..5,
    ) {
        let cands = candidates(&grasps);
        let t = covered_table(cands.len(), &bits);
        let keys = ContactKeys::new(&cands, None);
        let build = || OperationGraph::build(&t, &keys, LinkWeight::GripperMoves, None).unwrap();
        let feasible = |a: usize, b: usize| !failing[(a * 8 + b) % 64];
        let one_by_one = plan_with_transitions(&mut build(), &keys, 1000, |a, b| {
            Ok::<_, ()>(feasible(a, b).then_some((a, b)))
        });
        let batched = plan_in_batches(&mut build(), &keys, batch, feasible);
        match (one_by_one, batched) {
            (Ok(one), Ok(together)) => {
                prop_assert_eq!(&together.sequence, &one.sequence);
                prop_assert_eq!(&together.transitions, &one.transitions);
                prop_assert_eq!(together.removed_links, one.removed_links);
                prop_assert_eq!(together.from_start, one.from_start);
            }
            (Err(TransitionLoopError::Graph(one)), Err(together)) => {
                prop_assert_eq!(together, one);
            }
            (one, together) => prop_assert!(false, "one by one {:?}, batched {:?}", one, together),
        }
    }
}

#[test]
fn next_transitions_returns_every_unplanned_transition_of_the_best_sequence() {
    let cands = candidates(&[(1, 1), (1, 2), (3, 3)]);
    let t = table(&["1000", "0110", "0001"]);
    let keys = ContactKeys::new(&cands, None);
    let mut graph = OperationGraph::build(&t, &keys, LinkWeight::GripperMoves, None).unwrap();
    let need = next_transitions(&mut graph, &keys, 10, |_, _| None::<Option<()>>).unwrap();
    let TransitionNeed::Unplanned { sequence, pairs } = need else {
        panic!("nothing is planned yet");
    };
    assert_eq!(sequence.choices(), vec![0, 1, 1, 2]);
    assert_eq!(pairs, vec![(0, 1), (1, 2)]);
}

#[test]
fn every_transition_failing_ends_with_no_transition() {
    let cands = candidates(&[(1, 1), (3, 3)]);
    let keys = ContactKeys::new(&cands, None);
    let mut graph =
        OperationGraph::build(&table(&["10", "01"]), &keys, LinkWeight::GripperMoves, None)
            .unwrap();
    let result = plan_with_transitions(&mut graph, &keys, 10, |_, _| Ok::<Option<()>, ()>(None));
    assert!(matches!(
        result,
        Err(TransitionLoopError::Graph(GraphError::NoTransition { .. }))
    ));
}

#[test]
fn the_random_planner_counts_its_samples() {
    let cands = candidates(&[(1, 1), (2, 2), (3, 3), (4, 4)]);
    let keys = ContactKeys::new(&cands, None);
    let t = table(&["10", "00", "01", "00"]);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let outcome = random_plan(&t, &keys, None, 1000, &mut rng).unwrap();
    assert_eq!(outcome.sequence.choices(), vec![0, 2]);
    assert!(outcome.samples_per_sampled_operation >= 1.0);
    let none = table(&["10", "00"]);
    let exhausted = random_plan(&none, &keys, None, 50, &mut rng);
    assert_eq!(
        exhausted.unwrap_err(),
        GraphError::NoStableConfiguration { operation: 1 }
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    /// No plan from min-changes has more regrasps than greedy's, first-stable's or random's on the
    /// same candidates and table (issue 5's property).
    #[test]
    fn min_changes_never_needs_more_regrasps(
        grasps in prop::collection::vec((0u8..4, 0u8..4), 2..9),
        seed in any::<u64>(),
        density in 0.2f64..0.8,
        operations in 1usize..12,
    ) {
        let cands = candidates(&grasps);
        let keys = ContactKeys::new(&cands, None);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let stable = (0..cands.len() * operations)
            .map(|_| rand::RngExt::random_bool(&mut rng, density))
            .collect();
        let t = StableTable::new(cands.len(), operations, stable).unwrap();
        prop_assume!(t.first_uncovered().is_none());
        for weight in [LinkWeight::GripperMoves, LinkWeight::ContactChanges] {
            let best = min_changes_plan(&t, &keys, weight, None).unwrap();
            let greedy = greedy_plan(&t, &keys, weight, None).unwrap();
            let first = first_stable_plan(&t, &keys, None).unwrap();
            let random = random_plan(&t, &keys, None, 10_000, &mut rng).unwrap().sequence;
            for other in [&greedy, &first, &random] {
                prop_assert!(best.changes(weight) <= other.changes(weight));
            }
            let choices = best.choices();
            prop_assert_eq!(choices.len(), operations);
            for (o, c) in choices.iter().enumerate() {
                prop_assert!(t.is_stable(*c, o));
            }
        }
    }
}

/// The cost Dijkstra minimises, recomputed: changes first, then configuration switches.
fn path_cost(choices: &[usize], keys: &ContactKeys, weight: LinkWeight) -> u64 {
    choices
        .windows(2)
        .map(|w| {
            (u64::from(keys.changes(weight, w[0], w[1])) << 32)
                + u64::from(!keys.same_configuration(w[0], w[1]))
        })
        .sum()
}

/// The minimal cost by dynamic programming over every pair of neighbouring candidates, with the
/// transitions in `forbidden` left out.
fn brute_force_cost(
    t: &StableTable,
    keys: &ContactKeys,
    weight: LinkWeight,
    forbidden: &[(usize, usize)],
) -> Option<u64> {
    let mut best: Vec<Option<u64>> = (0..t.candidates)
        .map(|c| t.is_stable(c, 0).then_some(0))
        .collect();
    for o in 1..t.operations {
        best = (0..t.candidates)
            .map(|b| {
                if !t.is_stable(b, o) {
                    return None;
                }
                (0..t.candidates)
                    .filter(|a| !forbidden.contains(&(*a, b)))
                    .filter_map(|a| best[a].map(|d| d + path_cost(&[a, b], keys, weight)))
                    .min()
            })
            .collect();
    }
    best.into_iter().flatten().min()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]
    /// The hub links give exactly the cost of linking every pair of neighbouring candidates, before
    /// and after transitions are removed.
    #[test]
    fn hub_links_cost_exactly_the_pairwise_weights(
        grasps in prop::collection::vec((0u8..3, 0u8..3), 2..8),
        seed in any::<u64>(),
        operations in 1usize..8,
        removals in prop::collection::vec((0usize..8, 0usize..8), 0..4),
    ) {
        let cands = candidates(&grasps);
        let keys = ContactKeys::new(&cands, None);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let stable = (0..cands.len() * operations)
            .map(|_| rand::RngExt::random_bool(&mut rng, 0.6))
            .collect();
        let t = StableTable::new(cands.len(), operations, stable).unwrap();
        prop_assume!(t.first_uncovered().is_none());
        for weight in [LinkWeight::GripperMoves, LinkWeight::ContactChanges] {
            let mut graph = OperationGraph::build(&t, &keys, weight, None).unwrap();
            let mut forbidden = Vec::new();
            for &(a, b) in &removals {
                let (a, b) = (a % cands.len(), b % cands.len());
                graph.remove_transition(Some(a), b, &keys);
                forbidden.push((a, b));
                let expected = brute_force_cost(&t, &keys, weight, &forbidden);
                let found = graph.shortest_sequence(&keys).map(|s| path_cost(&s.choices(), &keys, weight));
                prop_assert_eq!(found, expected);
            }
            let best = brute_force_cost(&t, &keys, weight, &forbidden);
            let found = graph.shortest_sequence(&keys).map(|s| path_cost(&s.choices(), &keys, weight));
            prop_assert_eq!(found, best);
        }
    }
}
