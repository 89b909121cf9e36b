//! Poses, points and wrenches.
use fhrc_msgs::geometry_msgs::{Point, Pose, Quaternion, Vector3, Wrench};
use nalgebra::{
    Isometry3, Point3, Quaternion as NaQuaternion, Translation3, UnitQuaternion, Vector6,
};

use super::task::{ConversionError, ConversionErrorKind};

/// How far a quaternion's norm may be from 1 before it is rejected (not silently normalised).
pub const QUATERNION_NORM_TOLERANCE: f64 = 1e-3;

/// A finite number, or an error naming `field`.
pub fn finite(value: f64, field: &str) -> Result<f64, ConversionError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ConversionError::new(
            ConversionErrorKind::NonFinite,
            field,
            format!("{field} is {value}, not a finite number"),
        ))
    }
}

/// A point with finite coordinates.
pub fn point_from_msg(point: &Point, field: &str) -> Result<Point3<f64>, ConversionError> {
    Ok(Point3::new(
        finite(point.x, &format!("{field}.x"))?,
        finite(point.y, &format!("{field}.y"))?,
        finite(point.z, &format!("{field}.z"))?,
    ))
}

/// A pose with a finite position and a unit quaternion (within [`QUATERNION_NORM_TOLERANCE`];
/// it is then normalised exactly).
pub fn pose_from_msg(pose: &Pose, field: &str) -> Result<Isometry3<f64>, ConversionError> {
    let position = point_from_msg(&pose.position, &format!("{field}.position"))?;
    let rotation = rotation_from_msg(&pose.orientation, &format!("{field}.orientation"))?;
    Ok(Isometry3::from_parts(
        Translation3::from(position.coords),
        rotation,
    ))
}

fn rotation_from_msg(q: &Quaternion, field: &str) -> Result<UnitQuaternion<f64>, ConversionError> {
    for (value, axis) in [(q.x, "x"), (q.y, "y"), (q.z, "z"), (q.w, "w")] {
        finite(value, &format!("{field}.{axis}"))?;
    }
    let quaternion = NaQuaternion::new(q.w, q.x, q.y, q.z);
    let norm = quaternion.norm();
    if (norm - 1.0).abs() > QUATERNION_NORM_TOLERANCE {
        return Err(ConversionError::new(
            ConversionErrorKind::BadQuaternion,
            field,
            format!("{field} has norm {norm:.6}, not a unit quaternion"),
        ));
    }
    Ok(UnitQuaternion::from_quaternion(quaternion))
}

/// A pose message from an isometry.
pub fn pose_to_msg(pose: &Isometry3<f64>) -> Pose {
    let t = pose.translation.vector;
    let q = pose.rotation.quaternion();
    Pose {
        position: Point {
            x: t.x,
            y: t.y,
            z: t.z,
        },
        orientation: Quaternion {
            x: q.i,
            y: q.j,
            z: q.k,
            w: q.w,
        },
    }
}

/// A point message.
pub fn point_to_msg(point: &Point3<f64>) -> Point {
    Point {
        x: point.x,
        y: point.y,
        z: point.z,
    }
}

/// A wrench message from `[fx, fy, fz, tx, ty, tz]`.
pub fn wrench_to_msg(wrench: &Vector6<f64>) -> Wrench {
    Wrench {
        force: Vector3 {
            x: wrench[0],
            y: wrench[1],
            z: wrench[2],
        },
        torque: Vector3 {
            x: wrench[3],
            y: wrench[4],
            z: wrench[5],
        },
    }
}

/// `[fx, fy, fz, tx, ty, tz]` from a wrench message.
pub fn wrench_from_msg(wrench: &Wrench) -> Vector6<f64> {
    Vector6::new(
        wrench.force.x,
        wrench.force.y,
        wrench.force.z,
        wrench.torque.x,
        wrench.torque.y,
        wrench.torque.z,
    )
}
