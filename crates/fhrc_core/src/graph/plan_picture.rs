//! A planned stable sequence as a [`PlanPicture`] (thesis Figs. 5.7-5.10, 6.5): the operations at
//! their tool-frame origins in the object frame, each coloured by the step that covers it, and each
//! step's grippers where they touch the board.

use nalgebra::Vector3;

use super::candidate::{ArmContact, Candidate};
use super::picture::{
    BoardOutline, GripperMark, OperationMark, PictureGripper, PictureOperation, PictureStep,
    PlanPicture,
};
use super::sequence::StableSequence;
use crate::stability::Side;
use crate::task::{ModelledOperation, ObjectDescription, ObjectShape, OperationType};

/// The picture of `sequence` (steps indexing `candidates`) over `operations` on `object`.
///
/// Operations are drawn at their tool-frame origin (x, y) in the object frame; a cut's direction is
/// its tool +z (the path tangent, see `task` conventions) projected on the board plane. Each step
/// shows the grasping or pressing grippers of its candidate at their frame origin, labelled
/// `q<k>: <candidate id>`; the title carries `sequence.regrasps`. A box is drawn as a rectangle, a
/// cylinder as a circle, a convex hull by its bounding box. Operations no step covers (a
/// malformed sequence) are given the last step.
///
/// # Complexity
/// O(operations + steps).
pub fn plan_picture(
    title: &str,
    object: &ObjectDescription,
    operations: &[ModelledOperation],
    candidates: &[Candidate],
    sequence: &StableSequence,
) -> PlanPicture {
    let step_of = |o: usize| {
        sequence
            .steps
            .iter()
            .position(|s| s.operations.contains(&o))
            .unwrap_or(sequence.steps.len().saturating_sub(1))
    };
    PlanPicture {
        title: title.to_owned(),
        outline: outline(&object.shape),
        operations: operations
            .iter()
            .enumerate()
            .map(|(o, op)| picture_operation(op, step_of(o)))
            .collect(),
        steps: sequence
            .steps
            .iter()
            .enumerate()
            .map(|(k, step)| picture_step(k, &candidates[step.candidate]))
            .collect(),
        regrasps: sequence.regrasps,
    }
}

/// The board seen from above.
fn outline(shape: &ObjectShape) -> BoardOutline {
    match shape {
        ObjectShape::Box { size } => BoardOutline::Box {
            size_x: size.x,
            size_y: size.y,
        },
        ObjectShape::Cylinder { radius, .. } => BoardOutline::Round { radius: *radius },
        ObjectShape::Convex { vertices } => {
            let extent = |axis: usize| {
                vertices
                    .iter()
                    .map(|v| 2.0 * v[axis].abs())
                    .fold(0.0, f64::max)
            };
            BoardOutline::Box {
                size_x: extent(0),
                size_y: extent(1),
            }
        }
    }
}

fn picture_operation(op: &ModelledOperation, step: usize) -> PictureOperation {
    let pose = &op.operation.pose;
    let origin = pose.translation.vector;
    let mark = match op.operation.kind {
        OperationType::Cutting => OperationMark::Cutting,
        OperationType::Drilling => OperationMark::Drilling,
        OperationType::Puncturing => OperationMark::Puncturing,
        OperationType::Inserting => OperationMark::Inserting,
        OperationType::Custom => OperationMark::Other,
    };
    let direction = (op.operation.kind == OperationType::Cutting)
        .then(|| pose.rotation * Vector3::z())
        .filter(|d| d.x.hypot(d.y) > 1e-9)
        .map(|d| [d.x, d.y]);
    PictureOperation {
        position: [origin.x, origin.y],
        direction,
        mark,
        step,
    }
}

fn picture_step(k: usize, candidate: &Candidate) -> PictureStep {
    let grippers = [Side::Left, Side::Right]
        .into_iter()
        .filter_map(|side| {
            let (pose, mark) = match candidate.arm(side).contact {
                ArmContact::Grasp(pose) => (pose, GripperMark::Grasp),
                ArmContact::Press(pose) => (pose, GripperMark::Press),
                ArmContact::Free => return None,
            };
            let t = pose.translation.vector;
            Some(PictureGripper {
                side,
                position: [t.x, t.y],
                mark,
            })
        })
        .collect();
    PictureStep {
        grippers,
        label: format!("q{}: {}", k + 1, candidate.id),
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::{Isometry3, Translation3, UnitQuaternion};

    use super::*;
    use crate::graph::SequenceStep;
    use crate::graph::picture::PictureStyle;
    use crate::graph::{ArmState, ContactKeys};
    use crate::robot::ARM_DOF;
    use crate::task::patterns::TaskPattern;
    use crate::task::{OperationLibrary, model_task};

    fn grasp(x: f64, y: f64) -> ArmState {
        ArmState {
            contact: ArmContact::Grasp(Isometry3::from_parts(
                Translation3::new(x, y, 0.0),
                UnitQuaternion::identity(),
            )),
            joints: Some([0.0; ARM_DOF]),
        }
    }

    fn candidate(id: &str, left: ArmState, right: ArmState) -> Candidate {
        Candidate {
            id: id.into(),
            object_pose: Isometry3::identity(),
            left,
            right,
            environment: vec![],
        }
    }

    #[test]
    fn operations_steps_and_grippers_come_from_the_plan() {
        let task = TaskPattern::from_name("rectangular_cut")
            .unwrap()
            .generate(1)
            .unwrap();
        let operations = model_task(&task, &OperationLibrary::thesis())
            .unwrap()
            .operations;
        let n = operations.len();
        let candidates = vec![
            candidate("a", grasp(-0.3, 0.1), grasp(0.3, 0.1)),
            candidate("b", ArmState::FREE, grasp(0.3, -0.1)),
        ];
        let chosen: Vec<usize> = (0..n).map(|o| usize::from(o >= n / 2)).collect();
        let keys = ContactKeys::new(&candidates, None);
        let sequence = StableSequence::from_choices(&chosen, &keys, None);
        assert_eq!(sequence.regrasps, 2);
        let picture = plan_picture("rect", &task.object, &operations, &candidates, &sequence);
        assert_eq!(picture.operations.len(), n);
        assert_eq!(picture.operations[0].step, 0);
        assert_eq!(picture.operations[n - 1].step, 1);
        assert_eq!(picture.steps[0].grippers.len(), 2);
        assert_eq!(picture.steps[1].grippers[0].position, [0.3, -0.1]);
        assert_eq!(picture.steps[1].label, "q2: b");
        assert_eq!(picture.regrasps, 2);
        assert!(matches!(picture.outline, BoardOutline::Box { size_x, .. } if size_x == 0.6));
        for (p, op) in picture.operations.iter().zip(&operations) {
            let t = op.operation.pose.translation.vector;
            assert_eq!(p.position, [t.x, t.y]);
            let d = p.direction.expect("a cut has a direction");
            let z = op.operation.pose.rotation * Vector3::z();
            assert!((d[0] - z.x).abs() < 1e-12 && (d[1] - z.y).abs() < 1e-12);
        }
        let svg = picture.to_svg(&PictureStyle::default()).unwrap();
        assert!(svg.starts_with("<svg") || svg.starts_with("<?xml"));
    }

    #[test]
    fn punctures_have_no_direction_and_uncovered_operations_take_the_last_step() {
        let task = TaskPattern::from_name("random_puncturing")
            .unwrap()
            .generate(3)
            .unwrap();
        let operations = model_task(&task, &OperationLibrary::thesis())
            .unwrap()
            .operations;
        let candidates = vec![candidate("a", grasp(-0.3, 0.0), ArmState::FREE)];
        let sequence = StableSequence {
            steps: vec![SequenceStep {
                candidate: 0,
                operations: 0..2,
            }],
            ..StableSequence::default()
        };
        let picture = plan_picture("p", &task.object, &operations, &candidates, &sequence);
        assert!(picture.operations.iter().all(|o| o.direction.is_none()));
        assert!(picture.operations.iter().all(|o| o.step == 0));
        assert_eq!(picture.operations[0].mark, OperationMark::Puncturing);
    }
}
