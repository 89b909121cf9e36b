//! The ROS side of operation_graph_planner: the task cache from `/fhrc/tasks`, `/fhrc/plan`
//! requests answered one at a time, progress on `/fhrc/plan_progress`, the latest plan for RViz
//! (markers on `/fhrc/markers`, its step frames on `/tf_static`), and the services it calls
//! (`/fhrc/check_stability`, `/fhrc/plan_regrasp`, `/fhrc/optimise_comfort`).
use std::collections::HashMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use fhrc_core::graph::{Candidate, ContactKeys, StableTable};
use fhrc_core::robot::RobotModel;
use fhrc_core::robot::collision::Environment;
use fhrc_msgs::builtin_interfaces::Time;
use fhrc_msgs::msg::{ManipulationPlan, ModelledTask, PlanProgress};
use fhrc_msgs::srv::{
    CheckStabilityRequest, CheckStabilityResponse, GetTaskRequest, GetTaskResponse,
    OptimiseComfortRequest, OptimiseComfortResponse, PlanRegraspRequest, PlanRegraspResponse,
    PlanTaskRequest as Request, PlanTaskResponse as Response,
};
use fhrc_msgs::tf2_msgs::TFMessage;
use fhrc_msgs::visualization_msgs::MarkerArray;
use fhrc_ros::convert::{Thinning, modelled_operation_to_msg, object_to_msg};
use fhrc_ros::service::{CallError, CallOptions, MatchedClient};
use fhrc_ros::stability_client::{DEFAULT_MAX_ENTRIES, check_stability_batched};
use fhrc_ros::startup::{NodeLog, StartError, entity_error, shutdown_signal};
use fhrc_ros::topics::{advertise, advertise_with, subscribe_with};
use fhrc_ros::{NodeArgs, RosNode, config, names, qos, service};
use ros2_client::{Node, Publisher, Server, Subscription};

use crate::comfort_steps;
use crate::markers::{PlanView, plan_markers, view_steps};
use crate::motions::neutral_start;
use crate::plan_msg::{PlanParts, PlannedTransition, plan_to_msg};
use crate::planning::{ContactMode, Failure, PlanInput, Planned, Planning};
use crate::settings::Settings;

mod motion_run;
use motion_run::MotionProblem;

struct Endpoints {
    tasks: Subscription<ModelledTask>,
    plan: Server<Request, Response>,
    progress: Publisher<PlanProgress>,
    markers: Publisher<MarkerArray>,
    tf_static: Publisher<TFMessage>,
    stability: MatchedClient<CheckStabilityRequest, CheckStabilityResponse>,
    get_task: MatchedClient<GetTaskRequest, GetTaskResponse>,
    /// One client per transition planned at once (`motion_batch`): a reply to one of several
    /// concurrent calls on one client is read, and dropped, by whichever call reads first.
    regrasp: Vec<MatchedClient<PlanRegraspRequest, PlanRegraspResponse>>,
    comfort: MatchedClient<OptimiseComfortRequest, OptimiseComfortResponse>,
}

/// Runs the node until SIGINT/SIGTERM.
pub async fn run(args: &NodeArgs) -> Result<(), StartError> {
    let settings: Settings = config::load(
        config::node_config_path(args.config.as_deref(), "operation_graph_planner.yaml").as_deref(),
        &args.overrides,
    )?;
    settings
        .grasp_candidates
        .sampling
        .validate()
        .map_err(|e| entity_error("grasp_candidates", e))?;
    settings
        .contact_candidates
        .validate()
        .map_err(|e| entity_error("contact_candidates", e))?;
    let model = RobotModel::baxter().map_err(|e| entity_error("the robot model", e))?;
    let allowed =
        config::allowed_collisions().map_err(|e| entity_error("the allowed collisions", e))?;
    let library = config::operation_library(&settings.operations_file)
        .map_err(|e| entity_error("the operation library", e))?;
    let planning = Arc::new(
        Planning::new(settings, model, allowed, library)
            .map_err(|e| entity_error("the arm chains", e))?,
    );
    let mut ros = RosNode::start(args, "operation_graph_planner")?;
    let log = ros.logger();
    let workers = service::workers_or_cores(planning.settings.motion_batch);
    let endpoints = create_endpoints(&mut ros.node, ros.mapping, workers)?;
    log.info(&format!("ready: serving {}", names::PLAN));
    serve(&ros.node, &endpoints, &planning, &log).await;
    log.info("shutting down");
    drop((endpoints, log));
    ros.shutdown().await;
    Ok(())
}

fn create_endpoints(
    node: &mut Node,
    mapping: ros2_client::ServiceMapping,
    motion_batch: usize,
) -> Result<Endpoints, StartError> {
    let regrasp = (0..motion_batch.max(1))
        .map(|_| matched_client(node, mapping, names::PLAN_REGRASP))
        .collect::<Result<_, _>>()?;
    Ok(Endpoints {
        tasks: subscribe_with(node, names::TASKS, qos::latched())?,
        plan: service::create_server(node, mapping, names::PLAN)?,
        progress: advertise(node, names::PLAN_PROGRESS)?,
        markers: advertise(node, names::MARKERS)?,
        tf_static: advertise_with(node, names::TF_STATIC, qos::latest_latched())?,
        stability: matched_client(node, mapping, names::CHECK_STABILITY)?,
        get_task: matched_client(node, mapping, names::GET_TASK)?,
        regrasp,
        comfort: matched_client(node, mapping, names::OPTIMISE_COMFORT)?,
    })
}

fn matched_client<Req, Resp>(
    node: &mut Node,
    mapping: ros2_client::ServiceMapping,
    name: &str,
) -> Result<MatchedClient<Req, Resp>, StartError>
where
    Req: ros2_client::Message + fhrc_msgs::RosInterface + Clone + 'static,
    Resp: ros2_client::Message + 'static,
{
    service::create_client(node, mapping, name).map(MatchedClient::new)
}

async fn serve(node: &Node, endpoints: &Endpoints, planning: &Arc<Planning>, log: &NodeLog) {
    let mut tasks: HashMap<String, ModelledTask> = HashMap::new();
    let shutdown = shutdown_signal();
    tokio::pin!(shutdown);
    loop {
        tokio::select! {
            () = &mut shutdown => return,
            received = endpoints.tasks.async_take() => match received {
                Ok((task, _)) => drop(tasks.insert(task.id.clone(), task)),
                Err(e) => log.warn(&format!("dropped a task message that could not be read: {e:?}")),
            },
            request = endpoints.plan.async_receive_request() => match request {
                Ok((id, request)) => {
                    let started = Instant::now();
                    let answer = PlanRun::new(node, endpoints, planning, log).answer(&request, &mut tasks);
                    let response = tokio::select! {
                        () = &mut shutdown => {
                            log.info(&format!("stopped while planning {:?}", request.task_id));
                            return;
                        }
                        response = answer => response,
                    };
                    log.info(&format!("plan {:?}: {} ({:.2} s)", request.task_id, response.message, started.elapsed().as_secs_f64()));
                    if let Err(e) = endpoints.plan.async_send_response(id, response).await {
                        log.warn(&format!("could not answer a plan request: {e:?}"));
                    }
                }
                Err(e) => log.warn(&format!("dropped a plan request that could not be read: {e:?}")),
            },
        }
    }
}

/// One request being answered.
struct PlanRun<'a> {
    node: &'a Node,
    endpoints: &'a Endpoints,
    planning: &'a Arc<Planning>,
    log: &'a NodeLog,
    task_id: String,
    layers: Vec<(String, f64)>,
    clock: Instant,
}

impl<'a> PlanRun<'a> {
    fn new(
        node: &'a Node,
        endpoints: &'a Endpoints,
        planning: &'a Arc<Planning>,
        log: &'a NodeLog,
    ) -> Self {
        Self {
            node,
            endpoints,
            planning,
            log,
            task_id: String::new(),
            layers: Vec::new(),
            clock: Instant::now(),
        }
    }

    async fn answer(
        mut self,
        request: &Request,
        tasks: &mut HashMap<String, ModelledTask>,
    ) -> Response {
        let timeout = if request.timeout > 0.0 && request.timeout.is_finite() {
            request.timeout
        } else {
            self.planning.settings.timeout
        };
        let planned = tokio::time::timeout(
            Duration::from_secs_f64(timeout.min(1e6)),
            self.plan(request, tasks),
        )
        .await;
        match planned {
            Ok(Ok(response)) => response,
            Ok(Err((error_code, message))) => Response {
                error_code,
                message,
                ..Default::default()
            },
            Err(_) => Response {
                error_code: Response::ERROR_TIMEOUT,
                message: format!("planning took longer than {timeout} s"),
                ..Default::default()
            },
        }
    }

    async fn plan(
        &mut self,
        request: &Request,
        tasks: &mut HashMap<String, ModelledTask>,
    ) -> Result<Response, Failure> {
        self.task_id = request.task_id.clone();
        if !request.use_inline_task
            && !tasks.contains_key(&request.task_id)
            && let Some(task) = self.fetch_task(&request.task_id).await
        {
            tasks.insert(task.id.clone(), task);
        }
        let input = self.planning.input(request, tasks.get(&request.task_id))?;
        self.task_id = input.task_id.clone();
        check_motion_options(request, &input)?;
        self.require_services(request, &input).await?;
        let environment = self.environment(&input)?;
        self.progress(
            "candidates",
            0.05,
            &format!("sampling {} candidate configurations", input.samples),
        );
        let obstacles = environment.clone();
        let (mut candidates, cached) = self
            .blocking(&input, move |p, i| {
                p.cached_candidates(i, &obstacles, false)
            })
            .await?;
        self.layer(if cached {
            "candidates (cached)"
        } else {
            "candidates"
        });
        self.progress(
            "stability",
            0.3,
            &format!(
                "checking {} candidates x {} operations",
                candidates.len(),
                input.operations.len()
            ),
        );
        let mut table = self.stability(&input, &candidates).await?;
        let mut moved = String::new();
        if let Some(o) = table.first_uncovered()
            && self.planning.has_fallback(&input)
            && let Some((set, covered)) = self.fallback(&input, &environment).await?
        {
            (candidates, table) = (set, covered);
            moved = format!(
                "; the board is held at fallback_grasp_pose: no grasp at the configured task pose is stable against operation {o}"
            );
        }
        self.planning.require_cover(&input, &table)?;
        self.layer("stability");
        let mut all = candidates.to_vec();
        let start = input.start.clone().map(|s| {
            all.push(s);
            all.len() - 1
        });
        let entry = (request.plan_motions && start.is_none()).then(|| {
            all.push(neutral_start(all[0].object_pose));
            all.len() - 1
        });
        let keys = ContactKeys::new(&all, None);
        self.progress("operation_graph", 0.7, "searching the operation graph");
        let planned = if request.plan_motions {
            let problem = MotionProblem {
                input: &input,
                table: &table,
                keys: &keys,
                all: &all,
                entry,
                environment: &environment,
            };
            let (planned, motion_time) = self.motion_sequence(&problem).await?;
            self.split_layer("operation_graph", "motions", motion_time);
            planned
        } else {
            let planned = self.planning.sequence(&input, &table, &keys, |_, _| {
                Ok(Some(PlannedTransition::default()))
            })?;
            self.layer("operation_graph");
            planned
        };
        let notes = format!("{moved}{}", notes(&planned));
        let sequence = planned.sequence;
        let (from_start, transitions) =
            planned.transitions.unwrap_or((start.is_some(), Vec::new()));
        let parts = PlanParts {
            task_id: &input.task_id,
            candidates: &all,
            keys: &keys,
            start: start.or(entry),
            operations: &input.operations,
            transitions: &transitions,
            thinning: self.thinning(self.planning.settings.reply_period),
            from_start,
            layers: std::mem::take(&mut self.layers),
        };
        let mut plan = if request.plan_motions {
            self.fitting_plan(&sequence, parts)?
        } else {
            plan_to_msg(&sequence, parts, self.planning.arms())
        };
        let comfort = if request.optimise_comfort {
            self.progress("comfort", 0.85, "optimising the person's comfort");
            let note = self.optimise_comfort(&mut plan, &input, request).await?;
            self.layer("comfort");
            for (name, time) in self.layers.drain(..) {
                plan.layer_names.push(name);
                plan.layer_times.push(time);
            }
            note
        } else {
            String::new()
        };
        self.publish_view(&plan, &input, &environment);
        self.progress("done", 1.0, "planned");
        let message = format!(
            "{} configurations, {} regrasps, {} configuration changes for {} operations{}{}",
            sequence.steps.len(),
            sequence.regrasps,
            sequence.configuration_changes,
            input.operations.len(),
            notes,
            comfort
        );
        Ok(Response {
            error_code: Response::ERROR_NONE,
            message,
            plan,
        })
    }

    /// Every step's configuration moved for the person's comfort (see [`comfort_steps`]); a step
    /// the optimiser cannot improve keeps its configuration and is named in the returned note.
    async fn optimise_comfort(
        &self,
        plan: &mut ManipulationPlan,
        input: &PlanInput,
        request: &Request,
    ) -> Result<String, Failure> {
        let object = object_to_msg(&input.object);
        let operations: Vec<_> = input
            .operations
            .iter()
            .map(modelled_operation_to_msg)
            .collect();
        let options = CallOptions {
            attempt_timeout: Duration::from_secs(60),
            attempts: 1,
            ..CallOptions::default()
        };
        let (mut optimised, mut kept) = (0, Vec::new());
        for k in 0..plan.steps.len() {
            let step = comfort_steps::step_request(
                plan,
                k,
                &object,
                &operations,
                &request.person,
                request.seed,
            );
            let Ok(step_request) = step.map_err(|note| kept.push(note)) else {
                continue;
            };
            let reply = self
                .endpoints
                .comfort
                .call(self.node, step_request, options)
                .await
                .map_err(|e| unavailable(names::OPTIMISE_COMFORT, "comfort_optimiser", &e))?;
            match reply.error_code {
                OptimiseComfortResponse::ERROR_NONE => {
                    comfort_steps::apply(plan, k, reply);
                    optimised += 1;
                }
                OptimiseComfortResponse::ERROR_BAD_REQUEST => {
                    return Err((
                        Response::ERROR_BAD_REQUEST,
                        format!("optimise_comfort, step {}: {}", k + 1, reply.message),
                    ));
                }
                _ => kept.push(format!("step {}: {}", k + 1, reply.message)),
            }
        }
        let mut note = format!(
            "; comfort optimised for {optimised} of {} steps",
            plan.steps.len()
        );
        if !kept.is_empty() {
            note += &format!(" (kept: {})", kept.join("; "));
        }
        Ok(note)
    }

    async fn fetch_task(&self, id: &str) -> Option<ModelledTask> {
        let options = CallOptions {
            discovery_timeout: Duration::from_secs(2),
            attempts: 1,
            ..CallOptions::default()
        };
        let request = GetTaskRequest {
            task_id: id.to_owned(),
        };
        let reply = self
            .endpoints
            .get_task
            .call(self.node, request, options)
            .await
            .ok()?;
        reply.found.then_some(reply.task)
    }

    /// A clear error when motions or comfort are asked for and their service is not running.
    async fn require_services(&self, request: &Request, input: &PlanInput) -> Result<(), Failure> {
        let wait =
            Duration::from_secs_f64(self.planning.settings.discovery_timeout.clamp(0.0, 60.0));
        if request.plan_motions
            && input.mode == ContactMode::Grasps
            && tokio::time::timeout(
                wait,
                service::wait_for_service(self.node, self.endpoints.regrasp[0].client()),
            )
            .await
            .is_err()
        {
            return Err((
                Response::ERROR_SERVICE_UNAVAILABLE,
                format!(
                    "plan_motions with grasps only needs {} (the regrasp_planner node), which is not running",
                    names::PLAN_REGRASP
                ),
            ));
        }
        if request.optimise_comfort
            && tokio::time::timeout(
                wait,
                service::wait_for_service(self.node, self.endpoints.comfort.client()),
            )
            .await
            .is_err()
        {
            return Err((
                Response::ERROR_SERVICE_UNAVAILABLE,
                format!(
                    "optimise_comfort needs {} (the comfort_optimiser node), which is not running",
                    names::OPTIMISE_COMFORT
                ),
            ));
        }
        Ok(())
    }

    fn thinning(&self, period: f64) -> Thinning {
        Thinning {
            period,
            max_points: usize::MAX,
            accelerations: false,
        }
    }

    /// The plan message with its trajectories thinned to a point every `reply_period` (and at
    /// each gripper event), the period doubled up to `max_reply_period` while the reply is over
    /// `max_reply_bytes`; an error saying so when it still is.
    fn fitting_plan(
        &self,
        sequence: &fhrc_core::graph::StableSequence,
        parts: PlanParts<'_>,
    ) -> Result<ManipulationPlan, Failure> {
        let settings = &self.planning.settings;
        let mut period = settings.reply_period;
        loop {
            let thinned = PlanParts {
                thinning: self.thinning(period),
                layers: parts.layers.clone(),
                ..parts
            };
            let plan = plan_to_msg(sequence, thinned, self.planning.arms());
            let bytes = reply_size(&plan);
            if bytes <= settings.max_reply_bytes {
                self.log.info(&format!(
                    "plan with motions: {bytes} bytes, a point every {period} s"
                ));
                return Ok(plan);
            }
            if period * 2.0 > settings.max_reply_period + 1e-9 {
                return Err((
                    Response::ERROR_INTERNAL,
                    format!(
                        "the plan with motions would be a {bytes}-byte reply even with a point every {period} s; the reply limit is {} bytes (max_reply_bytes in config/operation_graph_planner.yaml): raise it or plan fewer operations per request",
                        settings.max_reply_bytes
                    ),
                ));
            }
            period *= 2.0;
        }
    }

    /// Records `first` as the time since the last layer minus `seconds`, and `second` as `seconds`.
    fn split_layer(&mut self, first: &str, second: &str, seconds: f64) {
        let total = self.clock.elapsed().as_secs_f64();
        self.layers
            .push((first.to_owned(), (total - seconds).max(0.0)));
        self.layers.push((second.to_owned(), seconds));
        self.clock = Instant::now();
    }

    /// The plan for RViz: its markers on `/fhrc/markers`, its step frames on `/tf_static`.
    fn publish_view(&self, plan: &ManipulationPlan, input: &PlanInput, environment: &Environment) {
        match view_steps(plan, self.planning.arms()) {
            Ok(steps) => {
                let view = PlanView {
                    steps: &steps,
                    operations: &input.operations,
                    object_size: object_size(input),
                    environment,
                };
                if let Err(e) = self.endpoints.markers.publish(plan_markers(&view)) {
                    self.log
                        .warn(&format!("could not publish the markers: {e:?}"));
                }
            }
            Err(e) => self.log.warn(&format!("no markers for the plan: {e}")),
        }
        let frames = fhrc_ros::tf::plan_static_transforms(plan, Time::now());
        if let Err(e) = self.endpoints.tf_static.publish(frames) {
            self.log
                .warn(&format!("could not publish the plan's frames: {e:?}"));
        }
    }

    fn environment(&self, input: &PlanInput) -> Result<Environment, Failure> {
        match &input.environment {
            None => Ok(fhrc_core::experiments::CollisionFilter::empty_environment()),
            Some(name) => config::environment(name).map_err(|e| {
                (
                    Response::ERROR_BAD_REQUEST,
                    format!("environment {name:?}: {e}"),
                )
            }),
        }
    }

    /// The grasps at the fallback task pose and their table, when they cover every operation
    /// (`None` otherwise, also when too few grasps are found there).
    async fn fallback(
        &self,
        input: &PlanInput,
        environment: &Environment,
    ) -> Result<Option<(Arc<Vec<Candidate>>, StableTable)>, Failure> {
        let obstacles = environment.clone();
        let sampled = self
            .blocking(input, move |p, i| p.cached_candidates(i, &obstacles, true))
            .await;
        let Ok((set, _)) = sampled else {
            return Ok(None);
        };
        let table = self.stability(input, &set).await?;
        Ok(table.first_uncovered().is_none().then_some((set, table)))
    }

    async fn stability(
        &self,
        input: &PlanInput,
        candidates: &[Candidate],
    ) -> Result<StableTable, Failure> {
        let request = self.planning.stability_request(input, candidates);
        let options = CallOptions {
            discovery_timeout: Duration::from_secs_f64(
                self.planning.settings.discovery_timeout.clamp(0.0, 60.0),
            ),
            attempt_timeout: Duration::from_secs(600),
            attempts: 1,
            ..CallOptions::default()
        };
        let stability = &self.endpoints.stability;
        let reply = check_stability_batched(
            self.node,
            stability.client(),
            &request,
            DEFAULT_MAX_ENTRIES,
            stability.options(options),
        )
        .await;
        stability.set_answered(reply.is_ok());
        let reply =
            reply.map_err(|e| unavailable(names::CHECK_STABILITY, "stability_service", &e))?;
        if reply.error_code != CheckStabilityResponse::ERROR_NONE {
            return Err((
                Response::ERROR_INTERNAL,
                format!("{}: {}", names::CHECK_STABILITY, reply.message),
            ));
        }
        StableTable::new(candidates.len(), input.operations.len(), reply.stable).map_err(|e| {
            (
                Response::ERROR_INTERNAL,
                format!("{}: {e}", names::CHECK_STABILITY),
            )
        })
    }

    async fn blocking<T: Send + 'static>(
        &self,
        input: &PlanInput,
        work: impl FnOnce(&Planning, &PlanInput) -> Result<T, Failure> + Send + 'static,
    ) -> Result<T, Failure> {
        let (planning, input) = (Arc::clone(self.planning), input.clone());
        tokio::task::spawn_blocking(move || work(&planning, &input))
            .await
            .unwrap_or_else(|e| Err((Response::ERROR_INTERNAL, format!("planning failed: {e}"))))
    }

    fn layer(&mut self, name: &str) {
        self.layers
            .push((name.to_owned(), self.clock.elapsed().as_secs_f64()));
        self.clock = Instant::now();
    }

    fn progress(&self, layer: &str, fraction: f32, message: &str) {
        let progress = PlanProgress {
            task_id: self.task_id.clone(),
            layer: layer.into(),
            fraction,
            message: message.into(),
            ..Default::default()
        };
        if let Err(e) = self.endpoints.progress.publish(progress) {
            self.log.warn(&format!("could not publish progress: {e:?}"));
        }
    }
}

fn notes<T>(planned: &Planned<T>) -> String {
    let mut notes = String::new();
    if planned.removed_links > 0 {
        notes += &format!(
            "; {} links removed after failed transitions",
            planned.removed_links
        );
    }
    if planned.samples_per_operation > 0.0 {
        notes += &format!(
            "; {:.1} random samples per sampled operation",
            planned.samples_per_operation
        );
    }
    notes
}

/// plan_motions needs the transition loop (min-changes) and configurations that stay put (not
/// moved for comfort afterwards).
fn check_motion_options(request: &Request, input: &PlanInput) -> Result<(), Failure> {
    if !request.plan_motions {
        return Ok(());
    }
    if input.planner != fhrc_core::graph::PlannerKind::MinChanges {
        return Err((
            Response::ERROR_BAD_REQUEST,
            "plan_motions needs planner PLANNER_MIN_CHANGES (the transition loop of Algorithms 1 and 2)".into(),
        ));
    }
    if request.optimise_comfort {
        return Err((
            Response::ERROR_BAD_REQUEST,
            "plan_motions with optimise_comfort is not supported: the comfort poses would need new motions".into(),
        ));
    }
    Ok(())
}

/// The CDR size of the reply carrying `plan`, with room for its message.
fn reply_size(plan: &ManipulationPlan) -> usize {
    fhrc_ros::service::cdr_size(plan) + 1024
}

fn unavailable(service: &str, node: &str, error: &CallError) -> Failure {
    (
        Response::ERROR_SERVICE_UNAVAILABLE,
        format!("{service} ({node}) did not answer: {error}"),
    )
}

fn object_size(input: &PlanInput) -> [f64; 3] {
    match &input.object.shape {
        fhrc_core::task::ObjectShape::Box { size } => [size.x, size.y, size.z],
        fhrc_core::task::ObjectShape::Cylinder { radius, height } => {
            [2.0 * radius, 2.0 * radius, *height]
        }
        _ => [0.1, 0.1, 0.1],
    }
}
