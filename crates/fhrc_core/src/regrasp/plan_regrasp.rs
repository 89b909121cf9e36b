//! PlanRegrasp of thesis Algorithm 1 (§5.2.2): build the grasp graph of the start and goal grasps
//! (Fig. 5.6), search it, Connect through the manifold intersections, and on failure remove the
//! failing link and search again, at most `max_attempts` times. The result is one timed trajectory
//! of both arms (14 joints, left then right) with the gripper events along it.
//!
//! Heavy and light objects (thesis Fig. 5.11, table 5.2) need no switch: SampleIntersection tries
//! the object where it is first, so a light object, which one gripper holds alone, is regrasped in
//! place; a heavy one is first moved, by both arms, to a pose where the kept gripper holds it.

use std::time::{Duration, Instant};

use nalgebra::Isometry3;
use rand::Rng;
use serde::{Deserialize, Serialize};

use super::baxter_scene::split;
use super::connect::{ConnectFailure, Connector, GripperAction, Piece};
use super::error::{RegraspError, require_setting};
use super::grasp_graph::{GraspGraph, GraspNode};
use super::motion_plan::MotionSettings;
use super::regrasp_scene::{RegraspScene, RegraspState, arm_of, holding_sides};
use super::sample_intersection::IntersectionSettings;
use super::time_parameterisation::{JointTrajectory, TrajectoryPoint};
use crate::experiments::{EdgeGraspSettings, sample_edge_grasp};
use crate::robot::ARM_DOF;
use crate::stability::Side;
use crate::task::ObjectDescription;
use crate::task::patterns::Board;

/// Settings of [`plan_regrasp`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RegraspSettings {
    /// Grasp sequences tried (Algorithm 1, PlanRegrasp line 5; default 3, thesis §5.3).
    pub max_attempts: usize,
    /// SampleIntersection.
    pub intersection: IntersectionSettings,
    /// MotionPlan within one manifold (each search's time budget is also cut to what is left;
    /// default: the core's with closed-chain rotation steps of 0.05 rad).
    pub motion: MotionSettings,
    /// Time budget of the whole regrasp, s (default 10).
    pub time_budget: f64,
    /// Time the robot stays still while a gripper opens or closes, s (default 0.5).
    pub gripper_time: f64,
    /// Smallest distance between the two grippers of a bimanual grasp, m (default 0.15).
    pub min_gripper_separation: f64,
    /// Largest distance of a start or goal gripper from its grasp at the object pose, m
    /// (default 1e-3).
    pub grasp_tolerance: f64,
    /// Gripper placements sampled per gripper besides the start's and goal's (Algorithm 1,
    /// PlanRegrasp line 1, "sample grasps and build the grasp graph"; thesis Fig. 5.6's `g'`;
    /// default 6): edge grasps on a box object ([`sample_edge_grasp`]), none on other shapes.
    /// A grasp sequence goes through them when the shorter ones have failed.
    pub intermediate_grasps: usize,
    /// Where the intermediate grasps sit on the box's edges.
    pub edge: EdgeGraspSettings,
}

/// The most intermediate grasps per gripper: the grasp graph has about their square of bimanual
/// nodes.
pub const MAX_INTERMEDIATE_GRASPS: usize = 50;

impl Default for RegraspSettings {
    fn default() -> Self {
        Self {
            max_attempts: 3,
            intersection: IntersectionSettings::default(),
            motion: default_motion(),
            time_budget: 10.0,
            gripper_time: 0.5,
            min_gripper_separation: 0.15,
            grasp_tolerance: 1e-3,
            intermediate_grasps: 6,
            edge: EdgeGraspSettings::default(),
        }
    }
}

/// MotionPlan's defaults with closed-chain rotation steps of 0.05 rad (the core's 0.1 rad lets
/// the right gripper turn off its grasp by a few mrad between the IK waypoints when the object
/// turns much).
fn default_motion() -> MotionSettings {
    let mut motion = MotionSettings::default();
    motion.closed_chain.rotation_step = 0.05;
    motion
}

impl RegraspSettings {
    /// Checks every part.
    pub fn validate(&self) -> Result<(), RegraspError> {
        self.intersection.validate()?;
        self.motion.validate()?;
        let positive = |v: f64| v.is_finite() && v > 0.0;
        require_setting(
            self.max_attempts >= 1,
            "max_attempts",
            self.max_attempts as f64,
            ">= 1",
        )?;
        require_setting(
            self.intermediate_grasps <= MAX_INTERMEDIATE_GRASPS,
            "intermediate_grasps",
            self.intermediate_grasps as f64,
            "<= 50 per gripper",
        )?;
        require_setting(
            positive(self.time_budget),
            "time_budget",
            self.time_budget,
            "> 0 s",
        )?;
        let g = self.gripper_time;
        require_setting(g.is_finite() && g >= 0.0, "gripper_time", g, ">= 0 s")?;
        let s = self.min_gripper_separation;
        require_setting(
            s.is_finite() && s >= 0.0,
            "min_gripper_separation",
            s,
            ">= 0 m",
        )?;
        require_setting(
            positive(self.grasp_tolerance),
            "grasp_tolerance",
            self.grasp_tolerance,
            "> 0 m",
        )
    }
}

/// The grasps of a grasp-graph node: `(left, right)`, `<side>_gripper` in the object frame,
/// `None` = that gripper is free.
pub type HeldGrasps = (Option<Isometry3<f64>>, Option<Isometry3<f64>>);

/// A gripper opening or closing at a time along the trajectory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GripperEvent {
    /// The gripper.
    pub side: Side,
    /// Open or close.
    pub action: GripperAction,
    /// Time from the start of the trajectory, s; the robot is still from then for `gripper_time`.
    pub time: f64,
    /// The grasp it closes on (`<side>_gripper` in the object frame); `None` when it opens.
    pub grasp: Option<Isometry3<f64>>,
}

/// Where the time of one regrasp went (thesis table 5.2: SampInt = graph search and intersection
/// sampling, Connect = motion planning), s.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RegraspTimes {
    /// Building and searching the grasp graph.
    pub graph: f64,
    /// SampleIntersection.
    pub sampling: f64,
    /// MotionPlan.
    pub motion: f64,
    /// Everything.
    pub total: f64,
}

/// A planned regrasp.
#[derive(Debug, Clone, PartialEq)]
pub struct RegraspPlan {
    /// Both arms (left then right), from the start configuration to the goal configuration.
    pub trajectory: JointTrajectory<{ 2 * ARM_DOF }>,
    /// The gripper events in time order.
    pub events: Vec<GripperEvent>,
    /// The grasp sequence used, start to goal: `(left, right)` grasps, `None` = free.
    pub grasps: Vec<HeldGrasps>,
    /// The manifold intersections passed through.
    pub waypoints: Vec<RegraspState>,
    /// Grasp sequences tried (1 = the first one connected).
    pub attempts: usize,
    /// Where the time went.
    pub times: RegraspTimes,
}

/// One stretch of a regrasp between gripper events: its trajectory (times from 0) and the
/// grasps held along it.
#[derive(Debug, Clone, PartialEq)]
pub struct RegraspPhase {
    /// The trajectory.
    pub trajectory: JointTrajectory<{ 2 * ARM_DOF }>,
    /// The left gripper's grasp, if it holds the object.
    pub left: Option<Isometry3<f64>>,
    /// The right gripper's grasp.
    pub right: Option<Isometry3<f64>>,
}

impl RegraspPlan {
    /// The plan cut at its gripper events, each stretch with the grasps held along it (the
    /// robot is still at every cut, so each stretch starts and ends at rest).
    pub fn phases(&self, start: &RegraspState) -> Vec<RegraspPhase> {
        let points = &self.trajectory.points;
        let (mut left, mut right) = (start.left, start.right);
        let mut phases = Vec::new();
        let mut from = 0;
        for event in &self.events {
            let to = points
                .iter()
                .position(|p| p.time_from_start >= event.time)
                .unwrap_or(points.len() - 1);
            phases.push(phase(&points[from..=to], left, right));
            from = to;
            let held = match event.action {
                GripperAction::Open => None,
                GripperAction::Close => event.grasp,
            };
            match event.side {
                Side::Left => left = held,
                Side::Right => right = held,
            }
        }
        phases.push(phase(&points[from..], left, right));
        phases
    }
}

fn phase(
    points: &[TrajectoryPoint<{ 2 * ARM_DOF }>],
    left: Option<Isometry3<f64>>,
    right: Option<Isometry3<f64>>,
) -> RegraspPhase {
    let t0 = points.first().map_or(0.0, |p| p.time_from_start);
    let points = points
        .iter()
        .map(|p| TrajectoryPoint {
            time_from_start: p.time_from_start - t0,
            ..*p
        })
        .collect();
    RegraspPhase {
        trajectory: JointTrajectory { points },
        left,
        right,
    }
}

/// PlanRegrasp (thesis Algorithm 1, §5.2.2-5.2.4): the regrasp from `start` to `goal` in `scene`.
///
/// Errors: bad settings; [`RegraspError::BadInput`] for a state holding nothing or not finite, or
/// edge settings that do not fit a box object (its intermediate grasps);
/// [`RegraspError::StartMismatch`] when a state's joints do not put its grippers at its grasps;
/// [`RegraspError::StartInvalid`] / [`RegraspError::GoalInvalid`] for a state in collision, out of
/// limits or not holding the object against gravity; [`RegraspError::NoGraspSequence`] when the
/// grasp graph does not connect them (e.g. both grippers at the same place);
/// [`RegraspError::Timeout`] when `time_budget` runs out; [`RegraspError::NoRegrasp`] when every
/// attempt fails.
///
/// # Complexity
/// A grasp graph of at most `(2 + intermediate_grasps)^2` bimanual nodes; at most `max_attempts`
/// Connects; each tries at most `k` intersections per link, each with a bounded MotionPlan; the
/// whole is bounded by `time_budget`.
pub fn plan_regrasp(
    scene: &RegraspScene,
    start: &RegraspState,
    goal: &RegraspState,
    settings: &RegraspSettings,
    rng: &mut impl Rng,
) -> Result<RegraspPlan, RegraspError> {
    let started = Instant::now();
    settings.validate()?;
    check_state(scene, start, settings, RegraspError::StartInvalid)?;
    check_state(scene, goal, settings, RegraspError::GoalInvalid)?;
    let budget = Duration::from_secs_f64(settings.time_budget);
    let deadline = started + budget;
    let intermediate = intermediate_placements(scene.object(), settings, rng)?;
    let mut graph = build_graph(start, goal, &intermediate, settings.min_gripper_separation);
    let (from, to) = match (
        graph.node_of(start.left.as_ref(), start.right.as_ref()),
        graph.node_of(goal.left.as_ref(), goal.right.as_ref()),
    ) {
        (Some(from), Some(to)) => (from, to),
        _ => return Err(RegraspError::NoGraspSequence),
    };
    let mut times = RegraspTimes {
        graph: started.elapsed().as_secs_f64(),
        ..RegraspTimes::default()
    };
    let mut last: Option<ConnectFailure> = None;
    for attempt in 1..=settings.max_attempts {
        let searched = Instant::now();
        let sequence = graph.shortest_sequence(from, to);
        times.graph += searched.elapsed().as_secs_f64();
        let Some(sequence) = sequence else {
            return Err(no_sequence(last, attempt - 1));
        };
        let mut connector = Connector {
            scene,
            graph: &graph,
            motion: settings.motion,
            intersection: settings.intersection,
            goal,
            deadline,
            rng: &mut *rng,
            sampling_time: 0.0,
            motion_time: 0.0,
        };
        let connected = connector.connect(start, &sequence, 0);
        times.sampling += connector.sampling_time;
        times.motion += connector.motion_time;
        match connected {
            Ok(pieces) => {
                let mut plan = assemble(start, pieces, settings);
                plan.grasps = sequence.iter().map(|n| grasps_of(&graph, *n)).collect();
                plan.attempts = attempt;
                times.total = started.elapsed().as_secs_f64();
                plan.times = times;
                return Ok(plan);
            }
            Err(failure) if failure.timed_out => return Err(RegraspError::Timeout { budget }),
            Err(failure) => {
                if sequence.len() < 2 {
                    return Err(RegraspError::NoRegrasp {
                        attempts: attempt,
                        reason: failure.reason,
                    });
                }
                let link = failure
                    .link
                    .unwrap_or(sequence.len() - 2)
                    .min(sequence.len() - 2);
                graph.remove_link(sequence[link], sequence[link + 1]);
                last = Some(failure);
            }
        }
    }
    Err(RegraspError::NoRegrasp {
        attempts: settings.max_attempts,
        reason: last.map_or_else(String::new, |f| f.reason),
    })
}

fn no_sequence(last: Option<ConnectFailure>, attempts: usize) -> RegraspError {
    match last {
        None => RegraspError::NoGraspSequence,
        Some(failure) => RegraspError::NoRegrasp {
            attempts,
            reason: failure.reason,
        },
    }
}

fn grasps_of(graph: &GraspGraph, node: GraspNode) -> HeldGrasps {
    let at = |side| node.placement(side).map(|i| graph.placements(side)[i]);
    (at(Side::Left), at(Side::Right))
}

/// Gripper placements for the grasp graph besides the start's and goal's (Algorithm 1,
/// PlanRegrasp line 1): `intermediate_grasps` edge grasps per gripper drawn by
/// [`sample_edge_grasp`] when the object is a box board, none otherwise. `[left, right]`.
/// [`RegraspError::BadInput`] when the edge settings do not fit the board.
fn intermediate_placements(
    object: &ObjectDescription,
    settings: &RegraspSettings,
    rng: &mut impl Rng,
) -> Result<[Vec<Isometry3<f64>>; 2], RegraspError> {
    let Ok(board) = Board::from_object(object) else {
        return Ok([Vec::new(), Vec::new()]);
    };
    let mut side = || {
        (0..settings.intermediate_grasps)
            .map(|_| sample_edge_grasp(&board, &settings.edge, rng).map(|g| g.pose))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| RegraspError::BadInput {
                what: "intermediate grasps".into(),
                reason: e.to_string(),
            })
    };
    Ok([side()?, side()?])
}

/// The grasp graph (thesis Fig. 5.6) over the start's, the goal's and the `intermediate`
/// (`[left, right]`) gripper placements, a bimanual grasp kept when its grippers are at least
/// `separation` apart.
fn build_graph(
    start: &RegraspState,
    goal: &RegraspState,
    intermediate: &[Vec<Isometry3<f64>>; 2],
    separation: f64,
) -> GraspGraph {
    let placements = |side| {
        let mut found: Vec<Isometry3<f64>> = Vec::new();
        let extra = &intermediate[usize::from(side == Side::Right)];
        let given = [start.grasp(side), goal.grasp(side)].into_iter().flatten();
        for pose in given.chain(extra.iter().copied()) {
            if !found
                .iter()
                .any(|p| super::grasp_graph::same_placement(p, &pose))
            {
                found.push(pose);
            }
        }
        found
    };
    GraspGraph::new(placements(Side::Left), placements(Side::Right), |l, r| {
        (l.translation.vector - r.translation.vector).norm() >= separation
    })
}

/// Bad input, then the grippers at their grasps, then valid (collision-free, within limits,
/// stable under gravity).
fn check_state(
    scene: &RegraspScene,
    state: &RegraspState,
    settings: &RegraspSettings,
    invalid: RegraspError,
) -> Result<(), RegraspError> {
    let sides = holding_sides(state);
    if sides.is_empty() {
        return Err(RegraspError::BadInput {
            what: "configuration".into(),
            reason: "no gripper holds the object".into(),
        });
    }
    let finite = state.joints.iter().all(|v| v.is_finite())
        && state
            .object_pose
            .translation
            .vector
            .iter()
            .all(|v| v.is_finite())
        && state
            .object_pose
            .rotation
            .coords
            .iter()
            .all(|v| v.is_finite());
    if !finite {
        return Err(RegraspError::BadInput {
            what: "configuration".into(),
            reason: "not finite".into(),
        });
    }
    let baxter = scene.baxter_scene(&state.joints)?;
    let (left, right) = split(&state.joints);
    let mut error: f64 = 0.0;
    for side in &sides {
        let (arm, q) = match side {
            Side::Left => (arm_of(Side::Left), &left),
            Side::Right => (arm_of(Side::Right), &right),
        };
        let gripper = baxter.chain(arm).pose(q)?;
        let target = state.object_pose * state.grasp(*side).unwrap_or_else(Isometry3::identity);
        error = error.max((gripper.translation.vector - target.translation.vector).norm());
    }
    if error > settings.grasp_tolerance {
        return Err(RegraspError::StartMismatch { error });
    }
    if scene.state_is_valid(&baxter, state) {
        Ok(())
    } else {
        Err(invalid)
    }
}

/// The pieces as one trajectory from `start`, a still stretch of `gripper_time` at each event.
fn assemble(start: &RegraspState, pieces: Vec<Piece>, settings: &RegraspSettings) -> RegraspPlan {
    let at_rest = |positions, time| TrajectoryPoint {
        positions,
        velocities: [0.0; 2 * ARM_DOF],
        accelerations: [0.0; 2 * ARM_DOF],
        time_from_start: time,
    };
    let mut points = vec![at_rest(start.joints, 0.0)];
    let (mut events, mut waypoints) = (Vec::new(), Vec::new());
    let period = settings.motion.timing.sample_period;
    for piece in pieces {
        let (end, q) = points
            .last()
            .map(|p| (p.time_from_start, p.positions))
            .unwrap_or((0.0, start.joints));
        match piece {
            Piece::Motion(trajectory) => {
                points.extend(trajectory.points.iter().skip(1).map(|p| TrajectoryPoint {
                    time_from_start: end + p.time_from_start,
                    ..*p
                }));
            }
            Piece::Event(side, action, grasp) => {
                events.push(GripperEvent {
                    side,
                    action,
                    time: end,
                    grasp,
                });
                let steps = (settings.gripper_time / period).ceil() as usize;
                let dt = if steps > 0 {
                    settings.gripper_time / steps as f64
                } else {
                    0.0
                };
                points.extend((1..=steps).map(|i| at_rest(q, end + i as f64 * dt)));
            }
            Piece::Waypoint(state) => waypoints.push(*state),
        }
    }
    RegraspPlan {
        trajectory: JointTrajectory { points },
        events,
        grasps: Vec::new(),
        waypoints,
        attempts: 0,
        times: RegraspTimes::default(),
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::{Point3, Vector3};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::super::grasp_graph::same_placement;
    use super::*;
    use crate::task::ObjectShape;

    fn object(shape: ObjectShape) -> ObjectDescription {
        ObjectDescription {
            name: "board".into(),
            shape,
            mass: 0.2,
            centre_of_mass: Point3::origin(),
            friction: 0.5,
        }
    }

    fn board() -> ObjectDescription {
        object(ObjectShape::Box {
            size: Vector3::new(0.6, 0.4, 0.02),
        })
    }

    fn state(left: Isometry3<f64>, right: Isometry3<f64>) -> RegraspState {
        RegraspState {
            object_pose: Isometry3::identity(),
            joints: [0.0; 2 * ARM_DOF],
            left: Some(left),
            right: Some(right),
        }
    }

    #[test]
    fn intermediate_grasps_lie_on_a_box_and_there_are_none_on_a_cylinder() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let settings = RegraspSettings::default();
        let [left, right] = intermediate_placements(&board(), &settings, &mut rng).unwrap();
        assert_eq!((left.len(), right.len()), (6, 6));
        for grasp in left.iter().chain(&right) {
            let p = grasp.translation.vector;
            assert!(
                p.x.abs() < 0.3 && p.y.abs() < 0.2 && p.z.abs() < 1e-12,
                "{p}"
            );
            // The palm (gripper +z) faces into the board.
            let z = grasp.rotation * Vector3::z();
            assert!(z.dot(&p) < 0.0, "{p} {z}");
        }
        let cylinder = object(ObjectShape::Cylinder {
            radius: 0.2,
            height: 0.02,
        });
        let [left, right] = intermediate_placements(&cylinder, &settings, &mut rng).unwrap();
        assert!(left.is_empty() && right.is_empty());
    }

    #[test]
    fn a_regrasp_whose_direct_links_fail_goes_through_an_intermediate_grasp() {
        let at = |x: f64, y: f64| Isometry3::translation(x, y, 0.0);
        let start = state(at(-0.28, 0.0), at(0.28, 0.0));
        let goal = state(at(-0.28, 0.0), at(0.0, 0.18));
        let intermediate = [vec![at(0.0, -0.18)], vec![at(0.1, -0.18)]];
        let mut graph = build_graph(&start, &goal, &intermediate, 0.15);
        let node = |g: &GraspGraph, s: &RegraspState| {
            g.node_of(s.left.as_ref(), s.right.as_ref()).unwrap()
        };
        let (from, to) = (node(&graph, &start), node(&graph, &goal));
        let direct = graph.shortest_sequence(from, to).unwrap();
        assert_eq!(direct.len(), 3, "{direct:?}");
        // The left gripper cannot keep the object while the right one lets go.
        assert!(graph.remove_link(direct[0], direct[1]));
        let detour = graph.shortest_sequence(from, to).unwrap();
        assert_eq!(detour.len(), 7, "{detour:?}");
        let through = graph.placements(Side::Left)[detour[2].placement(Side::Left).unwrap()];
        assert!(same_placement(&through, &at(0.0, -0.18)), "{detour:?}");
        // Without intermediate grasps there is no other way.
        let mut bare = build_graph(&start, &goal, &[Vec::new(), Vec::new()], 0.15);
        let (from, to) = (node(&bare, &start), node(&bare, &goal));
        let direct = bare.shortest_sequence(from, to).unwrap();
        bare.remove_link(direct[0], direct[1]);
        assert_eq!(bare.shortest_sequence(from, to), None);
    }

    #[test]
    fn too_many_intermediate_grasps_are_refused() {
        let settings = RegraspSettings {
            intermediate_grasps: MAX_INTERMEDIATE_GRASPS + 1,
            ..RegraspSettings::default()
        };
        assert!(matches!(
            settings.validate(),
            Err(RegraspError::BadSetting { .. })
        ));
    }

    #[test]
    fn bad_edge_settings_for_intermediate_grasps_are_refused() {
        let settings = RegraspSettings {
            edge: EdgeGraspSettings {
                corner_margin: 0.5,
                ..EdgeGraspSettings::default()
            },
            ..RegraspSettings::default()
        };
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let refused = intermediate_placements(&board(), &settings, &mut rng);
        assert!(
            matches!(refused, Err(RegraspError::BadInput { .. })),
            "{refused:?}"
        );
        // With no intermediate grasps wanted nothing is drawn, so nothing is refused.
        let none = RegraspSettings {
            intermediate_grasps: 0,
            ..settings
        };
        assert!(intermediate_placements(&board(), &none, &mut rng).is_ok());
    }
}
