//! Boolean collision queries: bounding-box pre-filter, then parry's exact narrow phase.
//!
//! Order of the pair categories (cheapest rejections and likeliest collisions first):
//! robot–environment (behind the union box of the environment), robot–object, self-collision,
//! object–environment. `is_collision_free` stops at the first collision.

use std::collections::BTreeSet;
use std::ops::ControlFlow;

use nalgebra::Isometry3;
use parry3d_f64::bounding_volume::BoundingVolume;
use parry3d_f64::math::Pose;
use parry3d_f64::query;
use parry3d_f64::shape::Shape;

use super::checker::{CollisionChecker, Scene};
use super::error::CollisionError;
use super::report::{Body, CollidingPair};

/// A pair found in collision, by indices.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Hit {
    /// Robot shape and environment box.
    Environment { shape: u32, body: u32 },
    /// Robot shape and the held object.
    Object { shape: u32 },
    /// Two robot shapes.
    SelfCollision { a: u32, b: u32 },
    /// The held object and an environment box.
    ObjectEnvironment { body: u32 },
}

/// Whether two placed convex shapes intersect (touching counts). A pair parry cannot handle
/// (none among boxes, cylinders, spheres and convex hulls) counts as a collision.
#[inline]
pub(crate) fn shapes_intersect(s1: &dyn Shape, p1: &Pose, s2: &dyn Shape, p2: &Pose) -> bool {
    query::intersection_test(p1, s1, p2, s2).map_or(true, |r| r.intersecting)
}

/// Whether two placed shapes penetrate deeper than `tolerance`.
fn shapes_penetrate(s1: &dyn Shape, p1: &Pose, s2: &dyn Shape, p2: &Pose, tolerance: f64) -> bool {
    match query::contact(p1, s1, p2, s2, 0.0) {
        Ok(Some(contact)) => contact.dist < -tolerance,
        Ok(None) => false,
        Err(_) => true,
    }
}

impl CollisionChecker {
    /// Whether configuration `q` (with the held object at `object_pose` in `base`, if given) is
    /// free of collisions: robot–environment, robot–object (the grasping grippers excepted),
    /// self-collision (the allowed pairs excepted) and object–environment beyond the contact
    /// tolerance. Stops at the first collision.
    ///
    /// Errors: the joint vector (count, NaN) from forward kinematics; a non-finite
    /// `object_pose`; an `object_pose` without a held object.
    ///
    /// # Complexity
    /// Forward kinematics, O(shapes) placements, O(shapes x boxes + self pairs) box overlap tests,
    /// and one exact test per overlapping pair.
    pub fn is_collision_free(
        &self,
        q: &[f64],
        object_pose: Option<&Isometry3<f64>>,
    ) -> Result<bool, CollisionError> {
        let link_poses = self.model.link_poses(q)?;
        self.is_collision_free_at(&link_poses, object_pose)
    }

    /// [`is_collision_free`](Self::is_collision_free) for link poses already computed (one per
    /// link, in model order, in `base`).
    pub fn is_collision_free_at(
        &self,
        link_poses: &[Isometry3<f64>],
        object_pose: Option<&Isometry3<f64>>,
    ) -> Result<bool, CollisionError> {
        let scene = self.scene(link_poses, object_pose)?;
        let found = self.visit_collisions(&scene, |_| ControlFlow::Break(()));
        Ok(found.is_continue())
    }

    /// Every pair of bodies in collision at `q`, each link pair once, sorted; empty when the
    /// configuration is collision-free. For diagnostics: it does not stop at the first one.
    pub fn colliding_pairs(
        &self,
        q: &[f64],
        object_pose: Option<&Isometry3<f64>>,
    ) -> Result<Vec<CollidingPair>, CollisionError> {
        let link_poses = self.model.link_poses(q)?;
        self.colliding_pairs_at(&link_poses, object_pose)
    }

    /// [`colliding_pairs`](Self::colliding_pairs) for link poses already computed.
    pub fn colliding_pairs_at(
        &self,
        link_poses: &[Isometry3<f64>],
        object_pose: Option<&Isometry3<f64>>,
    ) -> Result<Vec<CollidingPair>, CollisionError> {
        let scene = self.scene(link_poses, object_pose)?;
        let mut pairs = BTreeSet::new();
        let _ = self.visit_collisions(&scene, |hit| {
            pairs.insert(self.named(hit));
            ControlFlow::Continue(())
        });
        Ok(pairs.into_iter().collect())
    }

    /// Calls `on_hit` for every colliding pair until it breaks. Returns `Break` if it did.
    pub(crate) fn visit_collisions(
        &self,
        scene: &Scene,
        mut on_hit: impl FnMut(Hit) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        self.environment_hits(scene, &mut on_hit)?;
        self.object_hits(scene, &mut on_hit)?;
        self.self_hits(scene, &mut on_hit)?;
        self.visit_object_environment(scene, &mut on_hit)
    }

    fn environment_hits(
        &self,
        scene: &Scene,
        on_hit: &mut impl FnMut(Hit) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        let Some(union) = &self.environment_aabb else {
            return ControlFlow::Continue(());
        };
        for (shape, placed) in scene.robot.iter().enumerate() {
            if !union.intersects(&placed.aabb) {
                continue;
            }
            let robot_shape = &*self.robot.shapes()[shape].body.shape;
            for (body, env) in self.environment.iter().enumerate() {
                if placed.aabb.intersects(&env.placed.aabb)
                    && shapes_intersect(
                        robot_shape,
                        &placed.pose,
                        &*env.body.shape,
                        &env.placed.pose,
                    )
                {
                    on_hit(Hit::Environment {
                        shape: shape as u32,
                        body: body as u32,
                    })?;
                }
            }
        }
        ControlFlow::Continue(())
    }

    fn object_hits(
        &self,
        scene: &Scene,
        on_hit: &mut impl FnMut(Hit) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        let (Some(object), Some(placed_object)) = (&self.object, &scene.object) else {
            return ControlFlow::Continue(());
        };
        let object_shape = &*object.body.shape;
        for &shape in &object.checked_shapes {
            let placed = &scene.robot[shape as usize];
            if placed.aabb.intersects(&placed_object.aabb)
                && shapes_intersect(
                    &*self.robot.shapes()[shape as usize].body.shape,
                    &placed.pose,
                    object_shape,
                    &placed_object.pose,
                )
            {
                on_hit(Hit::Object { shape })?;
            }
        }
        ControlFlow::Continue(())
    }

    fn self_hits(
        &self,
        scene: &Scene,
        on_hit: &mut impl FnMut(Hit) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        let shapes = self.robot.shapes();
        for &(a, b) in &self.self_pairs {
            let (pa, pb) = (&scene.robot[a as usize], &scene.robot[b as usize]);
            if pa.aabb.intersects(&pb.aabb)
                && shapes_intersect(
                    &*shapes[a as usize].body.shape,
                    &pa.pose,
                    &*shapes[b as usize].body.shape,
                    &pb.pose,
                )
            {
                on_hit(Hit::SelfCollision { a, b })?;
            }
        }
        ControlFlow::Continue(())
    }

    pub(crate) fn visit_object_environment(
        &self,
        scene: &Scene,
        on_hit: &mut impl FnMut(Hit) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        let (Some(object), Some(placed_object)) = (&self.object, &scene.object) else {
            return ControlFlow::Continue(());
        };
        if !self.settings.object_environment {
            return ControlFlow::Continue(());
        }
        let tolerance = self.settings.contact_tolerance;
        for (body, env) in self.environment.iter().enumerate() {
            if placed_object.aabb.intersects(&env.placed.aabb)
                && shapes_penetrate(
                    &*object.body.shape,
                    &placed_object.pose,
                    &*env.body.shape,
                    &env.placed.pose,
                    tolerance,
                )
            {
                on_hit(Hit::ObjectEnvironment { body: body as u32 })?;
            }
        }
        ControlFlow::Continue(())
    }

    /// The names of the bodies of a hit.
    pub(crate) fn named(&self, hit: Hit) -> CollidingPair {
        let (a, b) = match hit {
            Hit::Environment { shape, body } => {
                (self.link_body(shape), self.environment_body(body))
            }
            Hit::Object { shape } => (self.link_body(shape), self.object_body()),
            Hit::SelfCollision { a, b } => (self.link_body(a), self.link_body(b)),
            Hit::ObjectEnvironment { body } => (self.object_body(), self.environment_body(body)),
        };
        CollidingPair { a, b }
    }

    pub(crate) fn link_body(&self, shape: u32) -> Body {
        let link = self.robot.shapes()[shape as usize].link;
        Body::Link(self.robot.link_names()[link].clone())
    }

    pub(crate) fn environment_body(&self, body: u32) -> Body {
        Body::Environment(self.environment[body as usize].name.clone())
    }

    pub(crate) fn object_body(&self) -> Body {
        let name = self.object.as_ref().map_or("object", |o| o.name.as_str());
        Body::Object(name.to_owned())
    }
}
