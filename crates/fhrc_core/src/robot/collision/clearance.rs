//! Distance queries for clearance: the closest pair of each category and its signed distance.
//!
//! Each category's pairs get a lower bound (the gap between their bounding boxes); the pair with
//! the smallest bound is measured exactly first, then only the pairs whose bound is below that
//! distance are sorted and measured, in order, until the bound exceeds the best distance found.
//! So usually only a few exact queries run.

use nalgebra::Isometry3;
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::Pose;
use parry3d_f64::query;
use parry3d_f64::shape::Shape;

use super::checker::{CollisionChecker, Scene};
use super::collision_query::Hit;
use super::error::CollisionError;
use super::report::{Clearance, PairDistance};
use super::robot_shapes::Placed;

/// Signed distance between two placed convex shapes: the separation when apart, minus the
/// penetration depth when overlapping.
pub(crate) fn signed_distance(s1: &dyn Shape, p1: &Pose, s2: &dyn Shape, p2: &Pose) -> f64 {
    let separation = query::distance(p1, s1, p2, s2).map_or(0.0, |d| d.distance);
    if separation > 0.0 {
        return separation;
    }
    match query::contact(p1, s1, p2, s2, 0.0) {
        Ok(Some(contact)) => contact.dist.min(0.0),
        _ => 0.0,
    }
}

/// Euclidean gap between two boxes: a lower bound of the distance of anything inside them.
fn aabb_gap(a: &Aabb, b: &Aabb) -> f64 {
    let below = a.mins - b.maxs;
    let above = b.mins - a.maxs;
    below
        .max(above)
        .max(parry3d_f64::math::Vector::ZERO)
        .length()
}

/// A candidate pair: its lower bound and the two placed shapes.
struct Candidate<'a> {
    bound: f64,
    hit: Hit,
    s1: &'a dyn Shape,
    p1: &'a Placed,
    s2: &'a dyn Shape,
    p2: &'a Placed,
}

impl<'a> Candidate<'a> {
    fn new(hit: Hit, s1: &'a dyn Shape, p1: &'a Placed, s2: &'a dyn Shape, p2: &'a Placed) -> Self {
        let bound = aabb_gap(&p1.aabb, &p2.aabb);
        Self {
            bound,
            hit,
            s1,
            p1,
            s2,
            p2,
        }
    }
}

impl Candidate<'_> {
    fn distance(&self) -> f64 {
        signed_distance(self.s1, &self.p1.pose, self.s2, &self.p2.pose)
    }
}

/// The closest candidate and its signed distance, visiting candidates by increasing bound.
fn closest(mut candidates: Vec<Candidate<'_>>) -> Option<(Hit, f64)> {
    let first = candidates
        .iter()
        .min_by(|x, y| x.bound.total_cmp(&y.bound))?;
    let mut best = (first.hit, first.distance());
    candidates.retain(|c| c.bound < best.1);
    candidates.sort_unstable_by(|x, y| x.bound.total_cmp(&y.bound));
    for c in &candidates {
        if c.bound >= best.1 {
            break;
        }
        let d = c.distance();
        if d < best.1 {
            best = (c.hit, d);
        }
    }
    Some(best)
}

impl CollisionChecker {
    /// The clearance of configuration `q` with the held object at `object_pose`: for each
    /// category (robot–environment, robot–object, self, object–environment) the closest pair
    /// over the pairs that [`is_collision_free`](Self::is_collision_free) checks, with its
    /// signed distance (negative: penetration depth).
    ///
    /// Errors as for `is_collision_free`.
    ///
    /// # Complexity
    /// O(P log P) for the P checked pairs' bounds, plus the exact distances of the pairs whose
    /// bound is below the best distance (typically a few per category).
    pub fn clearance(
        &self,
        q: &[f64],
        object_pose: Option<&Isometry3<f64>>,
    ) -> Result<Clearance, CollisionError> {
        let link_poses = self.model.link_poses(q)?;
        self.clearance_at(&link_poses, object_pose)
    }

    /// [`clearance`](Self::clearance) for link poses already computed.
    pub fn clearance_at(
        &self,
        link_poses: &[Isometry3<f64>],
        object_pose: Option<&Isometry3<f64>>,
    ) -> Result<Clearance, CollisionError> {
        let scene = self.scene(link_poses, object_pose)?;
        let report = |found: Option<(Hit, f64)>| {
            found.map(|(hit, distance)| {
                let pair = self.named(hit);
                PairDistance {
                    a: pair.a,
                    b: pair.b,
                    distance,
                }
            })
        };
        Ok(Clearance {
            robot_environment: report(closest(self.environment_candidates(&scene))),
            robot_object: report(closest(self.object_candidates(&scene))),
            self_collision: report(closest(self.self_candidates(&scene))),
            object_environment: report(closest(self.object_environment_candidates(&scene))),
        })
    }

    fn environment_candidates<'a>(&'a self, scene: &'a Scene) -> Vec<Candidate<'a>> {
        let shapes = self.robot.shapes();
        let pairs = scene.robot.iter().enumerate().flat_map(|(shape, placed)| {
            self.environment.iter().enumerate().map(move |(body, env)| {
                let hit = Hit::Environment {
                    shape: shape as u32,
                    body: body as u32,
                };
                let s1 = &*shapes[shape].body.shape;
                Candidate::new(hit, s1, placed, &*env.body.shape, &env.placed)
            })
        });
        pairs.collect()
    }

    fn object_candidates<'a>(&'a self, scene: &'a Scene) -> Vec<Candidate<'a>> {
        let (Some(object), Some(placed_object)) = (&self.object, &scene.object) else {
            return Vec::new();
        };
        let shapes = self.robot.shapes();
        let pairs = object.checked_shapes.iter().map(|&shape| {
            let (s1, p1) = (
                &*shapes[shape as usize].body.shape,
                &scene.robot[shape as usize],
            );
            Candidate::new(
                Hit::Object { shape },
                s1,
                p1,
                &*object.body.shape,
                placed_object,
            )
        });
        pairs.collect()
    }

    fn self_candidates<'a>(&'a self, scene: &'a Scene) -> Vec<Candidate<'a>> {
        let shapes = self.robot.shapes();
        let pairs = self.self_pairs.iter().map(|&(a, b)| {
            let (sa, sb) = (
                &*shapes[a as usize].body.shape,
                &*shapes[b as usize].body.shape,
            );
            let (pa, pb) = (&scene.robot[a as usize], &scene.robot[b as usize]);
            Candidate::new(Hit::SelfCollision { a, b }, sa, pa, sb, pb)
        });
        pairs.collect()
    }

    fn object_environment_candidates<'a>(&'a self, scene: &'a Scene) -> Vec<Candidate<'a>> {
        let (Some(object), Some(placed_object)) = (&self.object, &scene.object) else {
            return Vec::new();
        };
        let pairs = self.environment.iter().enumerate().map(|(body, env)| {
            let hit = Hit::ObjectEnvironment { body: body as u32 };
            let s1 = &*object.body.shape;
            Candidate::new(hit, s1, placed_object, &*env.body.shape, &env.placed)
        });
        pairs.collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry3d_f64::math::Vector;
    use parry3d_f64::shape::{Ball, Cuboid};

    #[test]
    fn signed_distance_is_negative_when_overlapping() {
        let ball = Ball::new(0.5);
        let cube = Cuboid::new(Vector::splat(0.5));
        let apart = signed_distance(
            &ball,
            &Pose::IDENTITY,
            &cube,
            &Pose::translation(2.0, 0.0, 0.0),
        );
        let overlapping = signed_distance(
            &ball,
            &Pose::IDENTITY,
            &cube,
            &Pose::translation(0.9, 0.0, 0.0),
        );
        assert!((apart - 1.0).abs() < 1e-9);
        assert!((overlapping + 0.1).abs() < 1e-9);
    }

    #[test]
    fn aabb_gap_is_zero_for_overlap_and_euclidean_apart() {
        let a = Aabb::new(Vector::ZERO, Vector::ONE);
        let b = Aabb::new(Vector::new(2.0, 2.0, 0.5), Vector::new(3.0, 3.0, 1.0));
        assert!((aabb_gap(&a, &b) - 2f64.sqrt()).abs() < 1e-12);
        assert_eq!(aabb_gap(&a, &a), 0.0);
    }
}
