//! The web page and its JSON API (axum). The page draws a task ([`Sketch`]), confirms it
//! (`/fhrc/task`), plans it (`/fhrc/plan`) and performs it (`/fhrc/execute_plan`, the person's
//! Regrasp / Next on `/fhrc/operator`); `/api/events` streams the console's state.
use std::convert::Infallible;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use axum::extract::State;
use axum::http::{StatusCode, header};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{Html, IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use fhrc_core::task::patterns::{Board, RoundBoard, Sketch, SketchIssue};
use fhrc_core::task::{
    ForcefulTask, ModelledOperation, OperationLibrary, OperationModel, OperationType, TaskLimits,
    model_task, validate_task,
};
use fhrc_msgs::msg::{ManipulationPlan, OperatorCommand};
use fhrc_msgs::srv::PlanTaskRequest;
use fhrc_ros::convert::task_to_msg;
use futures::StreamExt;
use serde::{Deserialize, Serialize};
use serde_json::json;
use tokio_stream::wrappers::WatchStream;

use crate::ros::Ros;
use crate::settings::Settings;
use crate::state::{Console, OperationView, PlanView, StepView, TaskState};

const INDEX_HTML: &str = include_str!("../assets/index.html");
const CONSOLE_JS: &str = include_str!("../assets/console.js");
const CONSOLE_CSS: &str = include_str!("../assets/console.css");

/// The console: its state, its ROS side and what the page has confirmed.
pub struct App {
    /// The state pages see.
    pub console: Console,
    /// Publishers and clients; `None` in tests of the page alone.
    pub ros: Option<Arc<Ros>>,
    /// Settings.
    pub settings: Settings,
    library: Mutex<OperationLibrary>,
    confirmed: Mutex<Option<Confirmed>>,
    plan: Mutex<Option<ManipulationPlan>>,
    next_id: AtomicU64,
}

impl std::fmt::Debug for App {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("App").finish_non_exhaustive()
    }
}

/// The task last confirmed, for the plan's picture.
#[derive(Debug, Clone)]
struct Confirmed {
    task: ForcefulTask,
    operations: Vec<ModelledOperation>,
}

/// An error reply: `{"error": ..., "issues": [...]}` with a status code.
#[derive(Debug)]
pub struct ApiError {
    status: StatusCode,
    message: String,
    issues: Vec<SketchIssue>,
}

impl ApiError {
    fn new(status: StatusCode, message: impl Into<String>) -> Self {
        Self {
            status,
            message: message.into(),
            issues: Vec::new(),
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let body = json!({"error": self.message, "issues": self.issues});
        (self.status, Json(body)).into_response()
    }
}

type ApiResult = Result<Json<serde_json::Value>, ApiError>;

/// Parses a JSON body, with an error that says what is wrong in it.
fn parse<T: for<'de> Deserialize<'de>>(body: &str) -> Result<T, ApiError> {
    serde_json::from_str(body)
        .map_err(|e| ApiError::new(StatusCode::BAD_REQUEST, format!("malformed request: {e}")))
}

impl App {
    /// A console with `library` as its operation models.
    pub fn new(settings: Settings, library: OperationLibrary, ros: Option<Arc<Ros>>) -> Self {
        Self {
            console: Console::new(),
            ros,
            settings,
            library: Mutex::new(library),
            confirmed: Mutex::new(None),
            plan: Mutex::new(None),
            next_id: AtomicU64::new(1),
        }
    }

    fn ros(&self) -> Result<&Arc<Ros>, ApiError> {
        self.ros
            .as_ref()
            .ok_or_else(|| ApiError::new(StatusCode::SERVICE_UNAVAILABLE, "no ROS node"))
    }

    fn library(&self) -> OperationLibrary {
        self.library
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }

    /// The sketch with the console's limits applied.
    fn limited(&self, mut sketch: Sketch) -> Sketch {
        sketch.max_operations = self.settings.max_operations;
        if sketch.cut_spacing <= 0.0 {
            sketch.cut_spacing = self.settings.cut_spacing;
        }
        sketch
    }

    /// The sketch's task with every operation carrying the console's model (so expert-mode
    /// edits apply at once), checked as task_intake will check it.
    fn drawn_task(&self, sketch: Sketch) -> Result<Confirmed, ApiError> {
        let mut task = self.limited(sketch).task().map_err(|issues| ApiError {
            status: StatusCode::UNPROCESSABLE_ENTITY,
            message: "the drawing has problems: see the shapes marked in red".into(),
            issues,
        })?;
        let library = self.library();
        for op in &mut task.operations {
            op.model = library.model(op.kind).copied();
        }
        let limits = TaskLimits {
            max_operations: self.settings.max_operations,
            ..TaskLimits::default()
        };
        let invalid = |e: fhrc_core::task::TaskError| {
            ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, e.to_string())
        };
        validate_task(&task, &library, &limits).map_err(invalid)?;
        let operations = model_task(&task, &library).map_err(invalid)?.operations;
        Ok(Confirmed { task, operations })
    }
}

/// The router of the page and the API.
pub fn router(app: Arc<App>) -> Router {
    Router::new()
        .route("/", get(|| async { Html(INDEX_HTML) }))
        .route(
            "/console.js",
            get(|| async { asset("text/javascript", CONSOLE_JS) }),
        )
        .route(
            "/console.css",
            get(|| async { asset("text/css", CONSOLE_CSS) }),
        )
        .route("/api/defaults", get(defaults))
        .route("/api/state", get(state))
        .route("/api/events", get(events))
        .route("/api/preview", post(preview))
        .route("/api/task", post(confirm_task))
        .route("/api/plan", post(start_plan))
        .route("/api/execute", post(start_execution))
        .route("/api/operator", post(operator))
        .route("/api/stop", post(stop))
        .route("/api/models", get(models).put(save_models))
        .with_state(app)
}

fn asset(content_type: &'static str, body: &'static str) -> impl IntoResponse {
    ([(header::CONTENT_TYPE, content_type)], body)
}

#[derive(Debug, Serialize, Deserialize, PartialEq)]
struct ModelEntry {
    kind: String,
    #[serde(flatten)]
    model: OperationModel,
}

fn model_entries(library: &OperationLibrary) -> Vec<ModelEntry> {
    let models = library.models();
    models
        .map(|(kind, model)| ModelEntry {
            kind: kind.name().to_owned(),
            model: *model,
        })
        .collect()
}

async fn defaults(State(app): State<Arc<App>>) -> Json<serde_json::Value> {
    Json(json!({
        "boards": {"rectangle": Board::default(), "round": RoundBoard::default()},
        "cut_spacing": app.settings.cut_spacing,
        "max_operations": app.settings.max_operations,
        "environments": environments(),
        "models": model_entries(&app.library()),
    }))
}

/// The names of `config/environments/*.yaml`.
fn environments() -> Vec<String> {
    let dir = fhrc_ros::config::config_dir().join("environments");
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter_map(|n| n.strip_suffix(".yaml").map(str::to_owned))
        .collect();
    names.sort();
    names
}

async fn state(State(app): State<Arc<App>>) -> impl IntoResponse {
    let snapshot = app.console.subscribe().borrow().clone();
    (
        [(header::CONTENT_TYPE, "application/json")],
        snapshot.to_string(),
    )
}

async fn events(
    State(app): State<Arc<App>>,
) -> Sse<impl futures::Stream<Item = Result<Event, Infallible>>> {
    let snapshots = WatchStream::new(app.console.subscribe());
    let stream = snapshots.map(|s| Ok(Event::default().event("state").data(s.as_ref())));
    Sse::new(stream).keep_alive(KeepAlive::default())
}

fn operation_views(operations: &[fhrc_core::task::ForcefulOperation]) -> Vec<OperationView> {
    let view = |op: &fhrc_core::task::ForcefulOperation| {
        let axis = op.pose.rotation * nalgebra::Vector3::z();
        let planar = nalgebra::Vector2::new(axis.x, axis.y);
        let direction = planar.try_normalize(1e-6).unwrap_or_default();
        let at = op.pose.translation.vector;
        OperationView {
            name: op.name.clone(),
            kind: op.kind.name().to_owned(),
            at: [at.x, at.y],
            direction: [direction.x, direction.y],
        }
    };
    operations.iter().map(view).collect()
}

/// The operations a drawing becomes, or its problems (always 200: a preview is not an action).
async fn preview(State(app): State<Arc<App>>, body: String) -> ApiResult {
    let sketch: Sketch = parse(&body)?;
    Ok(Json(match app.limited(sketch).task() {
        Ok(task) => json!({"operations": operation_views(&task.operations), "issues": []}),
        Err(issues) => json!({"operations": [], "issues": issues}),
    }))
}

/// Confirms the drawing: publishes it on `/fhrc/task` and waits for task_intake's verdict.
async fn confirm_task(State(app): State<Arc<App>>, body: String) -> ApiResult {
    let sketch: Sketch = parse(&body)?;
    let busy = app
        .console
        .read(|s| s.planning.running || s.execution.running);
    if busy {
        return Err(ApiError::new(
            StatusCode::CONFLICT,
            "a plan is being made or performed: wait for it or abort it first",
        ));
    }
    let mut confirmed = app.drawn_task(sketch)?;
    let ros = Arc::clone(app.ros()?);
    if confirmed.task.id.is_empty() {
        confirmed.task.id = new_task_id(&app);
    }
    let id = confirmed.task.id.clone();
    let views = operation_views(&confirmed.task.operations);
    app.console.update(|s| {
        s.task = Some(TaskState {
            id: id.clone(),
            status: "publishing".into(),
            operations: views,
            ..TaskState::default()
        });
        s.plan = None;
        s.planning = Default::default();
        s.execution = Default::default();
    });
    *app.plan.lock().unwrap_or_else(|e| e.into_inner()) = None;
    let message = task_to_msg(&confirmed.task, Default::default());
    *app.confirmed.lock().unwrap_or_else(|e| e.into_inner()) = Some(confirmed);
    let discovery = Duration::from_secs_f64(app.settings.discovery_timeout);
    if let Err(e) = ros.publish_task(message, discovery).await {
        app.console.update(|s| {
            if let Some(t) = s.task.as_mut().filter(|t| t.id == id) {
                t.status = "rejected".into();
                t.message = e.clone();
            }
        });
        return Err(ApiError::new(StatusCode::SERVICE_UNAVAILABLE, e));
    }
    verdict(&app, &id).await
}

fn new_task_id(app: &App) -> String {
    let seconds = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let n = app.next_id.fetch_add(1, Ordering::Relaxed);
    format!("drawn-{seconds}-{n}")
}

/// Waits for task_intake's verdict on task `id`.
async fn verdict(app: &App, id: &str) -> ApiResult {
    let mut snapshots = app.console.subscribe();
    let timeout = Duration::from_secs_f64(app.settings.status_timeout);
    let decided = tokio::time::timeout(timeout, async {
        loop {
            let task = app.console.read(|s| s.task.clone());
            if let Some(t) = task.filter(|t| t.id == id && t.status != "publishing") {
                return t;
            }
            if snapshots.changed().await.is_err() {
                std::future::pending::<()>().await;
            }
        }
    })
    .await;
    match decided {
        Ok(t) if t.status == "accepted" => Ok(Json(json!({"task_id": id, "message": t.message}))),
        Ok(t) => Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            format!("task_intake rejected the task: {}", t.message),
        )),
        Err(_) => {
            app.console.update(|s| {
                if let Some(t) = s.task.as_mut().filter(|t| t.id == id) {
                    t.status = "rejected".into();
                    t.message = "task_intake did not answer".into();
                }
            });
            Err(ApiError::new(
                StatusCode::GATEWAY_TIMEOUT,
                format!(
                    "task_intake did not answer within {} s: is it running?",
                    app.settings.status_timeout
                ),
            ))
        }
    }
}

/// The page's planning options.
#[derive(Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct PlanOptions {
    planner: String,
    contacts: String,
    environment: String,
    samples: u32,
    seed: u64,
    motions: bool,
    comfort: bool,
}

impl Default for PlanOptions {
    fn default() -> Self {
        Self {
            planner: "min_changes".into(),
            contacts: "grasps".into(),
            environment: String::new(),
            samples: 0,
            seed: 0,
            motions: true,
            comfort: false,
        }
    }
}

impl PlanOptions {
    fn request(&self, task_id: &str) -> Result<PlanTaskRequest, ApiError> {
        let bad = |what: &str, value: &str| {
            ApiError::new(StatusCode::BAD_REQUEST, format!("unknown {what} {value:?}"))
        };
        let planner = match self.planner.as_str() {
            "min_changes" => PlanTaskRequest::PLANNER_MIN_CHANGES,
            "greedy" => PlanTaskRequest::PLANNER_GREEDY,
            "random" => PlanTaskRequest::PLANNER_RANDOM,
            "first_stable" => PlanTaskRequest::PLANNER_FIRST_STABLE,
            other => return Err(bad("planner", other)),
        };
        let contact_mode = match self.contacts.as_str() {
            "grasps" => PlanTaskRequest::CONTACTS_GRASPS,
            "environment" => PlanTaskRequest::CONTACTS_ENVIRONMENT,
            other => return Err(bad("contact mode", other)),
        };
        if !self.environment.is_empty() && !environments().contains(&self.environment) {
            return Err(bad("environment", &self.environment));
        }
        Ok(PlanTaskRequest {
            task_id: task_id.to_owned(),
            planner,
            contact_mode,
            environment: self.environment.clone(),
            sample_count: self.samples,
            seed: self.seed,
            plan_motions: self.motions,
            optimise_comfort: self.comfort,
            ..Default::default()
        })
    }
}

/// Starts `/fhrc/plan` on the accepted task; progress and the plan arrive as state.
async fn start_plan(State(app): State<Arc<App>>, body: String) -> ApiResult {
    let options: PlanOptions = parse(&body)?;
    let task_id = app.console.read(|s| {
        let accepted = s.task.as_ref().filter(|t| t.status == "accepted");
        let busy = s.planning.running || s.execution.running;
        match (accepted, busy) {
            (_, true) => Err("a plan is being made or performed"),
            (None, _) => Err("confirm a task first: no accepted task to plan"),
            (Some(t), false) => Ok(t.id.clone()),
        }
    });
    let task_id = task_id.map_err(|e| ApiError::new(StatusCode::CONFLICT, e))?;
    let request = options.request(&task_id)?;
    let ros = Arc::clone(app.ros()?);
    app.console.update(|s| {
        s.planning = crate::state::PlanningState {
            running: true,
            message: "asking /fhrc/plan".into(),
            ..Default::default()
        };
        s.plan = None;
        s.execution = Default::default();
    });
    tokio::spawn(run_plan(app, ros, request));
    Ok(Json(json!({"task_id": task_id, "planning": true})))
}

async fn run_plan(app: Arc<App>, ros: Arc<Ros>, request: PlanTaskRequest) {
    let discovery = Duration::from_secs_f64(app.settings.discovery_timeout);
    let timeout = Duration::from_secs_f64(app.settings.plan_timeout);
    let planner_up = |s: &crate::state::Services| s.planner;
    let reply = tokio::select! {
        reply = ros.plan(request, discovery, timeout) => reply,
        gone = vanished(&app.console, planner_up) => Err(format!(
            "operation_graph_planner stopped while planning ({gone}): start it again and plan again"
        )),
    };
    let outcome = match reply {
        Ok(r) if r.error_code == 0 => Ok((plan_view(&app, &r.plan), r.plan, r.message)),
        Ok(r) => Err(format!("{} (error code {})", r.message, r.error_code)),
        Err(e) => Err(e),
    };
    ros.log.info(&match &outcome {
        Ok((_, _, m)) => format!("planned: {m}"),
        Err(e) => format!("planning failed: {e}"),
    });
    let view = match outcome {
        Ok((view, plan, message)) => {
            *app.plan.lock().unwrap_or_else(|e| e.into_inner()) = Some(plan);
            Ok((view, message))
        }
        Err(e) => Err(e),
    };
    app.console.update(|s| {
        s.planning.running = false;
        match view {
            Ok((view, message)) => {
                s.planning.fraction = 1.0;
                s.planning.message = message;
                s.plan = Some(view);
            }
            Err(e) => s.planning.error = e,
        }
    });
}

fn plan_view(app: &App, plan: &ManipulationPlan) -> PlanView {
    let confirmed = app
        .confirmed
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .clone();
    let svg = confirmed
        .map(|c| fhrc_ros::plan_picture::plan_svg(plan, &c.task.object, &c.operations))
        .unwrap_or_else(|| Err("no confirmed task".into()))
        .unwrap_or_else(|e| format!("<p>the plan could not be drawn: {e}</p>"));
    let steps = plan.steps.iter();
    PlanView {
        task_id: plan.task_id.clone(),
        steps: steps
            .map(|s| StepView {
                operations: s.operation_indices.clone(),
                instruction: s.instruction.clone(),
            })
            .collect(),
        regrasp_count: plan.regrasp_count,
        configuration_changes: plan.configuration_changes,
        layers: plan
            .layer_names
            .iter()
            .cloned()
            .zip(plan.layer_times.iter().copied())
            .collect(),
        executable: executable(plan),
        svg,
    }
}

/// Whether the bridge can run `plan`: it starts with a motion from the robot's pose and every
/// change of configuration has its trajectory.
fn executable(plan: &ManipulationPlan) -> bool {
    let moves = |t: &fhrc_msgs::msg::Transition| {
        t.from_start || t.gripper_moves > 0 || t.contact_changes > 0
    };
    let starts = plan.transitions.iter().any(|t| t.from_start);
    let all_planned = plan
        .transitions
        .iter()
        .filter(|t| moves(t))
        .all(|t| !t.trajectory.points.is_empty());
    starts && all_planned
}

/// Resolves once a node that was running while we waited has been gone for [`GONE_FOR`]; its
/// value says for how long. Pending for ever while the node runs, and when it never appeared (the
/// call's own discovery timeout reports that).
async fn vanished(console: &Console, running: impl Fn(&crate::state::Services) -> bool) -> String {
    let mut seen = false;
    let mut gone_since: Option<tokio::time::Instant> = None;
    let mut ticker = tokio::time::interval(Duration::from_millis(250));
    loop {
        ticker.tick().await;
        if console.read(|s| running(&s.services)) {
            seen = true;
            gone_since = None;
            continue;
        }
        let since = *gone_since.get_or_insert_with(tokio::time::Instant::now);
        if seen && since.elapsed() >= GONE_FOR {
            return format!("not discovered for {:.0} s", GONE_FOR.as_secs_f64());
        }
    }
}

/// How long a node must be gone before a call to it is given up.
const GONE_FOR: Duration = Duration::from_secs(3);

/// The page's execution options.
#[derive(Debug, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct ExecuteOptions {
    /// 0 < s <= 1, 0: the bridge's default.
    speed_scale: f64,
}

/// Starts `/fhrc/execute_plan` with the plan shown; feedback and prompts arrive as state.
async fn start_execution(State(app): State<Arc<App>>, body: String) -> ApiResult {
    let options: ExecuteOptions = if body.trim().is_empty() {
        ExecuteOptions::default()
    } else {
        parse(&body)?
    };
    if !(options.speed_scale.is_finite() && (0.0..=1.0).contains(&options.speed_scale)) {
        return Err(ApiError::new(
            StatusCode::BAD_REQUEST,
            format!("speed_scale {} must be in [0, 1]", options.speed_scale),
        ));
    }
    let plan = app.plan.lock().unwrap_or_else(|e| e.into_inner()).clone();
    let ready = app.console.read(|s| {
        if s.planning.running || s.execution.running {
            return Err("a plan is being made or performed");
        }
        match &s.plan {
            None => Err("plan the task first"),
            Some(p) if !p.executable => Err(
                "this plan has no motions between its configurations: plan it again with motions",
            ),
            Some(_) => Ok(()),
        }
    });
    ready.map_err(|e| ApiError::new(StatusCode::CONFLICT, e))?;
    let plan = plan.ok_or_else(|| ApiError::new(StatusCode::CONFLICT, "plan the task first"))?;
    let ros = Arc::clone(app.ros()?);
    app.console.update(|s| {
        s.execution = crate::state::ExecutionState {
            running: true,
            total_steps: plan.steps.len() as u32,
            phase: "starting".into(),
            ..Default::default()
        };
    });
    tokio::spawn(run_execution(app, ros, plan, options.speed_scale));
    Ok(Json(json!({"executing": true})))
}

async fn run_execution(app: Arc<App>, ros: Arc<Ros>, plan: ManipulationPlan, speed: f64) {
    let discovery = Duration::from_secs_f64(app.settings.discovery_timeout);
    let timeout = Duration::from_secs_f64(app.settings.execute_timeout);
    let bridge_up = |s: &crate::state::Services| s.bridge;
    let outcome = tokio::select! {
        outcome = ros.execute(plan, speed, &app.console, discovery, timeout) => outcome,
        gone = vanished(&app.console, bridge_up) => Err(format!(
            "baxter_bridge stopped during the execution ({gone}): the robot holds where it is \
             (its command timeout); start the bridge again"
        )),
    };
    let (failed, message) = match outcome {
        Ok((0, m)) => (false, m),
        Ok((code, m)) => (true, format!("{m} (error code {code})")),
        Err(e) => (true, e),
    };
    ros.log.info(&format!("execution finished: {message}"));
    app.console.update(|s| {
        s.execution.running = false;
        s.execution.failed = failed;
        s.execution.result = message;
        if !failed {
            s.execution.progress = 1.0;
        }
    });
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct OperatorRequest {
    /// "next", "regrasp" or "abort".
    command: String,
}

/// The person's button: publishes OperatorCommand on `/fhrc/operator`.
async fn operator(State(app): State<Arc<App>>, body: String) -> ApiResult {
    let request: OperatorRequest = parse(&body)?;
    let command = match request.command.as_str() {
        "next" => OperatorCommand::NEXT,
        "regrasp" => OperatorCommand::REGRASP,
        "abort" => OperatorCommand::ABORT,
        other => {
            return Err(ApiError::new(
                StatusCode::BAD_REQUEST,
                format!("unknown command {other:?}: next, regrasp or abort"),
            ));
        }
    };
    let task_id = app
        .console
        .read(|s| s.task.as_ref().map(|t| t.id.clone()))
        .unwrap_or_default();
    app.ros()?
        .publish_operator(&task_id, command)
        .map_err(|e| ApiError::new(StatusCode::INTERNAL_SERVER_ERROR, e))?;
    Ok(Json(json!({"sent": request.command})))
}

/// Holds the robot at once (`/fhrc/stop`).
async fn stop(State(app): State<Arc<App>>) -> ApiResult {
    app.ros()?
        .publish_stop()
        .map_err(|e| ApiError::new(StatusCode::INTERNAL_SERVER_ERROR, e))?;
    Ok(Json(json!({"stopped": true})))
}

async fn models(State(app): State<Arc<App>>) -> Json<Vec<ModelEntry>> {
    Json(model_entries(&app.library()))
}

/// Expert mode: replaces operation models, checks them and saves them to the expert file.
async fn save_models(State(app): State<Arc<App>>, body: String) -> ApiResult {
    let entries: Vec<ModelEntry> = parse(&body)?;
    let mut library = app.library();
    for entry in &entries {
        let kind: OperationType = entry.kind.parse().map_err(|_| {
            ApiError::new(
                StatusCode::BAD_REQUEST,
                format!("unknown operation {:?}", entry.kind),
            )
        })?;
        library = library.with_model(kind, entry.model).map_err(|e| {
            ApiError::new(
                StatusCode::UNPROCESSABLE_ENTITY,
                format!("{}: {e}", entry.kind),
            )
        })?;
    }
    let path = app.settings.resolved_expert_file();
    let text = format!(
        "# Operation models saved by the task console's expert mode (same format as operations.yaml).\n{}",
        library.to_yaml_string()
    );
    std::fs::write(&path, text).map_err(|e| {
        ApiError::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            format!("could not save {}: {e}", path.display()),
        )
    })?;
    *app.library.lock().unwrap_or_else(|e| e.into_inner()) = library.clone();
    Ok(Json(
        json!({"saved": path.display().to_string(), "models": model_entries(&library)}),
    ))
}

#[cfg(test)]
#[path = "web_tests.rs"]
mod tests;
