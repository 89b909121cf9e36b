//! Expansion of a task into primitive wrenches per operation (thesis §4.1.2, used by the stability
//! checks of §4.2 and ARCHITECTURE §4).

use nalgebra::{Isometry3, Vector6};
use serde::{Deserialize, Serialize};

use super::conic::primitive_wrenches;
use super::error::TaskError;
use super::forceful_task::ForcefulTask;
use super::library::OperationLibrary;
use super::operation::{ForcefulOperation, OperationModel, OperationType};
use super::validate::{check_pose, resolve_model};
use super::wrench_transform::wrenches_to_object_frame;

/// One operation with its model resolved and its primitive forces (thesis §4.1.2, Fig. 4.3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelledOperation {
    /// Position of the operation in the task (0-based).
    pub index: usize,
    /// The operation, with `model` filled in and its quaternion renormalised.
    pub operation: ForcefulOperation,
    /// The resolved operation model.
    pub model: OperationModel,
    /// The `nF` pyramid edges in the tool frame ([`primitive_wrenches`]).
    pub primitives_tool: Vec<Vector6<f64>>,
    /// The same wrenches moved to the object-frame origin, in the object frame
    /// ([`wrench_to_object_frame`](super::wrench_to_object_frame)).
    pub primitives_object: Vec<Vector6<f64>>,
}

/// A forceful task with every operation modelled (thesis §4.1.2): what the stability check and the
/// planners consume.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelledTask {
    /// The task as given.
    pub task: ForcefulTask,
    /// Its operations, modelled, in task order.
    pub operations: Vec<ModelledOperation>,
}

impl ModelledTask {
    /// Total number of primitive wrenches over all operations (worst-case stability checks per
    /// configuration, thesis §4.4.2).
    pub fn primitive_count(&self) -> usize {
        self.operations
            .iter()
            .map(|op| op.primitives_tool.len())
            .sum()
    }
}

/// Models every operation of `task` with the conic model (thesis §4.1.2): resolves the model (inline,
/// or `library`'s for the operation's kind), validates it, renormalises the pose's quaternion, and
/// computes the pyramid edges in the tool and object frames.
///
/// Checks poses for finite numbers and models for validity; call [`validate_task`](super::validate_task)
/// first for the full acceptance check (counts, object, surface, force limits).
///
/// # Complexity
/// O(sum of nF). The pyramid of each library model is computed once per kind and an inline model's
/// is reused by following operations with the same model.
pub fn model_task(
    task: &ForcefulTask,
    library: &OperationLibrary,
) -> Result<ModelledTask, TaskError> {
    let mut pyramids = PyramidCache::default();
    let operations = task
        .operations
        .iter()
        .enumerate()
        .map(|(index, operation)| {
            model_operation(index, operation, library, &mut pyramids)
                .map_err(|e| e.within(&format!("operations[{index}]")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(ModelledTask {
        task: task.clone(),
        operations,
    })
}

fn model_operation(
    index: usize,
    operation: &ForcefulOperation,
    library: &OperationLibrary,
    pyramids: &mut PyramidCache,
) -> Result<ModelledOperation, TaskError> {
    check_pose(&operation.pose).map_err(|e| e.within("pose"))?;
    let model = resolve_model(operation, library)?;
    let pose = renormalised(&operation.pose);
    let primitives_tool = pyramids.edges(operation, &model).to_vec();
    let primitives_object = wrenches_to_object_frame(&pose, &primitives_tool);
    let operation = ForcefulOperation {
        pose,
        model: Some(model),
        ..operation.clone()
    };
    Ok(ModelledOperation {
        index,
        operation,
        model,
        primitives_tool,
        primitives_object,
    })
}

fn renormalised(pose: &Isometry3<f64>) -> Isometry3<f64> {
    let mut pose = *pose;
    pose.rotation.renormalize();
    pose
}

/// Pyramids already computed: one per library kind, plus the last inline model's.
#[derive(Debug, Default)]
struct PyramidCache {
    library: [Option<Vec<Vector6<f64>>>; 5],
    inline: Option<(OperationModel, Vec<Vector6<f64>>)>,
}

impl PyramidCache {
    fn edges(&mut self, operation: &ForcefulOperation, model: &OperationModel) -> &[Vector6<f64>] {
        match operation.model {
            None => self.library_edges(operation.kind, model),
            Some(_) => self.inline_edges(model),
        }
    }

    fn library_edges(&mut self, kind: OperationType, model: &OperationModel) -> &[Vector6<f64>] {
        self.library[usize::from(kind.code())].get_or_insert_with(|| primitive_wrenches(model))
    }

    fn inline_edges(&mut self, model: &OperationModel) -> &[Vector6<f64>] {
        if self
            .inline
            .as_ref()
            .is_none_or(|(cached, _)| cached != model)
        {
            self.inline = Some((*model, primitive_wrenches(model)));
        }
        self.inline.as_ref().map_or(&[], |(_, edges)| edges)
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::{Point3, Quaternion, Translation3, UnitQuaternion, Vector3};

    use super::*;
    use crate::task::{ObjectDescription, ObjectShape, TaskErrorKind, wrench_to_object_frame};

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

    fn op(kind: OperationType, x: f64) -> ForcefulOperation {
        let pose = Isometry3::from_parts(
            Translation3::new(x, 0.0, 0.01),
            UnitQuaternion::from_euler_angles(3.0, 0.2, 0.1),
        );
        ForcefulOperation::new(kind, "op", pose)
    }

    #[test]
    fn library_models_are_filled_in() {
        let modelled = model_task(
            &task(vec![op(OperationType::Cutting, 0.0)]),
            &OperationLibrary::thesis(),
        )
        .unwrap();
        let first = &modelled.operations[0];
        assert_eq!(first.model, OperationModel::new(45.0, 4.0, 6.0));
        assert_eq!(first.operation.model, Some(first.model));
        assert_eq!(modelled.primitive_count(), 4);
    }

    #[test]
    fn object_primitives_are_the_transformed_tool_primitives() {
        let kinds = [
            OperationType::Drilling,
            OperationType::Cutting,
            OperationType::Drilling,
        ];
        let ops = kinds
            .iter()
            .enumerate()
            .map(|(i, k)| op(*k, 0.1 * i as f64))
            .collect();
        let modelled = model_task(&task(ops), &OperationLibrary::thesis()).unwrap();
        for m in &modelled.operations {
            assert_eq!(m.primitives_tool, primitive_wrenches(&m.model));
            for (t, o) in m.primitives_tool.iter().zip(&m.primitives_object) {
                assert!((wrench_to_object_frame(&m.operation.pose, t) - o).norm() < 1e-12);
            }
        }
    }

    #[test]
    fn changing_inline_models_are_not_confused() {
        let mut a = op(OperationType::Custom, 0.0);
        a.model = Some(OperationModel::new(5.0, 1.0, 1.0));
        let mut b = op(OperationType::Custom, 0.1);
        b.model = Some(OperationModel {
            n_primitives: 6,
            ..OperationModel::new(7.0, 2.0, 1.0)
        });
        let modelled =
            model_task(&task(vec![a.clone(), b, a]), &OperationLibrary::thesis()).unwrap();
        let counts: Vec<usize> = modelled
            .operations
            .iter()
            .map(|m| m.primitives_tool.len())
            .collect();
        assert_eq!(counts, [4, 6, 4]);
        assert_eq!(modelled.operations[2].primitives_tool[0][2], 5.0);
    }

    #[test]
    fn quaternions_are_renormalised() {
        let mut o = op(OperationType::Drilling, 0.0);
        o.pose.rotation = UnitQuaternion::new_unchecked(Quaternion::new(2.0, 0.0, 0.0, 0.0));
        let modelled = model_task(&task(vec![o]), &OperationLibrary::thesis()).unwrap();
        assert!(
            (modelled.operations[0]
                .operation
                .pose
                .rotation
                .quaternion()
                .norm()
                - 1.0)
                .abs()
                < 1e-12
        );
    }

    #[test]
    fn custom_without_model_fails_with_field() {
        let error = model_task(
            &task(vec![op(OperationType::Custom, 0.0)]),
            &OperationLibrary::thesis(),
        )
        .unwrap_err();
        assert_eq!(
            (error.kind(), error.field()),
            (TaskErrorKind::MissingModel, "operations[0].model")
        );
    }
}
