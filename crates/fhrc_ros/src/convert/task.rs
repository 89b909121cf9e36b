//! Forceful tasks: message <-> core, with field-naming errors mapped to TaskStatus codes.
use fhrc_core::task::{
    ForcefulOperation as CoreOperation, ForcefulTask as CoreTask,
    ModelledOperation as CoreModelledOperation, ModelledTask as CoreModelledTask,
    ObjectDescription as CoreObject, ObjectShape, OperationModel as CoreModel, OperationType,
    TaskError, TaskErrorKind, TaskLimits,
};
use fhrc_msgs::msg::{
    ForcefulOperation, ForcefulTask, ModelledOperation, ModelledTask, ObjectDescription,
    OperationModel, TaskStatus,
};
use fhrc_msgs::std_msgs::Header;
use nalgebra::Vector3;

use super::geometry::{
    finite, point_from_msg, point_to_msg, pose_from_msg, pose_to_msg, wrench_to_msg,
};

/// Most vertices a convex object may have.
pub const MAX_VERTICES: usize = 10_000;
/// Longest id, name or description accepted, in bytes.
pub const MAX_TEXT_LEN: usize = 4096;

/// What kind of input error a conversion found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConversionErrorKind {
    /// A NaN or infinite number.
    NonFinite,
    /// An orientation that is not a unit quaternion.
    BadQuaternion,
    /// An unknown enum value.
    UnknownOperationType,
    /// A bad object description.
    BadObject,
    /// A bad operation model.
    BadModel,
    /// A bad id or text field.
    BadId,
    /// An unknown joint, frame or other name.
    UnknownName,
    /// A list of the wrong length.
    WrongSize,
    /// Not the input's fault: the node could not do its part (e.g. persist a task).
    Internal,
    /// An error found by the core's validation.
    Task(TaskErrorKind),
}

/// A message that could not be converted: which field, and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct ConversionError {
    /// The kind of error.
    pub kind: ConversionErrorKind,
    /// The offending field, e.g. `operations[3].model.fz`.
    pub field: String,
    /// A human-readable explanation.
    pub message: String,
}

impl ConversionError {
    /// An error of `kind` at `field`.
    pub fn new(kind: ConversionErrorKind, field: &str, message: String) -> Self {
        Self {
            kind,
            field: field.to_string(),
            message,
        }
    }

    /// The TaskStatus error code of this error.
    pub fn status_code(&self) -> u16 {
        use ConversionErrorKind as K;
        match self.kind {
            K::NonFinite | K::Task(TaskErrorKind::NonFinite) => TaskStatus::ERROR_NON_FINITE,
            K::BadQuaternion => TaskStatus::ERROR_BAD_QUATERNION,
            K::UnknownOperationType | K::Task(TaskErrorKind::UnknownOperationType) => {
                TaskStatus::ERROR_UNKNOWN_OPERATION_TYPE
            }
            K::BadObject | K::Task(TaskErrorKind::BadObject) => TaskStatus::ERROR_BAD_OBJECT,
            K::BadModel | K::Task(TaskErrorKind::BadModel | TaskErrorKind::MissingModel) => {
                TaskStatus::ERROR_BAD_MODEL
            }
            K::BadId => TaskStatus::ERROR_BAD_ID,
            K::UnknownName | K::WrongSize | K::Internal => TaskStatus::ERROR_INTERNAL,
            K::Task(TaskErrorKind::NoOperations) => TaskStatus::ERROR_NO_OPERATIONS,
            K::Task(TaskErrorKind::TooManyOperations) => TaskStatus::ERROR_TOO_MANY_OPERATIONS,
            K::Task(TaskErrorKind::OffSurface) => TaskStatus::ERROR_OFF_SURFACE,
            K::Task(TaskErrorKind::BadPattern | TaskErrorKind::Parse) => TaskStatus::ERROR_INTERNAL,
        }
    }
}

impl From<TaskError> for ConversionError {
    fn from(error: TaskError) -> Self {
        Self {
            kind: ConversionErrorKind::Task(error.kind()),
            field: error.field().to_string(),
            message: error.to_string(),
        }
    }
}

/// Converts a task message, checking sizes before the per-operation work so a huge message is
/// rejected cheaply. The core's own validation (surface, models) is separate:
/// [`fhrc_core::task::validate_task`].
pub fn task_from_msg(msg: &ForcefulTask, limits: &TaskLimits) -> Result<CoreTask, ConversionError> {
    check_text(&msg.id, "id")?;
    check_text(&msg.description, "description")?;
    if msg.operations.len() > limits.max_operations {
        return Err(TaskError::TooManyOperations {
            field: "operations".into(),
            count: msg.operations.len(),
            max: limits.max_operations,
        }
        .into());
    }
    let object = object_from_msg(&msg.object)?;
    let operations = msg
        .operations
        .iter()
        .enumerate()
        .map(|(i, op)| operation_from_msg(op, &format!("operations[{i}]")))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(CoreTask {
        id: msg.id.clone(),
        description: msg.description.clone(),
        object,
        operations,
    })
}

fn check_text(text: &str, field: &str) -> Result<(), ConversionError> {
    if text.len() > MAX_TEXT_LEN {
        return Err(ConversionError::new(
            ConversionErrorKind::BadId,
            field,
            format!(
                "{field} is {} bytes long, more than {MAX_TEXT_LEN}",
                text.len()
            ),
        ));
    }
    Ok(())
}

/// Converts an object description.
pub fn object_from_msg(msg: &ObjectDescription) -> Result<CoreObject, ConversionError> {
    check_text(&msg.name, "object.name")?;
    Ok(CoreObject {
        name: msg.name.clone(),
        shape: shape_from_msg(msg)?,
        mass: finite(msg.mass, "object.mass")?,
        centre_of_mass: point_from_msg(&msg.centre_of_mass, "object.centre_of_mass")?,
        friction: finite(msg.friction, "object.friction")?,
    })
}

fn shape_from_msg(msg: &ObjectDescription) -> Result<ObjectShape, ConversionError> {
    let dims = dimensions(msg)?;
    match (msg.shape, dims.as_slice()) {
        (ObjectDescription::SHAPE_BOX, &[x, y, z]) => Ok(ObjectShape::Box {
            size: Vector3::new(x, y, z),
        }),
        (ObjectDescription::SHAPE_CYLINDER, &[radius, height]) => {
            Ok(ObjectShape::Cylinder { radius, height })
        }
        (ObjectDescription::SHAPE_CONVEX, _) => convex_from_msg(msg),
        (ObjectDescription::SHAPE_BOX, _) => Err(bad_dimensions(
            "3 values [size_x, size_y, size_z]",
            dims.len(),
        )),
        (ObjectDescription::SHAPE_CYLINDER, _) => {
            Err(bad_dimensions("2 values [radius, height]", dims.len()))
        }
        (other, _) => Err(ConversionError::new(
            ConversionErrorKind::BadObject,
            "object.shape",
            format!(
                "object.shape {other} is not SHAPE_BOX (0), SHAPE_CYLINDER (1) or SHAPE_CONVEX (2)"
            ),
        )),
    }
}

fn dimensions(msg: &ObjectDescription) -> Result<Vec<f64>, ConversionError> {
    if msg.dimensions.len() > 3 {
        return Err(bad_dimensions("at most 3 values", msg.dimensions.len()));
    }
    msg.dimensions
        .iter()
        .enumerate()
        .map(|(i, &d)| finite(d, &format!("object.dimensions[{i}]")))
        .collect()
}

fn bad_dimensions(expected: &str, got: usize) -> ConversionError {
    ConversionError::new(
        ConversionErrorKind::BadObject,
        "object.dimensions",
        format!("object.dimensions needs {expected} for this shape, got {got}"),
    )
}

fn convex_from_msg(msg: &ObjectDescription) -> Result<ObjectShape, ConversionError> {
    if msg.vertices.len() > MAX_VERTICES {
        return Err(ConversionError::new(
            ConversionErrorKind::BadObject,
            "object.vertices",
            format!(
                "object.vertices has {} points, more than {MAX_VERTICES}",
                msg.vertices.len()
            ),
        ));
    }
    let vertices = msg
        .vertices
        .iter()
        .enumerate()
        .map(|(i, v)| point_from_msg(v, &format!("object.vertices[{i}]")))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(ObjectShape::Convex { vertices })
}

/// Converts one operation; `field` is its path, e.g. `operations[3]`.
pub fn operation_from_msg(
    msg: &ForcefulOperation,
    field: &str,
) -> Result<CoreOperation, ConversionError> {
    check_text(&msg.name, &format!("{field}.name"))?;
    let kind = OperationType::from_code(msg.r#type).ok_or_else(|| {
        ConversionError::new(
            ConversionErrorKind::UnknownOperationType,
            &format!("{field}.type"),
            format!(
                "{field}.type {} is not a known operation type (0 cutting .. 4 custom)",
                msg.r#type
            ),
        )
    })?;
    let pose = pose_from_msg(&msg.pose, &format!("{field}.pose"))?;
    let model = if msg.use_default_model {
        None
    } else {
        Some(model_from_msg(&msg.model, &format!("{field}.model"))?)
    };
    Ok(CoreOperation {
        kind,
        name: msg.name.clone(),
        pose,
        model,
    })
}

/// Converts a modelled operation; its primitive wrenches are taken from the message when it has
/// them (checked finite), else expanded from its model (thesis 4.1.2).
pub fn modelled_operation_from_msg(
    msg: &ModelledOperation,
    field: &str,
) -> Result<CoreModelledOperation, ConversionError> {
    let operation = operation_from_msg(&msg.operation, &format!("{field}.operation"))?;
    let model = operation.model.ok_or_else(|| {
        ConversionError::new(
            ConversionErrorKind::BadModel,
            &format!("{field}.operation.model"),
            format!("{field}.operation needs its model (use_default_model false) in a modelled operation"),
        )
    })?;
    model
        .validate()
        .map_err(|e| ConversionError::from(e.within(&format!("{field}.operation.model"))))?;
    let primitives_tool =
        wrenches_from_msgs(&msg.primitives_tool, &format!("{field}.primitives_tool"))?;
    let primitives_object = wrenches_from_msgs(
        &msg.primitives_object,
        &format!("{field}.primitives_object"),
    )?;
    let expanded = fhrc_core::task::primitive_wrenches(&model);
    let primitives_tool = if primitives_tool.is_empty() {
        expanded
    } else {
        primitives_tool
    };
    let primitives_object = if primitives_object.is_empty() {
        fhrc_core::task::wrenches_to_object_frame(&operation.pose, &primitives_tool)
    } else {
        primitives_object
    };
    Ok(CoreModelledOperation {
        index: msg.index as usize,
        operation,
        model,
        primitives_tool,
        primitives_object,
    })
}

fn wrenches_from_msgs(
    msgs: &[fhrc_msgs::geometry_msgs::Wrench],
    field: &str,
) -> Result<Vec<nalgebra::Vector6<f64>>, ConversionError> {
    msgs.iter()
        .enumerate()
        .map(|(i, w)| {
            let wrench = super::geometry::wrench_from_msg(w);
            match wrench.iter().find(|v| !v.is_finite()) {
                Some(v) => Err(ConversionError::new(
                    ConversionErrorKind::NonFinite,
                    &format!("{field}[{i}]"),
                    format!("{field}[{i}] has {v}, not a finite number"),
                )),
                None => Ok(wrench),
            }
        })
        .collect()
}

/// Converts an operation model (numbers checked finite; ranges are the core's to check).
pub fn model_from_msg(msg: &OperationModel, field: &str) -> Result<CoreModel, ConversionError> {
    Ok(CoreModel {
        fz: finite(msg.fz, &format!("{field}.fz"))?,
        fx: finite(msg.fx, &format!("{field}.fx"))?,
        fy: finite(msg.fy, &format!("{field}.fy"))?,
        tz: finite(msg.tz, &format!("{field}.tz"))?,
        n_primitives: msg.n_primitives as usize,
    })
}

/// An operation model message.
pub fn model_to_msg(model: &CoreModel) -> OperationModel {
    OperationModel {
        fz: model.fz,
        fx: model.fx,
        fy: model.fy,
        tz: model.tz,
        n_primitives: model.n_primitives as u32,
    }
}

/// An operation message.
pub fn operation_to_msg(op: &CoreOperation) -> ForcefulOperation {
    ForcefulOperation {
        r#type: op.kind.code(),
        name: op.name.clone(),
        pose: pose_to_msg(&op.pose),
        use_default_model: op.model.is_none(),
        model: op.model.as_ref().map(model_to_msg).unwrap_or_default(),
    }
}

/// An object description message.
pub fn object_to_msg(object: &CoreObject) -> ObjectDescription {
    let (shape, dimensions, vertices) = match &object.shape {
        ObjectShape::Box { size } => (
            ObjectDescription::SHAPE_BOX,
            vec![size.x, size.y, size.z],
            vec![],
        ),
        ObjectShape::Cylinder { radius, height } => (
            ObjectDescription::SHAPE_CYLINDER,
            vec![*radius, *height],
            vec![],
        ),
        ObjectShape::Convex { vertices } => (
            ObjectDescription::SHAPE_CONVEX,
            vec![],
            vertices.iter().map(point_to_msg).collect(),
        ),
    };
    ObjectDescription {
        name: object.name.clone(),
        shape,
        dimensions,
        vertices,
        mass: object.mass,
        centre_of_mass: point_to_msg(&object.centre_of_mass),
        friction: object.friction,
    }
}

/// A task message (e.g. from a pattern generator), stamped with `header`.
pub fn task_to_msg(task: &CoreTask, header: Header) -> ForcefulTask {
    ForcefulTask {
        header,
        id: task.id.clone(),
        description: task.description.clone(),
        object: object_to_msg(&task.object),
        operations: task.operations.iter().map(operation_to_msg).collect(),
    }
}

/// A modelled-operation message: the operation with its model filled in and its primitives.
pub fn modelled_operation_to_msg(op: &CoreModelledOperation) -> ModelledOperation {
    let mut operation = operation_to_msg(&op.operation);
    operation.use_default_model = false;
    operation.model = model_to_msg(&op.model);
    ModelledOperation {
        index: op.index as u32,
        operation,
        primitives_tool: op.primitives_tool.iter().map(wrench_to_msg).collect(),
        primitives_object: op.primitives_object.iter().map(wrench_to_msg).collect(),
    }
}

/// A modelled-task message.
pub fn modelled_task_to_msg(task: &CoreModelledTask, header: Header) -> ModelledTask {
    ModelledTask {
        header,
        id: task.task.id.clone(),
        description: task.task.description.clone(),
        object: object_to_msg(&task.task.object),
        operations: task
            .operations
            .iter()
            .map(modelled_operation_to_msg)
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fhrc_core::task::TaskPattern;
    use fhrc_msgs::geometry_msgs::Quaternion;

    fn circular_cut_msg() -> ForcefulTask {
        task_to_msg(
            &TaskPattern::from_name("circular_cut")
                .unwrap()
                .generate(0)
                .unwrap(),
            Header::default(),
        )
    }

    #[test]
    fn task_round_trips_through_the_message() {
        let core = TaskPattern::from_name("drilling_grid")
            .unwrap()
            .generate(0)
            .unwrap();
        let back = task_from_msg(
            &task_to_msg(&core, Header::default()),
            &TaskLimits::default(),
        )
        .unwrap();
        assert_eq!(back.operations.len(), core.operations.len());
        for (a, b) in back.operations.iter().zip(&core.operations) {
            assert!((a.pose.translation.vector - b.pose.translation.vector).norm() < 1e-12);
            assert!(a.pose.rotation.angle_to(&b.pose.rotation) < 1e-9);
            assert_eq!(a.kind, b.kind);
        }
    }

    #[test]
    fn non_unit_quaternion_is_rejected_naming_the_orientation() {
        let mut msg = circular_cut_msg();
        msg.operations[2].pose.orientation = Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 2.0,
        };
        let error = task_from_msg(&msg, &TaskLimits::default()).unwrap_err();
        assert_eq!(error.field, "operations[2].pose.orientation");
        assert_eq!(error.status_code(), TaskStatus::ERROR_BAD_QUATERNION);
    }

    #[test]
    fn box_needs_three_dimensions() {
        let mut msg = circular_cut_msg();
        msg.object.dimensions = vec![0.6, 0.4];
        let error = task_from_msg(&msg, &TaskLimits::default()).unwrap_err();
        assert_eq!(
            (error.field.as_str(), error.status_code()),
            ("object.dimensions", TaskStatus::ERROR_BAD_OBJECT)
        );
    }

    #[test]
    fn unknown_shape_is_rejected() {
        let mut msg = circular_cut_msg();
        msg.object.shape = 9;
        assert_eq!(
            task_from_msg(&msg, &TaskLimits::default())
                .unwrap_err()
                .field,
            "object.shape"
        );
    }

    #[test]
    fn huge_operation_count_is_rejected_before_conversion() {
        let mut msg = circular_cut_msg();
        msg.operations = vec![msg.operations[0].clone(); 5000];
        let error = task_from_msg(&msg, &TaskLimits::default()).unwrap_err();
        assert_eq!(error.status_code(), TaskStatus::ERROR_TOO_MANY_OPERATIONS);
    }

    #[test]
    fn infinite_mass_names_the_field() {
        let mut msg = circular_cut_msg();
        msg.object.mass = f64::INFINITY;
        let error = task_from_msg(&msg, &TaskLimits::default()).unwrap_err();
        assert_eq!(
            (error.field.as_str(), error.status_code()),
            ("object.mass", TaskStatus::ERROR_NON_FINITE)
        );
    }
}
