//! SampleIntersection of thesis Algorithm 1 (§5.2.3): configurations in the intersection of a
//! bimanual grasp manifold and one of its unimanual manifolds, where both grasps hold the object
//! stable under gravity, found by sampling object poses in the robot's reachable space and solving
//! bimanual IK for the bimanual grasp.

use std::time::Instant;

use nalgebra::{Isometry3, Point3, Translation3, Unit, UnitQuaternion, Vector3};
use rand::{Rng, RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::baxter_scene::{BaxterScene, concat, split};
use super::error::{RegraspError, require_setting};
use super::gravity_hold::GravityHold;
use super::hanging_pose::{HangingLoad, hanging_rotation};
use super::regrasp_scene::{RegraspScene, RegraspState};
use crate::robot::BimanualGrasp;
use crate::stability::Side;

/// Settings of [`sample_intersection`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct IntersectionSettings {
    /// `k`, the configurations wanted (default 20, thesis §5.3).
    pub samples: usize,
    /// Object poses drawn at most per call (default 1000): the loop of Algorithm 1 is bounded.
    pub max_draws: usize,
    /// Largest offset of the kept gripper from where it is, per axis, m (default 0.15): the
    /// reachable space sampled is around the current grasp.
    pub translation_range: f64,
    /// Largest rotation of a perturbed pose, rad (default 0.8).
    pub rotation_range: f64,
    /// Fraction of the draws that turn the object to a hanging pose, its centre of mass (nearly)
    /// straight below or above the kept gripper with gravity's torque about the grip within the
    /// grip limits (default 0.5): the poses where one gripper holds a heavy object (thesis
    /// Fig. 5.11 b, d; [`hanging_rotation`](super::hanging_pose::hanging_rotation)).
    pub balanced_fraction: f64,
    /// Whether the object where it is is the first candidate (default true).
    pub include_current: bool,
    /// The point a hanging pose turns the object about (default either the kept gripper or the
    /// centre of mass, drawn per pose).
    pub hanging_pivot: HangingPivot,
}

/// The point of the object that a hanging pose ([`sample_object_pose`]) keeps near where it is.
///
/// The heavy (0.2 kg) in-air circular cut through `/fhrc/plan` (plan service defaults) plans on
/// seeds 1-6 but 5 with [`Self::Either`] (26 to 162 s), on seeds 1 and 2 of 1-3 with
/// [`Self::KeptGripper`], and not on seed 1 with [`Self::CentreOfMass`]; on table 5.2's tasks
/// [`Self::Either`] plans as many as [`Self::CentreOfMass`] with fewer failed regrasps, while
/// [`Self::KeptGripper`] is much slower. So the default is [`Self::Either`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HangingPivot {
    /// The kept gripper stays within the translation range of where it is, so its arm need not
    /// reach far.
    KeptGripper,
    /// The centre of mass stays within the translation range, the gripper swinging around it.
    CentreOfMass,
    /// Each hanging pose turns about one of the two, drawn with equal probability.
    #[default]
    Either,
}

impl HangingPivot {
    /// The pivot of one hanging pose in the object frame: the kept gripper's origin or the centre of
    /// mass ([`Self::Either`] draws one of them).
    fn point(self, kept: &Isometry3<f64>, hold: &GravityHold, rng: &mut impl Rng) -> Point3<f64> {
        let kept_gripper = match self {
            Self::KeptGripper => true,
            Self::CentreOfMass => false,
            Self::Either => rng.random_bool(0.5),
        };
        if kept_gripper {
            Point3::from(kept.translation.vector)
        } else {
            hold.object().centre_of_mass
        }
    }
}

impl Default for IntersectionSettings {
    fn default() -> Self {
        Self {
            samples: 20,
            max_draws: 1000,
            translation_range: 0.15,
            rotation_range: 0.8,
            balanced_fraction: 0.5,
            include_current: true,
            hanging_pivot: HangingPivot::Either,
        }
    }
}

impl IntersectionSettings {
    /// Checks the ranges (finite, >= 0), the fraction (in [0, 1]) and `samples >= 1`.
    pub fn validate(&self) -> Result<(), RegraspError> {
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        require_setting(self.samples >= 1, "samples", self.samples as f64, ">= 1")?;
        require_setting(
            ok(self.translation_range),
            "translation_range",
            self.translation_range,
            ">= 0 m",
        )?;
        require_setting(
            ok(self.rotation_range),
            "rotation_range",
            self.rotation_range,
            ">= 0 rad",
        )?;
        let f = self.balanced_fraction;
        require_setting(
            (0.0..=1.0).contains(&f),
            "balanced_fraction",
            f,
            "in [0, 1]",
        )
    }
}

/// An object pose near `current` (Algorithm 1, SampleIntersection line 4) for an object (`hold`'s)
/// held by a gripper at `kept` (its pose in the object frame): either the kept gripper moved by up
/// to `translation_range` per axis and the object turned randomly by up to `rotation_range`, or,
/// with probability `balanced_fraction`, a hanging pose (thesis Fig. 5.11 b, d): the object turned
/// the least way that puts the gripper's gravity torque within the grip limits
/// ([`hanging_rotation`]), then about the vertical by up to `rotation_range`, about the
/// `hanging_pivot` (the kept gripper or the centre of mass), which moves by up to
/// `translation_range` per axis. A hanging pose the limits cannot give (an object
/// too heavy for one gripper) falls back to the perturbed one.
pub fn sample_object_pose(
    current: &Isometry3<f64>,
    kept: &Isometry3<f64>,
    hold: &GravityHold,
    settings: &IntersectionSettings,
    rng: &mut impl Rng,
) -> Isometry3<f64> {
    let range = settings.translation_range;
    let offset = Vector3::from_fn(|_, _| {
        if range > 0.0 {
            rng.random_range(-range..=range)
        } else {
            0.0
        }
    });
    if rng.random_bool(settings.balanced_fraction) {
        let load = HangingLoad::new(kept, hold);
        if let Some(rotation) = hanging_rotation(current, kept, &load, settings.rotation_range, rng)
        {
            let pivot = settings.hanging_pivot.point(kept, hold, rng);
            return turned_about(current, &pivot, rotation, &offset);
        }
    }
    let rotation = random_turn(settings.rotation_range, rng) * current.rotation;
    turned_about(
        current,
        &Point3::from(kept.translation.vector),
        rotation,
        &offset,
    )
}

/// `current` turned to `rotation` about `pivot` (object frame), the pivot moved by `offset`
/// (`base`): the pose that puts the pivot at `current * pivot + offset`.
fn turned_about(
    current: &Isometry3<f64>,
    pivot: &Point3<f64>,
    rotation: UnitQuaternion<f64>,
    offset: &Vector3<f64>,
) -> Isometry3<f64> {
    let moved = (current * pivot).coords + offset;
    let lever = rotation * pivot.coords;
    Isometry3::from_parts(Translation3::from(moved - lever), rotation)
}

fn random_turn(range: f64, rng: &mut impl Rng) -> UnitQuaternion<f64> {
    let axis = Vector3::from_fn(|_, _| rng.random_range(-1.0..=1.0));
    match Unit::try_new(axis, 1e-6) {
        Some(axis) if range > 0.0 => {
            UnitQuaternion::from_axis_angle(&axis, rng.random_range(-range..=range))
        }
        _ => UnitQuaternion::identity(),
    }
}

/// Object poses [`sample_intersection`] draws and solves together (in parallel).
pub const DRAWS_PER_ROUND: usize = 16;

/// What became of the object poses SampleIntersection tried: the reason a regrasp finds no
/// intersection.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct IntersectionTally {
    /// Object poses tried.
    pub drawn: usize,
    /// Poses where inverse kinematics found no solution for both grippers.
    pub unreachable: usize,
    /// Poses solved but in collision or out of joint limits.
    pub colliding: usize,
    /// Valid poses where the kept gripper alone does not hold the object against gravity.
    pub not_held: usize,
}

impl IntersectionTally {
    /// Counts one pose tried.
    fn count(&mut self, outcome: &Result<RegraspState, Miss>) {
        self.drawn += 1;
        match outcome {
            Ok(_) => {}
            Err(Miss::Unreachable) => self.unreachable += 1,
            Err(Miss::Colliding) => self.colliding += 1,
            Err(Miss::NotHeld) => self.not_held += 1,
        }
    }

    /// Adds `other`'s counts.
    pub fn add(&mut self, other: &Self) {
        self.drawn += other.drawn;
        self.unreachable += other.unreachable;
        self.colliding += other.colliding;
        self.not_held += other.not_held;
    }
}

impl std::fmt::Display for IntersectionTally {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} object poses tried: {} out of the grippers' reach, {} in collision or out of limits, {} not held by the kept gripper alone",
            self.drawn, self.unreachable, self.colliding, self.not_held
        )
    }
}

/// Why one pose is not an intersection.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Miss {
    Unreachable,
    Colliding,
    NotHeld,
}

/// SampleIntersection (Algorithm 1, §5.2.3): up to `k = settings.samples` configurations where the
/// bimanual `grasp` holds the object and the gripper of `kept` alone holds it stable under gravity
/// ([`GravityHold`](super::GravityHold)), both arms collision-free with the object. The first
/// candidate is the object where `near` has it, unless `include_current` is off (a light object
/// is regrasped in place, thesis Fig. 5.11), then poses from [`sample_object_pose`]; IK is seeded with `near`'s joints, so the
/// arm that holds the object in `near` keeps its joints when the pose is unchanged.
///
/// The draws are made in rounds of `DRAWS_PER_ROUND` (16), each round's poses and IK seeds drawn in
/// order from `rng` and solved in parallel, so the result does not depend on the thread count.
/// Stops early, with what it found, at `deadline` (checked between rounds). Returns the
/// configurations and what became of every pose tried ([`IntersectionTally`]; those of the last
/// round beyond `k` included).
///
/// # Complexity
/// At most `max_draws + 1` bimanual IK solves (over the cores), collision checks and grasp LPs.
pub fn sample_intersection(
    scene: &RegraspScene,
    grasp: &BimanualGrasp,
    kept: Side,
    near: &RegraspState,
    settings: &IntersectionSettings,
    deadline: Option<Instant>,
    rng: &mut impl Rng,
) -> (Vec<RegraspState>, IntersectionTally) {
    let kept_grasp = match kept {
        Side::Left => grasp.left,
        Side::Right => grasp.right,
    };
    let mut found = Vec::new();
    let mut tally = IntersectionTally::default();
    let Ok(baxter) = scene.baxter_scene(&near.joints) else {
        return (found, tally);
    };
    let first = usize::from(!settings.include_current);
    let mut draws = (first..=settings.max_draws).peekable();
    while found.len() < settings.samples
        && deadline.is_none_or(|d| Instant::now() < d)
        && draws.peek().is_some()
    {
        let round: Vec<(Isometry3<f64>, u64)> = draws
            .by_ref()
            .take(DRAWS_PER_ROUND)
            .map(|draw| {
                let pose = if draw == 0 {
                    near.object_pose
                } else {
                    sample_object_pose(&near.object_pose, &kept_grasp, scene.hold(), settings, rng)
                };
                (pose, rng.random::<u64>())
            })
            .collect();
        let states: Vec<Result<RegraspState, Miss>> = round
            .par_iter()
            .map(|(pose, seed)| {
                let mut own = ChaCha8Rng::seed_from_u64(*seed);
                intersection_at(scene, &baxter, grasp, kept, near, pose, &mut own)
            })
            .collect();
        for state in &states {
            tally.count(state);
        }
        let wanted = settings.samples - found.len();
        found.extend(states.into_iter().flatten().take(wanted));
    }
    (found, tally)
}

/// The configuration holding `grasp` at `pose` by IK seeded with `near`, if collision-free and
/// stable with `kept` alone; else why not.
pub(crate) fn intersection_at(
    scene: &RegraspScene,
    baxter: &BaxterScene,
    grasp: &BimanualGrasp,
    kept: Side,
    near: &RegraspState,
    pose: &Isometry3<f64>,
    rng: &mut impl Rng,
) -> Result<RegraspState, Miss> {
    let (left, right) = split(&near.joints);
    let solution = scene
        .ik()
        .solve(pose, grasp, Some((&left, &right)), rng)
        .map_err(|_| Miss::Unreachable)?;
    let state = RegraspState {
        object_pose: *pose,
        joints: concat(&solution.left.q, &solution.right.q),
        left: Some(grasp.left),
        right: Some(grasp.right),
    };
    if !baxter.bimanual_is_valid(&state.joints, Some(pose)) {
        return Err(Miss::Colliding);
    }
    if !scene.holds(baxter, &state, &[kept]) {
        return Err(Miss::NotHeld);
    }
    Ok(state)
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;

    /// A 0.2 kg, 0.6 x 0.4 m board with its centre of mass at its centre.
    fn board() -> GravityHold {
        GravityHold::thesis(crate::task::ObjectDescription {
            name: "board".into(),
            shape: crate::task::ObjectShape::Box {
                size: Vector3::new(0.6, 0.4, 0.02),
            },
            mass: 0.2,
            centre_of_mass: nalgebra::Point3::origin(),
            friction: 0.5,
        })
    }

    #[test]
    fn hanging_poses_put_the_centre_of_mass_near_under_or_over_the_kept_gripper() {
        let pivots = [
            HangingPivot::KeptGripper,
            HangingPivot::CentreOfMass,
            HangingPivot::Either,
        ];
        for pivot in pivots {
            let (current, kept, poses) = hanging_draws(pivot, 1);
            for pose in poses {
                let gripper = (pose * kept).translation.vector;
                let com = pose * nalgebra::Point3::origin();
                let lever = com.coords - gripper;
                // The lever lies along the kept gripper's x, so the weight twists it about y and
                // z only, within 0.9 x their 0.1 and 0.15 N m limits: a horizontal lever of at
                // most 0.9 hypot(0.1, 0.15) / (0.2 x 9.81) = 8.3 cm (16 degrees out of 0.3 m).
                let most = 0.9 * 0.1_f64.hypot(0.15) / (0.2 * 9.81);
                assert!(lever.xy().norm() <= most + 1e-9, "{lever}");
                assert!((lever.norm() - 0.3).abs() < 1e-9);
                let [gripper_kept, com_kept] = pivots_kept(&current, &pose, &kept);
                let in_range = match pivot {
                    HangingPivot::KeptGripper => gripper_kept,
                    HangingPivot::CentreOfMass => com_kept,
                    HangingPivot::Either => gripper_kept || com_kept,
                };
                assert!(in_range, "{pivot:?}");
            }
        }
    }

    /// The board's pose, the kept gripper's and 50 hanging poses (`balanced_fraction` 1) drawn
    /// with `pivot` from `seed`.
    fn hanging_draws(
        pivot: HangingPivot,
        seed: u64,
    ) -> (Isometry3<f64>, Isometry3<f64>, Vec<Isometry3<f64>>) {
        let settings = IntersectionSettings {
            balanced_fraction: 1.0,
            hanging_pivot: pivot,
            ..IntersectionSettings::default()
        };
        let current = Isometry3::translation(0.6, 0.0, 0.2);
        let kept = Isometry3::translation(0.3, 0.0, 0.0);
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let poses = (0..50)
            .map(|_| sample_object_pose(&current, &kept, &board(), &settings, &mut rng))
            .collect();
        (current, kept, poses)
    }

    /// Whether the kept gripper and the centre of mass (the origin) of `pose` are within the
    /// default 0.15 m translation range of where they are at `current`.
    fn pivots_kept(
        current: &Isometry3<f64>,
        pose: &Isometry3<f64>,
        kept: &Isometry3<f64>,
    ) -> [bool; 2] {
        let gripper = (pose * kept).translation.vector - (current * kept).translation.vector;
        let com = pose.translation.vector - current.translation.vector;
        [gripper, com].map(|moved| moved.amax() <= 0.15 + 1e-12)
    }

    #[test]
    fn either_pivot_turns_some_hanging_poses_about_each_point() {
        let (current, kept, poses) = hanging_draws(HangingPivot::Either, 3);
        let (mut about_gripper, mut about_com) = (0, 0);
        for pose in poses {
            let [gripper_kept, com_kept] = pivots_kept(&current, &pose, &kept);
            about_gripper += usize::from(gripper_kept && !com_kept);
            about_com += usize::from(com_kept && !gripper_kept);
        }
        assert!(
            about_gripper > 5 && about_com > 5,
            "{about_gripper} {about_com}"
        );
    }

    #[test]
    fn perturbed_poses_stay_within_the_ranges() {
        let settings = IntersectionSettings {
            balanced_fraction: 0.0,
            ..IntersectionSettings::default()
        };
        let current = Isometry3::translation(0.6, 0.1, 0.2);
        let kept = Isometry3::translation(0.0, 0.2, 0.0);
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        for _ in 0..50 {
            let pose = sample_object_pose(&current, &kept, &board(), &settings, &mut rng);
            assert!(pose.rotation.angle_to(&current.rotation) <= 0.8 + 1e-9);
            let moved = (pose * kept).translation.vector - (current * kept).translation.vector;
            assert!(moved.amax() <= 0.15 + 1e-12);
        }
    }

    #[test]
    fn bad_settings_are_refused() {
        let settings = IntersectionSettings {
            samples: 0,
            ..IntersectionSettings::default()
        };
        assert!(settings.validate().is_err());
        let settings = IntersectionSettings {
            balanced_fraction: 2.0,
            ..IntersectionSettings::default()
        };
        assert!(settings.validate().is_err());
    }
}
