use fhrc_core::robot::BAXTER_URDF;
use fhrc_core::robot::RobotModel;
use fhrc_msgs::builtin_interfaces::Duration;
use fhrc_msgs::msg::{Configuration, PlanStep};
use fhrc_msgs::trajectory_msgs::JointTrajectoryPoint;

use super::*;

const NEUTRAL: ArmPositions = [
    0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0, 0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0,
];

fn joints() -> ArmJoints {
    ArmJoints::from_model(&RobotModel::from_urdf_str(BAXTER_URDF).unwrap()).unwrap()
}

fn names() -> Vec<String> {
    ARM_JOINTS.iter().map(|s| s.to_string()).collect()
}

fn configuration(positions: ArmPositions) -> Configuration {
    Configuration {
        joint_names: names(),
        joint_positions: positions.to_vec(),
        ..Configuration::default()
    }
}

fn shifted(by: f64) -> ArmPositions {
    let mut q = NEUTRAL;
    q[0] += by;
    q[7] -= by;
    q
}

fn trajectory(from: ArmPositions, to: ArmPositions, duration: f64) -> JointTrajectory {
    let points = (0..=10)
        .map(|i| {
            let s = f64::from(i) / 10.0;
            JointTrajectoryPoint {
                positions: from.iter().zip(&to).map(|(a, b)| a + s * (b - a)).collect(),
                time_from_start: Duration::from_secs_f64(s * duration),
                ..JointTrajectoryPoint::default()
            }
        })
        .collect();
    JointTrajectory {
        joint_names: names(),
        points,
        ..JointTrajectory::default()
    }
}

fn step(configuration_index: u32) -> PlanStep {
    PlanStep {
        configuration_index,
        operation_indices: vec![configuration_index],
        ..PlanStep::default()
    }
}

fn two_step_plan() -> ManipulationPlan {
    let a = shifted(0.1);
    let b = shifted(0.3);
    ManipulationPlan {
        configurations: vec![configuration(a), configuration(b)],
        steps: vec![step(0), step(1)],
        transitions: vec![
            Transition {
                from_start: true,
                trajectory: trajectory(NEUTRAL, a, 1.0),
                ..Transition::default()
            },
            Transition {
                from_step: 0,
                to_step: 1,
                trajectory: trajectory(a, b, 2.0),
                gripper_events: vec![
                    GripperEvent {
                        side: GripperEvent::SIDE_RIGHT,
                        action: GripperEvent::ACTION_OPEN,
                        time_from_start: Duration::from_secs_f64(0.0),
                        position: 100.0,
                    },
                    GripperEvent {
                        side: GripperEvent::SIDE_RIGHT,
                        action: GripperEvent::ACTION_CLOSE,
                        time_from_start: Duration::from_secs_f64(2.0),
                        position: 0.0,
                    },
                ],
                ..Transition::default()
            },
        ],
        ..ManipulationPlan::default()
    }
}

#[test]
fn a_plan_becomes_moves_gripper_actions_settles_and_prompts_in_order() {
    let script = compile(&two_step_plan(), &joints()).unwrap();
    let kinds: Vec<String> = script
        .stages
        .iter()
        .map(|s| match &s.action {
            Action::CheckStart(_) => "start".to_string(),
            Action::Move { from, to, .. } => format!("move {from}-{to}"),
            Action::Settle(_) => "settle".into(),
            Action::Gripper { side, position } => format!("gripper {side} {position}"),
            Action::Prompt => "prompt".into(),
        })
        .collect();
    assert_eq!(
        kinds,
        [
            "move 0-1",
            "settle",
            "prompt",
            "gripper 1 100",
            "move 0-2",
            "gripper 1 0",
            "settle",
            "prompt"
        ]
    );
    assert_eq!(script.grippers_used, [false, true]);
    assert!((script.motion_time - 3.0).abs() < 1e-9);
    assert_eq!(script.total_steps(), 2);
}

#[test]
fn the_path_interpolates_between_points_and_holds_at_the_ends() {
    let script = compile(&two_step_plan(), &joints()).unwrap();
    let Action::Move { path, .. } = &script.stages[0].action else {
        panic!("first stage is a move");
    };
    assert!((path.sample(0.5)[0] - 0.05).abs() < 1e-9);
    assert_eq!(path.sample(-1.0), NEUTRAL);
    assert!((path.sample(5.0)[0] - 0.1).abs() < 1e-9);
}

#[test]
fn a_configuration_change_without_a_trajectory_is_refused() {
    let mut plan = two_step_plan();
    plan.transitions.truncate(1);
    let error = compile(&plan, &joints()).unwrap_err();
    assert!(error.0.contains("plan_motions"), "{error}");
}

#[test]
fn a_first_step_without_motion_checks_the_start() {
    let mut plan = two_step_plan();
    plan.transitions.remove(0);
    let script = compile(&plan, &joints()).unwrap();
    assert!(matches!(script.stages[0].action, Action::CheckStart(_)));
}

/// Breaks a plan in one way.
type Breaker = Box<dyn Fn(&mut ManipulationPlan)>;

#[test]
fn bad_plans_get_errors_that_say_what_is_wrong() {
    let joints = joints();
    let cases: Vec<(Breaker, &str)> = vec![
        (Box::new(|p| p.steps.clear()), "no steps"),
        (
            Box::new(|p| p.steps[1].configuration_index = 9),
            "configuration 9",
        ),
        (
            Box::new(|p| p.configurations[0].joint_positions[3] = f64::NAN),
            "left_e1",
        ),
        (
            Box::new(|p| p.configurations[1].joint_positions[3] = 3.0),
            "outside its limits",
        ),
        (
            Box::new(|p| {
                p.configurations[1].joint_names.pop();
            }),
            "names",
        ),
        (
            Box::new(|p| {
                p.transitions[1].trajectory.points[4].time_from_start = Duration::default()
            }),
            "does not increase",
        ),
        (
            Box::new(|p| {
                p.transitions[1].trajectory.points[10].time_from_start =
                    Duration::from_secs_f64(1.805)
            }),
            "rad/s",
        ),
        (
            Box::new(|p| p.transitions[1].gripper_events[0].position = f64::NAN),
            "0..100",
        ),
        (
            Box::new(|p| {
                p.transitions[1].gripper_events[1].time_from_start = Duration::from_secs_f64(9.0)
            }),
            "outside the trajectory",
        ),
        (
            Box::new(|p| p.transitions[1].gripper_events[0].side = 7),
            "unknown side",
        ),
        (
            Box::new(|p| p.transitions[1].trajectory.points[0].positions[0] = 0.15),
            "previous step",
        ),
        (
            Box::new(|p| {
                let t = p.transitions[1].clone();
                p.transitions.push(t);
            }),
            "two transitions",
        ),
    ];
    for (break_plan, expected) in cases {
        let mut plan = two_step_plan();
        break_plan(&mut plan);
        let error = compile(&plan, &joints).unwrap_err();
        assert!(error.0.contains(expected), "{expected:?} not in {error}");
    }
}

#[test]
fn a_free_arm_may_be_left_out_of_a_configuration() {
    let mut plan = two_step_plan();
    for configuration in &mut plan.configurations {
        configuration.joint_names.truncate(7);
        configuration.joint_positions.truncate(7);
    }
    let script = compile(&plan, &joints()).unwrap();
    let Action::Settle(reached) = &script.stages[1].action else {
        panic!("a settle after the first motion");
    };
    assert!(
        reached.iter().all(|q| q.is_finite()),
        "the trajectory's end gives the free arm"
    );
    plan.transitions.remove(0);
    let script = compile(&plan, &joints()).unwrap();
    let Action::CheckStart(start) = &script.stages[0].action else {
        panic!("a start check");
    };
    assert!(
        start[0].is_finite() && start[7].is_nan(),
        "only the named joints are checked"
    );
}
