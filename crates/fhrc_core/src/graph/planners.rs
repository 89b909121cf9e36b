//! The stable-sequence planners of thesis tables 5.1 and 6.1 over a [`StableTable`]: min-change
//! (Dijkstra on the operation graph, with the transition loop of Algorithms 1 and 2), greedy
//! (operations revealed one by one), random (table 5.1's baseline) and first-stable (table 6.1's
//! baseline).

use std::collections::HashMap;

use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use super::error::GraphError;
use super::keys::{ContactKeys, LinkWeight};
use super::operation_graph::OperationGraph;
use super::sequence::{StableSequence, StableTable};

/// Which planner chooses the configurations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlannerKind {
    /// Dijkstra on the operation graph: the fewest changes (min-regrasp, thesis §5.2.1, §6.2.1).
    #[default]
    MinChanges,
    /// Operations revealed one by one (§5.2.1, the greedy planner).
    Greedy,
    /// Random sampling until stable, kept while stable (table 5.1's random planner).
    Random,
    /// For each operation the first stable candidate in order (table 6.1's baseline).
    FirstStable,
}

impl PlannerKind {
    /// Every planner, in table order.
    pub const ALL: [PlannerKind; 4] = [
        PlannerKind::Random,
        PlannerKind::Greedy,
        PlannerKind::MinChanges,
        PlannerKind::FirstStable,
    ];

    /// Its name in tables and settings.
    pub fn name(self) -> &'static str {
        match self {
            PlannerKind::MinChanges => "min_changes",
            PlannerKind::Greedy => "greedy",
            PlannerKind::Random => "random",
            PlannerKind::FirstStable => "first_stable",
        }
    }
}

/// A planned sequence and what the planner did to find it.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct PlannerOutcome {
    /// The sequence.
    pub sequence: StableSequence,
    /// Random planner: candidates drawn per operation that needed sampling (0 otherwise).
    pub samples_per_sampled_operation: f64,
    /// Min-changes planner: links removed because their transition failed.
    pub removed_links: usize,
}

/// The greedy planner (thesis §5.2.1): keep the current configuration while it is stable; when the
/// next operation needs a change, take the stable candidate with the fewest changes from the
/// current one (ties: the lowest index). It cannot look ahead.
///
/// # Complexity
/// O(operations x candidates).
pub fn greedy_plan(
    table: &StableTable,
    keys: &ContactKeys,
    weight: LinkWeight,
    start: Option<usize>,
) -> Result<StableSequence, GraphError> {
    check_coverage(table)?;
    let mut current = start;
    let mut chosen = Vec::with_capacity(table.operations);
    for o in 0..table.operations {
        let keep = current.filter(|&c| c < table.candidates && table.is_stable(c, o));
        let next = keep.unwrap_or_else(|| {
            table
                .column(o)
                .min_by_key(|&c| current.map_or(0, |cur| keys.changes(weight, cur, c)))
                .expect("column not empty")
        });
        chosen.push(next);
        current = Some(next);
    }
    Ok(StableSequence::from_choices(&chosen, keys, start))
}

/// The baseline of thesis table 6.1: for each operation, the first candidate in order that is stable
/// against it.
///
/// # Complexity
/// O(operations x candidates).
pub fn first_stable_plan(
    table: &StableTable,
    keys: &ContactKeys,
    start: Option<usize>,
) -> Result<StableSequence, GraphError> {
    check_coverage(table)?;
    let chosen: Vec<usize> = (0..table.operations)
        .map(|o| table.column(o).next().expect("column not empty"))
        .collect();
    Ok(StableSequence::from_choices(&chosen, keys, start))
}

/// The random planner of thesis table 5.1: for the first operation draw candidates uniformly (with
/// replacement) until one is stable; for each next operation keep the current one while stable,
/// else draw again. At most `max_samples` draws per operation.
///
/// # Complexity
/// O(operations x max_samples).
pub fn random_plan(
    table: &StableTable,
    keys: &ContactKeys,
    start: Option<usize>,
    max_samples: usize,
    rng: &mut impl Rng,
) -> Result<PlannerOutcome, GraphError> {
    check_coverage(table)?;
    let mut current = start.filter(|&c| c < table.candidates);
    let (mut chosen, mut draws, mut sampled) = (Vec::new(), 0_usize, 0_usize);
    for o in 0..table.operations {
        if let Some(c) = current.filter(|&c| table.is_stable(c, o)) {
            chosen.push(c);
            continue;
        }
        sampled += 1;
        let mut found = None;
        for _ in 0..max_samples {
            draws += 1;
            let c = rng.random_range(0..table.candidates);
            if table.is_stable(c, o) {
                found = Some(c);
                break;
            }
        }
        let c = found.ok_or(GraphError::SamplesExhausted {
            operation: o,
            samples: max_samples,
        })?;
        chosen.push(c);
        current = Some(c);
    }
    Ok(PlannerOutcome {
        sequence: StableSequence::from_choices(&chosen, keys, start),
        samples_per_sampled_operation: draws as f64 / sampled.max(1) as f64,
        removed_links: 0,
    })
}

/// The min-changes planner without transitions: Dijkstra on the operation graph.
pub fn min_changes_plan(
    table: &StableTable,
    keys: &ContactKeys,
    weight: LinkWeight,
    start: Option<usize>,
) -> Result<StableSequence, GraphError> {
    let graph = OperationGraph::build(table, keys, weight, start)?;
    graph
        .shortest_sequence(keys)
        .ok_or(GraphError::NoTransition { removed: 0 })
}

/// A sequence whose transitions were all planned, with those transitions in order.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannedSequence<T> {
    /// The sequence.
    pub sequence: StableSequence,
    /// The transitions in execution order: from the start configuration to step 0 first when a
    /// start was given and differs from it ([`Self::from_start`]), then between consecutive steps.
    pub transitions: Vec<T>,
    /// Whether `transitions[0]` leaves the start configuration.
    pub from_start: bool,
    /// Links removed from the graph because a transition failed.
    pub removed_links: usize,
    /// Searches made (1 when every transition of the first sequence was planned).
    pub searches: usize,
}

/// Why [`plan_with_transitions`] failed.
#[derive(Debug, Clone, PartialEq)]
pub enum TransitionLoopError<E> {
    /// No sequence could be found (graph errors, or every sequence needs a failing transition).
    Graph(GraphError),
    /// The transition planner failed for a reason other than "no transition" (it is passed on).
    Transition(E),
}

/// The outer loop of Algorithms 1 and 2 (PlanStableSequence): search the operation graph, plan the
/// transition between every two consecutive configurations (from the start configuration first, when
/// the graph has one) with `plan_transition(from, to)` (indices into `keys`; the start is its last
/// entry), and when one returns `Ok(None)` remove that transition's links
/// ([`OperationGraph::remove_transition`]) and search again, at most `max_searches` times.
/// Transitions already planned are reused across searches.
pub fn plan_with_transitions<T: Clone, E>(
    graph: &mut OperationGraph,
    keys: &ContactKeys,
    max_searches: usize,
    mut plan_transition: impl FnMut(usize, usize) -> Result<Option<T>, E>,
) -> Result<PlannedSequence<T>, TransitionLoopError<E>> {
    let start = graph.start();
    let mut planned: HashMap<(usize, usize), T> = HashMap::new();
    for search in 1..=max_searches.max(1) {
        let no_path = || GraphError::NoTransition {
            removed: graph.removed_links(),
        };
        let sequence = graph
            .shortest_sequence(keys)
            .ok_or_else(|| TransitionLoopError::Graph(no_path()))?;
        let pairs = transition_pairs(&sequence, keys, start);
        let mut failed = None;
        for &(from, to) in &pairs {
            if planned.contains_key(&(from, to)) {
                continue;
            }
            match plan_transition(from, to).map_err(TransitionLoopError::Transition)? {
                Some(t) => drop(planned.insert((from, to), t)),
                None => {
                    failed = Some((from, to));
                    break;
                }
            }
        }
        let Some((from, to)) = failed else {
            return Ok(PlannedSequence {
                from_start: pairs.first().is_some_and(|p| Some(p.0) == start),
                transitions: pairs.iter().map(|p| planned[p].clone()).collect(),
                sequence,
                removed_links: graph.removed_links(),
                searches: search,
            });
        };
        graph.remove_transition((Some(from) != start).then_some(from), to, keys);
    }
    Err(TransitionLoopError::Graph(GraphError::NoTransition {
        removed: graph.removed_links(),
    }))
}

/// What [`next_transitions`] found.
#[derive(Debug, Clone, PartialEq)]
pub enum TransitionNeed<T> {
    /// Every transition of the best sequence is planned and feasible.
    Planned(PlannedSequence<T>),
    /// The best sequence with the known failures' links removed, and its transitions not planned
    /// yet, in execution order.
    Unplanned {
        /// The sequence.
        sequence: StableSequence,
        /// Its unplanned transitions `(from, to)` (indices into the keys; the start is its last).
        pairs: Vec<(usize, usize)>,
    },
}

/// The outer loop of Algorithms 1 and 2 ([`plan_with_transitions`]) for a caller that plans
/// transitions itself, several at once: searches the graph with the transitions planned so far
/// (`known(from, to)`: `Some(Some(t))` feasible, `Some(None)` infeasible, `None` not planned) and
/// returns the sequence with all its transitions, or every transition of the best sequence still
/// to plan, in execution order and once each. Transitions of one sequence are independent (each
/// goes between two fixed configurations), so they can be planned together.
///
/// A known failure removes its links only where [`plan_with_transitions`] would meet it: when every
/// transition before it in the sequence is planned and feasible. So when each transition's outcome
/// does not depend on when it is planned, calling this until `Planned`, planning any non-empty
/// prefix of the pairs in between, gives exactly the sequence, transitions and removed links of
/// [`plan_with_transitions`] (a property test).
pub fn next_transitions<T: Clone>(
    graph: &mut OperationGraph,
    keys: &ContactKeys,
    max_searches: usize,
    known: impl Fn(usize, usize) -> Option<Option<T>>,
) -> Result<TransitionNeed<T>, GraphError> {
    let start = graph.start();
    let unplanned_seen = std::cell::Cell::new(false);
    let planned = plan_with_transitions(graph, keys, max_searches, |from, to| {
        let outcome = known(from, to);
        unplanned_seen.set(unplanned_seen.get() || outcome.is_none());
        Ok::<_, std::convert::Infallible>(match outcome {
            Some(Some(t)) => Some(Some(t)),
            // Met only after every earlier transition is feasible: one by one would stop here.
            Some(None) if !unplanned_seen.get() => None,
            // Not planned, or a failure behind one that is not: decided at a later call.
            _ => Some(None),
        })
    })
    .map_err(|e| match e {
        TransitionLoopError::Graph(e) => e,
        TransitionLoopError::Transition(never) => match never {},
    })?;
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    for (pair, transition) in transition_pairs(&planned.sequence, keys, start)
        .into_iter()
        .zip(&planned.transitions)
    {
        if transition.is_none() && known(pair.0, pair.1).is_none() && !pairs.contains(&pair) {
            pairs.push(pair);
        }
    }
    if planned.transitions.iter().any(Option::is_none) {
        return Ok(TransitionNeed::Unplanned {
            sequence: planned.sequence,
            pairs,
        });
    }
    Ok(TransitionNeed::Planned(PlannedSequence {
        transitions: planned.transitions.into_iter().flatten().collect(),
        sequence: planned.sequence,
        from_start: planned.from_start,
        removed_links: planned.removed_links,
        searches: planned.searches,
    }))
}

/// The consecutive configurations of `sequence` that need a transition, from `start` first.
fn transition_pairs(
    sequence: &StableSequence,
    keys: &ContactKeys,
    start: Option<usize>,
) -> Vec<(usize, usize)> {
    let visited: Vec<usize> = start
        .into_iter()
        .chain(sequence.steps.iter().map(|s| s.candidate))
        .collect();
    visited
        .windows(2)
        .filter(|w| !keys.same_configuration(w[0], w[1]))
        .map(|w| (w[0], w[1]))
        .collect()
}

fn check_coverage(table: &StableTable) -> Result<(), GraphError> {
    if table.operations == 0 {
        return Err(GraphError::NoOperations);
    }
    match table.first_uncovered() {
        Some(operation) => Err(GraphError::NoStableConfiguration { operation }),
        None => Ok(()),
    }
}
