//! The naive check, kept as the baseline of the benchmark and as a cross-check of the
//! bounding-box pre-filter: the same pairs, each through parry's exact test, no broad phase.

use nalgebra::Isometry3;

use super::checker::{CollisionChecker, Scene};
use super::collision_query::shapes_intersect;
use super::error::CollisionError;
use super::robot_shapes::Placed;

impl CollisionChecker {
    /// [`is_collision_free`](Self::is_collision_free) without the bounding-box pre-filter: every
    /// checked pair goes through parry's exact intersection test (object–environment through its
    /// penetration test as usual). Same verdicts, slower; a baseline.
    pub fn is_collision_free_naive(
        &self,
        q: &[f64],
        object_pose: Option<&Isometry3<f64>>,
    ) -> Result<bool, CollisionError> {
        let scene = self.scene(&self.model.link_poses(q)?, object_pose)?;
        let free = self.naive_robot_free(&scene) && self.naive_self_free(&scene);
        Ok(free && self.object_environment_free(&scene))
    }

    fn naive_robot_free(&self, scene: &Scene) -> bool {
        let shapes = self.robot.shapes();
        let hits_environment = |(s, p): (usize, &Placed)| {
            let shape = &*shapes[s].body.shape;
            let mut env = self.environment.iter();
            env.any(|e| shapes_intersect(shape, &p.pose, &*e.body.shape, &e.placed.pose))
        };
        if scene.robot.iter().enumerate().any(hits_environment) {
            return false;
        }
        let (Some(object), Some(placed_object)) = (&self.object, &scene.object) else {
            return true;
        };
        !object.checked_shapes.iter().any(|&s| {
            let (shape, placed) = (&*shapes[s as usize].body.shape, &scene.robot[s as usize]);
            shapes_intersect(
                shape,
                &placed.pose,
                &*object.body.shape,
                &placed_object.pose,
            )
        })
    }

    fn naive_self_free(&self, scene: &Scene) -> bool {
        let shapes = self.robot.shapes();
        !self.self_pairs.iter().any(|&(a, b)| {
            let (pa, pb) = (&scene.robot[a as usize], &scene.robot[b as usize]);
            let (sa, sb) = (
                &*shapes[a as usize].body.shape,
                &*shapes[b as usize].body.shape,
            );
            shapes_intersect(sa, &pa.pose, sb, &pb.pose)
        })
    }

    fn object_environment_free(&self, scene: &Scene) -> bool {
        let mut free = true;
        let _ = self.visit_object_environment(scene, &mut |_| {
            free = false;
            std::ops::ControlFlow::Break(())
        });
        free
    }
}
