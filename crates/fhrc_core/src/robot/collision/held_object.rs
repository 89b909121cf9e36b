//! The object held by the robot: its shape and the links allowed to touch it while it is grasped.

use serde::{Deserialize, Serialize};

use crate::task::ObjectShape;

/// An object attached to the grippers.
///
/// The shape is given in the object frame (origin at the geometric centre, boxes and cylinders
/// with their thickness along z, as in [`ObjectShape`]); its pose in `base` is an argument of every
/// query. Every link in the subtree of each of `touch_links` (e.g. `left_gripper_base`: the
/// gripper base, both fingers and their tips) may touch or penetrate the object: the fingers
/// close on it. Every other link colliding with the object is a collision.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeldObject {
    /// A name for diagnostics, e.g. `board`.
    #[serde(default = "default_name")]
    pub name: String,
    /// The geometry in the object frame.
    pub shape: ObjectShape,
    /// Roots of the link subtrees allowed to touch the object (the grasping grippers).
    pub touch_links: Vec<String>,
}

fn default_name() -> String {
    "object".to_owned()
}

impl HeldObject {
    /// An object grasped by the grippers whose subtrees start at `touch_links`.
    pub fn new(
        name: impl Into<String>,
        shape: ObjectShape,
        touch_links: impl IntoIterator<Item = impl Into<String>>,
    ) -> Self {
        Self {
            name: name.into(),
            shape,
            touch_links: touch_links.into_iter().map(Into::into).collect(),
        }
    }
}
