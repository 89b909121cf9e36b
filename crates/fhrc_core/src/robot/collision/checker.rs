//! The collision checker: the robot's shapes, the self-collision pairs left after the allowed
//! list, the environment and the held object, assembled once and queried many times.

use nalgebra::Isometry3;
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::math::Pose;
use serde::{Deserialize, Serialize};

use super::allowed::AllowedCollisions;
use super::environment::Environment;
use super::error::CollisionError;
use super::geometry::{ParryShape, Primitive, check_isometry, to_pose};
use super::held_object::HeldObject;
use super::model_view;
use super::robot_shapes::{Placed, RobotShapes};
use crate::robot::RobotModel;

/// Settings of the checker (all optional in YAML; unknown keys are errors).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CollisionSettings {
    /// Check the held object against the environment (an object resting on the table is in
    /// contact, not in collision: see `contact_tolerance`).
    pub object_environment: bool,
    /// Penetration of the held object into the environment still taken as contact, m (>= 0).
    pub contact_tolerance: f64,
}

impl Default for CollisionSettings {
    /// Object–environment checked, 2 mm of penetration accepted as contact.
    fn default() -> Self {
        Self {
            object_environment: true,
            contact_tolerance: 0.002,
        }
    }
}

/// An environment box placed in `base`.
#[derive(Debug, Clone)]
pub(crate) struct EnvironmentBody {
    pub name: String,
    pub body: ParryShape,
    pub placed: Placed,
}

/// The held object and the robot shapes checked against it.
#[derive(Debug, Clone)]
pub(crate) struct AttachedObject {
    pub name: String,
    pub body: ParryShape,
    /// Robot shape indices that may not touch the object (all but the grasping subtrees).
    pub checked_shapes: Vec<u32>,
}

/// Collision checking of one robot in one static environment, optionally holding an object.
///
/// Build it once ([`CollisionChecker::new`], then [`with_object`](Self::with_object)); each query
/// runs forward kinematics, places every shape, and tests robot–environment, robot–object,
/// self and object–environment pairs, skipping the pairs whose bounding boxes do not overlap.
#[derive(Debug, Clone)]
pub struct CollisionChecker {
    pub(crate) model: RobotModel,
    pub(crate) robot: RobotShapes,
    /// Robot shape index pairs checked for self-collision (not allowed, different links).
    pub(crate) self_pairs: Vec<(u32, u32)>,
    pub(crate) environment: Vec<EnvironmentBody>,
    /// Union of the environment's boxes, `None` when it is empty.
    pub(crate) environment_aabb: Option<Aabb>,
    pub(crate) object: Option<AttachedObject>,
    pub(crate) settings: CollisionSettings,
}

impl CollisionChecker {
    /// A checker for `model` in `environment`, not checking the self-collision pairs of `allowed`.
    ///
    /// Errors: a mesh collision element, a bad shape, an unknown link in `allowed`, a bad
    /// environment. O(shapes² + boxes).
    pub fn new(
        model: &RobotModel,
        allowed: &AllowedCollisions,
        environment: &Environment,
    ) -> Result<Self, CollisionError> {
        let robot = RobotShapes::from_links(&model_view::link_descriptions(model))?;
        let matrix = allowed.matrix(robot.link_names())?;
        let self_pairs = checked_self_pairs(&robot, |a, b| matrix.is_allowed(a, b));
        let environment = place_environment(environment)?;
        let environment_aabb = union_aabb(environment.iter().map(|e| e.placed.aabb));
        Ok(Self {
            model: model.clone(),
            robot,
            self_pairs,
            environment,
            environment_aabb,
            object: None,
            settings: CollisionSettings::default(),
        })
    }

    /// The same checker holding `object`; its pose is an argument of each query.
    /// Errors: a bad shape, an unknown link in `object.touch_links`.
    pub fn with_object(mut self, object: &HeldObject) -> Result<Self, CollisionError> {
        let primitive = Primitive::from_object_shape(&object.shape);
        let body = primitive.to_parry("object.shape", &Isometry3::identity())?;
        let roots = touch_roots(&self.robot, &object.touch_links)?;
        let checked_shapes = (0..self.robot.shape_count())
            .filter(|&s| {
                let link = self.robot.shapes()[s].link;
                !roots
                    .iter()
                    .any(|&root| self.robot.is_in_subtree(link, root))
            })
            .map(|s| s as u32)
            .collect();
        self.object = Some(AttachedObject {
            name: object.name.clone(),
            body,
            checked_shapes,
        });
        Ok(self)
    }

    /// The same checker without a held object.
    pub fn without_object(mut self) -> Self {
        self.object = None;
        self
    }

    /// The same checker with other settings. Errors: a negative or NaN `contact_tolerance`.
    pub fn with_settings(mut self, settings: CollisionSettings) -> Result<Self, CollisionError> {
        let tolerance = settings.contact_tolerance;
        if !(tolerance.is_finite() && tolerance >= 0.0) {
            return Err(CollisionError::BadSetting {
                field: "contact_tolerance".into(),
                value: tolerance,
                requirement: "finite and >= 0",
            });
        }
        self.settings = settings;
        Ok(self)
    }

    /// The robot model the checker runs forward kinematics on.
    pub fn model(&self) -> &RobotModel {
        &self.model
    }

    /// The robot's collision shapes.
    pub fn robot_shapes(&self) -> &RobotShapes {
        &self.robot
    }

    /// Number of robot shape pairs checked for self-collision.
    pub fn self_pair_count(&self) -> usize {
        self.self_pairs.len()
    }

    /// The settings in force.
    pub fn settings(&self) -> &CollisionSettings {
        &self.settings
    }

    /// The placed robot shapes (from `link_poses`) and the placed object (from `object_pose`).
    pub(crate) fn scene(
        &self,
        link_poses: &[Isometry3<f64>],
        object_pose: Option<&Isometry3<f64>>,
    ) -> Result<Scene, CollisionError> {
        let mut robot = Vec::with_capacity(self.robot.shape_count());
        self.robot.place_into(link_poses, &mut robot)?;
        let object = match (object_pose, &self.object) {
            (None, _) => None,
            (Some(_), None) => return Err(CollisionError::NoHeldObject),
            (Some(pose), Some(object)) => {
                check_isometry("object_pose", pose)?;
                Some(Placed::new(&to_pose(pose), &object.body))
            }
        };
        Ok(Scene { robot, object })
    }
}

/// Every shape placed in `base` for one query.
#[derive(Debug, Clone)]
pub(crate) struct Scene {
    /// Robot shapes, indexed like [`RobotShapes::shapes`].
    pub robot: Vec<Placed>,
    /// The held object, when a pose was given.
    pub object: Option<Placed>,
}

/// Shape pairs on different links whose link pair is not allowed, ordered by first shape.
fn checked_self_pairs(
    robot: &RobotShapes,
    allowed: impl Fn(usize, usize) -> bool,
) -> Vec<(u32, u32)> {
    let shapes = robot.shapes();
    let mut pairs = Vec::new();
    for (a, shape_a) in shapes.iter().enumerate() {
        for (b, shape_b) in shapes.iter().enumerate().skip(a + 1) {
            if shape_a.link != shape_b.link && !allowed(shape_a.link, shape_b.link) {
                pairs.push((a as u32, b as u32));
            }
        }
    }
    pairs
}

fn place_environment(environment: &Environment) -> Result<Vec<EnvironmentBody>, CollisionError> {
    environment.validate()?;
    let boxes = environment.placed_boxes()?.into_iter();
    let placed = boxes.map(|(name, body)| {
        let placed = Placed::new(&Pose::IDENTITY, &body);
        EnvironmentBody { name, body, placed }
    });
    Ok(placed.collect())
}

fn union_aabb(mut boxes: impl Iterator<Item = Aabb>) -> Option<Aabb> {
    let first = boxes.next()?;
    Some(boxes.fold(first, |acc, b| acc.merged(&b)))
}

fn touch_roots(robot: &RobotShapes, names: &[String]) -> Result<Vec<usize>, CollisionError> {
    let find = |(index, name): (usize, &String)| {
        robot
            .link_index(name)
            .ok_or_else(|| CollisionError::UnknownLink {
                field: format!("object.touch_links[{index}]"),
                link: name.clone(),
            })
    };
    names.iter().enumerate().map(find).collect()
}
