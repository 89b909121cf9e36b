//! An independent check of planned trajectories (issue 6, "Done when"): collision-free at a fine
//! resolution, within the joints' position, velocity and acceleration limits, the held object's
//! grasps unchanged and the object stable under gravity at every waypoint.
//!
//! It shares nothing with the planner's own checks but the robot model: joints are found by name in
//! the [`RobotModel`] and limits read from it; kinematics is the model's tree kinematics
//! (not the planner's fixed chains); collisions go through
//! [`CollisionChecker::is_collision_free_naive`] (no bounding-box pre-filter, unlike the planner's
//! [`CollisionChecker::is_collision_free`]); configurations between waypoints are interpolated here.
//! Only the grasp LP of the stability module is the same code (there is one Eq. 4.2).

use std::cmp::Ordering;

use nalgebra::{Isometry3, Point3};
use thiserror::Error;

use super::time_parameterisation::{DEFAULT_ACCELERATION_LIMIT, JointTrajectory};
use crate::robot::collision::CollisionChecker;
use crate::robot::{JointLimits, RobotModel};
use crate::stability::{
    CheckOptions, GraspConfiguration, GripLimits, GripperState, PreparedGrasp, Side,
};
use crate::task::ObjectDescription;

/// Why a trajectory is not executable.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TrajectoryViolation {
    /// The validator's input is wrong (unknown joint, wrong length, no points).
    #[error("bad input: {0}")]
    BadInput(String),
    /// Times do not start at 0, do not increase, or leave a gap longer than the follower's period.
    #[error("waypoint {waypoint}: {reason}")]
    Timing {
        /// The waypoint.
        waypoint: usize,
        /// What is wrong.
        reason: String,
    },
    /// The first or last waypoint is not at rest.
    #[error("waypoint {waypoint} should be at rest")]
    NotAtRest {
        /// The waypoint.
        waypoint: usize,
    },
    /// A joint position beyond the URDF limits.
    #[error("waypoint {waypoint}: {joint} = {value} outside its position limits")]
    PositionLimit {
        /// The waypoint.
        waypoint: usize,
        /// The joint.
        joint: String,
        /// Its position.
        value: f64,
    },
    /// A joint faster than its URDF velocity limit.
    #[error("waypoint {waypoint}: {joint} moves at {value} rad/s, limit {limit}")]
    VelocityLimit {
        /// The waypoint.
        waypoint: usize,
        /// The joint.
        joint: String,
        /// Its speed.
        value: f64,
        /// The limit.
        limit: f64,
    },
    /// A joint accelerating beyond the limit (reported, or between two waypoints).
    #[error("waypoint {waypoint}: {joint} accelerates at {value} rad/s^2, limit {limit}")]
    AccelerationLimit {
        /// The waypoint.
        waypoint: usize,
        /// The joint.
        joint: String,
        /// Its acceleration.
        value: f64,
        /// The limit.
        limit: f64,
    },
    /// Positions do not follow from the velocities between two waypoints.
    #[error(
        "waypoint {waypoint}: {joint} moves {moved} rad but its velocities integrate to {integrated}"
    )]
    Inconsistent {
        /// The later waypoint.
        waypoint: usize,
        /// The joint.
        joint: String,
        /// The position change.
        moved: f64,
        /// The integral of the velocities (trapezoidal).
        integrated: f64,
    },
    /// A collision at a waypoint or between two (`fraction` of the way to the next one).
    #[error("waypoint {waypoint} (+{fraction:.2}): collision {pairs:?}")]
    Collision {
        /// The waypoint.
        waypoint: usize,
        /// Where between it and the next, in [0, 1).
        fraction: f64,
        /// The colliding pairs.
        pairs: Vec<String>,
    },
    /// A gripper left its grasp on the object.
    #[error("waypoint {waypoint}: the {side} gripper is {error:.4} m / rad off its grasp")]
    GraspMoved {
        /// The waypoint.
        waypoint: usize,
        /// The gripper.
        side: Side,
        /// The larger of its position (m) and orientation (rad) errors.
        error: f64,
    },
    /// The grippers do not hold the object against gravity.
    #[error("waypoint {waypoint}: the object is not stable under gravity")]
    Unstable {
        /// The waypoint.
        waypoint: usize,
    },
    /// The robot model, the collision checker or the stability check refused a configuration.
    #[error("waypoint {waypoint}: {message}")]
    Model {
        /// The waypoint.
        waypoint: usize,
        /// The error.
        message: String,
    },
}

/// Tolerances and the limits the URDF does not give.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValidationSettings {
    /// Largest single-joint step between configurations checked for collision, rad (default 0.01).
    pub resolution: f64,
    /// Acceleration limit of every joint, rad/s^2 (default
    /// [`DEFAULT_ACCELERATION_LIMIT`]).
    pub acceleration_limit: f64,
    /// Largest time between waypoints, s (default 0.01: a 100 Hz follower).
    pub max_period: f64,
    /// Relative tolerance on the velocity and acceleration limits (default 1e-6).
    pub tolerance: f64,
    /// Largest drift of a gripper from its grasp, m and rad (default 2e-3).
    pub grasp_tolerance: f64,
}

impl Default for ValidationSettings {
    fn default() -> Self {
        Self {
            resolution: 0.01,
            acceleration_limit: DEFAULT_ACCELERATION_LIMIT,
            max_period: 0.01,
            tolerance: 1e-6,
            grasp_tolerance: 2e-3,
        }
    }
}

/// The object held during the trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct HeldObjectCheck {
    /// Each holding gripper and its pose in the object frame; the first places the object.
    pub grasps: Vec<(Side, Isometry3<f64>)>,
    /// When given, the object must be stable under gravity at every waypoint (Eq. 4.2 with the
    /// weight only) with these grip limits and options.
    pub stability: Option<(ObjectDescription, GripLimits, CheckOptions)>,
}

/// What a trajectory moves, where, and what it must respect.
#[derive(Debug, Clone)]
pub struct TrajectorySpec<'a> {
    /// The scene (its model is the robot's; attach the held object when there is one).
    pub checker: &'a CollisionChecker,
    /// The trajectory's joints by URDF name, in its order.
    pub joint_names: Vec<String>,
    /// The model configuration of every other joint.
    pub rest: Vec<f64>,
    /// The held object, if any.
    pub held: Option<HeldObjectCheck>,
    /// Tolerances.
    pub settings: ValidationSettings,
}

/// A joint of the trajectory: name, model configuration index, limits.
struct SpecJoint<'m> {
    name: &'m str,
    index: usize,
    limits: JointLimits,
}

/// Checks `trajectory` against `spec` independently of the planner (see the module documentation):
/// timing (from 0, increasing, at most `max_period` apart, at rest at both ends), position,
/// velocity and acceleration limits, positions consistent with velocities, no collision at the
/// waypoints nor between them at `resolution`, grasps unchanged and the object stable under gravity.
/// Returns the number of configurations checked for collision.
///
/// # Complexity
/// One naive collision query per checked configuration, one grasp LP per waypoint.
pub fn validate_trajectory<const N: usize>(
    trajectory: &JointTrajectory<N>,
    spec: &TrajectorySpec<'_>,
) -> Result<usize, TrajectoryViolation> {
    validate(trajectory, spec, None)
}

/// [`validate_trajectory`] for a trajectory around an object that rests where it is (on the
/// environment, thesis chapter 6) rather than being held: the checker's object is placed at
/// `object_pose` at every configuration checked (its touch links, the grippers, may touch it;
/// every other link must not).
pub fn validate_trajectory_around<const N: usize>(
    trajectory: &JointTrajectory<N>,
    spec: &TrajectorySpec<'_>,
    object_pose: &Isometry3<f64>,
) -> Result<usize, TrajectoryViolation> {
    validate(trajectory, spec, Some(object_pose))
}

fn validate<const N: usize>(
    trajectory: &JointTrajectory<N>,
    spec: &TrajectorySpec<'_>,
    resting: Option<&Isometry3<f64>>,
) -> Result<usize, TrajectoryViolation> {
    let joints = spec_joints(spec.checker.model(), &spec.joint_names, N)?;
    if spec.rest.len() != spec.checker.model().dof() {
        return Err(TrajectoryViolation::BadInput(
            "rest has the wrong length".into(),
        ));
    }
    check_timing(trajectory, &spec.settings)?;
    check_limits(trajectory, &joints, &spec.settings)?;
    let mut checked = 0;
    for (k, point) in trajectory.points.iter().enumerate() {
        check_held(spec, &joints, &point.positions, k)?;
        let next = trajectory.points.get(k + 1).map(|p| &p.positions);
        checked += check_collisions(spec, &joints, (&point.positions, next), k, resting)?;
    }
    Ok(checked)
}

fn spec_joints<'m>(
    model: &'m RobotModel,
    names: &[String],
    n: usize,
) -> Result<Vec<SpecJoint<'m>>, TrajectoryViolation> {
    if names.len() != n {
        return Err(TrajectoryViolation::BadInput(format!(
            "{} joint names for {n} joints",
            names.len()
        )));
    }
    names
        .iter()
        .map(|name| {
            let joint = model.joint(name);
            match joint.and_then(|j| j.configuration_index.map(|i| (j, i))) {
                Some((joint, index)) => Ok(SpecJoint {
                    name: joint.name.as_str(),
                    index,
                    limits: joint.limits,
                }),
                None => Err(TrajectoryViolation::BadInput(format!(
                    "no movable joint {name}"
                ))),
            }
        })
        .collect()
}

fn check_timing<const N: usize>(
    trajectory: &JointTrajectory<N>,
    settings: &ValidationSettings,
) -> Result<(), TrajectoryViolation> {
    let points = &trajectory.points;
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return Err(TrajectoryViolation::BadInput("no waypoints".into()));
    };
    let timing = |waypoint, reason: &str| TrajectoryViolation::Timing {
        waypoint,
        reason: reason.to_owned(),
    };
    if first.time_from_start != 0.0 {
        return Err(timing(0, "does not start at time 0"));
    }
    for (k, w) in points.windows(2).enumerate() {
        let dt = w[1].time_from_start - w[0].time_from_start;
        if dt.partial_cmp(&0.0) != Some(Ordering::Greater) {
            return Err(timing(k + 1, "time does not increase"));
        }
        if dt > settings.max_period * (1.0 + settings.tolerance) {
            return Err(timing(k + 1, "gap longer than the follower's period"));
        }
    }
    let at_rest = |p: &[f64; N]| p.iter().all(|v| *v == 0.0);
    if !at_rest(&first.velocities) {
        return Err(TrajectoryViolation::NotAtRest { waypoint: 0 });
    }
    if !at_rest(&last.velocities) {
        return Err(TrajectoryViolation::NotAtRest {
            waypoint: points.len() - 1,
        });
    }
    Ok(())
}

fn check_limits<const N: usize>(
    trajectory: &JointTrajectory<N>,
    joints: &[SpecJoint<'_>],
    settings: &ValidationSettings,
) -> Result<(), TrajectoryViolation> {
    for (k, point) in trajectory.points.iter().enumerate() {
        for (j, joint) in joints.iter().enumerate() {
            let values = (
                point.positions[j],
                point.velocities[j],
                point.accelerations[j],
            );
            check_joint(joint, values, k, settings)?;
        }
        if k > 0 {
            check_step(&trajectory.points[k - 1..=k], k, joints, settings)?;
        }
    }
    Ok(())
}

/// One joint's position, velocity and acceleration `(q, v, a)` at waypoint `k`.
fn check_joint(
    joint: &SpecJoint<'_>,
    (q, v, a): (f64, f64, f64),
    k: usize,
    settings: &ValidationSettings,
) -> Result<(), TrajectoryViolation> {
    let (slack, name) = (1.0 + settings.tolerance, joint.name.to_owned());
    let accel = settings.acceleration_limit;
    if !joint.limits.contains(q) {
        return Err(TrajectoryViolation::PositionLimit {
            waypoint: k,
            joint: name,
            value: q,
        });
    }
    if exceeds(v, joint.limits.velocity * slack) {
        return Err(TrajectoryViolation::VelocityLimit {
            waypoint: k,
            joint: name,
            value: v,
            limit: joint.limits.velocity,
        });
    }
    if exceeds(a, accel * slack) {
        return Err(acceleration(k, name, a, accel));
    }
    Ok(())
}

/// Whether `|value|` is above `limit` or not a number.
fn exceeds(value: f64, limit: f64) -> bool {
    !matches!(
        value.abs().partial_cmp(&limit),
        Some(Ordering::Less | Ordering::Equal)
    )
}

fn acceleration(waypoint: usize, joint: String, value: f64, limit: f64) -> TrajectoryViolation {
    TrajectoryViolation::AccelerationLimit {
        waypoint,
        joint,
        value,
        limit,
    }
}

/// The velocity change and the position change between two waypoints.
fn check_step<const N: usize>(
    pair: &[super::time_parameterisation::TrajectoryPoint<N>],
    k: usize,
    joints: &[SpecJoint<'_>],
    settings: &ValidationSettings,
) -> Result<(), TrajectoryViolation> {
    let (p0, p1) = (&pair[0], &pair[1]);
    let dt = p1.time_from_start - p0.time_from_start;
    let accel = settings.acceleration_limit;
    for (j, joint) in joints.iter().enumerate() {
        let dv = p1.velocities[j] - p0.velocities[j];
        if exceeds(dv, accel * dt * (1.0 + settings.tolerance) + 1e-12) {
            return Err(acceleration(k, joint.name.to_owned(), dv / dt, accel));
        }
        // With |q''| <= a, the trapezoidal rule is off by at most a dt^2 / 4.
        let moved = p1.positions[j] - p0.positions[j];
        let integrated = 0.5 * (p0.velocities[j] + p1.velocities[j]) * dt;
        if exceeds(moved - integrated, 0.25 * accel * dt * dt * 1.01 + 1e-9) {
            return Err(TrajectoryViolation::Inconsistent {
                waypoint: k,
                joint: joint.name.to_owned(),
                moved,
                integrated,
            });
        }
    }
    Ok(())
}

/// The model configuration with the trajectory's joints at `positions`.
fn model_configuration(rest: &[f64], joints: &[SpecJoint<'_>], positions: &[f64]) -> Vec<f64> {
    let mut q = rest.to_vec();
    for (joint, &value) in joints.iter().zip(positions) {
        q[joint.index] = value;
    }
    q
}

/// The object's pose from the first grasp's gripper, by the model's tree kinematics.
fn object_pose(
    model: &RobotModel,
    held: &HeldObjectCheck,
    q: &[f64],
) -> Result<Option<Isometry3<f64>>, String> {
    let Some((side, grasp)) = held.grasps.first() else {
        return Ok(None);
    };
    let gripper = model
        .frame_pose(q, side.gripper_frame())
        .map_err(|e| e.to_string())?;
    Ok(Some(gripper * grasp.inverse()))
}

fn check_collisions<const N: usize>(
    spec: &TrajectorySpec<'_>,
    joints: &[SpecJoint<'_>],
    (from, to): (&[f64; N], Option<&[f64; N]>),
    k: usize,
    resting: Option<&Isometry3<f64>>,
) -> Result<usize, TrajectoryViolation> {
    let to = to.unwrap_or(from);
    let step = (0..N).fold(0.0, |m: f64, j| m.max((to[j] - from[j]).abs()));
    let count = ((step / spec.settings.resolution).ceil() as usize).max(1);
    for i in 0..count {
        let fraction = i as f64 / count as f64;
        let positions: Vec<f64> = (0..N)
            .map(|j| from[j] + fraction * (to[j] - from[j]))
            .collect();
        check_configuration(spec, joints, &positions, (k, fraction), resting)?;
    }
    Ok(count)
}

fn check_configuration(
    spec: &TrajectorySpec<'_>,
    joints: &[SpecJoint<'_>],
    positions: &[f64],
    (waypoint, fraction): (usize, f64),
    resting: Option<&Isometry3<f64>>,
) -> Result<(), TrajectoryViolation> {
    let model_error = |message: String| TrajectoryViolation::Model { waypoint, message };
    let q = model_configuration(&spec.rest, joints, positions);
    let model = spec.checker.model();
    let pose = match &spec.held {
        Some(held) => object_pose(model, held, &q).map_err(model_error)?,
        None => resting.copied(),
    };
    let checker = spec.checker;
    let free = checker.is_collision_free_naive(&q, pose.as_ref());
    if free.map_err(|e| model_error(e.to_string()))? {
        return Ok(());
    }
    let pairs = checker
        .colliding_pairs(&q, pose.as_ref())
        .map_err(|e| model_error(e.to_string()))?;
    Err(TrajectoryViolation::Collision {
        waypoint,
        fraction,
        pairs: pairs.iter().map(ToString::to_string).collect(),
    })
}

fn check_held<const N: usize>(
    spec: &TrajectorySpec<'_>,
    joints: &[SpecJoint<'_>],
    positions: &[f64; N],
    waypoint: usize,
) -> Result<(), TrajectoryViolation> {
    let Some(held) = &spec.held else {
        return Ok(());
    };
    let model_error = |message: String| TrajectoryViolation::Model { waypoint, message };
    let model = spec.checker.model();
    let q = model_configuration(&spec.rest, joints, positions);
    let Some(object) = object_pose(model, held, &q).map_err(model_error)? else {
        return Ok(());
    };
    for (side, grasp) in &held.grasps {
        let actual = model
            .frame_pose(&q, side.gripper_frame())
            .map_err(|e| model_error(e.to_string()))?;
        let expected = object * grasp;
        let error = f64::max(
            (actual.translation.vector - expected.translation.vector).norm(),
            actual.rotation.angle_to(&expected.rotation),
        );
        if error > spec.settings.grasp_tolerance {
            return Err(TrajectoryViolation::GraspMoved {
                waypoint,
                side: *side,
                error,
            });
        }
    }
    check_stable(model, held, &object, &q, waypoint)
}

/// Eq. 4.2 with the weight only, gripper states from the model's tree kinematics.
fn check_stable(
    model: &RobotModel,
    held: &HeldObjectCheck,
    object_pose: &Isometry3<f64>,
    q: &[f64],
    waypoint: usize,
) -> Result<(), TrajectoryViolation> {
    let Some((object, limits, options)) = &held.stability else {
        return Ok(());
    };
    let model_error = |message: String| TrajectoryViolation::Model { waypoint, message };
    let grippers = held
        .grasps
        .iter()
        .map(|(side, _)| tree_gripper_state(model, *side, q))
        .collect::<Result<Vec<_>, _>>()
        .map_err(model_error)?;
    let configuration = GraspConfiguration {
        object_pose: *object_pose,
        grippers,
    };
    let gravity_only = CheckOptions {
        include_gravity: true,
        ..*options
    };
    let verdict = PreparedGrasp::new(&configuration, object, limits, &gravity_only)
        .and_then(|p| p.check_wrenches(&[nalgebra::Vector6::zeros()]))
        .map_err(|e| model_error(e.to_string()))?;
    if verdict.is_stable() {
        Ok(())
    } else {
        Err(TrajectoryViolation::Unstable { waypoint })
    }
}

/// The grasp check's view of one Baxter arm from the model's tree kinematics: its joints are
/// `<side>_s0` ... `<side>_w2`.
fn tree_gripper_state(model: &RobotModel, side: Side, q: &[f64]) -> Result<GripperState, String> {
    let frame = side.gripper_frame();
    let error = |e: crate::robot::RobotError| e.to_string();
    let pose = model.frame_pose(q, frame).map_err(error)?;
    let jacobian_all = model
        .frame_jacobian(q, frame, &Point3::origin())
        .map_err(error)?;
    let gravity_all = model.gravity_torques(q).map_err(error)?;
    let mut state = GripperState {
        side,
        pose,
        jacobian: nalgebra::SMatrix::zeros(),
        effort_limit: [0.0; 7],
        gravity_torque: [0.0; 7],
    };
    for (i, suffix) in ["s0", "s1", "e0", "e1", "w0", "w1", "w2"]
        .iter()
        .enumerate()
    {
        let name = format!("{}_{suffix}", side.name());
        let joint = model.joint(&name).ok_or(format!("no joint {name}"))?;
        let column = joint
            .configuration_index
            .ok_or(format!("{name} is fixed"))?;
        state.jacobian.set_column(i, &jacobian_all.column(column));
        state.effort_limit[i] = joint.limits.effort;
        state.gravity_torque[i] = gravity_all[column];
    }
    Ok(state)
}
