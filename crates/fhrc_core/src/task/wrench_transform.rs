//! Moving an operation wrench from the tool frame to the object frame (thesis §4.2: "R(p) transforms
//! the external wrench from the tool frame"; ARCHITECTURE §4 `Ad(p) * f_primitive`).

use nalgebra::{Isometry3, Matrix3, Matrix6, Rotation3, Vector3, Vector6};

/// The tool-frame wrench `w_tool = [f, tau]` applied at the tool origin, moved to the object-frame
/// origin and expressed in the object frame: `f_o = R f_t`, `tau_o = R tau_t + p x (R f_t)`, where
/// `(R, p)` is `tool_pose` (the tool frame in the object frame). This is the `Ad(p)` of
/// ARCHITECTURE §4 computed without forming the 6x6 matrix of [`wrench_adjoint_matrix`].
pub fn wrench_to_object_frame(tool_pose: &Isometry3<f64>, w_tool: &Vector6<f64>) -> Vector6<f64> {
    transform_with(
        &tool_pose.rotation.to_rotation_matrix(),
        &tool_pose.translation.vector,
        w_tool,
    )
}

/// [`wrench_to_object_frame`] for many wrenches at the same pose (the rotation matrix formed once).
///
/// # Complexity
/// O(len) with about 30 flops per wrench.
pub fn wrenches_to_object_frame(
    tool_pose: &Isometry3<f64>,
    w_tool: &[Vector6<f64>],
) -> Vec<Vector6<f64>> {
    let rotation = tool_pose.rotation.to_rotation_matrix();
    let p = tool_pose.translation.vector;
    w_tool
        .iter()
        .map(|w| transform_with(&rotation, &p, w))
        .collect()
}

fn transform_with(rotation: &Rotation3<f64>, p: &Vector3<f64>, w: &Vector6<f64>) -> Vector6<f64> {
    let force = rotation * Vector3::new(w[0], w[1], w[2]);
    let torque = rotation * Vector3::new(w[3], w[4], w[5]) + p.cross(&force);
    Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
}

/// The 6x6 wrench transformation matrix of `tool_pose`, `[[R, 0], [[p]x R, R]]`, so that
/// `wrench_adjoint_matrix(pose) * w_tool == wrench_to_object_frame(pose, w_tool)` (the transposed
/// twist adjoint of the inverse pose, Lynch & Park, Modern Robotics §3.3.5, in force-first layout).
pub fn wrench_adjoint_matrix(tool_pose: &Isometry3<f64>) -> Matrix6<f64> {
    let rotation: Matrix3<f64> = tool_pose.rotation.to_rotation_matrix().into_inner();
    let p_cross_r = tool_pose.translation.vector.cross_matrix() * rotation;
    let mut adjoint = Matrix6::zeros();
    adjoint.fixed_view_mut::<3, 3>(0, 0).copy_from(&rotation);
    adjoint.fixed_view_mut::<3, 3>(3, 0).copy_from(&p_cross_r);
    adjoint.fixed_view_mut::<3, 3>(3, 3).copy_from(&rotation);
    adjoint
}

#[cfg(test)]
mod tests {
    use nalgebra::{Translation3, UnitQuaternion};

    use super::*;

    fn pose() -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(0.2, -0.1, 0.01),
            UnitQuaternion::from_euler_angles(0.3, -1.1, 2.0),
        )
    }

    #[test]
    fn matrix_and_direct_transform_agree() {
        let w = Vector6::new(1.0, -2.0, 45.0, 0.1, 0.2, -0.3);
        let direct = wrench_to_object_frame(&pose(), &w);
        assert!((wrench_adjoint_matrix(&pose()) * w - direct).norm() < 1e-12);
    }

    #[test]
    fn pure_force_at_offset_creates_r_cross_f_torque() {
        let pose = Isometry3::translation(0.0, 1.0, 0.0);
        let w = wrench_to_object_frame(&pose, &Vector6::new(0.0, 0.0, 10.0, 0.0, 0.0, 0.0));
        assert_eq!(w, Vector6::new(0.0, 0.0, 10.0, 10.0, 0.0, 0.0));
    }

    #[test]
    fn batch_transform_matches_single() {
        let ws = [
            Vector6::new(1.0, 2.0, 3.0, 0.0, 0.0, 0.5),
            Vector6::new(-1.0, 0.0, 3.0, 0.0, 0.1, 0.0),
        ];
        let batch = wrenches_to_object_frame(&pose(), &ws);
        for (w, b) in ws.iter().zip(&batch) {
            assert!((wrench_to_object_frame(&pose(), w) - b).norm() < 1e-12);
        }
    }
}
