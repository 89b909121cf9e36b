//! The execution state machine against an ideal robot (it is wherever it was commanded, its
//! grippers obey at once), and the property of issue 8 over random plans: the bridge never
//! commands a position outside the limits or a step faster than the velocity limit allows.
use std::time::{Duration, Instant};

use fhrc_core::robot::{BAXTER_URDF, RobotModel};
use fhrc_msgs::baxter_core_msgs::{AssemblyState, EndEffectorState};
use fhrc_msgs::builtin_interfaces::Duration as RosDuration;
use fhrc_msgs::msg::{Configuration, GripperEvent, ManipulationPlan, PlanStep, Transition};
use fhrc_msgs::trajectory_msgs::{JointTrajectory, JointTrajectoryPoint};
use proptest::prelude::*;

use super::*;
use crate::script::compile;

const NEUTRAL: ArmPositions = [
    0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0, 0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0,
];

fn joints() -> ArmJoints {
    ArmJoints::from_model(&RobotModel::from_urdf_str(BAXTER_URDF).unwrap()).unwrap()
}

/// A robot that is where it was last commanded and whose grippers obey at once.
struct IdealRobot {
    view: RobotView,
    now: Instant,
}

impl IdealRobot {
    fn new(start: &ArmPositions) -> Self {
        let now = Instant::now();
        let mut view = RobotView::default();
        view.set_positions(start, now);
        view.assembly = Some(AssemblyState {
            enabled: true,
            ..AssemblyState::default()
        });
        for side in 0..2 {
            view.grippers[side] = Some(EndEffectorState {
                id: 65538 + side as u32,
                calibrated: EndEffectorState::STATE_FALSE,
                position: 100.0,
                ..EndEffectorState::default()
            });
        }
        Self { view, now }
    }

    fn apply(&mut self, tick: &Tick, period: f64) {
        self.now += Duration::from_secs_f64(period);
        if let Some(command) = &tick.command {
            self.view.set_positions(command, self.now);
        } else if let Some(q) = self.view.positions().copied() {
            self.view.set_positions(&q, self.now);
        }
        for (side, command) in &tick.grippers {
            let state = self.view.grippers[*side].as_mut().unwrap();
            state.command_sequence = command.sequence;
            match command.command.as_str() {
                EndEffectorCommand::CMD_CALIBRATE => {
                    state.calibrated = EndEffectorState::STATE_TRUE
                }
                EndEffectorCommand::CMD_GO => {
                    let args: serde_json::Value = serde_json::from_str(&command.args).unwrap();
                    state.position = args["position"].as_f64().unwrap() as f32;
                }
                _ => {}
            }
        }
    }
}

/// Runs `plan` to its end with prompts skipped; every command is passed to `check`.
fn run(plan: &ManipulationPlan, mut check: impl FnMut(&ArmPositions, &ArmPositions)) -> Outcome {
    let joints = joints();
    let settings = Settings::default();
    let period = settings.period();
    let script = compile(plan, &joints).expect("a valid plan");
    let mut robot = IdealRobot::new(&NEUTRAL);
    let mut execution =
        Execution::new(script, joints, settings, 1.0, true, robot.now).expect("an execution");
    let mut previous = NEUTRAL;
    for _ in 0..100_000 {
        let tick = execution.tick(&robot.view, robot.now);
        if let Some(command) = &tick.command {
            check(&previous, command);
            previous = *command;
        }
        robot.apply(&tick, period);
        if let Some(outcome) = tick.outcome {
            return outcome;
        }
    }
    panic!("the execution did not end");
}

fn names() -> Vec<String> {
    ARM_JOINTS.iter().map(|s| s.to_string()).collect()
}

/// A plan through `waypoints` (one step each), `durations[k]` s per motion, with the right
/// gripper opening and closing on every other motion.
fn plan_through(waypoints: &[ArmPositions], durations: &[f64]) -> ManipulationPlan {
    let mut from = NEUTRAL;
    let mut transitions = Vec::new();
    for (k, (to, duration)) in waypoints.iter().zip(durations).enumerate() {
        let points = (0..=10)
            .map(|i| {
                let s = f64::from(i) / 10.0;
                JointTrajectoryPoint {
                    positions: from.iter().zip(to).map(|(a, b)| a + s * (b - a)).collect(),
                    time_from_start: RosDuration::from_secs_f64(s * duration),
                    ..JointTrajectoryPoint::default()
                }
            })
            .collect();
        let gripper_events = if k % 2 == 1 {
            vec![
                GripperEvent {
                    side: GripperEvent::SIDE_RIGHT,
                    action: GripperEvent::ACTION_OPEN,
                    time_from_start: RosDuration::from_secs_f64(0.0),
                    position: 100.0,
                },
                GripperEvent {
                    side: GripperEvent::SIDE_RIGHT,
                    action: GripperEvent::ACTION_CLOSE,
                    time_from_start: RosDuration::from_secs_f64(*duration),
                    position: 0.0,
                },
            ]
        } else {
            Vec::new()
        };
        transitions.push(Transition {
            from_start: k == 0,
            from_step: k.saturating_sub(1) as u32,
            to_step: k as u32,
            trajectory: JointTrajectory {
                joint_names: names(),
                points,
                ..JointTrajectory::default()
            },
            gripper_events,
            ..Transition::default()
        });
        from = *to;
    }
    ManipulationPlan {
        configurations: waypoints
            .iter()
            .map(|q| Configuration {
                joint_names: names(),
                joint_positions: q.to_vec(),
                ..Configuration::default()
            })
            .collect(),
        steps: (0..waypoints.len())
            .map(|k| PlanStep {
                configuration_index: k as u32,
                ..PlanStep::default()
            })
            .collect(),
        transitions,
        ..ManipulationPlan::default()
    }
}

#[test]
fn an_ideal_robot_runs_a_plan_to_the_end_through_its_grippers() {
    let mut a = NEUTRAL;
    a[0] = 0.4;
    let mut b = a;
    b[8] = -0.2;
    let outcome = run(&plan_through(&[a, b], &[1.0, 1.0]), |_, _| {});
    assert_eq!(
        outcome.error_code,
        Outcome::ERROR_NONE,
        "{}",
        outcome.message
    );
    assert_eq!(outcome.steps_completed, 2);
}

#[test]
fn a_robot_that_never_enables_gets_a_clear_error() {
    let joints = joints();
    let settings = Settings {
        robot_timeout: 0.05,
        ..Settings::default()
    };
    let script = compile(&plan_through(&[NEUTRAL], &[1.0]), &joints).unwrap();
    let mut robot = IdealRobot::new(&NEUTRAL);
    robot.view.assembly = Some(AssemblyState::default());
    let mut execution = Execution::new(script, joints, settings, 1.0, true, robot.now).unwrap();
    let outcome = (0..100)
        .find_map(|_| {
            let tick = execution.tick(&robot.view, robot.now);
            robot.apply(&tick, 0.01);
            tick.outcome
        })
        .unwrap();
    assert_eq!(outcome.error_code, Outcome::ERROR_ROBOT_NOT_ENABLED);
}

fn waypoint() -> impl Strategy<Value = ArmPositions> {
    let joints = joints();
    let ranges: Vec<(f64, f64)> = (0..14)
        .map(|j| {
            let l = joints.limits(j);
            (l.lower, l.upper)
        })
        .collect();
    proptest::collection::vec(0.0..1.0f64, 14).prop_map(move |u| {
        let mut q = [0.0; 14];
        for j in 0..14 {
            q[j] = ranges[j].0 + u[j] * (ranges[j].1 - ranges[j].0);
        }
        q
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Issue 8: over random plans (waypoints anywhere in the joint ranges, limits included, and
    /// motion times that may be too short for the velocity limits), the bridge never commands a
    /// position outside the limits or a change per period faster than the velocity limit; plans
    /// it refuses are refused before anything is commanded.
    #[test]
    fn over_random_plans_commands_stay_within_position_and_velocity_limits(
        waypoints in proptest::collection::vec(waypoint(), 1..4),
        durations in proptest::collection::vec(0.05..3.0f64, 4),
    ) {
        let joints = joints();
        let settings = Settings::default();
        let period = settings.period();
        let plan = plan_through(&waypoints, &durations[..waypoints.len()]);
        if compile(&plan, &joints).is_err() {
            return Ok(());
        }
        let mut violation = None;
        let outcome = run(&plan, |previous, command| {
            for j in 0..14 {
                let l = joints.limits(j);
                let q = command[j];
                let inside = q >= l.lower + settings.position_margin - 1e-12
                    && q <= l.upper - settings.position_margin + 1e-12;
                let step = (q - previous[j]).abs();
                let fast = step > l.velocity * settings.velocity_fraction * period + 1e-12;
                if !inside || fast {
                    violation = Some((j, q, step));
                }
            }
        });
        prop_assert!(violation.is_none(), "{violation:?}");
        prop_assert_eq!(outcome.error_code, Outcome::ERROR_NONE, "{}", outcome.message);
    }
}
