//! The allowed-collision list by sampling, as MoveIt's setup assistant makes an SRDF:
//! adjacent links are disabled; every other pair of links with geometry is tested in `samples`
//! random configurations (uniform within the joint position limits); pairs in collision in more
//! than `always_fraction` of them are disabled as `always`, pairs in collision in none of them as
//! `never`, and of the rest, those in collision in one of the default configurations (poses the
//! real robot takes without any self-contact, so the contact is an over-approximation by the
//! primitives) as `default`. Every other pair is checked.
//!
//! `never` is a sampling estimate: a pair whose collision region covers less than about
//! `1 / samples` of the configuration space may be missed, and is then never checked. With the
//! default 100 000 samples (MoveIt's default is 10 000) that region would have to be smaller than
//! 0.001 % of the joint-limit box.

use rand::{Rng, RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::adjacent_links::adjacent_link_pairs;
use super::allowed::{
    AllowedCollisions, AllowedPair, AllowedReason, NamedConfiguration, SamplingSettings,
};
use super::collision_query::shapes_intersect;
use super::error::CollisionError;
use super::model_view::{link_descriptions, sampling_ranges};
use super::robot_shapes::{Placed, RobotShapes};
use crate::robot::RobotModel;
use parry3d_f64::bounding_volume::BoundingVolume;

/// How often a pair of links collided in the samples.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PairCount {
    /// One link (`a < b` by name).
    pub a: String,
    /// The other link.
    pub b: String,
    /// Number of samples in which they collided.
    pub collisions: usize,
}

/// The outcome of sampling self-collisions.
#[derive(Debug, Clone, PartialEq)]
pub struct CollisionStatistics {
    /// How the samples were drawn.
    pub settings: SamplingSettings,
    /// The default configurations.
    pub default_configurations: Vec<NamedConfiguration>,
    /// Adjacent link pairs (`a < b` by name), never sampled.
    pub adjacent: Vec<(String, String)>,
    /// Non-adjacent pairs in collision in a default configuration (`a < b` by name).
    pub default: Vec<(String, String)>,
    /// Every non-adjacent pair of links with geometry, with its collision count.
    pub counts: Vec<PairCount>,
}

impl CollisionStatistics {
    /// Fraction of the samples in which `pair` collided.
    pub fn fraction(&self, pair: &PairCount) -> f64 {
        pair.collisions as f64 / self.settings.samples as f64
    }

    /// The allowed-collision list for robot `robot`: adjacent, default, always and never pairs,
    /// sorted by reason then names.
    pub fn allowed(&self, robot: &str) -> AllowedCollisions {
        let named = |reason: AllowedReason| {
            move |(a, b): &(String, String)| AllowedPair {
                a: a.clone(),
                b: b.clone(),
                reason,
            }
        };
        let adjacent = self.adjacent.iter().map(named(AllowedReason::Adjacent));
        let sampled = self.counts.iter().filter_map(|c| {
            let reason = self.classify(c)?;
            Some(AllowedPair {
                a: c.a.clone(),
                b: c.b.clone(),
                reason,
            })
        });
        let mut pairs: Vec<AllowedPair> = adjacent.chain(sampled).collect();
        pairs.sort_by(|x, y| (x.reason, &x.a, &x.b).cmp(&(y.reason, &y.a, &y.b)));
        AllowedCollisions {
            robot: robot.to_owned(),
            sampling: self.settings,
            default_configurations: self.default_configurations.clone(),
            pairs,
        }
    }

    fn classify(&self, count: &PairCount) -> Option<AllowedReason> {
        if count.collisions == 0 {
            Some(AllowedReason::Never)
        } else if self.fraction(count) > self.settings.always_fraction {
            Some(AllowedReason::Always)
        } else if self.default.contains(&(count.a.clone(), count.b.clone())) {
            Some(AllowedReason::Default)
        } else {
            None
        }
    }
}

/// Samples self-collisions of `model` as `settings` says (seeded ChaCha8, reproducible), and
/// finds the pairs in collision in one of `defaults`.
///
/// Errors: a mesh collision element, bad settings (no samples, a fraction outside (0, 1]), an
/// unknown joint in a default configuration.
///
/// # Complexity
/// O(samples x (forward kinematics + L²)) for the L links with geometry; about 2 s in release
/// for Baxter (39 links with geometry) and 100 000 samples.
pub fn sample_collision_statistics(
    model: &RobotModel,
    settings: &SamplingSettings,
    defaults: &[NamedConfiguration],
) -> Result<CollisionStatistics, CollisionError> {
    check_settings(settings)?;
    let robot = RobotShapes::from_links(&link_descriptions(model))?;
    let adjacent = adjacent_link_pairs(&robot);
    let candidates = candidate_pairs(&robot, &adjacent);
    let default = default_pairs(model, &robot, &candidates, defaults)?;
    let mut counts = vec![0usize; candidates.len()];
    let mut rng = ChaCha8Rng::seed_from_u64(settings.seed);
    let ranges = sampling_ranges(model);
    let mut q = vec![0.0; ranges.len()];
    let mut placed = Vec::with_capacity(robot.shape_count());
    for _ in 0..settings.samples {
        random_configuration(&mut rng, &ranges, &mut q);
        robot.place_into(&model.link_poses(&q)?, &mut placed)?;
        for (count, &(a, b)) in counts.iter_mut().zip(&candidates) {
            *count += usize::from(links_collide(&robot, &placed, a, b));
        }
    }
    let names = Names(robot.link_names());
    Ok(CollisionStatistics {
        settings: *settings,
        default_configurations: defaults.to_vec(),
        adjacent: names.pairs(&adjacent),
        default: names.pairs(&default),
        counts: names.counts(&candidates, &counts),
    })
}

/// [`sample_collision_statistics`] turned into the allowed-collision list for `model`.
pub fn sample_allowed_collisions(
    model: &RobotModel,
    settings: &SamplingSettings,
    defaults: &[NamedConfiguration],
) -> Result<AllowedCollisions, CollisionError> {
    Ok(sample_collision_statistics(model, settings, defaults)?.allowed(model.name()))
}

/// The pairs among `pairs` in collision in at least one of `defaults`.
fn default_pairs(
    model: &RobotModel,
    robot: &RobotShapes,
    pairs: &[(usize, usize)],
    defaults: &[NamedConfiguration],
) -> Result<Vec<(usize, usize)>, CollisionError> {
    let mut placed = Vec::with_capacity(robot.shape_count());
    let mut found = Vec::new();
    for default in defaults {
        let q = default.configuration(model.movable_joint_names())?;
        robot.place_into(&model.link_poses(&q)?, &mut placed)?;
        let colliding = pairs
            .iter()
            .filter(|&&(a, b)| links_collide(robot, &placed, a, b));
        found.extend(
            colliding
                .filter(|p| !found.contains(*p))
                .copied()
                .collect::<Vec<_>>(),
        );
    }
    Ok(found)
}

fn check_settings(settings: &SamplingSettings) -> Result<(), CollisionError> {
    if settings.samples == 0 {
        return Err(CollisionError::BadSetting {
            field: "sampling.samples".into(),
            value: 0.0,
            requirement: "at least 1",
        });
    }
    let fraction = settings.always_fraction;
    if !(fraction > 0.0 && fraction <= 1.0) {
        return Err(CollisionError::BadSetting {
            field: "sampling.always_fraction".into(),
            value: fraction,
            requirement: "in (0, 1]",
        });
    }
    Ok(())
}

/// Pairs of links with geometry, not adjacent, `(smaller, larger)` index.
fn candidate_pairs(robot: &RobotShapes, adjacent: &[(usize, usize)]) -> Vec<(usize, usize)> {
    let links: Vec<usize> = (0..robot.link_names().len())
        .filter(|&l| robot.has_geometry(l))
        .collect();
    let mut pairs = Vec::new();
    for (i, &a) in links.iter().enumerate() {
        for &b in &links[i + 1..] {
            if adjacent.binary_search(&(a, b)).is_err() {
                pairs.push((a, b));
            }
        }
    }
    pairs
}

fn random_configuration(rng: &mut impl Rng, ranges: &[(f64, f64)], q: &mut [f64]) {
    for (value, &(lower, upper)) in q.iter_mut().zip(ranges) {
        *value = if upper > lower {
            rng.random_range(lower..=upper)
        } else {
            lower
        };
    }
}

/// Whether any shape of link `a` intersects any shape of link `b`.
fn links_collide(robot: &RobotShapes, placed: &[Placed], a: usize, b: usize) -> bool {
    let shapes = robot.shapes();
    robot.link_range(a).any(|sa| {
        robot.link_range(b).any(|sb| {
            let (pa, pb) = (&placed[sa], &placed[sb]);
            pa.aabb.intersects(&pb.aabb)
                && shapes_intersect(
                    &*shapes[sa].body.shape,
                    &pa.pose,
                    &*shapes[sb].body.shape,
                    &pb.pose,
                )
        })
    })
}

/// Link names for reporting pairs, each ordered `a < b` by name.
struct Names<'a>(&'a [String]);

impl Names<'_> {
    fn ordered(&self, (a, b): (usize, usize)) -> (String, String) {
        let (x, y) = (self.0[a].clone(), self.0[b].clone());
        if x <= y { (x, y) } else { (y, x) }
    }

    fn pairs(&self, pairs: &[(usize, usize)]) -> Vec<(String, String)> {
        pairs.iter().map(|&p| self.ordered(p)).collect()
    }

    fn counts(&self, pairs: &[(usize, usize)], counts: &[usize]) -> Vec<PairCount> {
        let each = pairs.iter().zip(counts).map(|(&pair, &collisions)| {
            let (a, b) = self.ordered(pair);
            PairCount { a, b, collisions }
        });
        each.collect()
    }
}
