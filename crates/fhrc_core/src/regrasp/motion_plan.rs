//! MotionPlan of thesis Algorithm 1 (§5.2.4): a timed, collision-free motion within one grasp
//! manifold, either in joint space (RRT-Connect, shortcut, simplify, time) or, for an object held by
//! both grippers, along an object pose path followed by bimanual IK.

use nalgebra::Isometry3;
use rand::Rng;
use serde::{Deserialize, Serialize};

use super::baxter_scene::{BaxterScene, BimanualConfiguration, ObjectPlacement, side_of, split};
use super::closed_chain::{ClosedChainSettings, follow_object_path, object_pose_path};
use super::closed_chain_search::search_closed_chain;
use super::error::{RegraspError, require_setting};
use super::gravity_hold::GravityHold;
use super::joint_path::{JointPath, max_joint_step, motion_is_valid};
use super::rrt_connect::{JointBounds, RrtSettings, rrt_connect};
use super::shortcut::{ShortcutSettings, shortcut, simplify};
use super::smooth_timing::time_parameterise_smooth;
use super::time_parameterisation::{JointTrajectory, TimingSettings, time_parameterise};
use crate::robot::{ARM_DOF, Arm, BimanualGrasp, BimanualIk};

/// Settings of MotionPlan. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MotionSettings {
    /// The joint-space search.
    pub rrt: RrtSettings,
    /// Shortcutting of its path (at the search's resolution).
    pub shortcut: ShortcutSettings,
    /// Closed-chain motions of an object held by both grippers.
    pub closed_chain: ClosedChainSettings,
    /// Time parameterisation.
    pub timing: TimingSettings,
    /// Resolution at which the timed trajectory itself is checked before it is returned: every
    /// point and the motions between consecutive points, rad (default 0.005, finer than the
    /// search's: a search step can graze an obstacle between two of its checks).
    pub verify_resolution: f64,
    /// Times a joint-space search is repeated, at half the resolution, when its trajectory fails
    /// that check (default 2).
    pub refinements: usize,
}

impl Default for MotionSettings {
    fn default() -> Self {
        Self {
            rrt: RrtSettings::default(),
            shortcut: ShortcutSettings::default(),
            closed_chain: ClosedChainSettings::default(),
            timing: TimingSettings::default(),
            verify_resolution: 0.005,
            refinements: 2,
        }
    }
}

impl MotionSettings {
    /// Checks every part and that `verify_resolution` is finite and positive.
    pub fn validate(&self) -> Result<(), RegraspError> {
        self.rrt.validate()?;
        self.closed_chain.validate()?;
        self.timing.validate()?;
        let resolution = self.verify_resolution;
        require_setting(
            resolution.is_finite() && resolution > 0.0,
            "verify_resolution",
            resolution,
            "> 0",
        )
    }
}

/// A planned motion: the geometric path and its timing.
#[derive(Debug, Clone, PartialEq)]
pub struct PlannedMotion<const N: usize> {
    /// Waypoints, start to goal; the motions between them are valid at the planner's resolution.
    pub path: JointPath<N>,
    /// The path timed for a 100 Hz follower.
    pub trajectory: JointTrajectory<N>,
    /// RRT-Connect iterations spent (0 for a straight or closed-chain motion).
    pub iterations: usize,
}

/// A joint space to plan in: the position bounds searched and the velocity limits timed with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointSpace<const N: usize> {
    /// Position bounds (sampling box of the search).
    pub bounds: JointBounds<N>,
    /// Velocity limits, rad/s.
    pub velocity_limits: [f64; N],
}

/// MotionPlan in joint space (thesis Algorithm 1, §5.2.4): [`rrt_connect`], then [`shortcut`] and
/// [`simplify`], all with `is_valid`, then [`time_parameterise`] within the velocity limits. The
/// timed trajectory itself is then checked with `verify` at `verify_resolution` (every point and
/// the motions between consecutive points): `verify` is the exact check and `is_valid` a
/// conservative one (padded obstacles), so that the paths the search pulls taut along the padded
/// obstacles verify. When the shortened path fails, the raw search path is timed and verified
/// instead, and when that fails too the search is repeated at half the resolution, at most
/// `refinements` times.
///
/// Errors: those of [`rrt_connect`] and [`time_parameterise`];
/// [`RegraspError::TrajectoryRejected`] when the last refinement still fails the check.
pub fn plan_joint_motion<const N: usize>(
    start: &[f64; N],
    goal: &[f64; N],
    space: &JointSpace<N>,
    settings: &MotionSettings,
    mut is_valid: impl FnMut(&[f64; N]) -> bool,
    mut verify: impl FnMut(&[f64; N]) -> bool,
    rng: &mut impl Rng,
) -> Result<PlannedMotion<N>, RegraspError> {
    settings.validate()?;
    let (mut search, mut rejected) = (settings.rrt, 0.0);
    for _ in 0..=settings.refinements {
        let found = rrt_connect(start, goal, &space.bounds, &search, &mut is_valid, rng)?;
        let (raw, iterations) = (found.path, found.iterations);
        let short = shortcut(
            &raw,
            &settings.shortcut,
            search.resolution,
            &mut is_valid,
            rng,
        );
        let simple = simplify(&short, search.resolution, &mut is_valid);
        for path in [simple, raw] {
            let trajectory = time_parameterise(&path, &space.velocity_limits, &settings.timing)?;
            match rejected_at(&trajectory, settings.verify_resolution, &mut verify) {
                None => {
                    return Ok(PlannedMotion {
                        path,
                        trajectory,
                        iterations,
                    });
                }
                Some(time) => rejected = time,
            }
        }
        search.resolution *= 0.5;
    }
    Err(RegraspError::TrajectoryRejected { time: rejected })
}

/// The time of the first point of `trajectory` at which `is_valid` fails, its points and the
/// motions between consecutive points checked at `resolution`.
fn rejected_at<const N: usize>(
    trajectory: &JointTrajectory<N>,
    resolution: f64,
    is_valid: &mut impl FnMut(&[f64; N]) -> bool,
) -> Option<f64> {
    let points = &trajectory.points;
    if !is_valid(&points.first()?.positions) {
        return Some(0.0);
    }
    (1..points.len())
        .find(|&i| {
            !motion_is_valid(
                &points[i - 1].positions,
                &points[i].positions,
                resolution,
                is_valid,
            )
        })
        .map(|i| points[i].time_from_start)
}

/// A motion of one Baxter arm for [`plan_arm_motion`].
#[derive(Debug, Clone, Copy)]
pub struct ArmMotion<'a> {
    /// The arm that moves (the other stays at the scene's configuration).
    pub arm: Arm,
    /// Its start configuration.
    pub start: [f64; ARM_DOF],
    /// Its goal configuration.
    pub goal: [f64; ARM_DOF],
    /// Where the object is during the motion.
    pub placement: ObjectPlacement,
    /// When the arm carries the object: the gravity-only stability check kept along the path.
    pub hold: Option<&'a GravityHold>,
}

/// MotionPlan for one Baxter arm in `scene` ([`plan_joint_motion`] with
/// [`BaxterScene::arm_is_valid`], verified with [`BaxterScene::arm_is_valid_exact`]): collision-free against the environment, the other arm and the
/// object placed as `motion.placement`, and the object stable under gravity when it is carried.
pub fn plan_arm_motion(
    scene: &BaxterScene,
    motion: &ArmMotion<'_>,
    settings: &MotionSettings,
    rng: &mut impl Rng,
) -> Result<PlannedMotion<ARM_DOF>, RegraspError> {
    let arm = motion.arm;
    let space = JointSpace {
        bounds: scene.bounds(arm),
        velocity_limits: scene.velocity_limits(arm),
    };
    let (placement, hold) = (&motion.placement, motion.hold);
    plan_joint_motion(
        &motion.start,
        &motion.goal,
        &space,
        settings,
        |q| scene.arm_is_valid(arm, q, placement, hold),
        |q| scene.arm_is_valid_exact(arm, q, placement, hold),
        rng,
    )
}

/// MotionPlan for both Baxter arms at once in joint space (14 joints, left then right;
/// [`plan_joint_motion`] with [`BaxterScene::bimanual_is_valid`]), with the object, if any, still at
/// `object_pose` (held by neither arm: an object held by both moves with them, see
/// [`plan_object_motion`]).
pub fn plan_bimanual_motion(
    scene: &BaxterScene,
    start: &BimanualConfiguration,
    goal: &BimanualConfiguration,
    object_pose: Option<&Isometry3<f64>>,
    settings: &MotionSettings,
    rng: &mut impl Rng,
) -> Result<PlannedMotion<{ 2 * ARM_DOF }>, RegraspError> {
    let space = JointSpace {
        bounds: scene.bimanual_bounds(),
        velocity_limits: scene.bimanual_velocity_limits(),
    };
    plan_joint_motion(
        start,
        goal,
        &space,
        settings,
        |q| scene.bimanual_is_valid(q, object_pose),
        |q| scene.bimanual_is_valid_exact(q, object_pose),
        rng,
    )
}

/// A closed-chain motion for [`plan_object_motion`]: the grasp held and the object's start and
/// goal poses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectMotion {
    /// The bimanual grasp, unchanged along the motion.
    pub grasp: BimanualGrasp,
    /// The object's pose at the start (where `start` holds it).
    pub start_pose: Isometry3<f64>,
    /// The object's pose at the goal.
    pub goal_pose: Isometry3<f64>,
    /// What the motion's last joints must be.
    pub goal_joints: GoalJoints,
}

/// The joints a closed-chain motion ends at (the arms are redundant: many hold the object at
/// its goal pose).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GoalJoints {
    /// Any: only the straight object path is tried.
    Any,
    /// Any, and these hold the object at the goal pose (an IK solution there): the closed-chain
    /// search ends at them when the straight path fails.
    Known(BimanualConfiguration),
    /// These (within [`GOAL_JOINTS_TOLERANCE`]): a straight path that ends elsewhere has failed,
    /// and the search ends at them.
    Required(BimanualConfiguration),
}

/// How far (rad, any joint) a closed-chain motion may end from [`GoalJoints::Required`] joints.
pub const GOAL_JOINTS_TOLERANCE: f64 = 1e-3;

impl GoalJoints {
    fn search_goal(&self) -> Option<BimanualConfiguration> {
        match self {
            Self::Any => None,
            Self::Known(q) | Self::Required(q) => Some(*q),
        }
    }

    /// Why a path ending at `end` does not end where it must, if it does not.
    fn missed_by(&self, end: &BimanualConfiguration) -> Option<RegraspError> {
        let Self::Required(goal) = self else {
            return None;
        };
        let off = max_joint_step(end, goal);
        (off > GOAL_JOINTS_TOLERANCE).then_some(RegraspError::OtherGoalJoints { off })
    }
}

/// MotionPlan for an object held by both grippers (thesis §5.2.4, closed chain): the object's pose
/// path ([`object_pose_path`]) followed by bimanual IK ([`follow_object_path`]), every waypoint
/// collision-free with the object attached and, when `hold` is given, the object stable under
/// gravity. When that straight path fails (or ends in other joints than
/// [`GoalJoints::Required`] ones) and the goal's joints are known, the closed-chain search
/// ([`search_closed_chain`](super::search_closed_chain), the thesis' "project onto the
/// constraint") looks for a path to them under the same checks. The path is then timed, without stops ([`time_parameterise_smooth`]) or stopping at each waypoint
/// ([`time_parameterise`]), whichever is faster and whose timed motion passes the exact check at
/// `settings.verify_resolution`, with the right gripper within `closure_tolerance` of its grasp.
pub fn plan_object_motion(
    scene: &BaxterScene,
    ik: &BimanualIk<ARM_DOF>,
    motion: &ObjectMotion,
    start: &BimanualConfiguration,
    hold: Option<&GravityHold>,
    settings: &MotionSettings,
    rng: &mut impl Rng,
) -> Result<PlannedMotion<{ 2 * ARM_DOF }>, RegraspError> {
    settings.validate()?;
    let mut check = |q: &BimanualConfiguration, pose: &Isometry3<f64>| {
        scene.bimanual_is_valid(q, Some(pose)) && holds(scene, hold, q, pose)
    };
    let straight = follow_straight(ik, motion, start, settings, &mut check, rng).and_then(|path| {
        let end = path.last().copied().unwrap_or(*start);
        motion.goal_joints.missed_by(&end).map_or(Ok(path), Err)
    });
    let path = match straight {
        Ok(path) => path,
        Err(straight) => match motion.goal_joints.search_goal() {
            Some(goal) if settings.closed_chain.search.enabled => {
                let search = &settings.closed_chain.search;
                search_closed_chain(ik, &motion.grasp, start, &goal, search, &mut check, rng)
                    .map_err(|searched| searched_after(straight, searched))?
            }
            _ => return Err(straight),
        },
    };
    let exact = |q: &BimanualConfiguration, pose: &Isometry3<f64>| {
        scene.bimanual_is_valid_exact(q, Some(pose)) && holds(scene, hold, q, pose)
    };
    let trajectory = fastest_valid_timing(scene, motion, &path, settings, exact)?;
    Ok(PlannedMotion {
        path,
        trajectory,
        iterations: 0,
    })
}

/// The faster of the smooth and the stopping timing of `path` whose timed motion passes
/// [`check_closed_chain`] (the first's error when neither does): on a short or jerky path the one
/// trapezoid of the smooth timing can be slower than stopping at each waypoint.
fn fastest_valid_timing(
    scene: &BaxterScene,
    motion: &ObjectMotion,
    path: &[BimanualConfiguration],
    settings: &MotionSettings,
    check: impl Fn(&BimanualConfiguration, &Isometry3<f64>) -> bool,
) -> Result<JointTrajectory<{ 2 * ARM_DOF }>, RegraspError> {
    let velocity = scene.bimanual_velocity_limits();
    let timings = [
        time_parameterise_smooth(path, &velocity, &settings.timing)?,
        time_parameterise(path, &velocity, &settings.timing)?,
    ];
    let mut best: Option<JointTrajectory<{ 2 * ARM_DOF }>> = None;
    let mut first_error = None;
    for trajectory in timings {
        match check_closed_chain(scene, motion, &trajectory, settings, &check) {
            Ok(())
                if best
                    .as_ref()
                    .is_none_or(|b| trajectory.duration() < b.duration()) =>
            {
                best = Some(trajectory);
            }
            Ok(()) => {}
            Err(e) => {
                first_error.get_or_insert(e);
            }
        }
    }
    best.ok_or_else(|| first_error.unwrap_or(RegraspError::TrajectoryRejected { time: 0.0 }))
}

/// Checks the timed curve, which leaves the straight motions between the IK waypoints: every
/// motion between two trajectory points at the resolution, the object placed by the left gripper,
/// the right gripper within `closure_tolerance` of its grasp.
fn check_closed_chain(
    scene: &BaxterScene,
    motion: &ObjectMotion,
    trajectory: &JointTrajectory<{ 2 * ARM_DOF }>,
    settings: &MotionSettings,
    check: impl Fn(&BimanualConfiguration, &Isometry3<f64>) -> bool,
) -> Result<(), RegraspError> {
    let (left_grasp, tolerance) = (
        motion.grasp.left.inverse(),
        settings.closed_chain.closure_tolerance,
    );
    let mut valid = |q: &BimanualConfiguration| {
        let (left, right) = split(q);
        let pose = scene.chain(Arm::Left).pose_unchecked(&left) * left_grasp;
        let right_pose = scene.chain(Arm::Right).pose_unchecked(&right);
        let gap = right_pose.translation.vector - (pose * motion.grasp.right).translation.vector;
        gap.norm() <= tolerance && check(q, &pose)
    };
    match rejected_at(trajectory, settings.verify_resolution, &mut valid) {
        Some(time) => Err(RegraspError::TrajectoryRejected { time }),
        None => Ok(()),
    }
}

/// The straight object pose path from the start pose to the goal pose, followed by bimanual IK.
fn follow_straight(
    ik: &BimanualIk<ARM_DOF>,
    motion: &ObjectMotion,
    start: &BimanualConfiguration,
    settings: &MotionSettings,
    check: impl FnMut(&BimanualConfiguration, &Isometry3<f64>) -> bool,
    rng: &mut impl Rng,
) -> Result<JointPath<{ 2 * ARM_DOF }>, RegraspError> {
    let chain = &settings.closed_chain;
    let poses = object_pose_path(&motion.start_pose, &motion.goal_pose, chain)?;
    follow_object_path(ik, &motion.grasp, &poses, start, chain, check, rng)
}

/// The search's failure, saying that the straight path failed first.
fn searched_after(straight: RegraspError, searched: RegraspError) -> RegraspError {
    RegraspError::ClosedChainSearch {
        straight: straight.to_string(),
        searched: searched.to_string(),
    }
}

fn holds(
    scene: &BaxterScene,
    hold: Option<&GravityHold>,
    q: &BimanualConfiguration,
    pose: &Isometry3<f64>,
) -> bool {
    let Some(hold) = hold else {
        return true;
    };
    let (left, right) = split(q);
    let arms = [
        (scene.chain(Arm::Left), side_of(Arm::Left), &left),
        (scene.chain(Arm::Right), side_of(Arm::Right), &right),
    ];
    hold.arms_hold(pose, &arms).unwrap_or(false)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_load_from_yaml_with_defaults_and_refuse_typos() {
        let text = "rrt: {step_size: 0.3, time_budget: 0.5}\ntiming: {acceleration_limit: 1.0}\n";
        let settings: MotionSettings = serde_norway::from_str(text).unwrap();
        assert_eq!(settings.rrt.step_size, 0.3);
        assert_eq!(settings.rrt.resolution, RrtSettings::default().resolution);
        assert_eq!(settings.timing.acceleration_limit, 1.0);
        let typo = serde_norway::from_str::<MotionSettings>("rrt: {step_sise: 0.3}\n");
        assert!(typo.unwrap_err().to_string().contains("step_sise"));
    }

    #[test]
    fn a_zero_verify_resolution_is_refused() {
        let settings = MotionSettings {
            verify_resolution: 0.0,
            ..MotionSettings::default()
        };
        assert!(matches!(
            settings.validate(),
            Err(RegraspError::BadSetting { .. })
        ));
    }
}
