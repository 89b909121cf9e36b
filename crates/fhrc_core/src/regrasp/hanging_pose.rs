//! Object orientations where one gripper alone holds a heavy object (thesis Fig. 5.11 b and d,
//! table 5.2's heavy row): the centre of mass hangs (nearly) straight below, or stands above, the
//! kept grasp, so that gravity's torque about the grip is within the grip limits of Eq. 4.2.
//!
//! With the weight `W = m g` the only load, gravity pointing along the unit vector `d` (gripper
//! frame) and the lever `l` from the gripper origin to the centre of mass (gripper frame), the
//! gripper must apply the wrench `(-W d, -l x W d)` (Eq. 4.2 with one gripper and no operation). On
//! Baxter's grip limits (ARCHITECTURE §4) the 0.1 N m about the plates' normal allows a 0.2 kg
//! board held 0.3 m from its centre to lean about 10° in its own plane, while the 0.5 N m about the
//! gripper x axis lets it pitch about the held edge up to about 58° from vertical (20° at 0.5 kg).
//! Uniformly random poses almost never land in this thin set; [`HangingLoad::sample_down`] draws
//! gravity directions inside it, and [`hanging_rotation`] turns the object the least way that puts
//! gravity at the nearest of them (a board held level by an edge pitches just past the limit rather
//! than all the way to vertical: the arms reach that far more often). The stability check stays the
//! judge: this only aims the samples.

use nalgebra::{Isometry3, Point3, Unit, UnitQuaternion, Vector3, Vector6};
use rand::{Rng, RngExt};

use super::gravity_hold::GravityHold;
use crate::stability::GripLimits;

/// Directions within the limits that [`HangingLoad::nearest_down`] picks the nearest of.
const NEAREST_OF: usize = 8;

/// Directions drawn at most by one [`HangingLoad::sample_down`] (each is a handful of flops).
const MAX_DIRECTION_DRAWS: usize = 64;

/// The grip wrench of a sampled direction stays within this fraction of the grip limits, so that
/// the joints' small IK and pose errors do not push it over.
const LIMIT_MARGIN: f64 = 0.9;

/// The weight of an object held by one gripper, in that gripper's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HangingLoad {
    /// From the gripper origin to the centre of mass, gripper frame, m.
    lever: Vector3<f64>,
    /// `m g`, N.
    weight: f64,
    /// The grip limits `f-`, `f+` (gripper frame).
    limits: GripLimits,
}

impl HangingLoad {
    /// The load of `hold`'s object on a gripper at `kept` (its pose in the object frame).
    pub fn new(kept: &Isometry3<f64>, hold: &GravityHold) -> Self {
        let com: Point3<f64> = hold.object().centre_of_mass;
        Self {
            lever: kept.inverse_transform_point(&com).coords,
            weight: hold.weight(),
            limits: *hold.limits(),
        }
    }

    /// The wrench `[f, tau]` the gripper must apply (gripper frame, about its origin) when gravity
    /// points along the unit vector `down` (gripper frame): `(-W d, -l x W d)`.
    pub fn grip_wrench(&self, down: &Vector3<f64>) -> Vector6<f64> {
        let force = -self.weight * down;
        let torque = self.lever.cross(&force);
        Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
    }

    /// Whether the grip wrench for gravity along `down` is within `margin` times the limits.
    pub fn within_limits(&self, down: &Vector3<f64>, margin: f64) -> bool {
        let wrench = self.grip_wrench(down);
        (0..6).all(|i| {
            wrench[i] <= margin * self.limits.upper[i] && wrench[i] >= margin * self.limits.lower[i]
        })
    }

    /// The widest angle between gravity and the lever axis (`+-l`) worth sampling, rad: where the
    /// torque `W |l| sin(angle)` reaches the largest torque limit.
    fn cone_angle(&self) -> f64 {
        let largest = (3..6)
            .map(|i| self.limits.upper[i].min(-self.limits.lower[i]))
            .fold(0.0, f64::max);
        let moment = self.weight * self.lever.norm();
        if moment <= largest {
            std::f64::consts::FRAC_PI_2
        } else {
            (largest / moment).asin()
        }
    }

    /// A gravity direction (unit, gripper frame) within `LIMIT_MARGIN` (90 %) of the grip
    /// limits, drawn uniformly in the cone of `cone_angle` (then in cones half, a quarter and an
    /// eighth as wide) around the lever (`below`: the centre of mass straight below the gripper)
    /// or against it (the centre of mass above). `None` when `MAX_DIRECTION_DRAWS` (64) draws all
    /// fail (too heavy for these limits, or no lever axis).
    ///
    /// # Complexity
    /// At most `MAX_DIRECTION_DRAWS` draws of O(1).
    pub fn sample_down(&self, below: bool, rng: &mut impl Rng) -> Option<Vector3<f64>> {
        let axis = Unit::try_new(self.lever, 1e-9)?;
        let axis = if below { axis } else { -axis };
        // The cone is halved every quarter of the draws: the set within the limits can be much
        // narrower than the cone of the largest limit (a lever along the friction axis).
        let cone = self.cone_angle();
        (0..MAX_DIRECTION_DRAWS)
            .map(|i| {
                let shrink = 0.5_f64.powi((4 * i / MAX_DIRECTION_DRAWS) as i32);
                cone_direction(&axis, (cone * shrink).cos(), rng)
            })
            .find(|d| self.within_limits(d, LIMIT_MARGIN))
    }

    /// Of `NEAREST_OF` (8) directions from [`sample_down`](Self::sample_down), the one nearest to
    /// `now` (gravity's direction now, gripper frame): the hanging pose the object reaches by
    /// the least turn, which the arms reach most often.
    ///
    /// # Complexity
    /// At most `NEAREST_OF` x `MAX_DIRECTION_DRAWS` draws of O(1).
    pub fn nearest_down(
        &self,
        below: bool,
        now: &Vector3<f64>,
        rng: &mut impl Rng,
    ) -> Option<Vector3<f64>> {
        (0..NEAREST_OF)
            .filter_map(|_| self.sample_down(below, rng))
            .max_by(|a, b| a.dot(now).total_cmp(&b.dot(now)))
    }
}

/// A unit vector drawn uniformly on the spherical cap of `axis` with `cos(angle) >= cos_cone`.
fn cone_direction(axis: &Unit<Vector3<f64>>, cos_cone: f64, rng: &mut impl Rng) -> Vector3<f64> {
    let cos_t = if cos_cone < 1.0 {
        rng.random_range(cos_cone..=1.0)
    } else {
        1.0
    };
    let sin_t = (1.0 - cos_t * cos_t).max(0.0).sqrt();
    let phi = rng.random_range(0.0..std::f64::consts::TAU);
    let helper = if axis.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let u = axis.cross(&helper).normalize();
    let v = axis.cross(&u);
    axis.into_inner() * cos_t + (u * phi.cos() + v * phi.sin()) * sin_t
}

/// The rotation that takes the unit vector `from` onto `to` by the least angle (a half turn about
/// a perpendicular axis when they are opposite).
fn least_rotation(from: &Vector3<f64>, to: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::rotation_between(from, to).unwrap_or_else(|| {
        let helper = if from.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        let axis = Unit::new_normalize(from.cross(&helper));
        UnitQuaternion::from_axis_angle(&axis, std::f64::consts::PI)
    })
}

/// An object rotation (in `base`) where a gripper at `kept` (object frame) holds `load` alone:
/// the object at `current` turned the least way that puts gravity along the direction of
/// [`HangingLoad::nearest_down`], then about the vertical by up to `yaw_range`. The centre of mass
/// stays on the side of the gripper it is on (below or above; either, at random, within 30° of
/// level). `None` when no direction within the limits was drawn.
pub fn hanging_rotation(
    current: &Isometry3<f64>,
    kept: &Isometry3<f64>,
    load: &HangingLoad,
    yaw_range: f64,
    rng: &mut impl Rng,
) -> Option<UnitQuaternion<f64>> {
    let gripper = current.rotation * kept.rotation;
    let down_now = gripper.inverse_transform_vector(&-Vector3::z());
    // The side the centre of mass is on now; either when it is within 30° of level.
    let side = load.lever.dot(&down_now) / load.lever.norm().max(1e-12);
    let below = if side.abs() < 0.5 {
        rng.random_bool(0.5)
    } else {
        side > 0.0
    };
    let down = load.nearest_down(below, &down_now, rng)?;
    let align = least_rotation(&(gripper * down), &-Vector3::z());
    let yaw = if yaw_range > 0.0 {
        rng.random_range(-yaw_range..=yaw_range)
    } else {
        0.0
    };
    Some(UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw) * align * current.rotation)
}

#[cfg(test)]
mod tests {
    use nalgebra::Translation3;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::regrasp::gravity_hold::tests::gripper;
    use crate::task::{ObjectDescription, ObjectShape};

    fn board(mass: f64) -> GravityHold {
        GravityHold::thesis(ObjectDescription {
            name: "board".into(),
            shape: ObjectShape::Box {
                size: Vector3::new(0.6, 0.4, 0.02),
            },
            mass,
            centre_of_mass: Point3::origin(),
            friction: 0.5,
        })
    }

    /// A gripper on the +x short edge, 0.02 m in, `along` m from its middle: fingers (z) towards
    /// the centre, plates' normal (y) along the board's z.
    fn edge_grasp(along: f64) -> Isometry3<f64> {
        let rotation = UnitQuaternion::from_basis_unchecked(&[
            Vector3::new(0.0, -1.0, 0.0),
            Vector3::new(0.0, 0.0, 1.0),
            Vector3::new(-1.0, 0.0, 0.0),
        ]);
        Isometry3::from_parts(Translation3::new(0.28, along, 0.0), rotation)
    }

    #[test]
    fn one_gripper_holds_every_hanging_pose_by_the_stability_check() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let level = Isometry3::translation(0.6, 0.0, 0.15);
        for mass in [0.2, 0.5, 1.0] {
            let hold = board(mass);
            for along in [0.0, 0.1, -0.15] {
                let kept = edge_grasp(along);
                let load = HangingLoad::new(&kept, &hold);
                for _ in 0..20 {
                    let rotation = hanging_rotation(&level, &kept, &load, 0.8, &mut rng).unwrap();
                    let pose = Isometry3::from_parts(level.translation, rotation);
                    let held = hold.is_stable(&pose, vec![gripper(pose * kept)]).unwrap();
                    assert!(held, "mass {mass}, grasp {along} m along the edge");
                }
            }
        }
    }

    #[test]
    fn the_level_board_is_out_of_the_limits_at_an_edge() {
        let hold = board(0.2);
        let load = HangingLoad::new(&edge_grasp(0.0), &hold);
        // Level: gravity along the plates' normal, 0.2 x 9.81 x 0.28 = 0.55 N m about x.
        assert!(!load.within_limits(&Vector3::y(), 1.0));
        assert!(load.within_limits(&Vector3::z(), 1.0));
        assert!(load.within_limits(&-Vector3::z(), 1.0));
    }

    #[test]
    fn a_heavy_board_hangs_nearer_the_vertical_than_a_light_one() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let widest = |mass: f64, rng: &mut ChaCha8Rng| {
            let load = HangingLoad::new(&edge_grasp(0.0), &board(mass));
            (0..200)
                .map(|_| load.sample_down(true, rng).unwrap().angle(&Vector3::z()))
                .fold(0.0, f64::max)
        };
        let (light, heavy) = (widest(0.2, &mut rng), widest(0.5, &mut rng));
        assert!(heavy < light, "{heavy} vs {light}");
        // asin(0.9 x 0.5 / (0.5 x 9.81 x 0.28)) = 19°.
        assert!(heavy < 0.35, "{heavy}");
    }

    #[test]
    fn a_board_too_heavy_for_the_grip_gets_no_direction() {
        // 20 kg pulls 196 N along the fingers, beyond the 100 N and 13 N limits.
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let load = HangingLoad::new(&edge_grasp(0.0), &board(20.0));
        assert!(load.sample_down(true, &mut rng).is_none());
        assert!(load.sample_down(false, &mut rng).is_none());
    }
}
