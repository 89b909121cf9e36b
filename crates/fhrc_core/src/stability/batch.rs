//! Batch checks: configurations x operations (thesis §4.4.2, §5.2, §6.3; the `/fhrc/check_stability`
//! request). Each configuration is prepared once and reused for every operation and primitive force.

use std::borrow::Cow;

use nalgebra::Vector6;
use rand::Rng;
use rayon::prelude::*;

use super::configuration::{ContactConfiguration, GraspConfiguration};
use super::conic_model::{ConicOutcome, operation_wrenches};
use super::contact_qp::PreparedContacts;
use super::containment::{ContainmentGraph, ContainmentTolerance};
use super::error::{StabilityError, require_finite};
use super::find_stable::{
    FoundStable, find_stable_configs_containment, find_stable_configs_guided_known,
    find_stable_configs_naive,
};
use super::grasp_lp::PreparedGrasp;
use super::interpolation::{InterpolationOrder, interpolation_order};
use super::options::{CheckOptions, GripLimits};
use super::verdict::{UnstableReason, Verdict};
use crate::task::{ModelledOperation, ObjectDescription};

/// The verdicts of a batch, row-major `configuration x operation` (entry `c * operations + o`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StabilityMatrix {
    /// Number of configurations (rows).
    pub configurations: usize,
    /// Number of operations (columns).
    pub operations: usize,
    /// Whether configuration `c` is stable against operation `o`.
    pub stable: Vec<bool>,
    /// The margin (see [`Verdict`]): the smallest over the wrenches checked (the primitives, then
    /// the weight alone with `CheckOptions::at_rest`), the failing one's when unstable; `None` when
    /// not computed (contact checks, and verdicts inferred by containment).
    pub margin: Vec<Option<f64>>,
    /// The first failing wrench of an unstable entry that was solved (one past the last primitive:
    /// the weight alone).
    pub failing_primitive: Vec<Option<usize>>,
    /// Primitive-force problems (LPs or QPs) solved.
    pub problems_solved: usize,
    /// Entries found stable by containment (Algorithm 4, Property 1) without solving.
    pub activated: usize,
    /// Entries found unstable by containment (Algorithm 4, Property 2) without solving.
    pub blocked: usize,
    /// Entries found stable without solving because the operation's wrenches lie between those of
    /// two operations the configuration is stable against ([`interpolation_order`]), or in the
    /// hull of wrenches it is known to resist (the guided containment strategy).
    pub interpolated: usize,
    /// Entries found unstable without solving because the infeasibility certificate of one of the
    /// configuration's earlier solves also proves a wrench of the operation infeasible (Farkas'
    /// lemma; the guided containment strategy only).
    pub certified: usize,
}

impl StabilityMatrix {
    fn new(configurations: usize, operations: usize) -> Self {
        let n = configurations * operations;
        Self {
            configurations,
            operations,
            stable: vec![false; n],
            margin: vec![None; n],
            failing_primitive: vec![None; n],
            ..Self::default()
        }
    }

    /// Whether configuration `c` is stable against operation `o` (`false` out of range).
    pub fn is_stable(&self, c: usize, o: usize) -> bool {
        o < self.operations && self.stable.get(c * self.operations + o) == Some(&true)
    }

    fn record(&mut self, entry: usize, outcome: &ConicOutcome, margin: bool) {
        self.stable[entry] = outcome.verdict.is_stable();
        self.margin[entry] = margin.then_some(outcome.margin);
        if let Verdict::Unstable {
            failing_primitive, ..
        } = outcome.verdict
        {
            self.failing_primitive[entry] = failing_primitive;
        }
        self.problems_solved += outcome.solved;
    }
}

/// Each operation's wrenches under the options' force model, checked for finite numbers once.
fn batch_wrenches<'a>(
    operations: &'a [ModelledOperation],
    options: &CheckOptions,
) -> Result<Vec<Cow<'a, [Vector6<f64>]>>, StabilityError> {
    operations
        .iter()
        .enumerate()
        .map(|(o, op)| {
            let wrenches = operation_wrenches(op, options.force_model, options.checks_rest());
            for (i, w) in wrenches.iter().enumerate() {
                require_finite(&format!("operations[{o}].wrenches[{i}]"), w.as_slice())?;
            }
            Ok(wrenches)
        })
        .collect()
}

/// The grasp check (Eq. 4.2) of every configuration against every operation under the conic (or
/// idealized) model: each configuration prepared once ([`PreparedGrasp`]), each operation's
/// primitives, then the weight alone (`CheckOptions::at_rest`, solved once per configuration),
/// checked until the first failure.
///
/// # Complexity
/// O(configs * (operations * nF + 1)) small problems (unimanual: no LP; bimanual: a 26x6 dense
/// LP).
pub fn check_batch(
    object: &ObjectDescription,
    configs: &[GraspConfiguration],
    operations: &[ModelledOperation],
    limits: &GripLimits,
    options: &CheckOptions,
) -> Result<StabilityMatrix, StabilityError> {
    let wrenches = batch_wrenches(operations, options)?;
    let mut matrix = StabilityMatrix::new(configs.len(), operations.len());
    // Rows are independent: solved in parallel (rayon), recorded in order.
    let rows = configs
        .par_iter()
        .enumerate()
        .map(|(c, config)| {
            let prepared = PreparedGrasp::new(config, object, limits, options)
                .map_err(|e| e.within(&format!("configurations[{c}]")))?;
            wrenches
                .iter()
                .map(|w| prepared.conic_outcome(w))
                .collect::<Result<Vec<_>, _>>()
        })
        .collect::<Result<Vec<_>, _>>()?;
    for (c, row) in rows.iter().enumerate() {
        for (o, outcome) in row.iter().enumerate() {
            matrix.record(c * operations.len() + o, outcome, true);
        }
    }
    Ok(matrix)
}

/// How [`check_contact_batch`] runs FindStableConfigs for each operation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FindStrategy {
    /// Algorithm 3: solve every configuration.
    Naive,
    /// Algorithm 4 with the guided pick order ([`find_stable_configs_guided`](super::find_stable_configs_guided)),
    /// each operation's prior being the verdicts of the operation processed before whose primitive
    /// wrenches are nearest (`nearest_processed`): infer verdicts through the
    /// containment graph built with this tolerance; operations are taken in
    /// [`interpolation_order`](super::interpolation_order), and a configuration stable against the
    /// two operations that bracket one is stable against it without solving. Deterministic (the RNG
    /// is not used).
    Containment(ContainmentTolerance),
    /// Algorithm 4 as in the thesis: configurations picked uniformly at random with the RNG.
    ContainmentRandom(ContainmentTolerance),
}

/// The contact check (Eq. 4.3) of every configuration against every operation, with FindStableConfigs
/// by `strategy` per operation (thesis §6.3). `rng` picks Algorithm 4's configurations.
///
/// # Complexity
/// Naive: O(configs * operations * nF) QPs. Containment: the graph costs O(configs^2 c) once, and each
/// operation solves only the configurations it cannot infer.
pub fn check_contact_batch(
    object: &ObjectDescription,
    configs: &[ContactConfiguration],
    operations: &[ModelledOperation],
    limits: &GripLimits,
    options: &CheckOptions,
    strategy: FindStrategy,
    rng: &mut impl Rng,
) -> Result<StabilityMatrix, StabilityError> {
    let wrenches = batch_wrenches(operations, options)?;
    let mut prepared = configs
        .par_iter()
        .enumerate()
        .map(|(c, config)| {
            PreparedContacts::new(config, object, limits, options)
                .map_err(|e| e.within(&format!("configurations[{c}]")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let graph = match strategy {
        FindStrategy::Naive => None,
        FindStrategy::Containment(tol) | FindStrategy::ContainmentRandom(tol) => {
            Some(ContainmentGraph::build(configs, &tol))
        }
    };
    let guided = matches!(strategy, FindStrategy::Containment(_));
    let order = match strategy {
        FindStrategy::Containment(_) => interpolation_order(&wrenches),
        _ => InterpolationOrder {
            order: (0..operations.len()).collect(),
            brackets: vec![None; operations.len()],
        },
    };
    let mut columns: Vec<(usize, Vec<bool>)> = Vec::new();
    let mut matrix = StabilityMatrix::new(configs.len(), operations.len());
    let n_ops = operations.len();
    for &o in &order.order {
        let w = &wrenches[o];
        let bracket = order.brackets[o];
        let certified = certified_failures(&prepared, w, guided);
        for (c, primitive) in certified.iter().enumerate() {
            if let Some(primitive) = primitive {
                matrix.record(c * n_ops + o, &certified_outcome(*primitive), false);
            }
        }
        // Checks `picks` (distinct configurations): those bracketed by two operations they hold,
        // or whose wrenches lie in the hull of wrenches they hold, are stable without solving; the
        // others are solved in parallel and recorded in order.
        let mut check_many = |picks: &[usize]| -> Result<Vec<bool>, StabilityError> {
            let mut verdicts = vec![true; picks.len()];
            let mut solve: Vec<(usize, usize)> = Vec::with_capacity(picks.len());
            for (k, &c) in picks.iter().enumerate() {
                match bracket {
                    Some((a, b))
                        if matrix.stable[c * n_ops + a] && matrix.stable[c * n_ops + b] =>
                    {
                        matrix.interpolated += 1;
                    }
                    _ if guided && prepared[c].holds_by_hull(w) => matrix.interpolated += 1,
                    _ => solve.push((k, c)),
                }
            }
            let outcomes = solve_parallel(&mut prepared, &solve, w)?;
            for (&(k, c), outcome) in solve.iter().zip(&outcomes) {
                matrix.record(c * n_ops + o, outcome, false);
                verdicts[k] = outcome.verdict.is_stable();
            }
            Ok(verdicts)
        };
        let found: FoundStable = match &graph {
            None => {
                let all: Vec<usize> = (0..configs.len()).collect();
                let stable = check_many(&all)?;
                find_stable_configs_naive(configs.len(), |c| Ok::<_, StabilityError>(stable[c]))?
            }
            Some(graph) if guided => find_stable_configs_guided_known(
                graph,
                nearest_processed(&wrenches, o, &columns),
                &certified.iter().map(Option::is_some).collect::<Vec<_>>(),
                guided_width(),
                &mut check_many,
            )?,
            Some(graph) => {
                find_stable_configs_containment(graph, rng, |c| Ok(check_many(&[c])?[0]))?
            }
        };
        if guided {
            for (c, _) in found.stable.iter().enumerate().filter(|(_, s)| **s) {
                prepared[c].record_held(w);
            }
        }
        columns.push((o, found.stable.clone()));
        for (c, stable) in found.stable.iter().enumerate() {
            matrix.stable[c * n_ops + o] = *stable;
        }
        matrix.activated += found.activated;
        matrix.blocked += found.blocked;
        matrix.certified += found.known;
    }
    Ok(matrix)
}

/// For each configuration, a wrench of `w` that one of its earlier infeasible solves proves
/// infeasible too (`PreparedContacts::certified_failure`); all `None` unless `enabled`.
fn certified_failures(
    prepared: &[PreparedContacts],
    w: &[Vector6<f64>],
    enabled: bool,
) -> Vec<Option<usize>> {
    if !enabled {
        return vec![None; prepared.len()];
    }
    prepared
        .par_iter()
        .map(|p| p.certified_failure(w))
        .collect()
}

/// The outcome of an entry proved unstable at `primitive` by an earlier solve's certificate.
fn certified_outcome(primitive: usize) -> ConicOutcome {
    ConicOutcome {
        verdict: Verdict::Unstable {
            failing_primitive: Some(primitive),
            reason: UnstableReason::ContactInfeasible,
        },
        margin: f64::NEG_INFINITY,
        solved: 0,
    }
}

/// The verdicts of the processed operation (`columns`: operation and verdicts) whose primitive
/// wrenches are nearest to operation `o`'s (the sum of their distances, primitive by primitive;
/// operations with another number of primitives are not compared); `None` when there is none.
fn nearest_processed<'a>(
    wrenches: &[Cow<'_, [Vector6<f64>]>],
    o: usize,
    columns: &'a [(usize, Vec<bool>)],
) -> Option<&'a [bool]> {
    let distance = |p: usize| -> f64 {
        wrenches[o]
            .iter()
            .zip(wrenches[p].iter())
            .map(|(a, b)| (a - b).norm())
            .sum()
    };
    columns
        .iter()
        .filter(|(p, _)| wrenches[*p].len() == wrenches[o].len())
        .map(|(p, column)| (distance(*p), column))
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, column)| column.as_slice())
}

/// Configurations solved per step of the guided order: 1 on one thread (exactly
/// [`find_stable_configs_guided`](super::find_stable_configs_guided)'s picks), else two per thread,
/// which balances steps whose picks need 1 and 4 primitive QPs (measured on the 2 cores here: the
/// operation-graph bench) and solves about 0.1% more QPs.
fn guided_width() -> usize {
    match rayon::current_num_threads() {
        0 | 1 => 1,
        threads => 2 * threads,
    }
}

/// The conic outcomes of configurations `solve[..].1` (distinct) under `w`, solved in parallel.
fn solve_parallel(
    prepared: &mut [PreparedContacts],
    solve: &[(usize, usize)],
    w: &[Vector6<f64>],
) -> Result<Vec<ConicOutcome>, StabilityError> {
    if solve.len() <= 1 {
        return solve
            .iter()
            .map(|&(_, c)| prepared[c].conic_outcome(w))
            .collect();
    }
    let mut wanted = vec![usize::MAX; prepared.len()];
    for (slot, &(_, c)) in solve.iter().enumerate() {
        wanted[c] = slot;
    }
    let mut picked: Vec<(usize, &mut PreparedContacts)> = prepared
        .iter_mut()
        .enumerate()
        .filter(|(c, _)| wanted[*c] != usize::MAX)
        .map(|(c, p)| (wanted[c], p))
        .collect();
    picked.sort_unstable_by_key(|(slot, _)| *slot);
    picked
        .par_iter_mut()
        .map(|(_, p)| p.conic_outcome(w))
        .collect()
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::experiments::config_changes::{TASKS, candidate_set};
    use crate::graph::contact_candidates::ContactCandidateSettings;

    /// The parallel batch gives the one-thread batch's matrix: naive entry for entry (margins,
    /// failing primitives and counts too), containment verdict for verdict (only which
    /// configurations are solved may differ).
    #[test]
    fn parallel_batches_equal_the_sequential_ones() {
        let prepared = TASKS[3].prepare().unwrap();
        let candidates =
            candidate_set(&prepared, 120, 5, &ContactCandidateSettings::default()).unwrap();
        let configs: Vec<_> = candidates
            .iter()
            .map(|c| c.contact_configuration(prepared.object.friction))
            .collect();
        let run = |threads: usize, strategy: FindStrategy| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                check_contact_batch(
                    &prepared.object,
                    &configs,
                    &prepared.operations,
                    &GripLimits::thesis(),
                    &CheckOptions::default(),
                    strategy,
                    &mut ChaCha8Rng::seed_from_u64(1),
                )
                .unwrap()
            })
        };
        let containment = FindStrategy::Containment(ContainmentTolerance::default());
        let naive = run(1, FindStrategy::Naive);
        assert_eq!(run(3, FindStrategy::Naive), naive);
        for threads in [1, 2, 3] {
            let fast = run(threads, containment);
            assert_eq!(fast.stable, naive.stable, "{threads} threads");
            assert!(fast.problems_solved < naive.problems_solved);
        }
        let stable = naive.stable.iter().filter(|s| **s).count();
        assert!(stable > 0 && stable < naive.stable.len(), "{stable}");
    }
}
