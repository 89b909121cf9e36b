//! Batch checks: configurations x operations (thesis §4.4.2, §5.2, §6.3; the `/fhrc/check_stability`
//! request). Each configuration is prepared once and reused for every operation and primitive force.

use std::borrow::Cow;

use nalgebra::Vector6;
use rand::Rng;

use super::configuration::{ContactConfiguration, GraspConfiguration};
use super::conic_model::{ConicOutcome, operation_wrenches};
use super::contact_qp::PreparedContacts;
use super::containment::{ContainmentGraph, ContainmentTolerance};
use super::error::{StabilityError, require_finite};
use super::find_stable::{
    FoundStable, find_stable_configs_containment, find_stable_configs_guided,
    find_stable_configs_naive,
};
use super::grasp_lp::PreparedGrasp;
use super::interpolation::{InterpolationOrder, interpolation_order};
use super::options::{CheckOptions, GripLimits};
use super::verdict::Verdict;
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
    /// The margin (see [`Verdict`]): the smallest over the primitives checked, the failing one's when
    /// unstable; `None` when not computed (contact checks, and verdicts inferred by containment).
    pub margin: Vec<Option<f64>>,
    /// The first failing primitive force of an unstable entry that was solved.
    pub failing_primitive: Vec<Option<usize>>,
    /// Primitive-force problems (LPs or QPs) solved.
    pub problems_solved: usize,
    /// Entries found stable by containment (Algorithm 4, Property 1) without solving.
    pub activated: usize,
    /// Entries found unstable by containment (Algorithm 4, Property 2) without solving.
    pub blocked: usize,
    /// Entries found stable without solving because the operation's wrenches lie between those of
    /// two operations the configuration is stable against ([`interpolation_order`]).
    pub interpolated: usize,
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
            let wrenches = operation_wrenches(op, options.force_model);
            for (i, w) in wrenches.iter().enumerate() {
                require_finite(&format!("operations[{o}].wrenches[{i}]"), w.as_slice())?;
            }
            Ok(wrenches)
        })
        .collect()
}

/// The grasp check (Eq. 4.2) of every configuration against every operation under the conic (or
/// idealized) model: each configuration prepared once ([`PreparedGrasp`]), each operation's
/// primitives checked until the first failure.
///
/// # Complexity
/// O(configs * operations * nF) small problems (unimanual: no LP; bimanual: a 26x6 dense LP).
pub fn check_batch(
    object: &ObjectDescription,
    configs: &[GraspConfiguration],
    operations: &[ModelledOperation],
    limits: &GripLimits,
    options: &CheckOptions,
) -> Result<StabilityMatrix, StabilityError> {
    let wrenches = batch_wrenches(operations, options)?;
    let mut matrix = StabilityMatrix::new(configs.len(), operations.len());
    for (c, config) in configs.iter().enumerate() {
        let prepared = PreparedGrasp::new(config, object, limits, options)
            .map_err(|e| e.within(&format!("configurations[{c}]")))?;
        for (o, w) in wrenches.iter().enumerate() {
            let outcome = prepared.conic_outcome(w)?;
            matrix.record(c * operations.len() + o, &outcome, true);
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
    /// each operation's prior being the previous operation's verdicts: infer verdicts through the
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
        .iter()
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
    let mut prior: Option<Vec<bool>> = None;
    let mut matrix = StabilityMatrix::new(configs.len(), operations.len());
    let n_ops = operations.len();
    for &o in &order.order {
        let w = &wrenches[o];
        let bracket = order.brackets[o];
        let mut check = |c: usize| -> Result<bool, StabilityError> {
            if let Some((a, b)) = bracket
                && matrix.stable[c * n_ops + a]
                && matrix.stable[c * n_ops + b]
            {
                matrix.interpolated += 1;
                return Ok(true);
            }
            let outcome = prepared[c].conic_outcome(w)?;
            matrix.record(c * n_ops + o, &outcome, false);
            Ok(outcome.verdict.is_stable())
        };
        let found: FoundStable = match &graph {
            None => find_stable_configs_naive(configs.len(), &mut check)?,
            Some(graph) if guided => {
                find_stable_configs_guided(graph, prior.as_deref(), &mut check)?
            }
            Some(graph) => find_stable_configs_containment(graph, rng, &mut check)?,
        };
        prior = Some(found.stable.clone());
        for (c, stable) in found.stable.iter().enumerate() {
            matrix.stable[c * n_ops + o] = *stable;
        }
        matrix.activated += found.activated;
        matrix.blocked += found.blocked;
    }
    Ok(matrix)
}
