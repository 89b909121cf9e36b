//! Connect of thesis Algorithm 1 (§5.2.4): a depth-first search through the manifold
//! intersections of a grasp sequence, each step a MotionPlan within one grasp manifold.
//!
//! The manifold motions are:
//! - bimanual grasp: the object moved by both arms in a closed chain ([`plan_object_motion`]);
//! - unimanual grasp: the holding arm carries the object ([`plan_arm_motion`] with
//!   [`ObjectPlacement::Carried`], the object stable under gravity), then the free arm goes to its
//!   next grasp with the object still ([`ObjectPlacement::Static`]).
//!
//! A closed-chain motion reaches an object pose, not given joints (the arms are redundant): the
//! intersection where a bimanual grasp is left is where that motion ends, and the last closed-chain
//! motion into the goal is planned backwards from the goal and reversed, so that the regrasp ends
//! exactly at the goal's joints.

use std::time::Instant;

use nalgebra::Isometry3;
use rand::Rng;

use super::baxter_scene::{BaxterScene, BimanualConfiguration, ObjectPlacement, concat};
use super::grasp_graph::{GraspGraph, GraspNode, same_placement};
use super::motion_plan::{
    ArmMotion, GoalJoints, MotionSettings, ObjectMotion, PlannedMotion, plan_arm_motion,
    plan_object_motion,
};
use super::regrasp_scene::{RegraspScene, RegraspState, arm_of};
use super::sample_intersection::{
    IntersectionSettings, IntersectionTally, intersection_at, sample_intersection,
    sample_object_pose,
};
use super::time_parameterisation::{JointTrajectory, TrajectoryPoint};
use crate::robot::{ARM_DOF, Arm, BimanualGrasp};
use crate::stability::Side;

/// Joints closer than this (rad) are the same configuration.
pub(crate) const SAME_JOINTS: f64 = 1e-6;

/// Opening or closing a gripper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GripperAction {
    /// Release the object.
    Open,
    /// Grasp the object.
    Close,
}

/// One step of a regrasp, in order.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Piece {
    /// A timed motion of both arms, starting where the previous piece ended.
    Motion(JointTrajectory<{ 2 * ARM_DOF }>),
    /// A gripper opens or closes (the robot still), with the grasp it closes on.
    Event(Side, GripperAction, Option<Isometry3<f64>>),
    /// A manifold intersection passed through.
    Waypoint(Box<RegraspState>),
}

/// Why Connect failed.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ConnectFailure {
    /// The index in the sequence of the deepest link that failed (`i` for `g_i` -> `g_{i+1}`),
    /// `None` when the last manifold's motion failed.
    pub link: Option<usize>,
    /// Whether the time budget ran out.
    pub timed_out: bool,
    /// What failed last.
    pub reason: String,
}

/// What one Connect works with, and its time accounting (table 5.2's SampInt and Connect).
pub(crate) struct Connector<'a, R: Rng> {
    pub scene: &'a RegraspScene,
    pub graph: &'a GraspGraph,
    pub motion: MotionSettings,
    pub intersection: IntersectionSettings,
    pub goal: &'a RegraspState,
    pub deadline: Instant,
    pub rng: &'a mut R,
    /// Time spent sampling intersections, s.
    pub sampling_time: f64,
    /// Time spent planning motions, s.
    pub motion_time: f64,
}

/// The failure of a step whose SampleIntersection found no candidate that led on.
const NO_INTERSECTION: &str = "no stable intersection of the two manifolds";

impl<R: Rng> Connector<'_, R> {
    /// Connect(`state`, `sequence`, goal): the pieces from `state` (holding `sequence[0]`) to the
    /// goal. `offset` is the index of `sequence[0]` in the whole sequence.
    pub fn connect(
        &mut self,
        state: &RegraspState,
        sequence: &[GraspNode],
        offset: usize,
    ) -> Result<Vec<Piece>, ConnectFailure> {
        self.check_time(offset)?;
        match sequence {
            [] => Err(self.failure(None, "empty grasp sequence")),
            [last] => self.finish(state, *last),
            [here, next, ..] if here.is_bimanual() && !next.is_bimanual() => {
                self.release(state, sequence, offset)
            }
            [here, next, ..] if !here.is_bimanual() && next.is_bimanual() => {
                self.close(state, sequence, offset)
            }
            _ => Err(self.failure(Some(offset), "the grasp sequence does not alternate")),
        }
    }

    fn failure(&self, link: Option<usize>, reason: impl Into<String>) -> ConnectFailure {
        ConnectFailure {
            link,
            timed_out: false,
            reason: reason.into(),
        }
    }

    fn check_time(&self, offset: usize) -> Result<(), ConnectFailure> {
        if Instant::now() >= self.deadline {
            return Err(ConnectFailure {
                link: Some(offset),
                timed_out: true,
                reason: "the time budget ran out".into(),
            });
        }
        Ok(())
    }

    /// The motion settings with the search's time budget cut to what is left.
    fn motion_settings(&self) -> MotionSettings {
        let left = self
            .deadline
            .saturating_duration_since(Instant::now())
            .as_secs_f64();
        let mut settings = self.motion;
        settings.rrt.time_budget = settings.rrt.time_budget.min(left).max(1e-3);
        let search = &mut settings.closed_chain.search;
        search.time_budget = search.time_budget.min(left).max(1e-3);
        settings
    }

    fn placement(&self, side: Side, node: GraspNode) -> Option<Isometry3<f64>> {
        node.placement(side).map(|i| self.graph.placements(side)[i])
    }

    fn bimanual_grasp(&self, node: GraspNode) -> Option<BimanualGrasp> {
        Some(BimanualGrasp {
            left: self.placement(Side::Left, node)?,
            right: self.placement(Side::Right, node)?,
        })
    }

    /// SampleIntersection in two batches: the object where it is first (enough for a light
    /// object), the other `k - 1` only when that one fails, so that a regrasp in place costs one
    /// IK solve. What became of the poses tried is added to `tally`.
    fn intersections(
        &mut self,
        grasp: &BimanualGrasp,
        kept: Side,
        near: &RegraspState,
        batch: usize,
        tally: &mut IntersectionTally,
    ) -> Vec<RegraspState> {
        let started = Instant::now();
        let settings = if batch == 0 {
            IntersectionSettings {
                samples: 1,
                max_draws: 0,
                include_current: true,
                ..self.intersection
            }
        } else {
            IntersectionSettings {
                samples: self.intersection.samples.saturating_sub(1).max(1),
                include_current: false,
                ..self.intersection
            }
        };
        let (found, tried) = sample_intersection(
            self.scene,
            grasp,
            kept,
            near,
            &settings,
            Some(self.deadline),
            self.rng,
        );
        tally.add(&tried);
        self.sampling_time += started.elapsed().as_secs_f64();
        found
    }

    /// Tries `candidates` in order: the first whose `step` and the rest of the search succeed.
    fn first_success(
        &mut self,
        candidates: Vec<RegraspState>,
        link: usize,
        mut step: impl FnMut(&mut Self, &RegraspState) -> Result<Vec<Piece>, ConnectFailure>,
    ) -> Result<Vec<Piece>, ConnectFailure> {
        let mut deepest = self.failure(Some(link), NO_INTERSECTION);
        for candidate in &candidates {
            match step(self, candidate) {
                Ok(pieces) => return Ok(pieces),
                Err(f) if f.timed_out => return Err(f),
                Err(f) => deepest = deeper(deepest, f),
            }
        }
        Err(deepest)
    }

    /// A bimanual grasp left for one of its unimanual grasps: the object moved (or not) to an
    /// intersection where the kept gripper alone holds it, then the other gripper opens.
    fn release(
        &mut self,
        state: &RegraspState,
        sequence: &[GraspNode],
        offset: usize,
    ) -> Result<Vec<Piece>, ConnectFailure> {
        let next = sequence[1];
        let kept = if next.placement(Side::Left).is_some() {
            Side::Left
        } else {
            Side::Right
        };
        let grasp = self
            .bimanual_grasp(sequence[0])
            .ok_or_else(|| self.failure(Some(offset), "not a bimanual grasp"))?;
        let baxter = self.baxter(&state.joints, offset)?;
        let mut last = self.failure(Some(offset), NO_INTERSECTION);
        let mut tally = IntersectionTally::default();
        for batch in 0..2 {
            let mut candidates = self.intersections(&grasp, kept, state, batch, &mut tally);
            nearest_joints_first(&mut candidates, state);
            let tried = self.first_success(candidates, offset, |this, candidate| {
                this.release_at(&baxter, &grasp, state, candidate, sequence, offset)
            });
            match tried {
                Ok(pieces) => return Ok(pieces),
                Err(f) if f.timed_out => return Err(f),
                Err(f) => last = deeper(last, f),
            }
        }
        Err(with_tally(last, &tally))
    }

    /// The closed-chain motion to `candidate`, the release there, and the rest of the search.
    fn release_at(
        &mut self,
        baxter: &BaxterScene,
        grasp: &BimanualGrasp,
        state: &RegraspState,
        candidate: &RegraspState,
        sequence: &[GraspNode],
        offset: usize,
    ) -> Result<Vec<Piece>, ConnectFailure> {
        let kept = if sequence[1].placement(Side::Left).is_some() {
            Side::Left
        } else {
            Side::Right
        };
        let freed = other(kept);
        let known = GoalJoints::Known(candidate.joints);
        let (mut pieces, end) = self.move_object(baxter, grasp, state, candidate, known, offset)?;
        if !self.scene.holds(baxter, &end, &[kept]) {
            return Err(self.failure(Some(offset), "the kept gripper cannot hold it alone"));
        }
        let mut released = end;
        match freed {
            Side::Left => released.left = None,
            Side::Right => released.right = None,
        }
        pieces.push(Piece::Waypoint(Box::new(end)));
        pieces.push(Piece::Event(freed, GripperAction::Open, None));
        pieces.extend(self.connect(&released, &sequence[1..], offset + 1)?);
        Ok(pieces)
    }

    /// The closed-chain motion from `state` to `candidate`'s object pose; the state it ends in.
    /// `goal_joints`: what the motion's last joints must be (see [`GoalJoints`]).
    fn move_object(
        &mut self,
        baxter: &BaxterScene,
        grasp: &BimanualGrasp,
        state: &RegraspState,
        candidate: &RegraspState,
        goal_joints: GoalJoints,
        link: usize,
    ) -> Result<(Vec<Piece>, RegraspState), ConnectFailure> {
        if same_pose(&state.object_pose, &candidate.object_pose) {
            return Ok((Vec::new(), *state));
        }
        let motion = ObjectMotion {
            grasp: *grasp,
            start_pose: state.object_pose,
            goal_pose: candidate.object_pose,
            goal_joints,
        };
        let planned = self.timed_motion(|this| {
            let settings = this.motion_settings();
            let hold = Some(this.scene.hold());
            let ik = this.scene.ik();
            plan_object_motion(
                baxter,
                ik,
                &motion,
                &state.joints,
                hold,
                &settings,
                this.rng,
            )
        });
        let planned = planned.map_err(|e| self.failure(Some(link), e.to_string()))?;
        if let Some(time) = closure_broken(baxter, grasp, &planned.trajectory) {
            let reason =
                format!("the closed chain opens by more than 1 mm / 1 mrad at {time:.2} s");
            return Err(self.failure(Some(link), reason));
        }
        let end = RegraspState {
            object_pose: candidate.object_pose,
            joints: last_positions(&planned.trajectory),
            ..*state
        };
        Ok((vec![Piece::Motion(planned.trajectory)], end))
    }

    fn timed_motion<T>(&mut self, plan: impl FnOnce(&mut Self) -> T) -> T {
        let started = Instant::now();
        let result = plan(self);
        self.motion_time += started.elapsed().as_secs_f64();
        result
    }

    fn baxter(
        &self,
        joints: &BimanualConfiguration,
        link: usize,
    ) -> Result<BaxterScene, ConnectFailure> {
        self.scene
            .baxter_scene(joints)
            .map_err(|e| self.failure(Some(link), e.to_string()))
    }

    /// A unimanual grasp left for a bimanual one: the holding arm carries the object to an
    /// intersection, the free arm goes to its grasp there, the gripper closes.
    fn close(
        &mut self,
        state: &RegraspState,
        sequence: &[GraspNode],
        offset: usize,
    ) -> Result<Vec<Piece>, ConnectFailure> {
        let kept = if state.left.is_some() {
            Side::Left
        } else {
            Side::Right
        };
        let grasp = self
            .bimanual_grasp(sequence[1])
            .ok_or_else(|| self.failure(Some(offset), "not a bimanual grasp"))?;
        let into_goal =
            sequence.len() == 2 && self.goal.left.is_some() && self.goal.right.is_some();
        let mut last = self.failure(Some(offset), NO_INTERSECTION);
        let mut tally = IntersectionTally::default();
        for batch in 0..2 {
            let candidates = if into_goal {
                let (started, motion) = (Instant::now(), self.motion_time);
                let found = self.goal_intersections(&grasp, kept, offset, batch)?;
                // The backward closed chains are motion planning, counted there.
                let sampling = started.elapsed().as_secs_f64() - (self.motion_time - motion);
                self.sampling_time += sampling.max(0.0);
                found
            } else {
                let near = RegraspState {
                    left: Some(grasp.left),
                    right: Some(grasp.right),
                    ..*state
                };
                let found = self.intersections(&grasp, kept, &near, batch, &mut tally);
                found
                    .into_iter()
                    .map(|c| (snap_kept(c, state, kept), None))
                    .collect()
            };
            let (states, finals): (Vec<_>, Vec<_>) = candidates.into_iter().unzip();
            let mut finals = finals.into_iter();
            let tried = self.first_success(states, offset, |this, candidate| {
                let last = finals.next().flatten();
                let mut pieces = this.carry_and_approach(state, candidate, kept, offset)?;
                pieces.push(Piece::Waypoint(Box::new(*candidate)));
                let closed = candidate.grasp(other(kept));
                pieces.push(Piece::Event(other(kept), GripperAction::Close, closed));
                match last {
                    Some(trajectory) => pieces.push(Piece::Motion(trajectory)),
                    None if into_goal => {}
                    None => pieces.extend(this.connect(candidate, &sequence[1..], offset + 1)?),
                }
                Ok(pieces)
            });
            match tried {
                Ok(pieces) => return Ok(pieces),
                Err(f) if f.timed_out => return Err(f),
                Err(f) => last = deeper(last, f),
            }
        }
        Err(with_tally(last, &tally))
    }

    /// Intersections for the last closed chain into the goal: the goal itself (batch 0), or
    /// poses near it reached backwards from the goal, each with the reversed motion into the goal.
    /// A pose the straight object path does not reach is searched for (the closed-chain search)
    /// when its IK solution from the goal's joints is collision-free and held by the kept gripper
    /// alone.
    #[allow(clippy::type_complexity)]
    fn goal_intersections(
        &mut self,
        grasp: &BimanualGrasp,
        kept: Side,
        link: usize,
        batch: usize,
    ) -> Result<Vec<(RegraspState, Option<JointTrajectory<{ 2 * ARM_DOF }>>)>, ConnectFailure> {
        let goal = *self.goal;
        let baxter = self.baxter(&goal.joints, link)?;
        let mut found = Vec::new();
        if batch == 0 {
            if self.scene.holds(&baxter, &goal, &[kept]) {
                found.push((goal, None));
            }
            return Ok(found);
        }
        let kept_grasp = match kept {
            Side::Left => grasp.left,
            Side::Right => grasp.right,
        };
        for _ in 0..self.intersection.max_draws {
            if found.len() + 1 >= self.intersection.samples || Instant::now() >= self.deadline {
                break;
            }
            let pose = sample_object_pose(
                &goal.object_pose,
                &kept_grasp,
                self.scene.hold(),
                &self.intersection,
                self.rng,
            );
            let candidate = RegraspState {
                object_pose: pose,
                ..goal
            };
            let moved = self
                .move_object(&baxter, grasp, &goal, &candidate, GoalJoints::Any, link)
                .or_else(|f| {
                    let solved =
                        intersection_at(self.scene, &baxter, grasp, kept, &goal, &pose, self.rng)
                            .map_err(|_| f)?;
                    let known = GoalJoints::Known(solved.joints);
                    self.move_object(&baxter, grasp, &goal, &candidate, known, link)
                });
            let Ok((pieces, end)) = moved else {
                continue;
            };
            if !self.scene.holds(&baxter, &end, &[kept]) {
                continue;
            }
            let Some(Piece::Motion(backwards)) = pieces.into_iter().next() else {
                continue;
            };
            found.push((end, Some(reversed(&backwards))));
        }
        Ok(found)
    }

    /// Within the unimanual manifold of `kept`: carry the object from `state` to `target`'s pose,
    /// then move the free arm to its grasp at `target`.
    fn carry_and_approach(
        &mut self,
        state: &RegraspState,
        target: &RegraspState,
        kept: Side,
        link: usize,
    ) -> Result<Vec<Piece>, ConnectFailure> {
        let (kept_arm, free_arm) = (arm_of(kept), arm_of(other(kept)));
        let kept_grasp = state
            .grasp(kept)
            .ok_or_else(|| self.failure(Some(link), "the kept gripper holds nothing"))?;
        let mut pieces = Vec::new();
        let mut now = *state;
        if !same_joints(&state.arm(kept_arm), &target.arm(kept_arm)) {
            let motion = ArmMotion {
                arm: kept_arm,
                start: state.arm(kept_arm),
                goal: target.arm(kept_arm),
                placement: ObjectPlacement::Carried(kept_grasp),
                hold: Some(self.scene.hold()),
            };
            let planned = self.arm_motion(&now.joints, &motion, link)?;
            pieces.push(Piece::Motion(expand(
                kept_arm,
                &planned,
                &state.arm(free_arm),
            )));
            now.joints = with_arm(&now.joints, kept_arm, &target.arm(kept_arm));
            now.object_pose = target.object_pose;
        }
        if !same_joints(&now.arm(free_arm), &target.arm(free_arm)) {
            let motion = ArmMotion {
                arm: free_arm,
                start: now.arm(free_arm),
                goal: target.arm(free_arm),
                placement: ObjectPlacement::Static(target.object_pose),
                hold: None,
            };
            let planned = self.arm_motion(&now.joints, &motion, link)?;
            pieces.push(Piece::Motion(expand(
                free_arm,
                &planned,
                &now.arm(kept_arm),
            )));
        }
        Ok(pieces)
    }

    fn arm_motion(
        &mut self,
        joints: &BimanualConfiguration,
        motion: &ArmMotion<'_>,
        link: usize,
    ) -> Result<PlannedMotion<ARM_DOF>, ConnectFailure> {
        let baxter = self.baxter(joints, link)?;
        self.timed_motion(|this| {
            let settings = this.motion_settings();
            plan_arm_motion(&baxter, motion, &settings, this.rng)
        })
        .map_err(|e| self.failure(Some(link), e.to_string()))
    }

    /// The last manifold (`g_ng`, Algorithm 1's Connect lines 1-7): already at the goal, or a
    /// motion within it to the goal.
    fn finish(
        &mut self,
        state: &RegraspState,
        node: GraspNode,
    ) -> Result<Vec<Piece>, ConnectFailure> {
        let goal = *self.goal;
        if same_joints(&state.joints, &goal.joints)
            && same_pose(&state.object_pose, &goal.object_pose)
        {
            return Ok(Vec::new());
        }
        if let Some(grasp) = self.bimanual_grasp(node) {
            // A closed chain reaches the goal pose; it must also end at the goal's joints.
            let baxter = self.baxter(&state.joints, usize::MAX)?;
            let required = GoalJoints::Required(goal.joints);
            let (pieces, _) = self
                .move_object(&baxter, &grasp, state, &goal, required, usize::MAX)
                .map_err(|f| ConnectFailure { link: None, ..f })?;
            return Ok(pieces);
        }
        let kept = if node.placement(Side::Left).is_some() {
            Side::Left
        } else {
            Side::Right
        };
        let target = RegraspState {
            joints: with_arm(&state.joints, arm_of(kept), &goal.arm(arm_of(kept))),
            ..goal
        };
        self.carry_and_approach(state, &target, kept, usize::MAX)
            .map_err(|f| ConnectFailure { link: None, ..f })
    }
}

/// Largest position (m) and orientation (rad) gap of the right gripper from its grasp, the
/// object placed by the left one, along a closed-chain trajectory: the motion core checks the
/// position only, the independent checker both (within 2 mm / 2 mrad).
const CLOSURE_TOLERANCE: f64 = 1e-3;

/// The first time along `trajectory` where the right gripper leaves its grasp by more than
/// [`CLOSURE_TOLERANCE`] in position or orientation.
fn closure_broken(
    baxter: &BaxterScene,
    grasp: &BimanualGrasp,
    trajectory: &JointTrajectory<{ 2 * ARM_DOF }>,
) -> Option<f64> {
    let left_inverse = grasp.left.inverse();
    trajectory.points.iter().find_map(|p| {
        let (left, right) = super::baxter_scene::split(&p.positions);
        let object = baxter.chain(Arm::Left).pose_unchecked(&left) * left_inverse;
        let expected = object * grasp.right;
        let actual = baxter.chain(Arm::Right).pose_unchecked(&right);
        let gap = (actual.translation.vector - expected.translation.vector).norm();
        let turn = actual.rotation.angle_to(&expected.rotation);
        (gap > CLOSURE_TOLERANCE || turn > CLOSURE_TOLERANCE).then_some(p.time_from_start)
    })
}

/// The failure that got further along the sequence (`b` on a tie: the later one).
/// `failure` with the tally of the poses its step's SampleIntersection tried, when it is
/// [`NO_INTERSECTION`].
fn with_tally(mut failure: ConnectFailure, tally: &IntersectionTally) -> ConnectFailure {
    if failure.reason == NO_INTERSECTION && tally.drawn > 0 {
        failure.reason = format!("{NO_INTERSECTION} ({tally})");
    }
    failure
}

fn deeper(a: ConnectFailure, b: ConnectFailure) -> ConnectFailure {
    if b.link.unwrap_or(usize::MAX) >= a.link.unwrap_or(usize::MAX) {
        b
    } else {
        a
    }
}

/// The other gripper.
pub(crate) fn other(side: Side) -> Side {
    match side {
        Side::Left => Side::Right,
        Side::Right => Side::Left,
    }
}

fn same_pose(a: &Isometry3<f64>, b: &Isometry3<f64>) -> bool {
    same_placement(a, b)
}

/// Sorts `candidates` by their largest joint change from `state`, smallest first. The closed chain
/// from `state` is followed by IK seeded at each waypoint: of the intersections of 24 grasp pairs of
/// a 0.2 kg board on Baxter, it reached none of the 35 whose IK solution had turned some joint by
/// 2 rad or more (another IK branch), and 18 of the 22 within 1 rad.
fn nearest_joints_first(candidates: &mut [RegraspState], state: &RegraspState) {
    let change = |c: &RegraspState| {
        c.joints
            .iter()
            .zip(&state.joints)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    };
    candidates.sort_by(|a, b| change(a).total_cmp(&change(b)));
}

fn same_joints(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= SAME_JOINTS)
}

/// `candidate` with the kept arm at `state`'s joints when IK found them again (within 1e-3 rad)
/// at the same pose: no carrying motion for a regrasp in place.
fn snap_kept(mut candidate: RegraspState, state: &RegraspState, kept: Side) -> RegraspState {
    let arm = arm_of(kept);
    let (now, found) = (state.arm(arm), candidate.arm(arm));
    let close = now.iter().zip(found).all(|(a, b)| (a - b).abs() <= 1e-3);
    if close && same_pose(&state.object_pose, &candidate.object_pose) {
        candidate.joints = with_arm(&candidate.joints, arm, &now);
    }
    candidate
}

fn with_arm(
    joints: &BimanualConfiguration,
    arm: Arm,
    values: &[f64; ARM_DOF],
) -> BimanualConfiguration {
    let mut q = *joints;
    let offset = if arm == Arm::Left { 0 } else { ARM_DOF };
    q[offset..offset + ARM_DOF].copy_from_slice(values);
    q
}

fn last_positions(trajectory: &JointTrajectory<{ 2 * ARM_DOF }>) -> BimanualConfiguration {
    trajectory
        .points
        .last()
        .map(|p| p.positions)
        .unwrap_or([0.0; 2 * ARM_DOF])
}

/// A one-arm trajectory as a both-arm one, the other arm still at `other_arm`.
pub(crate) fn expand(
    arm: Arm,
    motion: &PlannedMotion<ARM_DOF>,
    other_arm: &[f64; ARM_DOF],
) -> JointTrajectory<{ 2 * ARM_DOF }> {
    let zero = [0.0; ARM_DOF];
    let both = |moving: &[f64; ARM_DOF], still: &[f64; ARM_DOF]| match arm {
        Arm::Left => concat(moving, still),
        Arm::Right => concat(still, moving),
    };
    let points = motion
        .trajectory
        .points
        .iter()
        .map(|p| TrajectoryPoint {
            positions: both(&p.positions, other_arm),
            velocities: both(&p.velocities, &zero),
            accelerations: both(&p.accelerations, &zero),
            time_from_start: p.time_from_start,
        })
        .collect();
    JointTrajectory { points }
}

/// `trajectory` run backwards: positions in reverse order, velocities negated, accelerations kept
/// (the second derivative does not change sign under time reversal).
pub(crate) fn reversed<const N: usize>(trajectory: &JointTrajectory<N>) -> JointTrajectory<N> {
    let end = trajectory.duration();
    let points = trajectory
        .points
        .iter()
        .rev()
        .map(|p| TrajectoryPoint {
            positions: p.positions,
            velocities: p.velocities.map(|v| -v),
            accelerations: p.accelerations,
            time_from_start: (end - p.time_from_start).max(0.0),
        })
        .collect();
    JointTrajectory { points }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state_with(joints: [f64; 2 * ARM_DOF]) -> RegraspState {
        RegraspState {
            object_pose: Isometry3::identity(),
            joints,
            left: None,
            right: None,
        }
    }

    #[test]
    fn intersections_nearest_in_joints_come_first() {
        let now = state_with([0.0; 2 * ARM_DOF]);
        let moved = |joint: usize, by: f64| {
            let mut joints = [0.1; 2 * ARM_DOF];
            joints[joint] = by;
            state_with(joints)
        };
        // Largest joint changes 2.5, 0.1 and 0.8 rad.
        let mut candidates = vec![moved(13, 2.5), moved(0, -0.1), moved(6, -0.8)];
        nearest_joints_first(&mut candidates, &now);
        let firsts: Vec<f64> = candidates
            .iter()
            .map(|c| c.joints.iter().map(|q| q.abs()).fold(0.0, f64::max))
            .collect();
        assert_eq!(firsts, vec![0.1, 0.8, 2.5]);
    }
}
