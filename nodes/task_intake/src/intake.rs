//! What task_intake does with each message: convert and validate it, expand the conic model,
//! assign an id, keep it; and answer GetTask. No ROS entities here, so it is tested directly.
use fhrc_core::task::{OperationLibrary, TaskLimits, model_task, validate_task};
use fhrc_msgs::msg::{ForcefulTask, ModelledTask, TaskStatus};
use fhrc_msgs::srv::{GetTaskRequest, GetTaskResponse};
use fhrc_msgs::std_msgs::Header;
use fhrc_ros::convert::{
    ConversionError, ConversionErrorKind, modelled_task_to_msg, task_from_msg,
};

use crate::store::TaskStore;

/// Longest id accepted.
pub const MAX_ID_LEN: usize = 64;

/// The outcome of one incoming task: the status to publish and, when accepted, the modelled task.
#[derive(Debug)]
pub struct Intake {
    /// The status for `/fhrc/task_status`.
    pub status: TaskStatus,
    /// The modelled task for `/fhrc/tasks`, when accepted.
    pub accepted: Option<ModelledTask>,
}

/// The intake state: the operation library, the limits and the task store.
#[derive(Debug)]
pub struct TaskIntake {
    library: OperationLibrary,
    limits: TaskLimits,
    store: TaskStore,
}

impl TaskIntake {
    /// Intake with these models, limits and store.
    pub fn new(library: OperationLibrary, limits: TaskLimits, store: TaskStore) -> Self {
        Self {
            library,
            limits,
            store,
        }
    }

    /// The tasks held, oldest first.
    pub fn tasks(&self) -> impl Iterator<Item = &ModelledTask> {
        self.store.tasks()
    }

    /// Validates, models and stores one task.
    pub fn receive(&mut self, msg: &ForcefulTask) -> Intake {
        let id = if msg.id.is_empty() {
            format!("task-{}", self.store.next_sequence())
        } else {
            msg.id.clone()
        };
        match self.accept(msg, &id) {
            Ok(modelled) => Intake {
                status: accepted_status(&id, modelled.operations.len()),
                accepted: Some(modelled),
            },
            Err(error) => Intake {
                status: rejected_status(&id, &error),
                accepted: None,
            },
        }
    }

    fn accept(&mut self, msg: &ForcefulTask, id: &str) -> Result<ModelledTask, ConversionError> {
        self.check_id(id)?;
        let mut task = task_from_msg(msg, &self.limits)?;
        task.id = id.to_string();
        validate_task(&task, &self.library, &self.limits)?;
        let modelled = model_task(&task, &self.library)?;
        let header = Header {
            stamp: fhrc_msgs::builtin_interfaces::Time::now(),
            frame_id: msg.header.frame_id.clone(),
        };
        let modelled = modelled_task_to_msg(&modelled, header);
        self.store.insert(modelled.clone()).map_err(|e| {
            ConversionError::new(
                ConversionErrorKind::Internal,
                "",
                format!("could not persist the task: {e}"),
            )
        })?;
        Ok(modelled)
    }

    fn check_id(&self, id: &str) -> Result<(), ConversionError> {
        let valid_chars = id
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
        if id.len() > MAX_ID_LEN || !valid_chars || id.starts_with('.') {
            return Err(bad_id(format!(
                "id {id:?} must be 1-{MAX_ID_LEN} characters of A-Z a-z 0-9 - _ . (not starting with .)"
            )));
        }
        if self.store.contains(id) {
            return Err(bad_id(format!(
                "id {id:?} is already taken by an accepted task"
            )));
        }
        Ok(())
    }

    /// Answers `/fhrc/get_task`.
    pub fn get(&self, request: &GetTaskRequest) -> GetTaskResponse {
        let task_ids = self.store.tasks().map(|t| t.id.clone()).collect();
        if request.task_id.is_empty() {
            return GetTaskResponse {
                message: "listed the task ids".into(),
                task_ids,
                ..Default::default()
            };
        }
        match self.store.get(&request.task_id) {
            Some(task) => GetTaskResponse {
                message: format!("task {}", task.id),
                found: true,
                task: task.clone(),
                task_ids,
                ..Default::default()
            },
            None => GetTaskResponse {
                error_code: GetTaskResponse::ERROR_NOT_FOUND,
                message: format!("no task with id {:?}", request.task_id),
                task_ids,
                ..Default::default()
            },
        }
    }
}

fn bad_id(message: String) -> ConversionError {
    ConversionError::new(ConversionErrorKind::BadId, "id", message)
}

fn accepted_status(id: &str, operations: usize) -> TaskStatus {
    TaskStatus {
        header: Header::now(""),
        task_id: id.to_string(),
        state: TaskStatus::STATE_ACCEPTED,
        error_code: TaskStatus::ERROR_NONE,
        field: String::new(),
        message: format!("accepted {id}: {operations} operations modelled"),
    }
}

fn rejected_status(id: &str, error: &ConversionError) -> TaskStatus {
    TaskStatus {
        header: Header::now(""),
        task_id: id.to_string(),
        state: TaskStatus::STATE_REJECTED,
        error_code: error.status_code(),
        field: error.field.clone(),
        message: format!("rejected {id}: {}", error.message),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fhrc_core::task::TaskPattern;
    use fhrc_ros::convert::task_to_msg;

    fn intake() -> (TaskIntake, tempfile::TempDir) {
        let dir = tempfile::tempdir().unwrap();
        let (store, _) = TaskStore::open(dir.path(), 10).unwrap();
        (
            TaskIntake::new(OperationLibrary::thesis(), TaskLimits::default(), store),
            dir,
        )
    }

    fn circular_cut() -> ForcefulTask {
        let pattern = TaskPattern::from_name("circular_cut").unwrap();
        task_to_msg(&pattern.generate(0).unwrap(), Header::default())
    }

    #[test]
    fn task_without_id_is_accepted_under_a_generated_id() {
        let (mut intake, _dir) = intake();
        let mut task = circular_cut();
        task.id.clear();
        let outcome = intake.receive(&task);
        assert_eq!(
            outcome.status.state,
            TaskStatus::STATE_ACCEPTED,
            "{:?}",
            outcome.status
        );
        assert_eq!(outcome.status.task_id, "task-1");
        let modelled = outcome.accepted.unwrap();
        assert_eq!(modelled.operations.len(), 20);
        assert!(
            modelled
                .operations
                .iter()
                .all(|op| op.primitives_object.len() == 4 && !op.operation.use_default_model)
        );
    }

    #[test]
    fn taken_id_is_rejected_and_the_first_task_is_kept() {
        let (mut intake, _dir) = intake();
        let mut task = circular_cut();
        task.id = "same".into();
        assert_eq!(
            intake.receive(&task).status.state,
            TaskStatus::STATE_ACCEPTED
        );
        task.description = "second".into();
        let status = intake.receive(&task).status;
        assert_eq!(
            (status.state, status.error_code, status.field.as_str()),
            (TaskStatus::STATE_REJECTED, TaskStatus::ERROR_BAD_ID, "id")
        );
        assert_ne!(
            intake
                .get(&GetTaskRequest {
                    task_id: "same".into()
                })
                .task
                .description,
            "second"
        );
    }

    #[test]
    fn id_with_a_path_separator_is_rejected() {
        let (mut intake, _dir) = intake();
        let mut task = circular_cut();
        task.id = "../escape".into();
        assert_eq!(
            intake.receive(&task).status.error_code,
            TaskStatus::ERROR_BAD_ID
        );
    }

    #[test]
    fn get_task_lists_ids_and_reports_unknown_ones() {
        let (mut intake, _dir) = intake();
        let mut task = circular_cut();
        task.id = "one".into();
        intake.receive(&task);
        let listing = intake.get(&GetTaskRequest::default());
        assert_eq!(listing.task_ids, ["one"]);
        let missing = intake.get(&GetTaskRequest {
            task_id: "two".into(),
        });
        assert_eq!(missing.error_code, GetTaskResponse::ERROR_NOT_FOUND);
        assert!(!missing.found);
    }
}
