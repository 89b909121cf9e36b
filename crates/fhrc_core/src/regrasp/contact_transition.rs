//! The transition between two configurations of a chapter-6 plan (thesis §6.2, Algorithm 2's
//! PlanTransition): the object rests on the environment, and each gripper whose contact changes
//! opens and lifts off, moves collision-free (against the environment, the object where it lies and
//! the other arm), approaches its new contact and closes or presses, while the contacts that remain
//! keep the object stable under gravity (Eq. 4.3 with the weight only). When the object itself
//! moves, both grippers must keep their grasps and carry it (the closed chain of §5.2.4); otherwise
//! the transition is infeasible and Algorithm 2 removes its link and searches again.
//!
//! A free arm (a candidate's `joints: None`) is at [`NEUTRAL_ARM`]. A configuration with no
//! contact at all is the robot's start before it holds anything: the person holds the object until
//! the grippers close, so no stability is asked of the robot then.

use nalgebra::{Isometry3, Translation3, Vector3, Vector6};
use rand::Rng;
use serde::{Deserialize, Serialize};

use super::baxter_scene::{
    BaxterScene, BimanualConfiguration, ObjectPlacement, concat, padded_environment, split,
};
use super::connect::GripperAction;
use super::error::RegraspError;
use super::gravity_hold::GravityHold;
use super::joint_path::motion_is_valid;
use super::motion_plan::JointSpace;
use super::motion_plan::{
    GoalJoints, MotionSettings, ObjectMotion, plan_joint_motion, plan_object_motion,
};
use super::plan_regrasp::GripperEvent;
use super::time_parameterisation::{JointTrajectory, TrajectoryPoint, time_parameterise};
use crate::graph::{ArmContact, ArmState, Candidate};
use crate::robot::collision::{AllowedCollisions, CollisionChecker, Environment, HeldObject};
use crate::robot::{ARM_DOF, Arm, BimanualGrasp, BimanualIk, IkSettings, RobotModel};
use crate::stability::{CheckOptions, GripLimits, PreparedContacts, Side};
use crate::task::ObjectDescription;

/// Baxter's neutral arm pose (`baxter_interface` `move_to_neutral`, the same for both arms): where
/// a free arm rests.
pub const NEUTRAL_ARM: [f64; ARM_DOF] = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];

/// Two object poses within this distance (m) and angle (rad) are the same placement.
const SAME_POSE: f64 = 1e-6;

/// Settings of [`plan_contact_transition`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContactTransitionSettings {
    /// How far a gripper backs off its contact along its -z before moving freely, m (default 0.06).
    pub lift: f64,
    /// Largest joint change of the lift-off or approach, rad (default 0.6): a larger one means the
    /// IK jumped to another branch.
    pub max_lift_jump: f64,
    /// The free motions (RRT-Connect, shortcut, timing).
    pub motion: MotionSettings,
    /// The obstacles are grown by this for the search, m (default 0: the object rests on them, so
    /// a padded table would collide with it; the timed motion is verified at `verify_resolution`).
    pub padding: f64,
}

impl Default for ContactTransitionSettings {
    fn default() -> Self {
        Self {
            lift: 0.06,
            max_lift_jump: 0.6,
            motion: MotionSettings::default(),
            padding: 0.0,
        }
    }
}

/// A planned transition: one 14-joint trajectory (left then right) and the gripper events on it.
#[derive(Debug, Clone, PartialEq)]
pub struct TransitionMotion {
    /// From the `from` configuration's joints to the `to` configuration's.
    pub trajectory: JointTrajectory<{ 2 * ARM_DOF }>,
    /// Opens and closes, at times of trajectory points where the robot is at rest.
    pub events: Vec<GripperEvent>,
}

/// What [`plan_contact_transition`] found: a motion, or why there is none (an outcome, not an
/// error: Algorithm 2 removes the link).
#[derive(Debug, Clone, PartialEq)]
pub enum TransitionOutcome {
    /// The motion.
    Planned(TransitionMotion),
    /// No motion, and why.
    Infeasible(String),
}

/// Baxter, the object and the environment, prepared once per object and environment: collision
/// checkers with the object where each subset of the grippers may touch it (exact and padded), the
/// arms' IK and the object's gravity-only checks.
#[derive(Debug, Clone)]
pub struct ContactTransitionScene {
    /// Index: bit 0 the left gripper may touch the object, bit 1 the right.
    checkers: Vec<CollisionChecker>,
    padded: Vec<CollisionChecker>,
    ik: BimanualIk<ARM_DOF>,
    hold: GravityHold,
    limits: GripLimits,
    options: CheckOptions,
    rest: Vec<f64>,
}

fn touch_index(left: bool, right: bool) -> usize {
    usize::from(left) | (usize::from(right) << 1)
}

impl ContactTransitionScene {
    /// The scene of `object` in `environment`, searched with the boxes grown by `padding`.
    ///
    /// Errors: a model without Baxter's arms, a bad shape or environment.
    pub fn new(
        model: &RobotModel,
        allowed: &AllowedCollisions,
        environment: &Environment,
        object: &ObjectDescription,
        padding: f64,
    ) -> Result<Self, RegraspError> {
        let padded_env = padded_environment(environment, padding);
        let mut checkers = Vec::new();
        let mut padded = Vec::new();
        for index in 0..4 {
            let links: Vec<&str> = [(1, "left_gripper_base"), (2, "right_gripper_base")]
                .into_iter()
                .filter(|(bit, _)| index & bit != 0)
                .map(|(_, l)| l)
                .collect();
            let held = HeldObject::new(object.name.clone(), object.shape.clone(), links);
            checkers.push(CollisionChecker::new(model, allowed, environment)?.with_object(&held)?);
            padded.push(CollisionChecker::new(model, allowed, &padded_env)?.with_object(&held)?);
        }
        Ok(Self {
            checkers,
            padded,
            ik: BimanualIk::baxter(model, IkSettings::default())?,
            hold: GravityHold::thesis(object.clone()),
            limits: GripLimits::thesis(),
            options: CheckOptions::default(),
            rest: model.zero_configuration(),
        })
    }

    /// The exact checker with the grippers of `touching` allowed to touch the object.
    pub fn checker(&self, left: bool, right: bool) -> &CollisionChecker {
        &self.checkers[touch_index(left, right)]
    }

    /// Both arms' IK.
    pub fn ik(&self) -> &BimanualIk<ARM_DOF> {
        &self.ik
    }

    /// The object.
    pub fn object(&self) -> &ObjectDescription {
        self.hold.object()
    }

    /// The model configuration of every joint not planned (head, fingers at zero).
    pub fn rest(&self) -> &[f64] {
        &self.rest
    }

    fn baxter(&self, left: bool, right: bool, joints: &BimanualConfiguration) -> BaxterScene {
        let index = touch_index(left, right);
        let mut q = self.rest.clone();
        let chains = [self.ik.left().chain(), self.ik.right().chain()];
        let (l, r) = split(joints);
        for (chain, values) in chains.into_iter().zip([l, r]) {
            for (&i, &v) in chain.chain().configuration_indices().iter().zip(&values) {
                q[i] = v;
            }
        }
        BaxterScene::new(self.checkers[index].clone(), q)
            .expect("Baxter's scene from Baxter's model")
            .with_search_checker(self.padded[index].clone())
    }

    /// Whether the object at `candidate`'s pose is stable under gravity alone with its contacts
    /// (Eq. 4.3, the weight the only load); `false` with no contact at all.
    pub fn stable_under_gravity(&self, candidate: &Candidate) -> Result<bool, RegraspError> {
        if candidate.environment.is_empty() && candidate.touching_arms().next().is_none() {
            return Ok(false);
        }
        let config = candidate.contact_configuration(self.object().friction);
        let mut prepared =
            PreparedContacts::new(&config, self.object(), &self.limits, &self.options)?;
        Ok(prepared.check_wrenches(&[Vector6::zeros()])?.is_stable())
    }
}

/// Both arms of `candidate`, a free arm at [`NEUTRAL_ARM`].
pub fn full_joints(candidate: &Candidate) -> BimanualConfiguration {
    let arm = |a: &ArmState| a.joints.unwrap_or(NEUTRAL_ARM);
    concat(&arm(&candidate.left), &arm(&candidate.right))
}

fn same_pose(a: &Isometry3<f64>, b: &Isometry3<f64>) -> bool {
    (a.translation.vector - b.translation.vector).norm() <= SAME_POSE
        && a.rotation.angle_to(&b.rotation) <= SAME_POSE
}

fn has_contact(c: &Candidate) -> bool {
    !c.environment.is_empty() || c.touching_arms().next().is_some()
}

/// PlanTransition of Algorithm 2 (thesis §6.2) from `from` to `to` in `scene`: when the object
/// stays where it is, each gripper whose contact (or joints) change opens, lifts off, moves
/// collision-free with RRT-Connect, approaches and closes (`arm_change`), in the first order
/// (left first, or right first) in which the contacts that remain hold the object under gravity;
/// when it moves, both grippers carry it ([`plan_object_motion`]). The trajectory starts at
/// `from`'s joints and ends at `to`'s ([`full_joints`]).
///
/// Errors: bad settings or input; an infeasible transition is [`TransitionOutcome::Infeasible`].
///
/// # Complexity
/// At most two RRT-Connect searches per changing arm and order, bounded by the motion settings.
pub fn plan_contact_transition(
    scene: &ContactTransitionScene,
    from: &Candidate,
    to: &Candidate,
    settings: &ContactTransitionSettings,
    rng: &mut impl Rng,
) -> Result<TransitionOutcome, RegraspError> {
    settings.motion.validate()?;
    if !same_pose(&from.object_pose, &to.object_pose) {
        return carry(scene, from, to, settings, rng);
    }
    let changing: Vec<Side> = [Side::Left, Side::Right]
        .into_iter()
        .filter(|s| arm_changes(from.arm(*s), to.arm(*s)))
        .collect();
    let mut reason = String::from("nothing changes");
    let orders = [changing.clone(), changing.iter().rev().copied().collect()];
    for order in orders.iter().take(if changing.len() > 1 { 2 } else { 1 }) {
        match in_order(scene, from, to, order, settings, rng)? {
            Ok(motion) => return Ok(TransitionOutcome::Planned(motion)),
            Err(why) => reason = why,
        }
    }
    Ok(TransitionOutcome::Infeasible(reason))
}

fn arm_changes(a: &ArmState, b: &ArmState) -> bool {
    let joints = |s: &ArmState| s.joints.unwrap_or(NEUTRAL_ARM);
    let moved = joints(a)
        .iter()
        .zip(joints(b))
        .any(|(x, y)| (x - y).abs() > 1e-9);
    !a.contact.same_as(&b.contact) || moved
}

/// The arms of `order` changed one after the other; `Err(reason)` when one cannot be.
fn in_order(
    scene: &ContactTransitionScene,
    from: &Candidate,
    to: &Candidate,
    order: &[Side],
    settings: &ContactTransitionSettings,
    rng: &mut impl Rng,
) -> Result<Result<TransitionMotion, String>, RegraspError> {
    let handover = !has_contact(from);
    let mut now = from.clone();
    let mut motion = TransitionMotion {
        trajectory: JointTrajectory {
            points: vec![rest_point(&full_joints(from), 0.0)],
        },
        events: Vec::new(),
    };
    for &side in order {
        let mut released = now.clone();
        *arm_mut(&mut released, side) = ArmState::FREE;
        if !handover && !scene.stable_under_gravity(&released)? {
            return Ok(Err(format!(
                "the object is not stable under gravity while the {} gripper moves",
                side.name()
            )));
        }
        let target = *to.arm(side);
        match arm_change(scene, &now, side, &target, settings, rng)? {
            Ok(part) => append(&mut motion, part, side, &now, &target),
            Err(why) => return Ok(Err(why)),
        }
        *arm_mut(&mut now, side) = target;
    }
    Ok(Ok(motion))
}

fn arm_mut(c: &mut Candidate, side: Side) -> &mut ArmState {
    match side {
        Side::Left => &mut c.left,
        Side::Right => &mut c.right,
    }
}

fn arm_of(side: Side) -> Arm {
    match side {
        Side::Left => Arm::Left,
        Side::Right => Arm::Right,
    }
}

/// The three stretches of one arm's change, each timed from rest to rest: lift-off from its old
/// contact (the gripper allowed to touch the object), the free motion (it is not), the approach to
/// its new contact.
fn arm_change(
    scene: &ContactTransitionScene,
    now: &Candidate,
    side: Side,
    target: &ArmState,
    settings: &ContactTransitionSettings,
    rng: &mut impl Rng,
) -> Result<Result<Vec<JointTrajectory<ARM_DOF>>, String>, RegraspError> {
    let arm = arm_of(side);
    let joints = full_joints(now);
    let (start, goal) = (
        arm_joints(&joints, side),
        target.joints.unwrap_or(NEUTRAL_ARM),
    );
    let other_touches = now.arm(other(side)).contact.touches();
    let scenes = |moving: bool| match side {
        Side::Left => scene.baxter(moving, other_touches, &joints),
        Side::Right => scene.baxter(other_touches, moving, &joints),
    };
    let (touching, free) = (scenes(true), scenes(false));
    let pose = now.object_pose;
    let mut ends = |q: &[f64; ARM_DOF], touches: bool| {
        if touches {
            lift_off(scene, &touching, &free, arm, q, &pose, settings, rng)
        } else {
            Some(*q)
        }
    };
    let Some(free_start) = ends(&start, now.arm(side).contact.touches()) else {
        return Ok(Err(format!(
            "the {} gripper cannot lift off its contact",
            side.name()
        )));
    };
    let Some(free_goal) = ends(&goal, target.contact.touches()) else {
        return Ok(Err(format!(
            "the {} gripper cannot approach its contact",
            side.name()
        )));
    };
    let mut stretches = Vec::new();
    if free_start != start {
        stretches.push(straight(&touching, arm, &start, &free_start, settings)?);
    }
    match free_motion(&free, arm, &free_start, &free_goal, &pose, settings, rng) {
        Ok(t) => stretches.push(t),
        Err(e) => return Ok(Err(format!("the {} arm's free motion: {e}", side.name()))),
    }
    if free_goal != goal {
        stretches.push(straight(&touching, arm, &free_goal, &goal, settings)?);
    }
    Ok(Ok(stretches))
}

fn other(side: Side) -> Side {
    match side {
        Side::Left => Side::Right,
        Side::Right => Side::Left,
    }
}

fn arm_joints(joints: &BimanualConfiguration, side: Side) -> [f64; ARM_DOF] {
    let (l, r) = split(joints);
    match side {
        Side::Left => l,
        Side::Right => r,
    }
}

/// The arm's joints with its gripper backed off its contact along its -z (IK seeded at `q`), at
/// `settings.lift`, or 2/3 or 1/3 of it when that collides: within `max_lift_jump` of `q`, free
/// of the object in `free`, and the straight motion from `q` valid in `touching` (the gripper's
/// fingers leave the object).
#[allow(clippy::too_many_arguments)]
fn lift_off(
    scene: &ContactTransitionScene,
    touching: &BaxterScene,
    free: &BaxterScene,
    arm: Arm,
    q: &[f64; ARM_DOF],
    pose: &Isometry3<f64>,
    settings: &ContactTransitionSettings,
    rng: &mut impl Rng,
) -> Option<[f64; ARM_DOF]> {
    let solver = match arm {
        Arm::Left => scene.ik.left(),
        Arm::Right => scene.ik.right(),
    };
    let gripper = solver.chain().pose(q).ok()?;
    let placement = ObjectPlacement::Static(*pose);
    [1.0, 2.0 / 3.0, 1.0 / 3.0].into_iter().find_map(|f| {
        let back =
            Translation3::from(gripper.rotation * Vector3::new(0.0, 0.0, -f * settings.lift));
        let solution = solver.solve(&(back * gripper), Some(q), rng).ok()?.q;
        let jump = solution
            .iter()
            .zip(q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let ok = jump <= settings.max_lift_jump
            && free.arm_is_valid_exact(arm, &solution, &placement, None)
            && straight_is_valid(touching, arm, q, &solution, pose, settings);
        ok.then_some(solution)
    })
}

fn straight_is_valid(
    baxter: &BaxterScene,
    arm: Arm,
    a: &[f64; ARM_DOF],
    b: &[f64; ARM_DOF],
    pose: &Isometry3<f64>,
    settings: &ContactTransitionSettings,
) -> bool {
    let placement = ObjectPlacement::Static(*pose);
    let resolution = settings.motion.verify_resolution;
    motion_is_valid(a, b, resolution, &mut |q| {
        baxter.arm_is_valid_exact(arm, q, &placement, None)
    })
}

fn straight(
    baxter: &BaxterScene,
    arm: Arm,
    a: &[f64; ARM_DOF],
    b: &[f64; ARM_DOF],
    settings: &ContactTransitionSettings,
) -> Result<JointTrajectory<ARM_DOF>, RegraspError> {
    time_parameterise(
        &[*a, *b],
        &baxter.velocity_limits(arm),
        &settings.motion.timing,
    )
}

fn free_motion(
    baxter: &BaxterScene,
    arm: Arm,
    start: &[f64; ARM_DOF],
    goal: &[f64; ARM_DOF],
    pose: &Isometry3<f64>,
    settings: &ContactTransitionSettings,
    rng: &mut impl Rng,
) -> Result<JointTrajectory<ARM_DOF>, RegraspError> {
    let placement = ObjectPlacement::Static(*pose);
    let space = JointSpace {
        bounds: baxter.bounds(arm),
        velocity_limits: baxter.velocity_limits(arm),
    };
    plan_joint_motion(
        start,
        goal,
        &space,
        &settings.motion,
        |q| baxter.arm_is_valid(arm, q, &placement, None),
        |q| baxter.arm_is_valid_exact(arm, q, &placement, None),
        rng,
    )
    .map(|m| m.trajectory)
}

fn rest_point(q: &BimanualConfiguration, time: f64) -> TrajectoryPoint<{ 2 * ARM_DOF }> {
    TrajectoryPoint {
        positions: *q,
        velocities: [0.0; 2 * ARM_DOF],
        accelerations: [0.0; 2 * ARM_DOF],
        time_from_start: time,
    }
}

/// Appends one arm's stretches to `motion` (the other arm still), with its open event before and
/// its close event after.
fn append(
    motion: &mut TransitionMotion,
    stretches: Vec<JointTrajectory<ARM_DOF>>,
    side: Side,
    now: &Candidate,
    target: &ArmState,
) {
    let offset = if side == Side::Left { 0 } else { ARM_DOF };
    let base = motion
        .trajectory
        .points
        .last()
        .expect("a first point")
        .positions;
    if now.arm(side).contact.touches() {
        motion.events.push(event(
            side,
            GripperAction::Open,
            motion.trajectory.duration(),
            None,
        ));
    }
    for stretch in stretches {
        let t0 = motion.trajectory.duration();
        for p in stretch.points.iter().skip(1) {
            let mut point = rest_point(&base, t0 + p.time_from_start);
            point.positions[offset..offset + ARM_DOF].copy_from_slice(&p.positions);
            point.velocities[offset..offset + ARM_DOF].copy_from_slice(&p.velocities);
            point.accelerations[offset..offset + ARM_DOF].copy_from_slice(&p.accelerations);
            motion.trajectory.points.push(point);
        }
    }
    let grasp = match target.contact {
        ArmContact::Grasp(g) | ArmContact::Press(g) => Some(g),
        ArmContact::Free => None,
    };
    if grasp.is_some() {
        motion.events.push(event(
            side,
            GripperAction::Close,
            motion.trajectory.duration(),
            grasp,
        ));
    }
}

fn event(
    side: Side,
    action: GripperAction,
    time: f64,
    grasp: Option<Isometry3<f64>>,
) -> GripperEvent {
    GripperEvent {
        side,
        action,
        time,
        grasp,
    }
}

/// The object moves: both grippers must grasp it in both configurations with the same grasps and
/// carry it along a closed-chain motion that ends at `to`'s joints.
fn carry(
    scene: &ContactTransitionScene,
    from: &Candidate,
    to: &Candidate,
    settings: &ContactTransitionSettings,
    rng: &mut impl Rng,
) -> Result<TransitionOutcome, RegraspError> {
    let grasp = |c: &Candidate, s: Side| match c.arm(s).contact {
        ArmContact::Grasp(g) => Some(g),
        _ => None,
    };
    let kept = |s: Side| from.arm(s).contact.same_as(&to.arm(s).contact);
    let (Some(left), Some(right)) = (grasp(from, Side::Left), grasp(from, Side::Right)) else {
        return Ok(infeasible(
            "the object moves but is not grasped by both grippers",
        ));
    };
    if !(kept(Side::Left) && kept(Side::Right)) {
        return Ok(infeasible("the object moves and the grasps change"));
    }
    let start = full_joints(from);
    let motion = ObjectMotion {
        grasp: BimanualGrasp { left, right },
        start_pose: from.object_pose,
        goal_pose: to.object_pose,
        goal_joints: GoalJoints::Required(full_joints(to)),
    };
    let baxter = scene.baxter(true, true, &start);
    let planned = match plan_object_motion(
        &baxter,
        &scene.ik,
        &motion,
        &start,
        Some(&scene.hold),
        &settings.motion,
        rng,
    ) {
        Ok(p) => p,
        Err(e) => return Ok(infeasible(&format!("carrying the object: {e}"))),
    };
    Ok(TransitionOutcome::Planned(TransitionMotion {
        trajectory: planned.trajectory,
        events: Vec::new(),
    }))
}

fn infeasible(reason: &str) -> TransitionOutcome {
    TransitionOutcome::Infeasible(reason.to_owned())
}

#[cfg(test)]
#[path = "contact_transition_tests.rs"]
mod tests;
