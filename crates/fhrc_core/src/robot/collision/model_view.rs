//! What collision checking reads from a [`RobotModel`]: its links with their parents and
//! collision primitives, and the ranges random configurations are drawn from.

use super::geometry::Primitive;
use super::robot_shapes::LinkDescription;
use crate::robot::{CollisionShape, RobotModel};

/// Every link of `model` in model order, with its parent link and collision primitives
/// (meshes as `Err("mesh")`).
pub(crate) fn link_descriptions(model: &RobotModel) -> Vec<LinkDescription> {
    let joints = model.joints();
    let describe = |link: &crate::robot::Link| LinkDescription {
        name: link.name.clone(),
        parent: link.parent_joint.map(|j| joints[j].parent_link),
        collisions: link
            .collisions
            .iter()
            .map(|c| (c.origin, primitive(&c.shape)))
            .collect(),
    };
    model.links().iter().map(describe).collect()
}

fn primitive(shape: &CollisionShape) -> Result<Primitive, &'static str> {
    match shape {
        CollisionShape::Box { size } => Ok(Primitive::Box { size: *size }),
        CollisionShape::Cylinder { radius, length } => Ok(Primitive::Cylinder {
            radius: *radius,
            length: *length,
        }),
        CollisionShape::Sphere { radius } => Ok(Primitive::Sphere { radius: *radius }),
        CollisionShape::Mesh { .. } => Err("mesh"),
    }
}

/// The range each configuration value is sampled from (position limits; `[-pi, pi]` for
/// continuous joints), in configuration order.
pub(crate) fn sampling_ranges(model: &RobotModel) -> Vec<(f64, f64)> {
    model.limits().map(|l| l.sampling_range()).collect()
}
