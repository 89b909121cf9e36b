//! Acceptance check of a forceful task before planning (thesis §3.1 definitions, §4.1 models).

use nalgebra::{Isometry3, Point3};

use super::error::{TaskError, require_finite_components};
use super::forceful_task::ForcefulTask;
use super::library::OperationLibrary;
use super::limits::TaskLimits;
use super::object::PreparedShape;
use super::operation::{ForcefulOperation, OperationModel, OperationType};

/// Checks that `task` can be modelled and planned: at least one and at most `limits.max_operations`
/// operations, a valid object ([`ObjectDescription::validate`](super::ObjectDescription::validate)),
/// every number finite, every operation pose's origin on the object's surface within
/// `limits.surface_tolerance`, a model for every operation (inline, or from `library`; custom
/// operations need an inline one), every model valid and within `limits.max_force`.
///
/// Errors name the field, e.g. `operations[3].model.fz`. Quaternions need not be exactly unit
/// (they are renormalised by [`model_task`](super::model_task)) but must have a non-zero norm.
///
/// # Complexity
/// O(m) for boxes and cylinders, O(m h) for a convex object with h hull facets (plus building the
/// hull once).
pub fn validate_task(
    task: &ForcefulTask,
    library: &OperationLibrary,
    limits: &TaskLimits,
) -> Result<(), TaskError> {
    check_operation_count(task.operations.len(), limits)?;
    let shape = task
        .object
        .prepare_shape(limits)
        .map_err(|e| e.within("object"))?;
    for (index, operation) in task.operations.iter().enumerate() {
        check_operation(operation, library, limits, &shape)
            .map_err(|e| e.within(&format!("operations[{index}]")))?;
    }
    Ok(())
}

fn check_operation_count(count: usize, limits: &TaskLimits) -> Result<(), TaskError> {
    let field = "operations".to_owned();
    if count == 0 {
        return Err(TaskError::NoOperations { field });
    }
    if count > limits.max_operations {
        return Err(TaskError::TooManyOperations {
            field,
            count,
            max: limits.max_operations,
        });
    }
    Ok(())
}

fn check_operation(
    operation: &ForcefulOperation,
    library: &OperationLibrary,
    limits: &TaskLimits,
    shape: &PreparedShape,
) -> Result<(), TaskError> {
    check_pose(&operation.pose).map_err(|e| e.within("pose"))?;
    let model = resolve_model(operation, library)?;
    model
        .validate_force_limit(limits.max_force)
        .map_err(|e| e.within("model"))?;
    check_on_surface(&operation.pose, shape, limits.surface_tolerance)
}

/// Checks that the pose's translation and quaternion are finite and the quaternion can be normalised.
/// Field paths are relative (`translation.x`, `rotation.w`).
pub(crate) fn check_pose(pose: &Isometry3<f64>) -> Result<(), TaskError> {
    let translation = pose.translation.vector.iter().copied();
    require_finite_components("translation", ["x", "y", "z"], translation)?;
    let q = pose.rotation.quaternion();
    require_finite_components("rotation", ["x", "y", "z", "w"], q.coords.iter().copied())?;
    let norm = q.norm();
    if norm > 1e-9 {
        Ok(())
    } else {
        Err(TaskError::NonFinite {
            field: "rotation".to_owned(),
            value: norm,
        })
    }
}

/// The operation's model: its inline model (validated) or the library model of its kind.
/// Field paths are relative to the operation (`model.fz`, `model`).
pub(crate) fn resolve_model(
    operation: &ForcefulOperation,
    library: &OperationLibrary,
) -> Result<OperationModel, TaskError> {
    match (&operation.model, operation.kind) {
        (Some(model), _) => model
            .validate()
            .map(|()| *model)
            .map_err(|e| e.within("model")),
        (None, OperationType::Custom) => Err(missing_model(operation.kind)),
        (None, kind) => library
            .model(kind)
            .copied()
            .ok_or_else(|| missing_model(kind)),
    }
}

fn missing_model(kind: OperationType) -> TaskError {
    TaskError::MissingModel {
        field: "model".to_owned(),
        kind,
    }
}

fn check_on_surface(
    pose: &Isometry3<f64>,
    shape: &PreparedShape,
    tolerance: f64,
) -> Result<(), TaskError> {
    let origin = Point3::from(pose.translation.vector);
    let distance = shape.surface_distance(&origin);
    if distance <= tolerance {
        Ok(())
    } else {
        Err(TaskError::OffSurface {
            field: "pose.translation".to_owned(),
            distance,
            tolerance,
        })
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::{Quaternion, Translation3, UnitQuaternion, Vector3};

    use super::*;
    use crate::task::{ObjectDescription, ObjectShape, TaskErrorKind};

    fn on_top(x: f64, y: f64) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(x, y, 0.01),
            UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0),
        )
    }

    fn task(operations: Vec<ForcefulOperation>) -> ForcefulTask {
        let object = ObjectDescription {
            name: "board".into(),
            shape: ObjectShape::Box {
                size: Vector3::new(0.6, 0.4, 0.02),
            },
            mass: 0.5,
            centre_of_mass: Point3::origin(),
            friction: 0.5,
        };
        ForcefulTask {
            id: "t".into(),
            description: String::new(),
            object,
            operations,
        }
    }

    fn drill(x: f64, y: f64) -> ForcefulOperation {
        ForcefulOperation::new(OperationType::Drilling, "drill", on_top(x, y))
    }

    fn check(task: &ForcefulTask) -> Result<(), TaskError> {
        validate_task(task, &OperationLibrary::thesis(), &TaskLimits::default())
    }

    fn error_of(task: &ForcefulTask) -> (TaskErrorKind, String) {
        let error = check(task).unwrap_err();
        (error.kind(), error.field().to_owned())
    }

    #[test]
    fn valid_task_passes() {
        assert_eq!(check(&task(vec![drill(0.0, 0.0), drill(0.1, 0.1)])), Ok(()));
    }

    #[test]
    fn empty_task_has_no_operations() {
        assert_eq!(
            error_of(&task(vec![])),
            (TaskErrorKind::NoOperations, "operations".into())
        );
    }

    #[test]
    fn too_many_operations_are_rejected() {
        let limits = TaskLimits {
            max_operations: 1,
            ..TaskLimits::default()
        };
        let error = validate_task(
            &task(vec![drill(0.0, 0.0), drill(0.1, 0.0)]),
            &OperationLibrary::thesis(),
            &limits,
        );
        assert_eq!(error.unwrap_err().kind(), TaskErrorKind::TooManyOperations);
    }

    #[test]
    fn pose_above_surface_is_off_surface() {
        let mut op = drill(0.0, 0.0);
        op.pose.translation.z = 0.02;
        assert_eq!(
            error_of(&task(vec![drill(0.0, 0.0), op])),
            (
                TaskErrorKind::OffSurface,
                "operations[1].pose.translation".into()
            )
        );
    }

    #[test]
    fn pose_within_tolerance_passes() {
        let mut op = drill(0.0, 0.0);
        op.pose.translation.z = 0.014;
        assert_eq!(check(&task(vec![op])), Ok(()));
    }

    #[test]
    fn nan_translation_is_named() {
        let mut op = drill(0.0, 0.0);
        op.pose.translation.y = f64::NAN;
        assert_eq!(
            error_of(&task(vec![op])),
            (
                TaskErrorKind::NonFinite,
                "operations[0].pose.translation.y".into()
            )
        );
    }

    #[test]
    fn zero_quaternion_is_non_finite() {
        let mut op = drill(0.0, 0.0);
        op.pose.rotation = UnitQuaternion::new_unchecked(Quaternion::new(0.0, 0.0, 0.0, 0.0));
        assert_eq!(
            error_of(&task(vec![op])),
            (
                TaskErrorKind::NonFinite,
                "operations[0].pose.rotation".into()
            )
        );
    }

    #[test]
    fn custom_without_model_is_missing_model() {
        let op = ForcefulOperation::new(OperationType::Custom, "push", on_top(0.0, 0.0));
        assert_eq!(
            error_of(&task(vec![op])),
            (TaskErrorKind::MissingModel, "operations[0].model".into())
        );
    }

    #[test]
    fn custom_with_model_passes() {
        let op = ForcefulOperation {
            model: Some(OperationModel::new(5.0, 1.0, 1.0)),
            ..ForcefulOperation::new(OperationType::Custom, "push", on_top(0.0, 0.0))
        };
        assert_eq!(check(&task(vec![op])), Ok(()));
    }

    #[test]
    fn bad_inline_model_is_named() {
        let op = ForcefulOperation {
            model: Some(OperationModel::new(-5.0, 1.0, 1.0)),
            ..drill(0.0, 0.0)
        };
        assert_eq!(
            error_of(&task(vec![
                drill(0.0, 0.0),
                drill(0.0, 0.0),
                drill(0.0, 0.0),
                op
            ])),
            (TaskErrorKind::BadModel, "operations[3].model.fz".into())
        );
    }

    #[test]
    fn force_above_limit_is_bad_model() {
        let op = ForcefulOperation {
            model: Some(OperationModel::new(5000.0, 1.0, 1.0)),
            ..drill(0.0, 0.0)
        };
        assert_eq!(
            error_of(&task(vec![op])),
            (TaskErrorKind::BadModel, "operations[0].model.fz".into())
        );
    }

    #[test]
    fn bad_object_is_named_under_object() {
        let mut t = task(vec![drill(0.0, 0.0)]);
        t.object.mass = -1.0;
        assert_eq!(
            error_of(&t),
            (TaskErrorKind::BadObject, "object.mass".into())
        );
    }

    #[test]
    fn library_without_the_kind_is_missing_model() {
        let library =
            OperationLibrary::from_yaml_str("models:\n  cutting: {fz: 45, fx: 4, fy: 6}\n")
                .unwrap();
        let error = validate_task(
            &task(vec![drill(0.0, 0.0)]),
            &library,
            &TaskLimits::default(),
        )
        .unwrap_err();
        assert_eq!(error.kind(), TaskErrorKind::MissingModel);
    }

    #[test]
    fn task_yaml_round_trips() {
        let original = task(vec![drill(0.1, -0.05)]);
        let yaml = serde_norway::to_string(&original).unwrap();
        let parsed: ForcefulTask = serde_norway::from_str(&yaml).unwrap();
        assert_eq!(parsed, original);
    }
}
