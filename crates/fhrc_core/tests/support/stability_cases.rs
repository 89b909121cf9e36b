//! Random grasp-check instances for the stability tests and benchmark: realistic Baxter-like arms
//! (a random 7-revolute chain ending at the gripper gives the geometric Jacobian), random gripper
//! poses near the object, random operation wrenches.

#![allow(dead_code)]

use fhrc_core::stability::{ARM_JOINTS, GraspConfiguration, GripperState, Side};
use fhrc_core::task::{
    ForcefulOperation, ForcefulTask, ModelledOperation, ObjectDescription, ObjectShape,
    OperationLibrary, OperationType, model_task,
};
use nalgebra::{Isometry3, Point3, SMatrix, Translation3, UnitQuaternion, Vector3, Vector6};
use rand::{Rng, RngExt};

/// Baxter's URDF effort limits (s0, s1, e0, e1, w0, w1, w2), N m.
pub const BAXTER_EFFORT: [f64; ARM_JOINTS] = [50.0, 50.0, 50.0, 50.0, 15.0, 15.0, 15.0];

pub fn board(mass: f64, com: Point3<f64>) -> ObjectDescription {
    ObjectDescription {
        name: "board".into(),
        shape: ObjectShape::Box {
            size: Vector3::new(0.6, 0.4, 0.02),
        },
        mass,
        centre_of_mass: com,
        friction: 0.5,
    }
}

/// One drilling at `pose` (object frame) on `object`, modelled with the thesis' library.
pub fn drilling(object: &ObjectDescription, pose: Isometry3<f64>) -> ModelledOperation {
    let task = ForcefulTask {
        id: "t".into(),
        description: String::new(),
        object: object.clone(),
        operations: vec![ForcefulOperation::new(OperationType::Drilling, "d", pose)],
    };
    let mut modelled = model_task(&task, &OperationLibrary::thesis()).unwrap();
    modelled.operations.remove(0)
}

fn unit(rng: &mut impl Rng) -> Vector3<f64> {
    loop {
        let v = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let n = v.norm();
        if n > 0.1 && n <= 1.0 {
            return v / n;
        }
    }
}

pub fn rotation(rng: &mut impl Rng) -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(unit(rng) * rng.random_range(0.0..std::f64::consts::PI))
}

/// The geometric Jacobian (linear rows first, in base) at `tip` of a 7-revolute chain whose joints
/// sit at random points 0.1-1.1 m from the tip with random axes.
pub fn chain_jacobian(rng: &mut impl Rng, tip: &Point3<f64>) -> SMatrix<f64, 6, ARM_JOINTS> {
    let mut j = SMatrix::<f64, 6, ARM_JOINTS>::zeros();
    for c in 0..ARM_JOINTS {
        let reach = 0.1 + 1.0 * (ARM_JOINTS - c) as f64 / ARM_JOINTS as f64;
        let origin = tip + unit(rng) * reach * rng.random_range(0.5..1.0);
        let axis = unit(rng);
        let linear = axis.cross(&(tip - origin));
        for r in 0..3 {
            j[(r, c)] = linear[r];
            j[(3 + r, c)] = axis[r];
        }
    }
    j
}

pub fn gripper(rng: &mut impl Rng, side: Side, near: &Point3<f64>) -> GripperState {
    let offset = unit(rng) * rng.random_range(0.0..0.3);
    let position = near + offset;
    GripperState {
        side,
        pose: Isometry3::from_parts(Translation3::from(position.coords), rotation(rng)),
        jacobian: chain_jacobian(rng, &position),
        effort_limit: BAXTER_EFFORT,
        gravity_torque: std::array::from_fn(|_| rng.random_range(-8.0..8.0)),
    }
}

/// A random configuration with one or two grippers near an object at a random pose.
pub fn configuration(rng: &mut impl Rng, bimanual: bool) -> GraspConfiguration {
    let object_pose = Isometry3::from_parts(
        Translation3::new(
            rng.random_range(0.5..0.9),
            rng.random_range(-0.3..0.3),
            rng.random_range(0.0..0.4),
        ),
        rotation(rng),
    );
    let centre = object_pose * Point3::origin();
    let mut grippers = vec![gripper(rng, Side::Left, &centre)];
    if bimanual {
        grippers.push(gripper(rng, Side::Right, &centre));
    }
    GraspConfiguration {
        object_pose,
        grippers,
    }
}

/// A random operation wrench in the object frame about its origin (up to 40 N, 1.5 N m).
pub fn wrench(rng: &mut impl Rng) -> Vector6<f64> {
    let f = unit(rng) * rng.random_range(0.0..40.0);
    let t = unit(rng) * rng.random_range(0.0..1.5);
    Vector6::new(f.x, f.y, f.z, t.x, t.y, t.z)
}

use fhrc_core::stability::{ContactConfiguration, ContactPoint, ContactRegion};

/// A contact point on the 0.6 x 0.4 x 0.02 board of [`board`] with the face's outward normal.
pub fn board_point(x: f64, y: f64, face: usize, friction: f64) -> ContactPoint {
    let (position, normal) = match face {
        0 => (Point3::new(x, y, -0.01), -Vector3::z()),
        1 => (Point3::new(x, y, 0.01), Vector3::z()),
        2 => (Point3::new(0.3, y, 0.0), Vector3::x()),
        3 => (Point3::new(-0.3, y, 0.0), -Vector3::x()),
        4 => (Point3::new(x, 0.2, 0.0), Vector3::y()),
        _ => (Point3::new(x, -0.2, 0.0), -Vector3::y()),
    };
    ContactPoint {
        position,
        normal,
        friction,
    }
}

/// The board lying on a table: its bottom face's four corners touch the surface `table`.
pub fn on_table(friction: f64) -> ContactConfiguration {
    let corners = [(0.3, 0.2), (-0.3, 0.2), (0.3, -0.2), (-0.3, -0.2)];
    ContactConfiguration {
        object_pose: Isometry3::translation(0.7, 0.0, 0.0),
        environment: vec![ContactRegion {
            surface: "table".into(),
            points: corners
                .iter()
                .map(|(x, y)| board_point(*x, *y, 0, friction))
                .collect(),
        }],
        presses: vec![],
        grasps: vec![],
    }
}
