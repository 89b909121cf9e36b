//! A ManipulationPlan checked and turned into the stages the bridge runs (thesis 4.3, the
//! interaction loop): for each step, the transition's motion split at its gripper events, the
//! gripper actions, a settle at the configuration, then the person's prompt.
use std::sync::Arc;

use fhrc_msgs::msg::{GripperEvent, ManipulationPlan, Transition};
use fhrc_msgs::trajectory_msgs::JointTrajectory;

use crate::limits::{ARM_JOINTS, ArmJoints};

/// Joint positions of both arms in [`ARM_JOINTS`] order.
pub type ArmPositions = [f64; 14];

/// How far a trajectory's ends may be from the configurations they join, rad.
const END_TOLERANCE: f64 = 0.01;
/// Slack on the velocity a trajectory implies between two points (thinned paths cut corners).
const VELOCITY_SLACK: f64 = 1.1;
/// Most stages a plan may produce.
const MAX_STAGES: usize = 10_000;
/// Most points of one trajectory.
const MAX_POINTS: usize = 100_000;

/// Why a plan cannot be run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct PlanError(pub String);

fn bad(text: impl Into<String>) -> PlanError {
    PlanError(text.into())
}

/// A trajectory of both arms over time, interpolated between its points.
#[derive(Debug, Clone)]
pub struct TimedPath {
    times: Vec<f64>,
    positions: Vec<ArmPositions>,
    velocities: Option<Vec<ArmPositions>>,
}

impl TimedPath {
    /// The trajectory's length, s.
    pub fn duration(&self) -> f64 {
        self.times.last().copied().unwrap_or(0.0)
    }

    /// The first point.
    pub fn first(&self) -> &ArmPositions {
        &self.positions[0]
    }

    /// The last point.
    pub fn last(&self) -> &ArmPositions {
        &self.positions[self.positions.len() - 1]
    }

    /// The positions at `t` s: cubic Hermite between points when they carry velocities, linear
    /// otherwise; held at the ends.
    pub fn sample(&self, t: f64) -> ArmPositions {
        if t <= self.times[0] {
            return *self.first();
        }
        if t >= self.duration() {
            return *self.last();
        }
        let k = self.times.partition_point(|time| *time <= t) - 1;
        let (t0, t1) = (self.times[k], self.times[k + 1]);
        let h = t1 - t0;
        let s = (t - t0) / h;
        let (p0, p1) = (&self.positions[k], &self.positions[k + 1]);
        let mut out = [0.0; 14];
        match &self.velocities {
            Some(v) => {
                let (h00, h10) = (
                    2.0 * s.powi(3) - 3.0 * s * s + 1.0,
                    s.powi(3) - 2.0 * s * s + s,
                );
                let (h01, h11) = (-2.0 * s.powi(3) + 3.0 * s * s, s.powi(3) - s * s);
                for j in 0..14 {
                    out[j] = h00 * p0[j] + h10 * h * v[k][j] + h01 * p1[j] + h11 * h * v[k + 1][j];
                }
            }
            None => {
                for j in 0..14 {
                    out[j] = p0[j] + s * (p1[j] - p0[j]);
                }
            }
        }
        out
    }
}

/// One thing the bridge does.
#[derive(Debug, Clone)]
pub enum Action {
    /// The robot must already be near these positions (a plan without a start motion).
    CheckStart(ArmPositions),
    /// Follow `path` from `from` to `to` s (plan time).
    Move {
        path: Arc<TimedPath>,
        from: f64,
        to: f64,
    },
    /// Command `target` until the robot is there.
    Settle(ArmPositions),
    /// Open or close a gripper (0 left, 1 right) to `position` percent.
    Gripper { side: usize, position: f64 },
    /// Show the step's operations and wait for the person.
    Prompt,
}

/// An action and the plan step it leads to or belongs to.
#[derive(Debug, Clone)]
pub struct Stage {
    /// Index into the plan's steps.
    pub step: usize,
    /// What to do.
    pub action: Action,
}

/// A checked plan.
#[derive(Debug, Clone)]
pub struct Script {
    /// The stages, in order.
    pub stages: Vec<Stage>,
    /// Per step, the operations the person applies there.
    pub step_operations: Vec<Vec<u32>>,
    /// Per step, the instruction for the person.
    pub instructions: Vec<String>,
    /// Which grippers the plan uses (left, right).
    pub grippers_used: [bool; 2],
    /// Total motion time, s of plan time.
    pub motion_time: f64,
}

impl Script {
    /// The plan's steps.
    pub fn total_steps(&self) -> usize {
        self.step_operations.len()
    }

    /// The plan time of motion done before stage `index`, for progress.
    pub fn motion_time_before(&self, index: usize) -> f64 {
        self.stages[..index.min(self.stages.len())]
            .iter()
            .map(|stage| match stage.action {
                Action::Move { from, to, .. } => to - from,
                _ => 0.0,
            })
            .sum()
    }
}

/// Checks `plan` against Baxter's joints and turns it into stages.
pub fn compile(plan: &ManipulationPlan, joints: &ArmJoints) -> Result<Script, PlanError> {
    if plan.steps.is_empty() {
        return Err(bad("the plan has no steps"));
    }
    let configurations = configuration_positions(plan, joints)?;
    let mut script = Script {
        stages: Vec::new(),
        step_operations: plan
            .steps
            .iter()
            .map(|s| s.operation_indices.clone())
            .collect(),
        instructions: plan.steps.iter().map(|s| s.instruction.clone()).collect(),
        grippers_used: [false; 2],
        motion_time: 0.0,
    };
    let mut previous: Option<(usize, ArmPositions)> = None;
    for (k, step) in plan.steps.iter().enumerate() {
        let index = step.configuration_index as usize;
        let target = *configurations.get(index).ok_or_else(|| {
            bad(format!(
                "step {k} names configuration {index}, the plan has {}",
                configurations.len()
            ))
        })?;
        let transition = transition_to(plan, k)?;
        let reached = add_transition(&mut script, k, transition, previous, target, joints)?;
        script.stages.push(Stage {
            step: k,
            action: Action::Settle(reached),
        });
        script.stages.push(Stage {
            step: k,
            action: Action::Prompt,
        });
        previous = Some((index, reached));
        if script.stages.len() > MAX_STAGES {
            return Err(bad(format!("the plan has more than {MAX_STAGES} stages")));
        }
    }
    Ok(script)
}

fn configuration_positions(
    plan: &ManipulationPlan,
    joints: &ArmJoints,
) -> Result<Vec<ArmPositions>, PlanError> {
    plan.configurations
        .iter()
        .enumerate()
        .map(|(c, configuration)| {
            let what = format!("configuration {c} ({:?})", configuration.id);
            let positions = named_positions(
                &configuration.joint_names,
                &configuration.joint_positions,
                &what,
            )?;
            check_limits(&positions, joints, &what)?;
            Ok(positions)
        })
        .collect()
}

/// Positions for the 14 arm joints from named values: NaN for a joint not named (a free arm of a
/// configuration); other joints are ignored.
fn named_positions(
    names: &[String],
    values: &[f64],
    what: &str,
) -> Result<ArmPositions, PlanError> {
    if names.len() != values.len() {
        return Err(bad(format!(
            "{what}: {} joint names but {} positions",
            names.len(),
            values.len()
        )));
    }
    let mut out = [f64::NAN; 14];
    for (name, value) in names.iter().zip(values) {
        if let Some(j) = ArmJoints::index_of(name) {
            if !value.is_finite() {
                return Err(bad(format!("{what}: joint {name} is {value}")));
            }
            out[j] = *value;
        }
    }
    Ok(out)
}

/// Positions for all 14 arm joints from named values (other joints are ignored).
fn arm_positions(names: &[String], values: &[f64], what: &str) -> Result<ArmPositions, PlanError> {
    let out = named_positions(names, values, what)?;
    match out.iter().position(|q| q.is_nan()) {
        Some(j) => Err(bad(format!("{what}: joint {} is missing", ARM_JOINTS[j]))),
        None => Ok(out),
    }
}

fn check_limits(positions: &ArmPositions, joints: &ArmJoints, what: &str) -> Result<(), PlanError> {
    for (j, q) in positions.iter().enumerate() {
        let limits = joints.limits(j);
        if !q.is_nan() && !limits.contains(*q) {
            return Err(bad(format!(
                "{what}: joint {} at {q:.4} rad is outside its limits [{:.4}, {:.4}]",
                ARM_JOINTS[j], limits.lower, limits.upper
            )));
        }
    }
    Ok(())
}

/// The transition that leads to step `k`, if the plan has one.
fn transition_to(plan: &ManipulationPlan, k: usize) -> Result<Option<&Transition>, PlanError> {
    let mut matching = plan.transitions.iter().filter(|t| {
        t.to_step as usize == k
            && if k == 0 {
                t.from_start
            } else {
                !t.from_start && t.from_step as usize + 1 == k
            }
    });
    let first = matching.next();
    if matching.next().is_some() {
        return Err(bad(format!("the plan has two transitions to step {k}")));
    }
    Ok(first)
}

fn add_transition(
    script: &mut Script,
    k: usize,
    transition: Option<&Transition>,
    previous: Option<(usize, ArmPositions)>,
    target: ArmPositions,
    joints: &ArmJoints,
) -> Result<ArmPositions, PlanError> {
    let has_motion = transition.is_some_and(|t| !t.trajectory.points.is_empty());
    if !has_motion {
        if transition.is_some_and(|t| !t.gripper_events.is_empty()) {
            return Err(bad(format!(
                "the transition to step {k} has gripper events but no trajectory"
            )));
        }
        return add_without_motion(script, k, previous, target);
    }
    let transition = transition.expect("has_motion");
    let what = format!("the trajectory to step {k}");
    let path = Arc::new(timed_path(&transition.trajectory, joints, &what)?);
    if let Some((_, from)) = previous {
        check_near(
            path.first(),
            &from,
            &format!("{what} starts"),
            "the previous step",
        )?;
    }
    check_near(
        path.last(),
        &target,
        &format!("{what} ends"),
        "its configuration",
    )?;
    let events = gripper_events(&transition.gripper_events, path.duration(), &what)?;
    let mut from = 0.0;
    for (time, side, position) in events {
        push_move(script, k, &path, from, time);
        script.grippers_used[side] = true;
        script.stages.push(Stage {
            step: k,
            action: Action::Gripper { side, position },
        });
        from = time;
    }
    push_move(script, k, &path, from, path.duration());
    script.motion_time += path.duration();
    Ok(*path.last())
}

/// A step reached without motion: the robot must be there already. Returns the positions held
/// there (NaN for a free arm's joints at the first step: they stay where they are).
fn add_without_motion(
    script: &mut Script,
    k: usize,
    previous: Option<(usize, ArmPositions)>,
    target: ArmPositions,
) -> Result<ArmPositions, PlanError> {
    match previous {
        None => {
            script.stages.push(Stage {
                step: k,
                action: Action::CheckStart(target),
            });
            Ok(target)
        }
        Some((_, from)) if max_distance(&from, &target) <= END_TOLERANCE => Ok(from),
        Some((index, _)) => Err(bad(format!(
            "step {k} changes the robot's configuration (from configuration {index}) but the plan has \
             no trajectory for it: plan with plan_motions"
        ))),
    }
}

fn push_move(script: &mut Script, k: usize, path: &Arc<TimedPath>, from: f64, to: f64) {
    if to > from {
        script.stages.push(Stage {
            step: k,
            action: Action::Move {
                path: Arc::clone(path),
                from,
                to,
            },
        });
    }
}

fn check_near(
    a: &ArmPositions,
    b: &ArmPositions,
    what: &str,
    other: &str,
) -> Result<(), PlanError> {
    let distance = max_distance(a, b);
    if distance > END_TOLERANCE {
        return Err(bad(format!(
            "{what} {distance:.4} rad away from {other} (tolerance {END_TOLERANCE})"
        )));
    }
    Ok(())
}

/// The largest joint distance between two positions, rad; joints NaN on either side (free)
/// are skipped.
pub fn max_distance(a: &ArmPositions, b: &ArmPositions) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn timed_path(
    trajectory: &JointTrajectory,
    joints: &ArmJoints,
    what: &str,
) -> Result<TimedPath, PlanError> {
    if trajectory.points.len() > MAX_POINTS {
        return Err(bad(format!("{what} has more than {MAX_POINTS} points")));
    }
    let mut times = Vec::with_capacity(trajectory.points.len());
    let mut positions = Vec::with_capacity(trajectory.points.len());
    let mut velocities = Vec::with_capacity(trajectory.points.len());
    for (i, point) in trajectory.points.iter().enumerate() {
        let at = format!("{what}, point {i}");
        let time = point.time_from_start.as_secs_f64();
        if !time.is_finite() || time < 0.0 || times.last().is_some_and(|t| time <= *t) {
            return Err(bad(format!(
                "{at}: time_from_start {time} s does not increase"
            )));
        }
        let p = arm_positions(&trajectory.joint_names, &point.positions, &at)?;
        check_limits(&p, joints, &at)?;
        times.push(time);
        positions.push(p);
        if point.velocities.len() == point.positions.len() {
            velocities.push(arm_positions(
                &trajectory.joint_names,
                &point.velocities,
                &at,
            )?);
        }
    }
    check_speeds(&times, &positions, joints, what)?;
    let velocities = (velocities.len() == positions.len()).then_some(velocities);
    Ok(TimedPath {
        times,
        positions,
        velocities,
    })
}

fn check_speeds(
    times: &[f64],
    positions: &[ArmPositions],
    joints: &ArmJoints,
    what: &str,
) -> Result<(), PlanError> {
    for i in 1..times.len() {
        let dt = times[i] - times[i - 1];
        for j in 0..14 {
            let speed = (positions[i][j] - positions[i - 1][j]).abs() / dt;
            let limit = joints.limits(j).velocity;
            if speed > limit * VELOCITY_SLACK {
                return Err(bad(format!(
                    "{what} moves {} at {speed:.3} rad/s between points {} and {i}, above its \
                     limit {limit}",
                    ARM_JOINTS[j],
                    i - 1
                )));
            }
        }
    }
    Ok(())
}

/// The gripper events as (time, side, position), in time order.
fn gripper_events(
    events: &[GripperEvent],
    duration: f64,
    what: &str,
) -> Result<Vec<(f64, usize, f64)>, PlanError> {
    let mut out = events
        .iter()
        .enumerate()
        .map(|(i, event)| {
            let at = format!("{what}, gripper event {i}");
            let time = event.time_from_start.as_secs_f64();
            if !(0.0..=duration + 1e-9).contains(&time) {
                return Err(bad(format!(
                    "{at}: at {time} s, outside the trajectory's 0..{duration} s"
                )));
            }
            let side = match event.side {
                GripperEvent::SIDE_LEFT => 0,
                GripperEvent::SIDE_RIGHT => 1,
                other => return Err(bad(format!("{at}: unknown side {other}"))),
            };
            let position = match event.action {
                GripperEvent::ACTION_OPEN | GripperEvent::ACTION_CLOSE
                    if (0.0..=100.0).contains(&event.position) =>
                {
                    event.position
                }
                GripperEvent::ACTION_OPEN | GripperEvent::ACTION_CLOSE => {
                    return Err(bad(format!(
                        "{at}: position {} is not within 0..100 %",
                        event.position
                    )));
                }
                other => return Err(bad(format!("{at}: unknown action {other}"))),
            };
            Ok((time.min(duration), side, position))
        })
        .collect::<Result<Vec<_>, _>>()?;
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(out)
}

#[cfg(test)]
#[path = "script_tests.rs"]
mod tests;
