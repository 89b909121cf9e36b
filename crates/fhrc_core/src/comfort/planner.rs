//! The comfort planners of thesis §7.1 and §7.4.2 (Eq. 7.1, 7.3; table 7.1): the object pose and
//! robot configuration that keep the grasp stable under the operation while the person, choosing
//! their most comfortable posture, is most comfortable.
//!
//! The thesis solved Eq. 7.1 with SLSQP. Its constraints here are not smooth (inverse kinematics
//! succeeds or not, the grasp is stable or not, things collide or not), so this is a multi-start
//! derivative-free search: the (1+1)-CMA-ES of Igel, Suttorp and Hansen (2006), run from feasible
//! starts (searched in parallel rounds and climbed in parallel, each attempt with its own generator
//! drawn in order, so the answer does not depend on the thread count). Because the person chooses their best posture (Eq. 7.3), the maximum over the robot's
//! choices of the maximum over the person's is one joint maximum; the search moves the person
//! (where they stand, their arm, the tool's turn in the hand) and derives the object pose from the
//! tool pose, then the robot's joints by inverse kinematics of its fixed grasps. Cheap terms come
//! first: a candidate that does not improve the comfort is dropped before its collision and
//! stability checks.

use nalgebra::{DVector, Isometry3, Point3, UnitQuaternion, Vector3};
use std::sync::atomic::{AtomicUsize, Ordering};

use rand::{Rng, RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::cma::OnePlusOneCma;
use super::error::{ComfortError, require_finite};
use super::human::{BodyPose, HUMAN_ARM_DOF};
use super::muscular::{Muscular, ToolLoad, hand_wrench, muscular_comfort, ranked_postures};
use super::peripersonal::{nearest_distance, weighted_mean_distance};
use super::scene::ComfortScene;
use crate::graph::{ArmContact, ArmState, Candidate as GraphCandidate};
use crate::robot::ARM_DOF;
use crate::stability::{GraspConfiguration, GripperState, Side, Verdict, check_grasp};
use crate::task::ModelledOperation;

/// Arm postures ranked for the posture library of one request.
const LIBRARY_SAMPLES: usize = 3000;

/// The best of them kept.
const LIBRARY_KEPT: usize = 300;

/// Which planner of table 7.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ComfortPlannerKind {
    /// Eq. 7.1 with both terms (message code 0).
    Comfort,
    /// Muscular comfort only (`w_P = 0`, code 1).
    Muscular,
    /// Peripersonal-space comfort only (`w_M = 0`, code 2).
    Peripersonal,
    /// A random reachable object pose with the first stable robot configuration, then the person's
    /// best posture (the baseline, code 3).
    Random,
}

impl ComfortPlannerKind {
    /// All planners in message-code order.
    pub const ALL: [Self; 4] = [
        Self::Comfort,
        Self::Muscular,
        Self::Peripersonal,
        Self::Random,
    ];

    /// Snake-case name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Comfort => "comfort",
            Self::Muscular => "muscular",
            Self::Peripersonal => "peripersonal",
            Self::Random => "random",
        }
    }

    /// The planner of message code `code`.
    pub fn from_code(code: u8) -> Option<Self> {
        Self::ALL.get(usize::from(code)).copied()
    }
}

/// The weights `w_M`, `w_P` of Eq. 7.2-7.3.
///
/// The thesis weighs both terms equally in its own units, where both span similar ranges (its
/// figures 7.7-7.8: muscular 4-59, peripersonal 20-45). Here muscular comfort (dimensionless)
/// spans about 1-12 over feasible postures and the peripersonal-space metric (metres) about
/// 0.4-0.9, so the default `w_P = 10` per metre gives both terms the same say.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ComfortWeights {
    /// Weight of the muscular comfort.
    pub muscular: f64,
    /// Weight of the peripersonal-space comfort, per metre.
    pub peripersonal: f64,
}

impl Default for ComfortWeights {
    fn default() -> Self {
        Self {
            muscular: 1.0,
            peripersonal: 10.0,
        }
    }
}

impl ComfortWeights {
    /// Non-negative finite weights, not both zero.
    pub fn validate(&self) -> Result<(), ComfortError> {
        let m = require_finite("muscular_weight", self.muscular)?;
        let p = require_finite("peripersonal_weight", self.peripersonal)?;
        if m < 0.0 || p < 0.0 || m + p == 0.0 {
            return Err(ComfortError::invalid(
                "weights",
                "weights must be non-negative and not both zero",
            ));
        }
        Ok(())
    }

    /// The weights a planner optimises with.
    pub fn for_planner(self, kind: ComfortPlannerKind) -> Self {
        match kind {
            ComfortPlannerKind::Muscular => Self {
                peripersonal: 0.0,
                ..self
            },
            ComfortPlannerKind::Peripersonal => Self {
                muscular: 0.0,
                ..self
            },
            _ => self,
        }
    }
}

/// Search settings. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ComfortSettings {
    /// Feasible starts searched from (multi-start, default 4).
    pub starts: usize,
    /// Evolution-strategy steps per start (default 300).
    pub iterations: usize,
    /// Candidates tried to find the starts (default 800).
    pub attempts: usize,
    /// Object poses the random planner draws at most (default 50 000): most random poses are out
    /// of the other arm's reach or out of the person's. The optimisers draw as many when they find
    /// no start otherwise.
    pub random_attempts: usize,
    /// Where random object poses are drawn, a box in `base` (m): Baxter's reach in front of it.
    pub region_min: [f64; 3],
    /// Upper corner of that box.
    pub region_max: [f64; 3],
    /// Tilt of random object poses from the request's start pose, rad (default pi/4).
    pub max_tilt: f64,
    /// Whether a candidate's comfort is compared before its collision and stability checks run
    /// (default true). `false` checks every candidate fully: the baseline of the benchmark.
    pub cheap_terms_first: bool,
}

impl Default for ComfortSettings {
    fn default() -> Self {
        Self {
            starts: 4,
            iterations: 300,
            attempts: 800,
            random_attempts: 50_000,
            region_min: [0.45, -0.45, -0.15],
            region_max: [0.95, 0.45, 0.45],
            max_tilt: std::f64::consts::FRAC_PI_4,
            cheap_terms_first: true,
        }
    }
}

impl ComfortSettings {
    /// Positive counts (at most 10 000 each) and a finite, ordered region.
    pub fn validate(&self) -> Result<(), ComfortError> {
        for (field, value) in [
            ("starts", self.starts),
            ("iterations", self.iterations),
            ("attempts", self.attempts),
            ("random_attempts", self.random_attempts),
        ] {
            if value == 0 || value > 1_000_000 {
                return Err(ComfortError::invalid(field, "must lie in 1..=1000000"));
            }
        }
        let ordered = (0..3).all(|i| self.region_min[i] <= self.region_max[i]);
        let finite = self
            .region_min
            .iter()
            .chain(&self.region_max)
            .all(|v| v.is_finite());
        if !(ordered && finite) {
            return Err(ComfortError::invalid(
                "region",
                "needs finite corners with region_min <= region_max",
            ));
        }
        require_finite("max_tilt", self.max_tilt)?;
        Ok(())
    }
}

/// The robot's grasps, each gripper frame in the object frame (`None`: the arm is free).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeldGrasps {
    /// Left gripper.
    pub left: Option<Isometry3<f64>>,
    /// Right gripper.
    pub right: Option<Isometry3<f64>>,
}

impl HeldGrasps {
    /// The grasps of an operation-graph configuration, which comfort planning moves in the air:
    /// [`ComfortError::Invalid`] for a press, environment contacts, or no grasp at all.
    pub fn of_candidate(candidate: &GraphCandidate) -> Result<Self, ComfortError> {
        let grasp = |arm: &ArmState, side: &str| match arm.contact {
            ArmContact::Free => Ok(None),
            ArmContact::Grasp(pose) => Ok(Some(pose)),
            ArmContact::Press(_) => Err(ComfortError::invalid(
                &format!("configuration.{side}_mode"),
                "comfort optimisation keeps grasps only, not presses",
            )),
        };
        let grasps = Self {
            left: grasp(&candidate.left, "left")?,
            right: grasp(&candidate.right, "right")?,
        };
        if grasps.left.is_none() && grasps.right.is_none() {
            return Err(ComfortError::invalid(
                "configuration",
                "the robot must grasp the object with at least one gripper",
            ));
        }
        if !candidate.environment.is_empty() {
            return Err(ComfortError::invalid(
                "configuration",
                "comfort optimisation moves the object in the air; environment contacts are not kept",
            ));
        }
        Ok(grasps)
    }

    fn sides(&self) -> Vec<(Side, Isometry3<f64>)> {
        [(Side::Left, self.left), (Side::Right, self.right)]
            .into_iter()
            .filter_map(|(side, grasp)| grasp.map(|g| (side, g)))
            .collect()
    }
}

/// A known configuration of the grasps: the object pose and the left and right arms' joints.
pub type StartConfiguration = (Isometry3<f64>, [Option<[f64; ARM_DOF]>; 2]);

/// The start configuration of a candidate: its object pose and the joints of both arms.
pub fn start_of(candidate: &GraphCandidate) -> StartConfiguration {
    (
        candidate.object_pose,
        [candidate.left.joints, candidate.right.joints],
    )
}

/// One request: the operation, the robot's grasps, an optional known configuration to start
/// from (object pose and joints), the weights and the planner.
#[derive(Debug, Clone)]
pub struct ComfortQuery<'a> {
    /// The operation the person applies.
    pub operation: &'a ModelledOperation,
    /// Other operations the grasp must also stay stable for at the chosen pose (the rest of a
    /// plan step applied in the same configuration); their comfort is not optimised.
    pub also_stable: &'a [ModelledOperation],
    /// The grasps kept.
    pub grasps: HeldGrasps,
    /// A configuration of these grasps to start from: object pose and joints (left, right).
    pub start: Option<StartConfiguration>,
    /// Weights.
    pub weights: ComfortWeights,
    /// Planner.
    pub planner: ComfortPlannerKind,
}

/// A planner's answer.
#[derive(Debug, Clone, PartialEq)]
pub struct ComfortPlan {
    /// The object pose in `base`.
    pub object_pose: Isometry3<f64>,
    /// Joint angles of the holding arms.
    pub joints: Vec<(Side, [f64; ARM_DOF])>,
    /// Where the person stands.
    pub body: BodyPose,
    /// The person's arm joints.
    pub human_joints: [f64; HUMAN_ARM_DOF],
    /// The tool's turn about its axis in the hand, rad.
    pub tool_roll: f64,
    /// Muscular comfort (Eq. 7.9).
    pub muscular: f64,
    /// Peripersonal-space comfort (Eq. 7.13), m.
    pub peripersonal: f64,
    /// `w_M muscular + w_P peripersonal` with the request's weights.
    pub comfort: f64,
    /// The stability verdict of the grasp under the operation at this pose, checked afresh.
    pub verdict: Verdict,
    /// Candidate configurations evaluated.
    pub evaluations: usize,
    /// Candidates dropped on the way, by reason.
    pub dropped: Dropped,
}

/// The person's variables.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Posture {
    body: BodyPose,
    q: [f64; HUMAN_ARM_DOF],
    roll: f64,
}

/// A candidate with its cheap terms computed.
#[derive(Debug, Clone)]
struct Candidate {
    posture: Posture,
    object_pose: Isometry3<f64>,
    joints: Vec<(Side, [f64; ARM_DOF])>,
    muscular: Muscular,
    peripersonal_m: f64,
    score: f64,
    /// The person's points off the hand (for the object clearance), in `base`.
    body_points: Vec<Point3<f64>>,
    /// The smallest distance from the person to the robot (Eq. 7.11).
    robot_distance: f64,
}

/// Plans one operation (thesis Eq. 7.1 with Eq. 7.3, or the random baseline).
///
/// Errors: [`ComfortError::Invalid`] for bad weights, settings, grasps or operation;
/// [`ComfortError::Infeasible`] when no start is found within `settings.attempts` object poses
/// (the person cannot reach, or the robot cannot hold the object stably in reach).
pub fn plan_comfort(
    scene: &ComfortScene,
    query: &ComfortQuery<'_>,
    settings: &ComfortSettings,
    rng: &mut impl Rng,
) -> Result<ComfortPlan, ComfortError> {
    query.weights.validate()?;
    settings.validate()?;
    let search = Search::new(scene, query, settings)?;
    let best = match query.planner {
        ComfortPlannerKind::Random => search.random_plan(rng)?,
        _ => search.optimise(rng)?,
    };
    search.finish(best)
}

/// The state of one planning request.
struct Search<'a> {
    scene: &'a ComfortScene,
    query: &'a ComfortQuery<'a>,
    settings: &'a ComfortSettings,
    weights: ComfortWeights,
    tool_in_grip: Isometry3<f64>,
    symmetric: bool,
    load: ToolLoad,
    sides: Vec<(Side, Isometry3<f64>)>,
    evaluations: AtomicUsize,
    rejections: Rejections,
}

/// Why candidates were dropped, counted while searching.
#[derive(Debug, Default)]
struct Rejections {
    person: AtomicUsize,
    robot_ik: AtomicUsize,
    clearance: AtomicUsize,
    collision: AtomicUsize,
    unstable: AtomicUsize,
}

impl Rejections {
    fn count(cell: &AtomicUsize) {
        cell.fetch_add(1, Ordering::Relaxed);
    }

    fn snapshot(&self) -> Dropped {
        let read = |cell: &AtomicUsize| cell.load(Ordering::Relaxed);
        Dropped {
            person: read(&self.person),
            robot_ik: read(&self.robot_ik),
            clearance: read(&self.clearance),
            collision: read(&self.collision),
            unstable: read(&self.unstable),
        }
    }
}

/// How many candidates a search dropped, by reason.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Dropped {
    /// The person cannot reach the tool pose, or cannot apply the force there (`alpha > 1`).
    pub person: usize,
    /// An arm of the robot cannot reach its grasp at the object pose.
    pub robot_ik: usize,
    /// The person comes closer than the clearance to the robot or the object.
    pub clearance: usize,
    /// The robot collides with itself or the object.
    pub collision: usize,
    /// The grasp is not stable under the operation.
    pub unstable: usize,
}

impl std::fmt::Display for Dropped {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "dropped: {} person cannot reach or apply the force, {} robot cannot reach its grasps, \
             {} too close, {} collide, {} unstable",
            self.person, self.robot_ik, self.clearance, self.collision, self.unstable
        )
    }
}

impl<'a> Search<'a> {
    fn new(
        scene: &'a ComfortScene,
        query: &'a ComfortQuery<'a>,
        settings: &'a ComfortSettings,
    ) -> Result<Self, ComfortError> {
        let op = query.operation;
        let tool = scene.human.settings().tools.for_kind(op.operation.kind);
        let sides = query.grasps.sides();
        if sides.is_empty() {
            return Err(ComfortError::invalid(
                "configuration",
                "the robot must hold the object with at least one gripper",
            ));
        }
        let load = ToolLoad::of(&op.model, tool)?;
        Ok(Self {
            scene,
            query,
            settings,
            weights: query.weights.for_planner(query.planner),
            tool_in_grip: tool.in_grip()?,
            symmetric: tool.symmetric,
            load,
            sides,
            evaluations: AtomicUsize::new(0),
            rejections: Rejections::default(),
        })
    }

    fn floor(&self) -> f64 {
        self.scene.human.person().floor()
    }

    fn score(&self, muscular: f64, peripersonal_m: f64) -> f64 {
        self.weights.muscular * muscular + self.weights.peripersonal * peripersonal_m
    }

    /// The tool pose in `base` for a posture.
    fn tool_pose(
        &self,
        posture: &Posture,
    ) -> Result<(Isometry3<f64>, Isometry3<f64>), ComfortError> {
        let body = posture.body.isometry(self.floor());
        let grip = body * self.scene.human.chain().pose(&posture.q)?;
        let roll = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), posture.roll);
        Ok((grip, grip * self.tool_in_grip * roll))
    }

    /// The cheap terms of a posture: the object follows the tool, the robot's joints come from
    /// inverse kinematics seeded with `seeds`. `None` when the person cannot apply the force or
    /// the robot cannot reach its grasps.
    fn evaluate(
        &self,
        posture: Posture,
        seeds: &[(Side, [f64; ARM_DOF])],
        rng: &mut impl Rng,
    ) -> Result<Option<Candidate>, ComfortError> {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        let (grip, tool) = self.tool_pose(&posture)?;
        let body = posture.body.isometry(self.floor());
        let hand = hand_wrench(&grip, &tool, &self.load);
        let muscular = muscular_comfort(&self.scene.human, &body, &posture.q, &hand)?;
        if !muscular.is_feasible() {
            Rejections::count(&self.rejections.person);
            return Ok(None);
        }
        let object_pose = tool * self.query.operation.operation.pose.inverse();
        let Some(joints) = self.robot_joints(&object_pose, seeds, rng) else {
            Rejections::count(&self.rejections.robot_ik);
            return Ok(None);
        };
        self.candidate(posture, object_pose, joints, muscular)
            .map(Some)
    }

    fn candidate(
        &self,
        posture: Posture,
        object_pose: Isometry3<f64>,
        joints: Vec<(Side, [f64; ARM_DOF])>,
        muscular: Muscular,
    ) -> Result<Candidate, ComfortError> {
        let (mut person, hand_points) = self.scene.person_points(&posture.body, &posture.q)?;
        let robot = self.robot_points(&joints)?;
        let distances: Vec<f64> = person.iter().map(|p| nearest_distance(p, &robot)).collect();
        let peripersonal_m = weighted_mean_distance(&distances);
        person.truncate(person.len() - hand_points);
        Ok(Candidate {
            posture,
            object_pose,
            joints,
            score: self.score(muscular.comfort, peripersonal_m),
            muscular,
            peripersonal_m,
            body_points: person,
            robot_distance: distances.iter().copied().fold(f64::INFINITY, f64::min),
        })
    }

    fn robot_points(
        &self,
        joints: &[(Side, [f64; ARM_DOF])],
    ) -> Result<Vec<Point3<f64>>, ComfortError> {
        let q = self.scene.robot_configuration(joints)?;
        let poses = self.scene.robot.link_poses(&q)?;
        Ok(self.scene.robot_points(&poses))
    }

    /// Joints of the holding arms reaching their grasps at `object_pose`, seeded per side.
    fn robot_joints(
        &self,
        object_pose: &Isometry3<f64>,
        seeds: &[(Side, [f64; ARM_DOF])],
        rng: &mut impl Rng,
    ) -> Option<Vec<(Side, [f64; ARM_DOF])>> {
        self.sides
            .iter()
            .map(|(side, grasp)| {
                let seed = seeds.iter().find(|(s, _)| s == side).map(|(_, q)| q);
                let target = object_pose * grasp;
                let arm = self.scene.arm(*side);
                if !arm.may_reach(&target) {
                    return None;
                }
                arm.ik.solve(&target, seed, rng).ok().map(|s| (*side, s.q))
            })
            .collect()
    }

    /// Whether `candidate` is feasible and better than `incumbent`; with `cheap_terms_first` the
    /// comparison runs first and spares the expensive checks of a worse candidate.
    fn accepts(
        &self,
        candidate: &Candidate,
        incumbent: Option<&Candidate>,
    ) -> Result<bool, ComfortError> {
        let better = incumbent.is_none_or(|b| candidate.score > b.score);
        if self.settings.cheap_terms_first && !better {
            return Ok(false);
        }
        let feasible = self.is_feasible(candidate)?;
        Ok(feasible && better)
    }

    /// The expensive constraints: clearances, collisions and the stability of the grasp.
    fn is_feasible(&self, candidate: &Candidate) -> Result<bool, ComfortError> {
        let r = &self.rejections;
        let failed = if !self.keeps_clear(candidate) {
            &r.clearance
        } else if !self.is_collision_free(candidate)? {
            &r.collision
        } else if !self.verdict(candidate)?.is_stable() {
            &r.unstable
        } else {
            return Ok(true);
        };
        Rejections::count(failed);
        Ok(false)
    }

    fn keeps_clear(&self, candidate: &Candidate) -> bool {
        let clearance = self.scene.human.settings().min_clearance;
        if candidate.robot_distance < clearance {
            return false;
        }
        let to_object = candidate.object_pose.inverse();
        candidate
            .body_points
            .iter()
            .all(|p| self.scene.shape.signed_distance(&(to_object * p)) >= clearance)
    }

    fn is_collision_free(&self, candidate: &Candidate) -> Result<bool, ComfortError> {
        let q = self.scene.robot_configuration(&candidate.joints)?;
        let sides: Vec<Side> = candidate.joints.iter().map(|(s, _)| *s).collect();
        self.scene
            .checker(&sides)
            .is_collision_free(&q, Some(&candidate.object_pose))
            .map_err(|e| ComfortError::invalid("robot", &e.to_string()))
    }

    fn verdict(&self, candidate: &Candidate) -> Result<Verdict, ComfortError> {
        let grippers = candidate
            .joints
            .iter()
            .map(|(side, q)| GripperState::from_arm(&self.scene.arm(*side).chain, *side, q))
            .collect::<Result<Vec<_>, _>>()?;
        let config = GraspConfiguration {
            object_pose: candidate.object_pose,
            grippers,
        };
        let mut verdict = Verdict::Stable {
            margin: f64::INFINITY,
        };
        for op in std::iter::once(self.query.operation).chain(self.query.also_stable) {
            let v = check_grasp(
                &config,
                &self.scene.object,
                op,
                &self.scene.limits,
                &self.scene.options,
            )?;
            if !v.is_stable() {
                return Ok(v);
            }
            if v.margin() < verdict.margin() {
                verdict = v;
            }
        }
        Ok(verdict)
    }

    /// Multi-start evolution strategy (the comfort, muscular and peripersonal planners): the
    /// starts are found in order, then climbed in parallel, each with its own generator seeded in
    /// order from `rng` (the answer does not depend on the thread count).
    fn optimise(&self, rng: &mut impl Rng) -> Result<Candidate, ComfortError> {
        let starts: Vec<(Candidate, u64)> = self
            .starts(rng)?
            .into_iter()
            .map(|start| (start, rng.random::<u64>()))
            .collect();
        let climbed: Vec<Candidate> = starts
            .into_par_iter()
            .map(|(start, seed)| self.climb(start, &mut ChaCha8Rng::seed_from_u64(seed)))
            .collect::<Result<_, _>>()?;
        let mut best: Option<Candidate> = None;
        for found in climbed {
            if best.as_ref().is_none_or(|b| found.score > b.score) {
                best = Some(found);
            }
        }
        best.ok_or_else(|| self.infeasible())
    }

    /// (1+1)-CMA-ES ([`OnePlusOneCma`]) over the person's variables, each scaled by
    /// [`Self::mutation_scales`]: the mutation learns the narrow ridges of Eq. 7.9 (where the
    /// force's torques and the arm's weight nearly cancel) from its successful steps.
    fn climb(&self, start: Candidate, rng: &mut impl Rng) -> Result<Candidate, ComfortError> {
        let scales = self.mutation_scales();
        let mut cma = OnePlusOneCma::new(scales.len(), 1.0);
        let mut current = start;
        for _ in 0..self.settings.iterations {
            let (step, shaped) = cma.sample(rng);
            let posture = self.moved(&current.posture, &scales, &step);
            let improved = match self.evaluate(posture, &current.joints, rng)? {
                Some(c) if self.accepts(&c, Some(&current))? => Some(c),
                _ => None,
            };
            cma.update(improved.is_some(), &shaped);
            if let Some(c) = improved {
                current = c;
            }
        }
        Ok(current)
    }

    /// Scale of each of the person's variables in the mutation: body x, y (m), yaw, the arm's
    /// joints and the tool's turn (rad; only a symmetric tool turns).
    fn mutation_scales(&self) -> Vec<f64> {
        let mut scales = vec![0.04, 0.04, 0.08];
        scales.extend([0.06; HUMAN_ARM_DOF]);
        if self.symmetric {
            scales.push(0.15);
        }
        scales
    }

    /// `posture` moved by `step` (in units of `scales`), kept in the standing area and the range
    /// of motion.
    fn moved(&self, posture: &Posture, scales: &[f64], step: &DVector<f64>) -> Posture {
        let person = self.scene.human.person();
        let rom = self.scene.human.settings().range_of_motion.radians();
        let d = |i: usize| scales[i] * step[i];
        let mut next = *posture;
        next.body.x = (next.body.x + d(0)).clamp(person.area_min.x, person.area_max.x);
        next.body.y = (next.body.y + d(1)).clamp(person.area_min.y, person.area_max.y);
        next.body.yaw += d(2);
        for (j, (q, [lo, hi])) in next.q.iter_mut().zip(rom).enumerate() {
            *q = (*q + d(3 + j)).clamp(lo, hi);
        }
        if self.symmetric {
            next.roll += d(3 + HUMAN_ARM_DOF);
        }
        next
    }

    /// Up to `settings.starts` feasible starts: the request's configuration with the person's best
    /// posture there first; then in turn object poses drawn around it with the person's best
    /// posture, and postures drawn around a relaxed working posture at the front of the standing
    /// area with the object following the tool; without any start then, the random planner's draws.
    fn starts(&self, rng: &mut impl Rng) -> Result<Vec<Candidate>, ComfortError> {
        let seeds = self.start_seeds();
        let library = self.posture_library(rng)?;
        let wanted = 2 * self.settings.starts;
        let attempt = |attempt: usize, rng: &mut ChaCha8Rng| match (attempt, &self.query.start) {
            (0, Some((pose, _))) => self.best_response_at(pose, &seeds, rng),
            (a, Some(_)) if a % 4 == 1 => {
                let pose = self.random_object_pose(rng);
                self.best_response_at(&pose, &seeds, rng)
            }
            _ => self.human_first(&library, &seeds, rng),
        };
        let mut starts = in_rounds(self.settings.attempts, wanted, rng, attempt)?;
        if starts.is_empty() {
            starts = self.arm_first_fallback(&seeds, rng)?;
        }
        if starts.is_empty() {
            return Err(self.infeasible());
        }
        starts.sort_by(|a, b| b.score.total_cmp(&a.score));
        starts.truncate(self.settings.starts);
        Ok(starts)
    }

    /// Without any start yet, up to `random_attempts` of the random planner's draws, in rounds of
    /// [`ATTEMPTS_PER_ROUND`] until a round finds some (all of them are kept), so that the
    /// optimisers answer wherever the random planner does (it draws the object pose from the
    /// robot's reachable space, where a turned object may be held).
    fn arm_first_fallback(
        &self,
        seeds: &[(Side, [f64; ARM_DOF])],
        rng: &mut impl Rng,
    ) -> Result<Vec<Candidate>, ComfortError> {
        in_rounds(self.settings.random_attempts, 1, rng, |_, rng| {
            self.arm_first(seeds, rng)
        })
    }

    /// The arm postures of highest muscular comfort for this operation, best first, with the
    /// height of the tool tip above the floor ([`ranked_postures`]: they depend on the arm's
    /// joints only, and the tool's turn about its axis leaves the force and the tip in place), so
    /// postures drawn uniformly over the range of motion are ranked once per request.
    fn posture_library(
        &self,
        rng: &mut impl Rng,
    ) -> Result<Vec<([f64; HUMAN_ARM_DOF], f64)>, ComfortError> {
        let ranked = ranked_postures(
            &self.scene.human,
            &self.tool_in_grip,
            &self.load,
            LIBRARY_SAMPLES,
            rng,
        )?;
        Ok(ranked
            .into_iter()
            .take(LIBRARY_KEPT)
            .map(|p| (p.q, p.tool_height))
            .collect())
    }

    /// A library posture whose tool tip is within 15 cm of the height of the operation at the
    /// start pose (any library posture without a start, or when none is).
    fn library_posture(
        &self,
        library: &[([f64; HUMAN_ARM_DOF], f64)],
        rng: &mut impl Rng,
    ) -> Option<[f64; HUMAN_ARM_DOF]> {
        let height = self.query.start.as_ref().map(|(start, _)| {
            (start * self.query.operation.operation.pose).translation.z - self.floor()
        });
        let near: Vec<&[f64; HUMAN_ARM_DOF]> = library
            .iter()
            .filter(|(_, z)| height.is_none_or(|h| (z - h).abs() < 0.15))
            .map(|(q, _)| q)
            .collect();
        match (near.is_empty(), library.is_empty()) {
            (false, _) => Some(*near[rng.random_range(0..near.len())]),
            (true, false) => Some(library[rng.random_range(0..library.len())].0),
            (true, true) => None,
        }
    }

    /// A random posture (from the library of comfortable ones, or near the working posture),
    /// facing the robot from the front of the standing area and moved towards the operation at
    /// the start pose, if the robot can then hold the object stably.
    fn human_first(
        &self,
        library: &[([f64; HUMAN_ARM_DOF], f64)],
        seeds: &[(Side, [f64; ARM_DOF])],
        rng: &mut impl Rng,
    ) -> Result<Option<Candidate>, ComfortError> {
        let mut posture = self.random_posture(rng);
        if rng.random_bool(0.7)
            && let Some(q) = self.library_posture(library, rng)
        {
            posture.q = q;
        }
        let posture = self.aligned_with_start(posture, rng)?;
        let posture = self.shifted_towards_start(posture, rng)?;
        match self.evaluate(posture, seeds, rng)? {
            Some(c) if self.is_feasible(&c)? => Ok(Some(c)),
            _ => Ok(None),
        }
    }

    /// `count` evenly spread turns of a symmetric tool in the hand, else only `fixed`.
    fn tool_rolls(&self, count: u32, fixed: f64) -> Vec<f64> {
        if !self.symmetric {
            return vec![fixed];
        }
        (0..count)
            .map(|k| f64::from(k) * std::f64::consts::TAU / f64::from(count))
            .collect()
    }

    /// `posture` with the body turned (and the tool turned in the hand, if it may) so that the
    /// object's orientation comes closest to the request's start pose, where the robot is known
    /// to reach its grasps: for each tool turn the best turn about the vertical is the yaw of
    /// `R_start A^-1` (A the object's orientation in the body frame).
    fn aligned_with_start(
        &self,
        mut posture: Posture,
        rng: &mut impl Rng,
    ) -> Result<Posture, ComfortError> {
        let Some((start, _)) = &self.query.start else {
            return Ok(posture);
        };
        let tool_in_body = self.scene.human.chain().pose(&posture.q)? * self.tool_in_grip;
        let op = self.query.operation.operation.pose.rotation;
        let rolls = self.tool_rolls(12, posture.roll);
        let mut best = (f64::INFINITY, posture.body.yaw, posture.roll);
        for roll in rolls {
            let turn = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), roll);
            let in_body = tool_in_body.rotation * turn * op.inverse();
            let m = (start.rotation * in_body.inverse()).to_rotation_matrix();
            let m = m.matrix();
            let yaw = (m[(1, 0)] - m[(0, 1)]).atan2(m[(0, 0)] + m[(1, 1)]);
            let aligned = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw) * in_body;
            let residual = aligned.angle_to(&start.rotation);
            if residual < best.0 {
                best = (residual, yaw, roll);
            }
        }
        posture.body.yaw = best.1 + 0.1 * normal(rng);
        posture.roll = best.2;
        Ok(posture)
    }

    /// `posture` with the body moved on the floor so that the tool tip comes over the operation
    /// at the request's start pose (give or take a few centimetres), within the standing area:
    /// there the robot is known to reach its grasps, only the object's turn differs.
    fn shifted_towards_start(
        &self,
        mut posture: Posture,
        rng: &mut impl Rng,
    ) -> Result<Posture, ComfortError> {
        let Some((start, _)) = &self.query.start else {
            return Ok(posture);
        };
        let target = (start * self.query.operation.operation.pose)
            .translation
            .vector;
        let (_, tool) = self.tool_pose(&posture)?;
        let tip = tool.translation.vector;
        let person = self.scene.human.person();
        posture.body.x = (posture.body.x + target.x - tip.x + 0.05 * normal(rng))
            .clamp(person.area_min.x, person.area_max.x);
        posture.body.y = (posture.body.y + target.y - tip.y + 0.05 * normal(rng))
            .clamp(person.area_min.y, person.area_max.y);
        Ok(posture)
    }

    fn random_posture(&self, rng: &mut impl Rng) -> Posture {
        let human = &self.scene.human;
        let person = human.person();
        let rom = human.settings().range_of_motion.radians();
        let front = (person.area_min.x + 0.4).min(person.area_max.x);
        let x = rng.random_range(person.area_min.x..=front);
        let y = rng.random_range(person.area_min.y..=person.area_max.y);
        let towards_robot = (-y).atan2(-x);
        let working = human.working_posture();
        let q =
            std::array::from_fn(|i| (working[i] + 0.5 * normal(rng)).clamp(rom[i][0], rom[i][1]));
        let roll = if self.symmetric {
            rng.random_range(0.0..std::f64::consts::TAU)
        } else {
            0.0
        };
        Posture {
            body: BodyPose {
                x,
                y,
                yaw: towards_robot + 0.3 * normal(rng),
            },
            q,
            roll,
        }
    }

    /// The random planner (thesis §7.4.2): an object pose drawn in the robot's reachable space
    /// (uniform joint angles of the first holding arm, the object following its grasp), the first
    /// inverse kinematics solution of the other arm, kept when the grasp is stable and nothing
    /// collides, and the person's best posture there (Eq. 7.3); drawn again while the person
    /// cannot apply the operation.
    fn random_plan(&self, rng: &mut impl Rng) -> Result<Candidate, ComfortError> {
        let seeds = self.start_seeds();
        for _ in 0..self.settings.random_attempts {
            if let Some(c) = self.arm_first(&seeds, rng)? {
                return Ok(c);
            }
        }
        Err(self.infeasible())
    }

    /// One draw of the random planner: uniform joint angles of the first holding arm, the object
    /// following its grasp, the other arm by inverse kinematics (seeded with the request's joints,
    /// if any), and the person's best posture there (Eq. 7.3); `None` when any of it fails.
    fn arm_first(
        &self,
        seeds: &[(Side, [f64; ARM_DOF])],
        rng: &mut impl Rng,
    ) -> Result<Option<Candidate>, ComfortError> {
        let (side, grasp) = self.sides[0];
        let arm = self.scene.arm(side);
        let q = arm.ik.random_configuration(rng);
        let pose = arm.chain.pose(&q)? * grasp.inverse();
        let mut seeds: Vec<(Side, [f64; ARM_DOF])> =
            seeds.iter().copied().filter(|(s, _)| *s != side).collect();
        seeds.push((side, q));
        self.best_response_at(&pose, &seeds, rng)
    }

    /// The request's known joints, as inverse kinematics seeds.
    fn start_seeds(&self) -> Vec<(Side, [f64; ARM_DOF])> {
        self.query
            .start
            .as_ref()
            .map(|(_, joints)| known_joints(joints))
            .unwrap_or_default()
    }

    /// At a fixed object pose: the robot's joints (first inverse kinematics solution), then the
    /// person's most comfortable feasible posture over tool turns and body placements (Eq. 7.3).
    fn best_response_at(
        &self,
        object_pose: &Isometry3<f64>,
        seeds: &[(Side, [f64; ARM_DOF])],
        rng: &mut impl Rng,
    ) -> Result<Option<Candidate>, ComfortError> {
        let Some(joints) = self.robot_joints(object_pose, seeds, rng) else {
            Rejections::count(&self.rejections.robot_ik);
            return Ok(None);
        };
        let tool = object_pose * self.query.operation.operation.pose;
        let mut best: Option<Candidate> = None;
        let postures = self.postures_reaching(&tool, rng);
        if postures.is_empty() {
            Rejections::count(&self.rejections.person);
        }
        for posture in postures {
            self.evaluations.fetch_add(1, Ordering::Relaxed);
            let (grip, tool_pose) = self.tool_pose(&posture)?;
            let body = posture.body.isometry(self.floor());
            let hand = hand_wrench(&grip, &tool_pose, &self.load);
            let muscular = muscular_comfort(&self.scene.human, &body, &posture.q, &hand)?;
            if !muscular.is_feasible() {
                Rejections::count(&self.rejections.person);
                continue;
            }
            let c = self.candidate(posture, *object_pose, joints.clone(), muscular)?;
            if self.accepts(&c, best.as_ref())? {
                best = Some(c);
            }
        }
        Ok(best)
    }

    /// Postures whose tool reaches `tool` (in `base`): for each tool turn and body placement
    /// facing the tool, the arm's inverse kinematics, skipped where the grip lies beyond the
    /// arm's reach bound ([`ReachBound`]; most random object poses put it there).
    ///
    /// [`ReachBound`]: crate::robot::ReachBound
    fn postures_reaching(&self, tool: &Isometry3<f64>, rng: &mut impl Rng) -> Vec<Posture> {
        let human = &self.scene.human;
        let rolls = self.tool_rolls(6, 0.0);
        let mut postures = Vec::new();
        for roll in rolls {
            let turn = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), roll);
            let grip = tool * turn.inverse() * self.tool_in_grip.inverse();
            for body in self.placements(&grip.translation.vector) {
                let in_body = body.isometry(self.floor()).inverse() * grip;
                let grip_point = Point3::from(in_body.translation.vector);
                if !human.may_reach(&grip_point) {
                    continue;
                }
                let seed = human.working_posture();
                if let Ok(solution) = human.ik().solve(&in_body, Some(&seed), rng) {
                    postures.push(Posture {
                        body,
                        q: solution.q,
                        roll,
                    });
                }
            }
        }
        postures
    }

    /// Body placements within the standing area with the grip ahead of the shoulder: facing
    /// directions around the one from the area towards the grip, at three horizontal reaches.
    fn placements(&self, grip: &Vector3<f64>) -> Vec<BodyPose> {
        let human = &self.scene.human;
        let person = human.person();
        let centre = (person.area_min.coords + person.area_max.coords) / 2.0;
        let facing = (grip.y - centre.y).atan2(grip.x - centre.x);
        let shoulder = human.shoulder();
        let mut placements = Vec::new();
        for turn in [-0.8, -0.4, 0.0, 0.4, 0.8] {
            let yaw = facing + turn;
            let rotation = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw);
            for fraction in [0.45, 0.6, 0.75] {
                let ahead = Vector3::new(fraction * human.reach(), 0.0, 0.0);
                let offset = rotation * (Vector3::new(shoulder.x, shoulder.y, 0.0) + ahead);
                let x = (grip.x - offset.x).clamp(person.area_min.x, person.area_max.x);
                let y = (grip.y - offset.y).clamp(person.area_min.y, person.area_max.y);
                placements.push(BodyPose { x, y, yaw });
            }
        }
        placements
    }

    /// A pose around the request's start pose (tilted by at most `max_tilt`, turned about the
    /// vertical, moved within the region), or uniform in the region without a start.
    fn random_object_pose(&self, rng: &mut impl Rng) -> Isometry3<f64> {
        let Some((start, _)) = &self.query.start else {
            return self.uniform_object_pose(rng);
        };
        let tilt_axis = Vector3::new(normal(rng), normal(rng), 0.0);
        let tilt = nalgebra::Unit::try_new(tilt_axis, 1e-9)
            .map(|axis| {
                UnitQuaternion::from_axis_angle(
                    &axis,
                    rng.random_range(0.0..=self.settings.max_tilt),
                )
            })
            .unwrap_or_else(UnitQuaternion::identity);
        let yaw = UnitQuaternion::from_axis_angle(
            &Vector3::z_axis(),
            rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
        );
        let mut pose = *start;
        pose.rotation = yaw * tilt * start.rotation;
        pose.translation.vector = self.region_point(rng);
        pose
    }

    /// Uniform position in the region, uniform orientation.
    fn uniform_object_pose(&self, rng: &mut impl Rng) -> Isometry3<f64> {
        let q = nalgebra::Quaternion::new(normal(rng), normal(rng), normal(rng), normal(rng));
        let rotation = UnitQuaternion::try_new(q, 1e-9).unwrap_or_else(UnitQuaternion::identity);
        Isometry3::from_parts(self.region_point(rng).into(), rotation)
    }

    fn region_point(&self, rng: &mut impl Rng) -> Vector3<f64> {
        let (lo, hi) = (self.settings.region_min, self.settings.region_max);
        Vector3::from_fn(|i, _| {
            if hi[i] > lo[i] {
                rng.random_range(lo[i]..=hi[i])
            } else {
                lo[i]
            }
        })
    }

    fn infeasible(&self) -> ComfortError {
        let person = self.scene.human.person();
        let tries = match self.query.planner {
            ComfortPlannerKind::Random => self.settings.random_attempts,
            _ => self.settings.attempts,
        };
        ComfortError::Infeasible(format!(
            "no object pose within {} tries lets the robot hold the object stably while a person of \
             {:.2} m standing in x {:.2}..{:.2}, y {:.2}..{:.2} applies operation {} ({}); {}",
            tries,
            person.height,
            person.area_min.x,
            person.area_max.x,
            person.area_min.y,
            person.area_max.y,
            self.query.operation.index,
            self.query.operation.operation.kind.name(),
            self.rejections.snapshot(),
        ))
    }

    /// The answer, with its stability re-checked.
    fn finish(&self, best: Candidate) -> Result<ComfortPlan, ComfortError> {
        let verdict = self.verdict(&best)?;
        let peripersonal = best.peripersonal_m;
        let w = self.query.weights;
        Ok(ComfortPlan {
            object_pose: best.object_pose,
            joints: best.joints.clone(),
            body: best.posture.body,
            human_joints: best.posture.q,
            tool_roll: best.posture.roll,
            muscular: best.muscular.comfort,
            peripersonal,
            comfort: w.muscular * best.muscular.comfort + w.peripersonal * peripersonal,
            verdict,
            evaluations: self.evaluations.load(Ordering::Relaxed),
            dropped: self.rejections.snapshot(),
        })
    }
}

/// Attempts [`Search::starts`] and its fallback make together, in parallel.
pub const ATTEMPTS_PER_ROUND: usize = 16;

/// Runs `attempt(i, rng)` for `i` in `0..attempts` in rounds of [`ATTEMPTS_PER_ROUND`] solved in
/// parallel, each attempt with its own generator seeded in order from `rng` (the finds do not
/// depend on the thread count), until at least `wanted` were found; the finds in attempt order.
fn in_rounds(
    attempts: usize,
    wanted: usize,
    rng: &mut impl Rng,
    attempt: impl Fn(usize, &mut ChaCha8Rng) -> Result<Option<Candidate>, ComfortError> + Sync,
) -> Result<Vec<Candidate>, ComfortError> {
    let mut found = Vec::new();
    let mut indices = 0..attempts;
    while found.len() < wanted {
        let round: Vec<(usize, u64)> = indices
            .by_ref()
            .take(ATTEMPTS_PER_ROUND)
            .map(|i| (i, rng.random::<u64>()))
            .collect();
        if round.is_empty() {
            break;
        }
        let finds: Vec<Option<Candidate>> = round
            .into_par_iter()
            .map(|(i, seed)| attempt(i, &mut ChaCha8Rng::seed_from_u64(seed)))
            .collect::<Result<_, _>>()?;
        found.extend(finds.into_iter().flatten());
    }
    Ok(found)
}

fn known_joints(joints: &[Option<[f64; ARM_DOF]>; 2]) -> Vec<(Side, [f64; ARM_DOF])> {
    [(Side::Left, joints[0]), (Side::Right, joints[1])]
        .into_iter()
        .filter_map(|(side, q)| q.map(|q| (side, q)))
        .collect()
}

/// A standard normal draw.
fn normal(rng: &mut impl Rng) -> f64 {
    rng.sample(StandardNormal)
}
