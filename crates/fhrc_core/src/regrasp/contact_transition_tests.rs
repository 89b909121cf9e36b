//! Tests of the chapter-6 transitions: planned between contact candidates of the flat table and
//! re-checked by the independent trajectory validator.
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::*;
use crate::graph::contact_candidates::{ContactCandidateSettings, contact_candidates};
use crate::regrasp::{TrajectorySpec, ValidationSettings, validate_trajectory_around};
use crate::robot::collision::AllowedCollisions;
use crate::task::patterns::Board;

const FLAT: &str = include_str!("../../../../config/environments/flat_table.yaml");
const ALLOWED: &str = include_str!("../../../../config/robot/baxter_allowed_collisions.yaml");

fn setup() -> (ContactTransitionScene, Vec<Candidate>) {
    let environment = Environment::from_yaml_str(FLAT).unwrap();
    let object = Board::default().object();
    let settings = ContactCandidateSettings {
        count: 144,
        ..ContactCandidateSettings::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let candidates = contact_candidates(&environment, &object, &settings, &mut rng).unwrap();
    let model = RobotModel::baxter().unwrap();
    let allowed = AllowedCollisions::from_yaml_str(ALLOWED).unwrap();
    let scene = ContactTransitionScene::new(&model, &allowed, &environment, &object, 0.0).unwrap();
    (scene, candidates)
}

fn joint_names() -> Vec<String> {
    ["left", "right"]
        .iter()
        .flat_map(|s| ["s0", "s1", "e0", "e1", "w0", "w1", "w2"].map(|j| format!("{s}_{j}")))
        .collect()
}

fn assert_valid(
    scene: &ContactTransitionScene,
    motion: &TransitionMotion,
    from: &Candidate,
    to: &Candidate,
) {
    let points = &motion.trajectory.points;
    let close = |a: &[f64; 14], b: &[f64; 14]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-3);
    assert!(close(&points[0].positions, &full_joints(from)));
    assert!(close(&points.last().unwrap().positions, &full_joints(to)));
    let spec = TrajectorySpec {
        checker: scene.checker(true, true),
        joint_names: joint_names(),
        rest: scene.rest().to_vec(),
        held: None,
        settings: ValidationSettings::default(),
    };
    validate_trajectory_around(&motion.trajectory, &spec, &from.object_pose).unwrap();
    for e in &motion.events {
        assert!(e.time >= 0.0 && e.time <= motion.trajectory.duration());
        assert!(points.iter().any(|p| p.time_from_start == e.time));
    }
}

#[test]
fn a_gripper_that_changes_its_contact_on_the_table_moves_collision_free() {
    let (scene, candidates) = setup();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let pair = candidates.iter().enumerate().find_map(|(i, a)| {
        candidates[i + 1..]
            .iter()
            .find(|b| {
                same_pose(&a.object_pose, &b.object_pose)
                    && crate::graph::gripper_moves(a, b) == 1
                    && a.touching_arms().count() + b.touching_arms().count() >= 1
            })
            .map(|b| (a, b))
    });
    let (from, to) = pair.expect("two placements that differ by one gripper");
    let outcome = plan_contact_transition(
        &scene,
        from,
        to,
        &ContactTransitionSettings::default(),
        &mut rng,
    )
    .unwrap();
    let TransitionOutcome::Planned(motion) = outcome else {
        panic!("{outcome:?}");
    };
    assert!(!motion.events.is_empty());
    assert_valid(&scene, &motion, from, to);
}

#[test]
fn from_the_neutral_pose_the_grippers_approach_their_contacts() {
    let (scene, candidates) = setup();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let to = candidates
        .iter()
        .find(|c| c.touching_arms().count() == 2)
        .expect("a two-gripper candidate");
    let from = Candidate {
        id: "neutral".into(),
        left: ArmState::FREE,
        right: ArmState::FREE,
        ..to.clone()
    };
    let outcome = plan_contact_transition(
        &scene,
        &from,
        to,
        &ContactTransitionSettings::default(),
        &mut rng,
    )
    .unwrap();
    let TransitionOutcome::Planned(motion) = outcome else {
        panic!("{outcome:?}");
    };
    assert_eq!(motion.events.len(), 2);
    assert_valid(&scene, &motion, &from, to);
}

#[test]
fn an_object_that_moves_without_both_grasps_is_infeasible() {
    let (scene, candidates) = setup();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let a = &candidates[0];
    let b = candidates
        .iter()
        .find(|b| !same_pose(&a.object_pose, &b.object_pose) && !b.is_grasp_only())
        .unwrap();
    let both_grasp = |c: &Candidate| {
        c.touching_arms()
            .filter(|(_, s)| matches!(s.contact, ArmContact::Grasp(_)))
            .count()
            == 2
    };
    if both_grasp(a) && both_grasp(b) {
        return;
    }
    let outcome = plan_contact_transition(
        &scene,
        a,
        b,
        &ContactTransitionSettings::default(),
        &mut rng,
    )
    .unwrap();
    assert!(
        matches!(outcome, TransitionOutcome::Infeasible(_)),
        "{outcome:?}"
    );
}

#[test]
fn a_board_resting_on_the_flat_table_is_stable_under_gravity_alone() {
    let (scene, candidates) = setup();
    let resting = Candidate {
        left: ArmState::FREE,
        right: ArmState::FREE,
        ..candidates[0].clone()
    };
    assert!(scene.stable_under_gravity(&resting).unwrap());
    let in_air = Candidate {
        environment: Vec::new(),
        ..resting
    };
    assert!(!scene.stable_under_gravity(&in_air).unwrap());
}
