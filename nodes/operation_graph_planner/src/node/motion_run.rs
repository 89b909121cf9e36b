//! plan_motions: the transition loop of Algorithms 1 and 2 with every transition's motion, from
//! `/fhrc/plan_regrasp` (in-air regrasps, chapter 5) or planned in-process (contact transitions on
//! the environment, chapter 6), a failing transition's links removed and the graph searched again.
use std::collections::HashMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use fhrc_core::graph::{
    Candidate, ContactKeys, PlannedSequence, StableTable, TransitionLoopError,
    plan_with_transitions,
};
use fhrc_core::regrasp::{ContactTransitionScene, TransitionMotion};
use fhrc_core::robot::collision::Environment;
use fhrc_msgs::srv::PlanTaskResponse as Response;
use fhrc_ros::names;
use fhrc_ros::service::{CallOptions, call};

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
        let (mut motions, mut spent) = (Motions::new(), 0.0);
        loop {
            let pair = match next_pair(&mut graph, problem, &motions, settings.max_searches)? {
                Next::Done(planned) => return Ok((planned, spent)),
                Next::Plan(pair) => pair,
            };
            if motions.len() >= settings.max_transitions {
                return Err((
                    Response::ERROR_NO_TRANSITION,
                    format!(
                        "no executable sequence after planning {} transitions (max_transitions)",
                        motions.len()
                    ),
                ));
            }
            let clock = Instant::now();
            let motion = self.plan_pair(problem, &scene, pair, motions.len()).await?;
            spent += clock.elapsed().as_secs_f64();
            motions.insert(pair, motion);
        }
    }

    async fn motion_scene(
        &self,
        problem: &MotionProblem<'_>,
    ) -> Result<Arc<ContactTransitionScene>, Failure> {
        let environment = problem.environment.clone();
        self.blocking(problem.input, move |p, i| p.motion_scene(i, &environment))
            .await
    }

    /// The motion of one transition (`None`: infeasible), from the regrasp service or in-process.
    async fn plan_pair(
        &self,
        problem: &MotionProblem<'_>,
        scene: &Arc<ContactTransitionScene>,
        (a, b): (usize, usize),
        count: usize,
    ) -> Result<Option<TransitionMotion>, Failure> {
        let to = problem.all[b].clone();
        let from = if Some(a) == problem.entry {
            neutral_before(&to)
        } else {
            problem.all[a].clone()
        };
        let seed = problem.input.seed ^ (0x6d6f_7469_6f6e + count as u64);
        self.progress(
            "motions",
            0.75,
            &format!("planning the motion {} -> {}", from.id, to.id),
        );
        if uses_regrasp_service(&from, &to) {
            return self.regrasp(problem.input, (&from, &to), seed).await;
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
    ) -> Result<Option<TransitionMotion>, Failure> {
        let timeout = self.planning.settings.regrasp_timeout;
        let request = regrasp_request(input, pair, self.planning.arms(), timeout, seed);
        let options = CallOptions {
            attempt_timeout: Duration::from_secs_f64(timeout + 30.0),
            attempts: 1,
            ..CallOptions::default()
        };
        let reply = call(self.node, &self.endpoints.regrasp, request, options)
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

enum Next {
    Done(Planned<PlannedTransition>),
    Plan((usize, usize)),
}

/// Runs the transition loop over the motions planned so far: the finished sequence, or the next
/// transition it needs. A known failure removes its links (inside the loop for the transitions
/// between steps, here for the neutral start's first one).
fn next_pair(
    graph: &mut fhrc_core::graph::OperationGraph,
    problem: &MotionProblem<'_>,
    motions: &Motions,
    max_searches: usize,
) -> Result<Next, Failure> {
    loop {
        let mut missing = None;
        let result = plan_with_transitions(graph, problem.keys, max_searches, |a, b| match motions
            .get(&(a, b))
        {
            Some(m) => Ok(m.clone()),
            None => {
                missing = Some((a, b));
                Err(())
            }
        });
        let planned = match result {
            Ok(planned) => planned,
            Err(TransitionLoopError::Transition(())) => {
                return Ok(Next::Plan(missing.expect("the missing transition")));
            }
            Err(TransitionLoopError::Graph(e)) => return Err(graph_error(&e)),
        };
        let Some(entry) = problem.entry else {
            return Ok(Next::Done(done(planned, None)));
        };
        let first = planned.sequence.steps[0].candidate;
        match motions.get(&(entry, first)) {
            None => return Ok(Next::Plan((entry, first))),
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
