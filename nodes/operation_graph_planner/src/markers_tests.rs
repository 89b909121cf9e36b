use fhrc_core::graph::contact_candidates::{ContactCandidateSettings, contact_candidates};
use fhrc_core::task::{OperationLibrary, OperationModel, TaskPattern, model_task};
use nalgebra::{Translation3, UnitQuaternion};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::*;

const FLAT_TABLE: &str = include_str!("../../../config/environments/flat_table.yaml");

fn circular_cut() -> Vec<ModelledOperation> {
    let task = TaskPattern::from_name("circular_cut")
        .unwrap()
        .generate(0)
        .unwrap();
    model_task(&task, &OperationLibrary::thesis())
        .unwrap()
        .operations
}

/// A tool frame tilted and moved away from `base`'s axes, so that a frame mix-up shows.
fn tilted_tool() -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(0.7, -0.1, 0.05),
        UnitQuaternion::from_euler_angles(0.4, -0.3, 1.1),
    )
}

fn operation_with(model: OperationModel) -> ModelledOperation {
    ModelledOperation {
        model,
        primitives_tool: primitive_wrenches(&model),
        ..circular_cut()[0].clone()
    }
}

fn namespaces(markers: &MarkerArray, ns: &str) -> Vec<Marker> {
    markers
        .markers
        .iter()
        .filter(|m| m.ns == ns)
        .cloned()
        .collect()
}

#[test]
fn pyramid_edges_are_the_force_bounds_scaled_and_end_at_the_tool_tip() {
    let (fz, fx, fy) = (45.0, 4.0, 6.0);
    let tool = tilted_tool();
    let pyramid = ForcePyramid::of(
        &tool,
        &operation_with(OperationModel::new(fz, fx, fy)),
        FORCE_SCALE,
    );
    assert!((pyramid.apex - Point3::from(tool.translation.vector)).norm() < 1e-12);
    let expected = [(fx, fy), (-fx, fy), (-fx, -fy), (fx, -fy)];
    assert_eq!(pyramid.base.len(), 4);
    for (vertex, (ex, ey)) in pyramid.base.iter().zip(expected) {
        let force = tool.rotation.inverse() * (pyramid.apex - vertex) / FORCE_SCALE;
        assert!(
            (force - V3::new(ex, ey, fz)).norm() < 1e-9,
            "{force} != ({ex}, {ey}, {fz})"
        );
    }
}

#[test]
fn pyramid_of_nf_edges_has_nf_side_faces_a_base_and_nf_force_lines() {
    let model = OperationModel {
        n_primitives: 6,
        ..OperationModel::new(19.0, 6.0, 6.0)
    };
    let pyramid = ForcePyramid::of(&tilted_tool(), &operation_with(model), FORCE_SCALE);
    assert_eq!(pyramid.triangles().len(), 3 * (6 + 4));
    assert_eq!(pyramid.edges().len(), 2 * (6 + 6));
    let axis_length = 19.0 * FORCE_SCALE;
    let axis = tilted_tool().rotation * V3::z();
    for vertex in &pyramid.base {
        let depth = (pyramid.apex - vertex).dot(&axis);
        assert!((depth - axis_length).abs() < 1e-12, "{depth}");
    }
}

#[test]
fn pyramid_markers_carry_each_operations_geometry_at_its_tool_tip() {
    let operations = circular_cut();
    let view_step = ViewStep {
        configuration: Candidate {
            id: "held".into(),
            object_pose: tilted_tool(),
            left: fhrc_core::graph::ArmState::FREE,
            right: fhrc_core::graph::ArmState::FREE,
            environment: Vec::new(),
        },
        operations: vec![0, 1, 2],
    };
    let markers = plan_markers(&PlanView {
        steps: std::slice::from_ref(&view_step),
        operations: &operations,
        object_size: [0.3, 0.3, 0.02],
        environment: &fhrc_core::experiments::CollisionFilter::empty_environment(),
    });
    let faces = namespaces(&markers, "fhrc_plan/force_pyramids");
    let edges = namespaces(&markers, "fhrc_plan/force_edges");
    assert_eq!((faces.len(), edges.len()), (3, 3));
    for (o, (face, edge)) in faces.iter().zip(&edges).enumerate() {
        assert_eq!(face.r#type, Marker::TRIANGLE_LIST);
        assert_eq!(edge.r#type, Marker::LINE_LIST);
        let tool = tilted_tool() * operations[o].operation.pose;
        let expected = ForcePyramid::of(&tool, &operations[o], FORCE_SCALE);
        let points: Vec<Point> = expected.triangles().iter().map(point_to_msg).collect();
        assert_eq!(face.points, points);
    }
    assert!(namespaces(&markers, "fhrc_plan/environment").is_empty());
}

#[test]
fn a_chapter_6_plan_shows_the_environment_and_its_contacts() {
    let environment = Environment::from_yaml_str(FLAT_TABLE).unwrap();
    let operations = circular_cut();
    let object = TaskPattern::from_name("circular_cut")
        .unwrap()
        .generate(0)
        .unwrap()
        .object;
    let settings = ContactCandidateSettings {
        count: 2,
        ..ContactCandidateSettings::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let candidates = contact_candidates(&environment, &object, &settings, &mut rng).unwrap();
    assert!(candidates.iter().all(|c| !c.environment.is_empty()));
    let steps: Vec<ViewStep> = candidates
        .iter()
        .enumerate()
        .map(|(k, c)| ViewStep {
            configuration: c.clone(),
            operations: vec![k],
        })
        .collect();
    let markers = plan_markers(&PlanView {
        steps: &steps,
        operations: &operations,
        object_size: [0.3, 0.3, 0.02],
        environment: &environment,
    });
    let first = &markers.markers[0];
    assert_eq!(
        (first.ns.as_str(), first.action),
        ("fhrc_plan", Marker::DELETEALL)
    );
    let boxes = namespaces(&markers, "fhrc_plan/environment");
    assert_eq!(boxes.len(), environment.boxes.len());
    assert_eq!(boxes[0].r#type, Marker::CUBE);
    assert!((boxes[0].pose.position.z - -0.22).abs() < 1e-12);
    assert!((boxes[0].scale.x - 0.60).abs() < 1e-12);
    let contacts = namespaces(&markers, "fhrc_plan/environment_contacts");
    assert_eq!(contacts.len(), steps.len());
    for contact in &contacts {
        assert!(
            contact
                .points
                .iter()
                .all(|p| (p.z - -0.20).abs() < 1e-6 && p.x > 0.5 && p.x < 1.1),
            "contact points off the table top: {:?}",
            contact.points
        );
    }
    assert!(!namespaces(&markers, "fhrc_plan/grippers").is_empty());
    assert_eq!(namespaces(&markers, "fhrc_plan/object").len(), steps.len());
}

#[test]
fn every_marker_is_in_base_under_fhrc_plan_with_a_unique_id() {
    let environment = Environment::from_yaml_str(FLAT_TABLE).unwrap();
    let operations = circular_cut();
    let step = ViewStep {
        configuration: Candidate {
            id: "held".into(),
            object_pose: tilted_tool(),
            left: fhrc_core::graph::ArmState {
                contact: ArmContact::Grasp(Isometry3::translation(0.15, 0.0, 0.0)),
                joints: None,
            },
            right: fhrc_core::graph::ArmState::FREE,
            environment: Vec::new(),
        },
        operations: (0..operations.len()).collect(),
    };
    let markers = plan_markers(&PlanView {
        steps: std::slice::from_ref(&step),
        operations: &operations,
        object_size: [0.3, 0.3, 0.02],
        environment: &environment,
    });
    let mut ids: Vec<i32> = markers.markers.iter().map(|m| m.id).collect();
    ids.sort_unstable();
    ids.dedup();
    assert_eq!(ids.len(), markers.markers.len());
    assert!(
        markers.markers.iter().all(|m| m.header.frame_id == "base"
            && (m.ns == "fhrc_plan" || m.ns.starts_with("fhrc_plan/")))
    );
    assert_eq!(namespaces(&markers, "fhrc_plan/grippers").len(), 1);
}
