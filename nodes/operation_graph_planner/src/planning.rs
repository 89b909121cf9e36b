//! Answering `/fhrc/plan` without ROS: the request's task and options, the candidate
//! configurations (chapter 5 grasps or chapter 6 contacts), the stability request, and the
//! planners over the stability table (Algorithms 1 and 2, tables 5.1 and 6.1).
use fhrc_core::graph::contact_candidates::contact_candidates;
use fhrc_core::graph::{
    Candidate, ContactKeys, GraphError, LinkWeight, OperationGraph, PlannedSequence, PlannerKind,
    StableSequence, StableTable, TransitionLoopError, first_stable_plan, grasp_candidates,
    greedy_plan, plan_with_transitions, random_plan,
};
use fhrc_core::regrasp::{
    ContactTransitionScene, TransitionMotion, TransitionOutcome, plan_contact_transition,
};
use fhrc_core::robot::RobotModel;
use fhrc_core::robot::collision::{AllowedCollisions, Environment};
use fhrc_core::task::{ModelledOperation, ObjectDescription, OperationLibrary, model_task};
use fhrc_msgs::msg::ModelledTask;
use fhrc_msgs::srv::{
    CheckStabilityRequest, PlanTaskRequest as Request, PlanTaskResponse as Response,
};
use fhrc_ros::convert::{
    BaxterArms, candidate_from_msg, candidate_to_msg, modelled_operation_from_msg,
    modelled_operation_to_msg, object_from_msg, object_to_msg, task_from_msg,
};
use std::sync::{Arc, Mutex};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::settings::Settings;

/// An error reply: code and message.
pub type Failure = (u16, String);

fn bad(message: impl Into<String>) -> Failure {
    (Response::ERROR_BAD_REQUEST, message.into())
}

/// Whether the candidates are grasps only (chapter 5) or environment and robot contacts (chapter 6).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ContactMode {
    /// Grasps only, the board held in the air at its task pose.
    Grasps,
    /// Placements on the environment with presses and grasps.
    Environment,
}

/// A request, checked and resolved.
#[derive(Debug, Clone)]
pub struct PlanInput {
    /// The task's id (empty for an unnamed inline task).
    pub task_id: String,
    /// The object.
    pub object: ObjectDescription,
    /// The modelled operations, in order.
    pub operations: Vec<ModelledOperation>,
    /// The robot's configuration now, when given.
    pub start: Option<Candidate>,
    /// The planner.
    pub planner: PlannerKind,
    /// The candidates' kind.
    pub mode: ContactMode,
    /// The environment's name; `None`: the board is held in the air (grasps only, no name given).
    pub environment: Option<String>,
    /// Candidates wanted.
    pub samples: usize,
    /// The seed of every random choice.
    pub seed: u64,
}

impl PlanInput {
    /// The link weight the planner minimises.
    pub fn weight(&self) -> LinkWeight {
        match self.mode {
            ContactMode::Grasps => LinkWeight::GripperMoves,
            ContactMode::Environment => LinkWeight::ContactChanges,
        }
    }
}

/// The planner's fixed state: robot model, arm chains, collision pairs, operation library.
pub struct Planning {
    /// Settings.
    pub settings: Settings,
    model: RobotModel,
    arms: BaxterArms,
    allowed: AllowedCollisions,
    library: OperationLibrary,
    cache: Mutex<Vec<(String, Arc<Vec<Candidate>>)>>,
    motion_scene: Mutex<Option<(String, Arc<ContactTransitionScene>)>>,
}

/// Candidate sets kept for reuse: a set depends only on the object, the contact mode, the
/// environment, the count and the seed, not on the operations (the operation graph is
/// transferable, thesis §5.2.1), so a second plan of the same board skips the sampling.
const CACHED_CANDIDATE_SETS: usize = 8;

impl Planning {
    /// The state for these settings.
    pub fn new(
        settings: Settings,
        model: RobotModel,
        allowed: AllowedCollisions,
        library: OperationLibrary,
    ) -> Result<Self, String> {
        let arms = BaxterArms::new(&model).map_err(|e| e.to_string())?;
        Ok(Self {
            settings,
            model,
            arms,
            allowed,
            library,
            cache: Mutex::new(Vec::new()),
            motion_scene: Mutex::new(None),
        })
    }

    /// The arm chains.
    pub fn arms(&self) -> &BaxterArms {
        &self.arms
    }

    /// Checks the request's options and resolves its task (`published` is the task looked up by
    /// id, when the request names one).
    pub fn input(
        &self,
        request: &Request,
        published: Option<&ModelledTask>,
    ) -> Result<PlanInput, Failure> {
        let (task_id, object, operations) = if request.use_inline_task {
            self.inline_task(request)?
        } else {
            let task = published.ok_or_else(|| {
                (
                    Response::ERROR_UNKNOWN_TASK,
                    format!(
                        "no accepted task {:?}: publish it on /fhrc/task first, or send it inline",
                        request.task_id
                    ),
                )
            })?;
            published_task(task)?
        };
        let planner = planner_kind(request.planner)?;
        let mode = match request.contact_mode {
            Request::CONTACTS_GRASPS => ContactMode::Grasps,
            Request::CONTACTS_ENVIRONMENT => ContactMode::Environment,
            other => {
                return Err(bad(format!(
                    "contact_mode {other} is not CONTACTS_GRASPS (0) or CONTACTS_ENVIRONMENT (1)"
                )));
            }
        };
        let samples = self.sample_count(request.sample_count as usize, mode)?;
        let start = if request.has_start {
            Some(
                candidate_from_msg(&request.start, "start", &self.arms)
                    .map_err(|e| bad(e.to_string()))?,
            )
        } else {
            None
        };
        let environment = match (request.environment.is_empty(), mode) {
            (false, _) => Some(request.environment.clone()),
            (true, ContactMode::Grasps) => None,
            (true, ContactMode::Environment) => Some(self.settings.default_environment.clone()),
        };
        Ok(PlanInput {
            task_id,
            object,
            operations,
            start,
            planner,
            mode,
            environment,
            samples,
            seed: request.seed,
        })
    }

    fn inline_task(
        &self,
        request: &Request,
    ) -> Result<(String, ObjectDescription, Vec<ModelledOperation>), Failure> {
        let task = task_from_msg(&request.task, &self.settings.limits)
            .map_err(|e| bad(format!("task: {e}")))?;
        let modelled = model_task(&task, &self.library).map_err(|e| bad(format!("task: {e}")))?;
        Ok((task.id.clone(), task.object.clone(), modelled.operations))
    }

    fn sample_count(&self, asked: usize, mode: ContactMode) -> Result<usize, Failure> {
        let default = match mode {
            ContactMode::Grasps => self.settings.grasp_candidates.count,
            ContactMode::Environment => self.settings.contact_candidates.count,
        };
        let count = if asked == 0 { default } else { asked };
        if count > self.settings.max_samples {
            return Err(bad(format!(
                "sample_count {count} is more than max_samples {}",
                self.settings.max_samples
            )));
        }
        Ok(count)
    }

    /// Whether `input` has a fallback task pose to try ([`Settings::fallback_grasp_pose`]):
    /// grasps only, with board turns configured.
    pub fn has_fallback(&self, input: &PlanInput) -> bool {
        input.mode == ContactMode::Grasps
            && !self.settings.fallback_grasp_pose.object_yaws.is_empty()
    }

    /// The candidate configurations of `input` (blocking: IK and collision checks), from the
    /// cache when the same set was sampled before; `true` when it was. `fallback`: grasps at
    /// [`Settings::fallback_grasp_pose`] instead of the configured task pose.
    pub fn cached_candidates(
        &self,
        input: &PlanInput,
        environment: &Environment,
        fallback: bool,
    ) -> Result<(Arc<Vec<Candidate>>, bool), Failure> {
        let key = format!(
            "{:?}|{:?}|{:?}|{}|{}|{fallback}",
            input.object, input.mode, input.environment, input.samples, input.seed
        );
        let lock = || {
            self.cache
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
        };
        if let Some((_, set)) = lock().iter().find(|(k, _)| *k == key) {
            return Ok((Arc::clone(set), true));
        }
        let set = Arc::new(self.candidates(input, environment, fallback)?);
        let mut cache = lock();
        if cache.len() == CACHED_CANDIDATE_SETS {
            cache.remove(0);
        }
        cache.push((key, Arc::clone(&set)));
        Ok((set, false))
    }

    /// The candidate configurations of `input` (blocking: IK and collision checks).
    fn candidates(
        &self,
        input: &PlanInput,
        environment: &Environment,
        fallback: bool,
    ) -> Result<Vec<Candidate>, Failure> {
        let mut rng = ChaCha8Rng::seed_from_u64(input.seed);
        let failure = |e: String| {
            (
                Response::ERROR_BAD_REQUEST,
                format!("candidate configurations: {e}"),
            )
        };
        match input.mode {
            ContactMode::Grasps => {
                let mut settings = self.settings.grasp_candidates.clone();
                settings.count = input.samples;
                settings.sampling.board = board_of(&input.object).map_err(bad)?;
                if fallback {
                    let pose = &self.settings.fallback_grasp_pose;
                    settings.sampling.object_position = pose.object_position;
                    settings.object_yaws.clone_from(&pose.object_yaws);
                }
                grasp_candidates(&self.model, &self.allowed, environment, &settings, &mut rng)
                    .map_err(|e| failure(e.to_string()))
            }
            ContactMode::Environment => {
                let mut settings = self.settings.contact_candidates.clone();
                settings.count = input.samples;
                contact_candidates(environment, &input.object, &settings, &mut rng)
                    .map_err(|e| failure(e.to_string()))
            }
        }
    }

    /// The one batch request to `/fhrc/check_stability` (containment on for contact candidates).
    pub fn stability_request(
        &self,
        input: &PlanInput,
        candidates: &[Candidate],
    ) -> CheckStabilityRequest {
        CheckStabilityRequest {
            object: object_to_msg(&input.object),
            configurations: candidates
                .iter()
                .map(|c| candidate_to_msg(c, &self.arms))
                .collect(),
            operations: input
                .operations
                .iter()
                .map(modelled_operation_to_msg)
                .collect(),
            use_containment: input.mode == ContactMode::Environment,
            ..Default::default()
        }
    }

    /// The operation graph of the min-changes planner (with the start's first link weights, when
    /// given), for the transition loop of plan_motions.
    pub fn min_changes_graph(
        &self,
        input: &PlanInput,
        table: &StableTable,
        keys: &ContactKeys,
    ) -> Result<OperationGraph, Failure> {
        let start = input.start.as_ref().map(|_| table.candidates);
        OperationGraph::build(table, keys, input.weight(), start).map_err(|e| graph_error(&e))
    }

    /// The error for a table with an operation no candidate is stable against, with why for
    /// grasp-only candidates. `Ok` when every operation is covered.
    pub fn require_cover(&self, input: &PlanInput, table: &StableTable) -> Result<(), Failure> {
        uncovered_failure(input, table).map_or(Ok(()), Err)
    }

    /// The motion planning scene of `input`'s object in `environment`, kept while they stay the
    /// same (building its collision checkers takes longer than a transition).
    pub fn motion_scene(
        &self,
        input: &PlanInput,
        environment: &Environment,
    ) -> Result<Arc<ContactTransitionScene>, Failure> {
        let key = format!("{:?}|{:?}", input.object, input.environment);
        let mut cached = self
            .motion_scene
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some((k, scene)) = cached.as_ref()
            && *k == key
        {
            return Ok(Arc::clone(scene));
        }
        let padding = self.settings.contact_transitions.padding;
        let scene = ContactTransitionScene::new(
            &self.model,
            &self.allowed,
            environment,
            &input.object,
            padding,
        )
        .map_err(|e| (Response::ERROR_INTERNAL, format!("the motion scene: {e}")))?;
        let scene = Arc::new(scene);
        *cached = Some((key, Arc::clone(&scene)));
        Ok(scene)
    }

    /// PlanTransition of Algorithm 2 in-process (blocking): `None` when the transition is
    /// infeasible (with the reason), so that its link is removed.
    pub fn contact_transition(
        &self,
        scene: &ContactTransitionScene,
        from: &Candidate,
        to: &Candidate,
        seed: u64,
    ) -> Result<Result<TransitionMotion, String>, Failure> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let settings = &self.settings.contact_transitions;
        match plan_contact_transition(scene, from, to, settings, &mut rng) {
            Ok(TransitionOutcome::Planned(motion)) => Ok(Ok(motion)),
            Ok(TransitionOutcome::Infeasible(why)) => Ok(Err(why)),
            Err(e) => Err((
                Response::ERROR_INTERNAL,
                format!("transition {} -> {}: {e}", from.id, to.id),
            )),
        }
    }

    /// Plans the stable sequence with the request's planner. Min-changes runs the transition loop
    /// of Algorithms 1 and 2 with `plan_transition` (indices into the keys: candidates, then the
    /// start).
    pub fn sequence<T: Clone>(
        &self,
        input: &PlanInput,
        table: &StableTable,
        keys: &ContactKeys,
        plan_transition: impl FnMut(usize, usize) -> Result<Option<T>, Failure>,
    ) -> Result<Planned<T>, Failure> {
        let start = input.start.as_ref().map(|_| table.candidates);
        let weight = input.weight();
        let graph_failure = |e: GraphError| graph_error(&e);
        let plain = |sequence: StableSequence| Planned {
            sequence,
            transitions: None,
            removed_links: 0,
            samples_per_operation: 0.0,
        };
        match input.planner {
            PlannerKind::MinChanges => {
                let mut graph =
                    OperationGraph::build(table, keys, weight, start).map_err(graph_failure)?;
                let planned: PlannedSequence<T> = plan_with_transitions(
                    &mut graph,
                    keys,
                    self.settings.max_searches,
                    plan_transition,
                )
                .map_err(|e| match e {
                    TransitionLoopError::Graph(e) => graph_error(&e),
                    TransitionLoopError::Transition(failure) => failure,
                })?;
                Ok(Planned {
                    sequence: planned.sequence,
                    transitions: Some((planned.from_start, planned.transitions)),
                    removed_links: planned.removed_links,
                    samples_per_operation: 0.0,
                })
            }
            PlannerKind::Greedy => greedy_plan(table, keys, weight, start)
                .map(plain)
                .map_err(graph_failure),
            PlannerKind::FirstStable => first_stable_plan(table, keys, start)
                .map(plain)
                .map_err(graph_failure),
            PlannerKind::Random => {
                let mut rng = ChaCha8Rng::seed_from_u64(input.seed ^ 0x7a11d);
                let outcome = random_plan(
                    table,
                    keys,
                    start,
                    self.settings.random_max_samples,
                    &mut rng,
                )
                .map_err(graph_failure)?;
                Ok(Planned {
                    samples_per_operation: outcome.samples_per_sampled_operation,
                    ..plain(outcome.sequence)
                })
            }
        }
    }
}

/// A planned sequence with the transitions the min-changes loop planned.
#[derive(Debug, Clone)]
pub struct Planned<T> {
    /// The sequence.
    pub sequence: StableSequence,
    /// `(from_start, transitions)` when the transition loop ran.
    pub transitions: Option<(bool, Vec<T>)>,
    /// Links removed because their transition failed.
    pub removed_links: usize,
    /// Random planner: draws per sampled operation.
    pub samples_per_operation: f64,
}

fn planner_kind(code: u8) -> Result<PlannerKind, Failure> {
    Ok(match code {
        Request::PLANNER_MIN_CHANGES => PlannerKind::MinChanges,
        Request::PLANNER_GREEDY => PlannerKind::Greedy,
        Request::PLANNER_RANDOM => PlannerKind::Random,
        Request::PLANNER_FIRST_STABLE => PlannerKind::FirstStable,
        other => {
            return Err(bad(format!(
                "planner {other} is not PLANNER_MIN_CHANGES (0), PLANNER_GREEDY (1), PLANNER_RANDOM (2) or PLANNER_FIRST_STABLE (3)"
            )));
        }
    })
}

fn published_task(
    task: &ModelledTask,
) -> Result<(String, ObjectDescription, Vec<ModelledOperation>), Failure> {
    let internal = |e: String| {
        (
            Response::ERROR_INTERNAL,
            format!("the published task {}: {e}", task.id),
        )
    };
    let object = object_from_msg(&task.object).map_err(|e| internal(e.to_string()))?;
    let operations = task
        .operations
        .iter()
        .enumerate()
        .map(|(i, op)| modelled_operation_from_msg(op, &format!("operations[{i}]")))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| internal(e.to_string()))?;
    Ok((task.id.clone(), object, operations))
}

/// The board of a box object (chapter-5 grasps are sampled on a box's edges).
fn board_of(object: &ObjectDescription) -> Result<fhrc_core::task::patterns::Board, String> {
    fhrc_core::task::patterns::Board::from_object(object)
        .map_err(|e| format!("grasp candidates need a box board: {e}"))
}

/// [`Planning::require_cover`] without the planner: the first operation `table` leaves uncovered,
/// as ERROR_NO_STABLE_CONFIGURATION with its cause.
pub fn uncovered_failure(input: &PlanInput, table: &StableTable) -> Option<Failure> {
    let o = table.first_uncovered()?;
    let why = match input.mode {
        ContactMode::Grasps => {
            ": with grasps only, the board stays at its task pose and two grippers on opposite \
             edges resist a cut only along the line between them (Eq. 4.2, the thesis' grip \
             limits), and they must also hold the board under its weight alone, before and after \
             the operation's force (a heavy board needs grasps near the line through its centre \
             of mass); add board turns or another task pose (grasp_candidates.object_yaws, \
             grasp_candidates.sampling.object_position, fallback_grasp_pose), try more samples \
             (sample_count), a lighter board, or plan with environment contacts"
        }
        ContactMode::Environment => {
            ": try more samples (sample_count), another environment or contact mode"
        }
    };
    Some((
        Response::ERROR_NO_STABLE_CONFIGURATION,
        format!("no candidate configuration is stable against operation {o}{why}"),
    ))
}

/// The reply of a planner error.
pub fn graph_error(error: &GraphError) -> Failure {
    let code = match error {
        GraphError::NoStableConfiguration { .. } | GraphError::SamplesExhausted { .. } => {
            Response::ERROR_NO_STABLE_CONFIGURATION
        }
        GraphError::NoTransition { .. } => Response::ERROR_NO_TRANSITION,
        GraphError::NoOperations | GraphError::BadSetting { .. } | GraphError::BadTable { .. } => {
            Response::ERROR_BAD_REQUEST
        }
        _ => Response::ERROR_INTERNAL,
    };
    let hint = match error {
        GraphError::NoStableConfiguration { .. } => {
            ": try more samples (sample_count), another environment or contact mode"
        }
        _ => "",
    };
    (code, format!("{error}{hint}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(mode: ContactMode) -> PlanInput {
        PlanInput {
            task_id: "t".into(),
            object: fhrc_core::task::patterns::Board::default().object(),
            operations: Vec::new(),
            start: None,
            planner: PlannerKind::MinChanges,
            mode,
            environment: None,
            samples: 2,
            seed: 0,
        }
    }

    /// Two candidates x two operations, row-major.
    fn table(stable: [bool; 4]) -> StableTable {
        StableTable::new(2, 2, stable.to_vec()).unwrap()
    }

    #[test]
    fn a_covered_table_passes() {
        let all = table([true, false, false, true]);
        assert!(uncovered_failure(&input(ContactMode::Grasps), &all).is_none());
    }

    #[test]
    fn an_uncovered_grasp_operation_names_the_task_pose_as_the_cause() {
        let (code, message) = uncovered_failure(
            &input(ContactMode::Grasps),
            &table([true, false, true, false]),
        )
        .unwrap();
        assert_eq!(code, Response::ERROR_NO_STABLE_CONFIGURATION);
        assert!(message.contains("operation 1"), "{message}");
        assert!(message.contains("object_yaws"), "{message}");
        assert!(message.contains("weight alone"), "{message}");
    }
}
