//! Task pattern generators (thesis §3.1, §5.3.1, §6.4): counts, geometry, reproducibility and
//! acceptance by `validate_task`.

use fhrc_core::task::patterns::{Board, CircularCut, DrillingAndCutting, VPuncturing};
use fhrc_core::task::{
    ForcefulTask, OperationLibrary, OperationType, TaskErrorKind, TaskLimits, TaskPattern,
    model_task, validate_task,
};
use nalgebra::{Matrix3, Point3, Vector3};

fn generate(name: &str, seed: u64) -> ForcefulTask {
    let pattern = TaskPattern::from_name(name).unwrap_or_else(|| panic!("no pattern {name}"));
    pattern
        .generate(seed)
        .unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn kinds(task: &ForcefulTask) -> Vec<OperationType> {
    task.operations.iter().map(|op| op.kind).collect()
}

fn runs(task: &ForcefulTask) -> Vec<(OperationType, usize)> {
    let mut runs: Vec<(OperationType, usize)> = Vec::new();
    for kind in kinds(task) {
        match runs.last_mut() {
            Some((last, n)) if *last == kind => *n += 1,
            _ => runs.push((kind, 1)),
        }
    }
    runs
}

#[test]
fn every_pattern_has_the_thesis_operation_count() {
    let expected = [
        ("circular_cut", 20),
        ("rectangular_cut", 20),
        ("square_cut", 20),
        ("cross_cut", 20),
        ("wave_cut", 20),
        ("v_puncturing", 40),
        ("random_puncturing", 10),
        ("circular_puncturing", 40),
        ("drilling_grid", 9),
        ("drilling_and_cutting", 14),
        ("table_assembly", 36),
        ("chair_assembly", 20),
        ("stool_fabrication", 28),
    ];
    assert_eq!(expected.len(), TaskPattern::names().len());
    for (name, count) in expected {
        assert_eq!(generate(name, 1).operations.len(), count, "{name}");
    }
}

#[test]
fn every_operation_pose_lies_on_the_surface_with_a_proper_rotation() {
    for name in TaskPattern::names() {
        let task = generate(name, 3);
        for op in &task.operations {
            let origin = Point3::from(op.pose.translation.vector);
            assert!(
                task.object.surface_distance(&origin) < 1e-12,
                "{name} {}: off surface",
                op.name
            );
            let r: Matrix3<f64> = op.pose.rotation.to_rotation_matrix().into_inner();
            assert!(
                (r.transpose() * r - Matrix3::identity()).norm() < 1e-12,
                "{name}: not orthonormal"
            );
            assert!(
                (r.determinant() - 1.0).abs() < 1e-12,
                "{name}: not right-handed"
            );
            assert!((op.pose.rotation.quaternion().norm() - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn pushing_operations_point_into_the_object() {
    for name in TaskPattern::names() {
        let task = generate(name, 5);
        for op in task
            .operations
            .iter()
            .filter(|op| op.kind != OperationType::Cutting)
        {
            let origin = Point3::from(op.pose.translation.vector);
            let axis = op.pose.rotation * Vector3::z();
            assert!(
                (axis + task.object.outward_normal_at(&origin)).norm() < 1e-12,
                "{name} {}",
                op.name
            );
        }
    }
}

#[test]
fn cutting_operations_cut_along_the_surface_with_y_into_the_object() {
    for name in TaskPattern::names() {
        let task = generate(name, 5);
        for op in task
            .operations
            .iter()
            .filter(|op| op.kind == OperationType::Cutting)
        {
            let normal = task
                .object
                .outward_normal_at(&Point3::from(op.pose.translation.vector));
            assert!(
                (op.pose.rotation * Vector3::z()).dot(&normal).abs() < 1e-12,
                "{name}: z not tangential"
            );
            assert!(
                (op.pose.rotation * Vector3::y() + normal).norm() < 1e-12,
                "{name}: y not into the board"
            );
        }
    }
}

#[test]
fn every_generated_task_passes_validation_and_modelling() {
    let library = OperationLibrary::thesis();
    for name in TaskPattern::names() {
        for seed in 0..20 {
            let task = generate(name, seed);
            assert_eq!(
                validate_task(&task, &library, &TaskLimits::default()),
                Ok(()),
                "{name} seed {seed}"
            );
            assert!(model_task(&task, &library).is_ok(), "{name} seed {seed}");
        }
    }
}

#[test]
fn random_patterns_are_reproducible_from_a_seed() {
    for pattern in TaskPattern::defaults().iter().filter(|p| p.is_random()) {
        assert_eq!(
            pattern.generate(42),
            pattern.generate(42),
            "{}",
            pattern.name()
        );
    }
}

#[test]
fn random_patterns_differ_between_seeds() {
    for pattern in TaskPattern::defaults().iter().filter(|p| p.is_random()) {
        let (a, b) = (pattern.generate(1).unwrap(), pattern.generate(2).unwrap());
        assert_ne!(a.operations, b.operations, "{}", pattern.name());
        assert_eq!(a.id, format!("{}-1", pattern.name()));
    }
}

#[test]
fn deterministic_patterns_ignore_the_seed() {
    for pattern in TaskPattern::defaults().iter().filter(|p| !p.is_random()) {
        assert_eq!(
            pattern.generate(1),
            pattern.generate(2),
            "{}",
            pattern.name()
        );
        assert_eq!(
            pattern.generate(1).map(|t| t.id),
            Ok(pattern.name().to_owned())
        );
    }
}

#[test]
fn circular_cut_is_tangential_to_its_circle() {
    let task = CircularCut {
        radius: 0.1,
        centre: [0.05, -0.02],
        ..CircularCut::default()
    }
    .generate()
    .unwrap();
    for op in &task.operations {
        let radial = op.pose.translation.vector - Vector3::new(0.05, -0.02, 0.01);
        assert!(((radial.norm()) - 0.1).abs() < 1e-12);
        assert!(radial.dot(&(op.pose.rotation * Vector3::z())).abs() < 1e-12);
    }
}

#[test]
fn circle_larger_than_the_board_is_a_bad_pattern() {
    let error = TaskPattern::CircularCut(CircularCut {
        radius: 0.25,
        ..CircularCut::default()
    })
    .generate(0)
    .unwrap_err();
    assert_eq!(
        (error.kind(), error.field()),
        (TaskErrorKind::BadPattern, "radius")
    );
}

#[test]
fn v_arms_longer_than_the_board_are_a_bad_pattern() {
    let error = VPuncturing {
        min_segment_length: 1.0,
        ..VPuncturing::default()
    }
    .generate(&mut rand_chacha_rng())
    .unwrap_err();
    assert_eq!(
        (error.kind(), error.field()),
        (TaskErrorKind::BadPattern, "min_segment_length")
    );
}

fn rand_chacha_rng() -> impl rand::Rng {
    use rand::SeedableRng;
    rand_chacha::ChaCha8Rng::seed_from_u64(9)
}

#[test]
fn zero_count_is_a_bad_pattern() {
    let error = TaskPattern::CircularCut(CircularCut {
        count: 0,
        ..CircularCut::default()
    })
    .generate(0)
    .unwrap_err();
    assert_eq!(error.field(), "count");
}

#[test]
fn v_puncturing_lies_on_two_segments_through_a_common_point() {
    let task = generate("v_puncturing", 11);
    let points: Vec<Vector3<f64>> = task
        .operations
        .iter()
        .map(|op| op.pose.translation.vector)
        .collect();
    let apex = points[19];
    for arm in [&points[..20], &points[19..]] {
        let direction = (arm[0] - arm[arm.len() - 1]).normalize();
        for p in arm {
            assert!((p - apex).cross(&direction).norm() < 1e-12, "not collinear");
        }
    }
}

/// Drilling & cutting (Fig. 5.12): the last two drillings lie on the cut's line at its ends, and
/// the line crosses the board from one short side to the other.
#[test]
fn drilling_and_cutting_drills_its_last_holes_on_a_cut_that_spans_the_board() {
    let half = Board::default().usable_half_extents();
    for seed in 0..40 {
        let task = generate("drilling_and_cutting", seed);
        let points: Vec<Vector3<f64>> = task
            .operations
            .iter()
            .map(|op| op.pose.translation.vector)
            .collect();
        let (drills, cuts) = points.split_at(4);
        let direction = (cuts[cuts.len() - 1] - cuts[0]).normalize();
        for hole in &drills[2..] {
            let off_line = (hole - cuts[0]).cross(&direction).norm();
            assert!(
                off_line < 1e-12,
                "seed {seed}: a hole {off_line} m off the cut"
            );
        }
        let span = drills[3] - drills[2];
        for cut in cuts {
            let along = (cut - drills[2]).dot(&span) / span.norm_squared();
            assert!(
                along > 0.0 && along < 1.0,
                "seed {seed}: a cut beyond the holes"
            );
        }
        for side in [-half.x, half.x] {
            let y = cuts[0].y + (side - cuts[0].x) * direction.y / direction.x;
            assert!(
                y.abs() <= half.y + 1e-12,
                "seed {seed}: leaves by a long side"
            );
        }
    }
}

#[test]
fn drilling_and_cutting_refuses_more_holes_on_the_cut_than_holes() {
    let error = DrillingAndCutting {
        drills_on_cut: 5,
        ..DrillingAndCutting::default()
    }
    .generate(&mut rand_chacha_rng())
    .unwrap_err();
    assert_eq!(
        (error.kind(), error.field()),
        (TaskErrorKind::BadPattern, "drills_on_cut")
    );
}

#[test]
fn assembly_tasks_follow_the_thesis_sequence() {
    use OperationType::{Cutting as C, Drilling as D, Inserting as I};
    assert_eq!(
        runs(&generate("table_assembly", 0)),
        [(D, 8), (C, 20), (I, 8)]
    );
    assert_eq!(
        runs(&generate("chair_assembly", 0)),
        [(D, 4), (I, 8), (D, 4), (I, 4)]
    );
    assert_eq!(
        runs(&generate("stool_fabrication", 0)),
        [(C, 20), (D, 4), (I, 4)]
    );
    assert_eq!(
        runs(&generate("drilling_and_cutting", 0)),
        [(D, 4), (C, 10)]
    );
}

#[test]
fn insertions_go_into_drilled_holes() {
    for name in ["table_assembly", "chair_assembly", "stool_fabrication"] {
        let task = generate(name, 0);
        let drilled: Vec<Vector3<f64>> = task
            .operations
            .iter()
            .filter(|op| op.kind == OperationType::Drilling)
            .map(|op| op.pose.translation.vector)
            .collect();
        for op in task
            .operations
            .iter()
            .filter(|op| op.kind == OperationType::Inserting)
        {
            assert!(
                drilled
                    .iter()
                    .any(|hole| (hole - op.pose.translation.vector).norm() < 1e-12),
                "{name} {}",
                op.name
            );
        }
    }
}

#[test]
fn generated_task_round_trips_through_yaml() {
    let task = generate("chair_assembly", 0);
    let yaml = serde_norway::to_string(&task).unwrap();
    assert_eq!(serde_norway::from_str::<ForcefulTask>(&yaml).unwrap(), task);
}
