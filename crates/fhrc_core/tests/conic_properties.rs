//! Property tests of the conic operation model (thesis §4.1.2, Fig. 4.3) and the wrench transform
//! (thesis §4.2, ARCHITECTURE §4).

use std::f64::consts::{PI, TAU};

use fhrc_core::task::{
    OperationModel, primitive_wrenches, wrench_adjoint_matrix, wrench_to_object_frame,
    wrenches_to_object_frame,
};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3, Vector6};
use proptest::prelude::*;

fn model_strategy() -> impl Strategy<Value = OperationModel> {
    (
        0.5..100.0f64,
        0.1..50.0f64,
        0.1..50.0f64,
        -2.0..2.0f64,
        3usize..=64,
    )
        .prop_map(|(fz, fx, fy, tz, n)| OperationModel {
            fz,
            fx,
            fy,
            tz,
            n_primitives: n,
        })
}

fn pose_strategy() -> impl Strategy<Value = Isometry3<f64>> {
    (
        prop::array::uniform3(-1.0..1.0f64),
        prop::array::uniform3(-PI..PI),
    )
        .prop_map(|(t, [roll, pitch, yaw])| {
            Isometry3::from_parts(
                Translation3::new(t[0], t[1], t[2]),
                UnitQuaternion::from_euler_angles(roll, pitch, yaw),
            )
        })
}

fn wrench_strategy() -> impl Strategy<Value = Vector6<f64>> {
    prop::array::uniform6(-50.0..50.0f64).prop_map(Vector6::from)
}

fn force(w: &Vector6<f64>) -> Vector3<f64> {
    Vector3::new(w[0], w[1], w[2])
}

/// Inward facet normals `e_k x e_{k+1}` of the pyramid (edges are counter-clockwise about +z).
fn facet_normals(edges: &[Vector6<f64>]) -> Vec<Vector3<f64>> {
    let next = edges.iter().cycle().skip(1);
    edges
        .iter()
        .zip(next)
        .map(|(a, b)| force(a).cross(&force(b)))
        .collect()
}

proptest! {
    #[test]
    fn pyramid_contains_the_elliptic_cone(
        model in model_strategy(), r in prop_oneof![Just(1.0), 0.0..=1.0f64], angle in 0.0..TAU, t in 0.0..10.0f64,
    ) {
        // r = 1 half the time: the cone's boundary, which an inscribed pyramid would not contain.
        let f = t * Vector3::new(model.fx * r * angle.cos(), model.fy * r * angle.sin(), model.fz);
        for normal in facet_normals(&primitive_wrenches(&model)) {
            prop_assert!(normal.dot(&f) >= -1e-9 * normal.norm() * f.norm().max(1.0), "force {f} outside facet {normal}");
        }
    }

    #[test]
    fn pyramid_edges_touch_the_cone_tangentially(model in model_strategy()) {
        let edges = primitive_wrenches(&model);
        let next = edges.iter().cycle().skip(1);
        for (a, b) in edges.iter().zip(next) {
            let middle = (force(a) + force(b)) / 2.0;
            let on_ellipse = (middle.x / model.fx).powi(2) + (middle.y / model.fy).powi(2);
            prop_assert!((on_ellipse - 1.0).abs() < 1e-9, "facet middle at ellipse level {on_ellipse}");
            prop_assert!((middle.z - model.fz).abs() < 1e-9);
        }
    }

    #[test]
    fn pyramid_has_one_edge_per_primitive_with_the_axis_force_and_torque(model in model_strategy()) {
        let edges = primitive_wrenches(&model);
        prop_assert_eq!(edges.len(), model.n_primitives);
        for edge in &edges {
            prop_assert_eq!((edge[2], edge[3], edge[4], edge[5]), (model.fz, 0.0, 0.0, model.tz));
        }
    }

    #[test]
    fn four_primitives_are_plus_minus_fx_fy(fz in 0.5..100.0f64, fx in 0.0..50.0f64, fy in 0.0..50.0f64) {
        let edges = primitive_wrenches(&OperationModel::new(fz, fx, fy));
        let expected = [(fx, fy), (-fx, fy), (-fx, -fy), (fx, -fy)];
        for (edge, (x, y)) in edges.iter().zip(expected) {
            prop_assert!((force(edge) - Vector3::new(x, y, fz)).norm() <= 1e-12 * (fz + fx + fy));
        }
    }

    #[test]
    fn wrench_transform_preserves_power(
        pose in pose_strategy(), w_tool in wrench_strategy(),
        v_object in prop::array::uniform3(-2.0..2.0f64), omega_object in prop::array::uniform3(-2.0..2.0f64),
    ) {
        // A rigid-body twist given at the object origin, in the object frame ...
        let (v_o, omega_o) = (Vector3::from(v_object), Vector3::from(omega_object));
        // ... seen at the tool origin, in the tool frame.
        let p = pose.translation.vector;
        let v_t = pose.rotation.inverse() * (v_o + omega_o.cross(&p));
        let omega_t = pose.rotation.inverse() * omega_o;
        let power_tool = force(&w_tool).dot(&v_t) + Vector3::new(w_tool[3], w_tool[4], w_tool[5]).dot(&omega_t);
        let w_o = wrench_to_object_frame(&pose, &w_tool);
        let power_object = force(&w_o).dot(&v_o) + Vector3::new(w_o[3], w_o[4], w_o[5]).dot(&omega_o);
        prop_assert!((power_tool - power_object).abs() < 1e-9 * (1.0 + power_tool.abs()));
    }

    #[test]
    fn wrench_transform_equals_r_cross_f_about_the_origin(pose in pose_strategy(), w_tool in wrench_strategy()) {
        let rotation = pose.rotation.to_rotation_matrix();
        let f_object = rotation * force(&w_tool);
        let tau_object = rotation * Vector3::new(w_tool[3], w_tool[4], w_tool[5]) + pose.translation.vector.cross(&f_object);
        let direct = Vector6::new(f_object.x, f_object.y, f_object.z, tau_object.x, tau_object.y, tau_object.z);
        let w_o = wrench_to_object_frame(&pose, &w_tool);
        prop_assert!((w_o - direct).norm() < 1e-9);
        prop_assert!((wrench_adjoint_matrix(&pose) * w_tool - w_o).norm() < 1e-9);
        prop_assert!((wrenches_to_object_frame(&pose, &[w_tool])[0] - w_o).norm() < 1e-12);
    }
}
