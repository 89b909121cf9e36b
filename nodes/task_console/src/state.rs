//! What the page shows: one snapshot of the console's state, sent to every page over server-sent
//! events whenever it changes (the latest snapshot only: a slow page skips stale ones).
use std::sync::{Arc, Mutex};

use serde::Serialize;
use tokio::sync::watch;

/// Which of the nodes the console talks to are running (their endpoints are discovered).
#[derive(Debug, Clone, Default, Serialize, PartialEq)]
pub struct Services {
    /// task_intake (`/fhrc/task` has a subscriber).
    pub task_intake: bool,
    /// operation_graph_planner (`/fhrc/plan`).
    pub planner: bool,
    /// regrasp_planner (`/fhrc/plan_regrasp`), needed for in-air motions.
    pub regrasp_planner: bool,
    /// comfort_optimiser (`/fhrc/optimise_comfort`).
    pub comfort_optimiser: bool,
    /// baxter_bridge (`/fhrc/execute_plan`).
    pub bridge: bool,
}

/// The task last confirmed on the page.
#[derive(Debug, Clone, Default, Serialize)]
pub struct TaskState {
    /// Its id.
    pub id: String,
    /// "publishing", "accepted" or "rejected".
    pub status: String,
    /// task_intake's message.
    pub message: String,
    /// The offending field when rejected.
    pub field: String,
    /// The operations as drawn: position on the top surface and tool axis, for the page's board.
    pub operations: Vec<OperationView>,
}

/// One operation as the page draws it.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct OperationView {
    /// Its name.
    pub name: String,
    /// cutting, drilling, puncturing, inserting.
    pub kind: String,
    /// Position on the top surface (object frame x, y), m.
    pub at: [f64; 2],
    /// The tool axis projected on the top surface (cutting direction), unit or zero.
    pub direction: [f64; 2],
}

/// A `/fhrc/plan` request in progress or finished.
#[derive(Debug, Clone, Default, Serialize)]
pub struct PlanningState {
    /// A request is running.
    pub running: bool,
    /// 0..1 from `/fhrc/plan_progress`.
    pub fraction: f32,
    /// The planner's current layer.
    pub layer: String,
    /// The latest progress or the reply's message.
    pub message: String,
    /// Why the last request failed.
    pub error: String,
}

/// The plan the page shows and can execute.
#[derive(Debug, Clone, Default, Serialize)]
pub struct PlanView {
    /// The task it covers.
    pub task_id: String,
    /// Each step's operations and instruction.
    pub steps: Vec<StepView>,
    /// Gripper changes (chapter 5) of the plan.
    pub regrasp_count: u32,
    /// Configuration changes (chapter 6).
    pub configuration_changes: u32,
    /// Planning layers and their times, s.
    pub layers: Vec<(String, f64)>,
    /// Whether every configuration change carries a trajectory (needed to execute).
    pub executable: bool,
    /// The plan drawn on the board (SVG, thesis figures 5.7 and 5.9).
    pub svg: String,
}

/// One step of the plan.
#[derive(Debug, Clone, Default, Serialize)]
pub struct StepView {
    /// Indices into the task's operations.
    pub operations: Vec<u32>,
    /// What the person is told.
    pub instruction: String,
}

/// The execution of the plan on the robot.
#[derive(Debug, Clone, Default, Serialize)]
pub struct ExecutionState {
    /// A goal is running.
    pub running: bool,
    /// The current step, 0-based as the bridge counts them.
    pub step: u32,
    /// Steps in the plan.
    pub total_steps: u32,
    /// The operations to apply now.
    pub operations: Vec<u32>,
    /// "moving", "gripper", "waiting_for_operator".
    pub phase: String,
    /// 0..1.
    pub progress: f32,
    /// The bridge's prompt to the person.
    pub prompt: String,
    /// The result's message once finished.
    pub result: String,
    /// The result was an error.
    pub failed: bool,
}

/// The robot as `/robot/state` reports it.
#[derive(Debug, Clone, Default, Serialize)]
pub struct RobotState {
    /// A state message has arrived.
    pub seen: bool,
    /// Enabled (motors on).
    pub enabled: bool,
    /// The e-stop is pressed.
    pub stopped: bool,
}

/// Everything the page shows.
#[derive(Debug, Clone, Default, Serialize)]
pub struct ConsoleState {
    /// Increases with each change.
    pub revision: u64,
    /// Running nodes.
    pub services: Services,
    /// The confirmed task.
    pub task: Option<TaskState>,
    /// Planning.
    pub planning: PlanningState,
    /// The plan.
    pub plan: Option<PlanView>,
    /// Execution.
    pub execution: ExecutionState,
    /// The robot.
    pub robot: RobotState,
}

/// The shared state and the channel that tells pages about changes.
#[derive(Debug, Clone)]
pub struct Console {
    state: Arc<Mutex<ConsoleState>>,
    snapshots: watch::Sender<Arc<str>>,
}

impl Default for Console {
    fn default() -> Self {
        Self::new()
    }
}

impl Console {
    /// An empty console.
    pub fn new() -> Self {
        let state = ConsoleState::default();
        let (snapshots, _) = watch::channel(snapshot(&state));
        Self {
            state: Arc::new(Mutex::new(state)),
            snapshots,
        }
    }

    /// Changes the state with `change` and tells every page.
    pub fn update<R>(&self, change: impl FnOnce(&mut ConsoleState) -> R) -> R {
        let mut state = self.state.lock().unwrap_or_else(|e| e.into_inner());
        let result = change(&mut state);
        state.revision += 1;
        self.snapshots.send_replace(snapshot(&state));
        result
    }

    /// Like [`Self::update`], but tells the pages only when `change` returns true.
    pub fn update_if(&self, change: impl FnOnce(&mut ConsoleState) -> bool) {
        let mut state = self.state.lock().unwrap_or_else(|e| e.into_inner());
        if change(&mut state) {
            state.revision += 1;
            self.snapshots.send_replace(snapshot(&state));
        }
    }

    /// A copy of the state now.
    pub fn read<R>(&self, view: impl FnOnce(&ConsoleState) -> R) -> R {
        view(&self.state.lock().unwrap_or_else(|e| e.into_inner()))
    }

    /// The snapshots, the current one first.
    pub fn subscribe(&self) -> watch::Receiver<Arc<str>> {
        self.snapshots.subscribe()
    }
}

fn snapshot(state: &ConsoleState) -> Arc<str> {
    serde_json::to_string(state)
        .unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
        .into()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn updates_reach_subscribers_and_count_revisions() {
        let console = Console::new();
        let mut pages = console.subscribe();
        console.update(|s| s.robot.enabled = true);
        assert!(pages.has_changed().unwrap());
        let latest: serde_json::Value = serde_json::from_str(&pages.borrow_and_update()).unwrap();
        assert_eq!(latest["revision"], 1);
        assert_eq!(latest["robot"]["enabled"], true);
        console.update_if(|_| false);
        assert!(!pages.has_changed().unwrap());
    }
}
