//! Closed-chain motion of an object held by both grippers (thesis §5.2.4: a motion within one
//! bimanual grasp manifold, the object stable against gravity along the whole path): the object's
//! pose path is planned in the workspace and followed by bimanual IK, each solve seeded by the
//! previous solution.

use nalgebra::{Isometry3, Translation3};
use rand::Rng;
use serde::{Deserialize, Serialize};

use super::baxter_scene::{BimanualConfiguration, concat, split};
use super::closed_chain_search::ClosedChainSearchSettings;
use super::error::{RegraspError, require_setting};
use super::joint_path::JointPath;
use crate::robot::{ARM_DOF, BimanualGrasp, BimanualIk};

/// Settings of the closed-chain motion. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ClosedChainSettings {
    /// Largest translation of the object between two waypoints, m (default 0.02).
    pub translation_step: f64,
    /// Largest rotation of the object between two waypoints, rad (default 0.1).
    pub rotation_step: f64,
    /// Largest change of any joint between two waypoints' IK solutions, rad (default 0.2): a
    /// larger one is a jump to another IK branch, not a continuous motion.
    pub max_joint_jump: f64,
    /// Largest distance of a start gripper from its grasp at the start pose, m (default 1e-3).
    pub start_tolerance: f64,
    /// Largest distance of the right gripper from its grasp along the timed motion between the IK
    /// waypoints (the object placed by the left gripper), m (default 1e-3).
    pub closure_tolerance: f64,
    /// The search for a closed-chain motion when the straight object path fails
    /// ([`search_closed_chain`](super::search_closed_chain)).
    pub search: ClosedChainSearchSettings,
}

impl Default for ClosedChainSettings {
    fn default() -> Self {
        Self {
            translation_step: 0.02,
            rotation_step: 0.1,
            max_joint_jump: 0.2,
            start_tolerance: 1e-3,
            closure_tolerance: 1e-3,
            search: ClosedChainSearchSettings::default(),
        }
    }
}

impl ClosedChainSettings {
    /// Checks that every step and tolerance is finite and positive.
    pub fn validate(&self) -> Result<(), RegraspError> {
        let fields = [
            ("translation_step", self.translation_step),
            ("rotation_step", self.rotation_step),
            ("max_joint_jump", self.max_joint_jump),
            ("start_tolerance", self.start_tolerance),
            ("closure_tolerance", self.closure_tolerance),
        ];
        for (field, value) in fields {
            require_setting(value.is_finite() && value > 0.0, field, value, "> 0")?;
        }
        self.search.validate()
    }
}

/// Object poses from `start` to `goal` (both included): the translation interpolated linearly and
/// the rotation by slerp with the same parameter, in the fewest equal steps that keep each step
/// within `translation_step` and `rotation_step`.
pub fn object_pose_path(
    start: &Isometry3<f64>,
    goal: &Isometry3<f64>,
    settings: &ClosedChainSettings,
) -> Result<Vec<Isometry3<f64>>, RegraspError> {
    settings.validate()?;
    let translation = (goal.translation.vector - start.translation.vector).norm();
    let rotation = start.rotation.angle_to(&goal.rotation);
    let steps = f64::max(
        translation / settings.translation_step,
        rotation / settings.rotation_step,
    )
    .ceil();
    if !steps.is_finite() {
        return Err(RegraspError::BadInput {
            what: "object pose".into(),
            reason: "not finite".into(),
        });
    }
    let steps = steps.max(1.0) as usize;
    let between = (1..steps).map(|k| {
        let t = k as f64 / steps as f64;
        let p = start.translation.vector.lerp(&goal.translation.vector, t);
        Isometry3::from_parts(
            Translation3::from(p),
            start.rotation.slerp(&goal.rotation, t),
        )
    });
    let mut poses = vec![*start];
    poses.extend(between);
    poses.push(*goal);
    Ok(poses)
}

/// Follows the object poses `poses` with both arms holding `grasp`: bimanual IK at each pose,
/// seeded by the previous waypoint's solution, starting from `start` (which must hold the object
/// at `poses[0]`). Every waypoint must pass `check(q, object_pose)` (e.g. collision-free and the
/// object stable under gravity, [`GravityHold`](super::GravityHold)), and no joint may move more than
/// `max_joint_jump` from one waypoint to the next. Returns one configuration per pose, `start` first.
///
/// The motion between two waypoints is the straight joint motion; with the default steps the
/// grippers leave the closed chain by well under a millimetre there.
///
/// Errors: [`RegraspError::StartMismatch`], [`Unreachable`](RegraspError::Unreachable),
/// [`JointJump`](RegraspError::JointJump), [`WaypointRejected`](RegraspError::WaypointRejected),
/// bad settings.
///
/// # Complexity
/// One bimanual IK solve (usually a few iterations from the seed) and one check per pose.
pub fn follow_object_path(
    ik: &BimanualIk<ARM_DOF>,
    grasp: &BimanualGrasp,
    poses: &[Isometry3<f64>],
    start: &BimanualConfiguration,
    settings: &ClosedChainSettings,
    mut check: impl FnMut(&BimanualConfiguration, &Isometry3<f64>) -> bool,
    rng: &mut impl Rng,
) -> Result<JointPath<{ 2 * ARM_DOF }>, RegraspError> {
    settings.validate()?;
    let Some(first) = poses.first() else {
        return Err(RegraspError::BadInput {
            what: "poses".into(),
            reason: "no object pose".into(),
        });
    };
    check_start(ik, grasp, first, start, settings)?;
    if !check(start, first) {
        return Err(RegraspError::WaypointRejected { waypoint: 0 });
    }
    let mut path = vec![*start];
    for (waypoint, pose) in poses.iter().enumerate().skip(1) {
        let previous = path[path.len() - 1];
        let next = solve_near(ik, grasp, pose, &previous, waypoint, rng)?;
        check_jump(&previous, &next, waypoint, settings.max_joint_jump)?;
        if !check(&next, pose) {
            return Err(RegraspError::WaypointRejected { waypoint });
        }
        path.push(next);
    }
    Ok(path)
}

fn check_start(
    ik: &BimanualIk<ARM_DOF>,
    grasp: &BimanualGrasp,
    pose: &Isometry3<f64>,
    start: &BimanualConfiguration,
    settings: &ClosedChainSettings,
) -> Result<(), RegraspError> {
    let (left, right) = split(start);
    let (left_target, right_target) = grasp.gripper_targets(pose);
    let left_pose = ik.left().chain().pose(&left)?;
    let right_pose = ik.right().chain().pose(&right)?;
    let error = f64::max(
        (left_pose.translation.vector - left_target.translation.vector).norm(),
        (right_pose.translation.vector - right_target.translation.vector).norm(),
    );
    if error > settings.start_tolerance {
        return Err(RegraspError::StartMismatch { error });
    }
    Ok(())
}

fn solve_near(
    ik: &BimanualIk<ARM_DOF>,
    grasp: &BimanualGrasp,
    pose: &Isometry3<f64>,
    previous: &BimanualConfiguration,
    waypoint: usize,
    rng: &mut impl Rng,
) -> Result<BimanualConfiguration, RegraspError> {
    let (left, right) = split(previous);
    let solution = ik
        .solve(pose, grasp, Some((&left, &right)), rng)
        .map_err(|e| RegraspError::Unreachable {
            waypoint,
            reason: e.to_string(),
        })?;
    Ok(concat(&solution.left.q, &solution.right.q))
}

fn check_jump(
    previous: &BimanualConfiguration,
    next: &BimanualConfiguration,
    waypoint: usize,
    limit: f64,
) -> Result<(), RegraspError> {
    let (joint, jump) = (0..2 * ARM_DOF)
        .map(|j| (j, (next[j] - previous[j]).abs()))
        .fold((0, 0.0), |best, c| if c.1 > best.1 { c } else { best });
    if jump > limit {
        return Err(RegraspError::JointJump {
            waypoint,
            joint,
            jump,
            limit,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use nalgebra::{UnitQuaternion, Vector3};
    use proptest::prelude::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::experiments::{GraspSampler, GraspSamplingSettings, sample_grasp_configuration};
    use crate::robot::{IkSettings, RobotModel};

    fn pose(x: f64, y: f64, z: f64, yaw: f64) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(x, y, z),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
        )
    }

    /// Baxter's IK, a bimanual grasp of chapter 5's board, and a configuration holding it at
    /// [`start_pose`].
    fn held_board(
        rng: &mut ChaCha8Rng,
    ) -> (BimanualIk<ARM_DOF>, BimanualGrasp, BimanualConfiguration) {
        let ik = BimanualIk::baxter(&RobotModel::baxter().unwrap(), IkSettings::default()).unwrap();
        let sampler = GraspSampler::baxter(GraspSamplingSettings::default()).unwrap();
        // A sample from which the lift can be followed (from some, a joint limit forces a jump
        // to another IK branch at once).
        let lift = object_pose_path(&start_pose(), &lifted(), &ClosedChainSettings::default());
        let follows = |s: &crate::experiments::SampledConfiguration, rng: &mut ChaCha8Rng| {
            let grasp = BimanualGrasp {
                left: s.arms[0].grasp.pose,
                right: s.arms[1].grasp.pose,
            };
            let q = concat(&s.arms[0].joints, &s.arms[1].joints);
            let settings = ClosedChainSettings::default();
            let poses = lift.as_ref().unwrap();
            follow_object_path(&ik, &grasp, poses, &q, &settings, |_, _| true, rng).is_ok()
        };
        let mut found = None;
        for _ in 0..200 {
            let sample = sample_grasp_configuration(&sampler, rng).unwrap();
            if let Some(sample) = sample.filter(|s| follows(s, rng)) {
                found = Some(sample);
                break;
            }
        }
        let sample = found.unwrap();
        assert_eq!(sample.configuration.object_pose, start_pose());
        let grasp = BimanualGrasp {
            left: sample.arms[0].grasp.pose,
            right: sample.arms[1].grasp.pose,
        };
        (
            ik,
            grasp,
            concat(&sample.arms[0].joints, &sample.arms[1].joints),
        )
    }

    fn start_pose() -> Isometry3<f64> {
        GraspSamplingSettings::default().object_pose()
    }

    /// [`start_pose`] 0.1 m higher.
    fn lifted() -> Isometry3<f64> {
        Translation3::new(0.0, 0.0, 0.1) * start_pose()
    }

    #[test]
    fn following_a_short_lift_keeps_the_grasp_and_the_steps_small() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let (ik, grasp, start) = held_board(&mut rng);
        let settings = ClosedChainSettings::default();
        let goal = lifted();
        let poses = object_pose_path(&start_pose(), &goal, &settings).unwrap();
        let path = follow_object_path(
            &ik,
            &grasp,
            &poses,
            &start,
            &settings,
            |_, _| true,
            &mut rng,
        );
        let path = path.unwrap();
        assert_eq!(path.len(), poses.len());
        for (q, pose) in path.iter().zip(&poses) {
            let (left, _) = split(q);
            let gripper = ik.left().chain().pose(&left).unwrap();
            let target = pose * grasp.left;
            assert!((gripper.translation.vector - target.translation.vector).norm() < 1e-4);
        }
        for w in path.windows(2) {
            let step = (0..2 * ARM_DOF)
                .map(|j| (w[1][j] - w[0][j]).abs())
                .fold(0.0, f64::max);
            assert!(step <= settings.max_joint_jump);
        }
    }

    #[test]
    fn a_tiny_jump_limit_reports_the_jump() {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let (ik, grasp, start) = held_board(&mut rng);
        let settings = ClosedChainSettings {
            max_joint_jump: 1e-4,
            ..ClosedChainSettings::default()
        };
        let goal = lifted();
        let poses = object_pose_path(&start_pose(), &goal, &settings).unwrap();
        let path = follow_object_path(
            &ik,
            &grasp,
            &poses,
            &start,
            &settings,
            |_, _| true,
            &mut rng,
        );
        assert!(matches!(
            path,
            Err(RegraspError::JointJump { waypoint: 1, .. })
        ));
    }

    #[test]
    fn rejected_waypoints_and_wrong_starts_are_reported() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let (ik, grasp, start) = held_board(&mut rng);
        let settings = ClosedChainSettings::default();
        let goal = lifted();
        let poses = object_pose_path(&start_pose(), &goal, &settings).unwrap();
        let below = |_: &BimanualConfiguration, p: &Isometry3<f64>| p.translation.z < 0.2;
        let path = follow_object_path(&ik, &grasp, &poses, &start, &settings, below, &mut rng);
        assert!(matches!(
            path,
            Err(RegraspError::WaypointRejected { waypoint: 3 })
        ));
        let elsewhere = Translation3::new(0.1, 0.0, 0.0) * start_pose();
        let path = follow_object_path(
            &ik,
            &grasp,
            &[elsewhere],
            &start,
            &settings,
            |_, _| true,
            &mut rng,
        );
        assert!(matches!(path, Err(RegraspError::StartMismatch { .. })));
    }

    proptest! {
        #[test]
        fn object_pose_steps_stay_within_the_settings(
            a in prop::array::uniform4(-1.0..1.0f64),
            b in prop::array::uniform4(-1.0..1.0f64),
        ) {
            let settings = ClosedChainSettings::default();
            let (start, goal) = (pose(a[0], a[1], a[2], 3.0 * a[3]), pose(b[0], b[1], b[2], 3.0 * b[3]));
            let poses = object_pose_path(&start, &goal, &settings).unwrap();
            prop_assert_eq!(poses[0], start);
            let last = poses[poses.len() - 1];
            prop_assert!((last.translation.vector - goal.translation.vector).norm() < 1e-12);
            prop_assert!(last.rotation.angle_to(&goal.rotation) < 1e-9);
            for w in poses.windows(2) {
                let moved = (w[1].translation.vector - w[0].translation.vector).norm();
                prop_assert!(moved <= settings.translation_step * (1.0 + 1e-9));
                prop_assert!(w[0].rotation.angle_to(&w[1].rotation) <= settings.rotation_step * (1.0 + 1e-6));
            }
        }
    }
}
