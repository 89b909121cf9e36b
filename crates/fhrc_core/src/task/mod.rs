//! Forceful operations and tasks, their conic force model, and the thesis' task patterns
//! (thesis chapter 3, §4.1, §4.4; ARCHITECTURE §3-§4).
//!
//! # Conventions
//! - SI units, wrenches `[fx, fy, fz, tx, ty, tz]`, quaternions `[x, y, z, w]` in YAML.
//! - The object frame is at the object's geometric centre; boards have their thickness along z and
//!   their top surface at `z = +thickness / 2`.
//! - An operation's pose is its tool frame in the object frame, with +z along the operation axis:
//!   the direction in which the tool pushes on the object (thesis Fig. 4.3). Its primitive wrenches
//!   are the forces applied BY the tool ON the object.
//! - Drilling, puncturing and inserting: tool +z = -outward surface normal (into the object); the
//!   generators put tool x along the board's x.
//! - Cutting: tool +z along the path tangent (the cutting direction), tool +y into the board
//!   (-outward normal), tool x = y x z. So `fx` deviates sideways in the board's plane and `fy` pushes
//!   into the board.
//! - Generated operation poses lie on the top surface.
//!
//! Typical use: [`validate_task`] with a [`TaskLimits`] and an [`OperationLibrary`] (from
//! `config/operations.yaml` or [`OperationLibrary::thesis`]), then [`model_task`].

mod conic;
mod convex_hull;
mod error;
mod forceful_task;
mod library;
mod limits;
mod modelled;
mod object;
mod operation;
pub mod patterns;
mod validate;
mod wrench_transform;

pub use conic::{ForceModel, idealized_wrench, primitive_wrenches};
pub use convex_hull::{ConvexHull, MAX_HULL_VERTICES};
pub use error::{TaskError, TaskErrorKind};
pub use forceful_task::ForcefulTask;
pub use library::OperationLibrary;
pub use limits::TaskLimits;
pub use modelled::{ModelledOperation, ModelledTask, model_task};
pub use object::{MAX_FRICTION, ObjectDescription, ObjectShape, PreparedShape};
pub use operation::{
    DEFAULT_PRIMITIVES, ForcefulOperation, MAX_PRIMITIVES, MIN_PRIMITIVES, OperationModel,
    OperationType,
};
pub use patterns::TaskPattern;
pub use validate::validate_task;
pub use wrench_transform::{
    wrench_adjoint_matrix, wrench_to_object_frame, wrenches_to_object_frame,
};
