//! plan_motions: the transition loop of Algorithms 1 and 2 with every transition's motion, from
//! `/fhrc/plan_regrasp` (in-air regrasps, chapter 5) or planned in-process (contact transitions on
//! the environment, chapter 6), a failing transition's links removed and the graph searched again.
//! The unplanned transitions of the best sequence are planned together (`motion_batch` at most):
//! each goes between two fixed configurations with its own seed, so they are independent, and the
//! plan is the one planning them one by one gives as long as no time budget binds (a regrasp
//! sharing the cores with others may run out of its budget where it would succeed alone).
//! Transitions planned ahead of a failure count towards `max_transitions`.
use std::collections::HashMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use fhrc_core::graph::{
    Candidate, ContactKeys, PlannedSequence, StableTable, TransitionNeed, next_transitions,
};
use fhrc_core::regrasp::{ContactTransitionScene, TransitionMotion};
use fhrc_core::robot::collision::Environment;
use fhrc_msgs::srv::PlanTaskResponse as Response;
use fhrc_ros::names;
use fhrc_ros::service::CallOptions;

use super::{PlanRun, unavailable};
use crate::motions::{neutral_before, regrasp_outcome, regrasp_request, uses_regrasp_service};
use crate::plan_msg::PlannedTransition;
use crate::planning::{Failure, PlanInput, Planned, graph_error};

/// What the loop plans over: the candidates (then the start, or the neutral start `entry`), their
/// keys and the stability table.
pub(super) struct MotionProblem<'p> {
    pub input: &'p PlanInput,
    pub table: &'p StableTable,
    pub keys: &'p ContactKeys,
    pub all: &'p [Candidate],
    /// The neutral start's index in `all` when the request gave no start.
    pub entry: Option<usize>,
    pub environment: &'p Environment,
}

/// Transitions planned so far: `None` for one that failed.
type Motions = HashMap<(usize, usize), Option<TransitionMotion>>;

impl PlanRun<'_> {
    /// The min-changes sequence whose every transition has a motion (the neutral start's first),
    /// and the seconds spent planning motions.
    pub(super) async fn motion_sequence(
        &self,
        problem: &MotionProblem<'_>,
    ) -> Result<(Planned<PlannedTransition>, f64), Failure> {
        let settings = &self.planning.settings;
        let mut graph =
            self.planning
                .min_changes_graph(problem.input, problem.table, problem.keys)?;
        let scene = self.motion_scene(problem).await?;
        // One regrasp client per transition planned at once (`motion_batch`, made at start-up).
        let workers = self.endpoints.regrasp.len();
        let (mut motions, mut spent) = (Motions::new(), 0.0);
        loop {
            let pairs = match next_pairs(&mut graph, problem, &motions, settings.max_searches)? {
                Next::Done(planned) => return Ok((planned, spent)),
                Next::Plan(pairs) => pairs,
            };
            let room = settings.max_transitions.saturating_sub(motions.len());
            let batch = &pairs[..pairs.len().min(workers).min(room)];
            if batch.is_empty() {
                return Err(out_of_transitions(motions.len(), pairs.len()));
            }
            let clock = Instant::now();
            let planned = self.plan_batch(problem, &scene, batch).await;
            spent += clock.elapsed().as_secs_f64();
            for (&pair, motion) in batch.iter().zip(planned) {
                motions.insert(pair, motion?);
            }
        }
    }

    /// The motions of `batch`'s transitions, planned at once (one regrasp client each).
    async fn plan_batch(
        &self,
        problem: &MotionProblem<'_>,
        scene: &Arc<ContactTransitionScene>,
        batch: &[(usize, usize)],
    ) -> Vec<Result<Option<TransitionMotion>, Failure>> {
        let motions = batch
            .iter()
            .enumerate()
            .map(|(k, &pair)| self.plan_pair(problem, scene, pair, (k, batch.len())));
        futures::future::join_all(motions).await
    }

    async fn motion_scene(
        &self,
        problem: &MotionProblem<'_>,
    ) -> Result<Arc<ContactTransitionScene>, Failure> {
        let environment = problem.environment.clone();
        self.blocking(problem.input, move |p, i| p.motion_scene(i, &environment))
            .await
    }

    /// The motion of one transition (`None`: infeasible), from the regrasp service (on client
    /// `slot` of the `batch` sent together) or in-process. Its seed is the request's and the
    /// pair's, so its outcome does not depend on what else is planned with it.
    async fn plan_pair(
        &self,
        problem: &MotionProblem<'_>,
        scene: &Arc<ContactTransitionScene>,
        (a, b): (usize, usize),
        (slot, batch): (usize, usize),
    ) -> Result<Option<TransitionMotion>, Failure> {
        let to = problem.all[b].clone();
        let from = if Some(a) == problem.entry {
            neutral_before(&to)
        } else {
            problem.all[a].clone()
        };
        let seed = transition_seed(problem.input.seed, (a, b));
        self.progress(
            "motions",
            0.75,
            &format!("planning the motion {} -> {}", from.id, to.id),
        );
        if uses_regrasp_service(&from, &to) {
            return self
                .regrasp(problem.input, (&from, &to), seed, (slot, batch))
                .await;
        }
        let scene = Arc::clone(scene);
        let planned = self
            .blocking(problem.input, move |p, _| {
                p.contact_transition(&scene, &from, &to, seed)
            })
            .await?;
        Ok(planned
            .map_err(|why| {
                let (f, t) = (&problem.all[a].id, &problem.all[b].id);
                self.log
                    .info(&format!("transition {f} -> {t} infeasible: {why}"));
            })
            .ok())
    }

    async fn regrasp(
        &self,
        input: &PlanInput,
        pair: (&Candidate, &Candidate),
        seed: u64,
        (slot, batch): (usize, usize),
    ) -> Result<Option<TransitionMotion>, Failure> {
        let timeout = self.planning.settings.regrasp_timeout;
        let request = regrasp_request(input, pair, self.planning.arms(), timeout, seed);
        // The regrasp planner may answer the batch one at a time (its `workers`).
        let options = CallOptions {
            attempt_timeout: Duration::from_secs_f64(timeout * batch as f64 + 30.0),
            attempts: 1,
            ..CallOptions::default()
        };
        let reply = self.endpoints.regrasp[slot]
            .call(self.node, request, options)
            .await
            .map_err(|e| unavailable(names::PLAN_REGRASP, "regrasp_planner", &e))?;
        if reply.error_code != 0 {
            self.log.info(&format!(
                "regrasp {} -> {} failed: {}",
                pair.0.id, pair.1.id, reply.message
            ));
        }
        regrasp_outcome(&reply)
    }
}

/// The error when `max_transitions` (`planned` so far) leaves no room for the next transitions
/// (`wanted`: none means the loop named nothing to plan, which it never should).
fn out_of_transitions(planned: usize, wanted: usize) -> Failure {
    if wanted == 0 {
        return (
            Response::ERROR_INTERNAL,
            "the transition loop named no transition to plan".into(),
        );
    }
    (
        Response::ERROR_NO_TRANSITION,
        format!("no executable sequence after planning {planned} transitions (max_transitions)"),
    )
}

/// The seed of the transition `from -> to` (indices into the keys) of a request seeded `seed`.
fn transition_seed(seed: u64, (from, to): (usize, usize)) -> u64 {
    seed ^ 0x6d6f_7469_6f6e ^ ((from as u64) << 32) ^ (to as u64).rotate_left(16)
}

enum Next {
    Done(Planned<PlannedTransition>),
    Plan(Vec<(usize, usize)>),
}

/// Runs the transition loop over the motions planned so far: the finished sequence, or every
/// transition its best sequence still needs. The neutral start's first transition comes last, as
/// in the one-by-one loop: it is planned along with the others, but its failure removes the first
/// step's links only once every transition between the steps is planned and feasible (in
/// `next_transitions` for those).
fn next_pairs(
    graph: &mut fhrc_core::graph::OperationGraph,
    problem: &MotionProblem<'_>,
    motions: &Motions,
    max_searches: usize,
) -> Result<Next, Failure> {
    loop {
        let need = next_transitions(graph, problem.keys, max_searches, |a, b| {
            motions.get(&(a, b)).cloned()
        })
        .map_err(|e| graph_error(&e))?;
        let planned = match need {
            TransitionNeed::Unplanned {
                sequence,
                mut pairs,
            } => {
                let entry = problem.entry.map(|e| (e, sequence.steps[0].candidate));
                pairs.extend(entry.filter(|pair| !motions.contains_key(pair)));
                return Ok(Next::Plan(pairs));
            }
            TransitionNeed::Planned(planned) => planned,
        };
        let Some(entry) = problem.entry else {
            return Ok(Next::Done(done(planned, None)));
        };
        let first = planned.sequence.steps[0].candidate;
        match motions.get(&(entry, first)) {
            None => return Ok(Next::Plan(vec![(entry, first)])),
            Some(Some(m)) => return Ok(Next::Done(done(planned, Some(m.clone())))),
            Some(None) => drop(graph.remove_transition(None, first, problem.keys)),
        }
    }
}

fn done(
    planned: PlannedSequence<TransitionMotion>,
    entry: Option<TransitionMotion>,
) -> Planned<PlannedTransition> {
    let from_start = planned.from_start || entry.is_some();
    let transitions = entry
        .into_iter()
        .chain(planned.transitions)
        .map(|m| PlannedTransition { motion: Some(m) })
        .collect();
    Planned {
        sequence: planned.sequence,
        transitions: Some((from_start, transitions)),
        removed_links: planned.removed_links,
        samples_per_operation: 0.0,
    }
}
