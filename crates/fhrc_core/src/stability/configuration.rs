//! The inputs of the stability checks (thesis §4.2; ARCHITECTURE §4): grasp configurations given by
//! the grippers' poses, Jacobians, effort limits and gravity torques as plain numbers (so this module
//! does not depend on the robot model), and contact configurations given by contact points.

use std::fmt;

use nalgebra::{Isometry3, Point3, SMatrix, Vector3};
use serde::{Deserialize, Serialize};

use super::error::{StabilityError, require, require_finite};

/// Number of joints of one Baxter arm.
pub const ARM_JOINTS: usize = 7;

/// Which Baxter arm a gripper belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// The left arm, frame `left_gripper`.
    Left,
    /// The right arm, frame `right_gripper`.
    Right,
}

impl Side {
    /// `left` or `right`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Left => "left",
            Self::Right => "right",
        }
    }

    /// The gripper frame's name in `urdf/baxter.urdf`: `left_gripper` or `right_gripper`.
    pub fn gripper_frame(self) -> &'static str {
        match self {
            Self::Left => "left_gripper",
            Self::Right => "right_gripper",
        }
    }
}

impl fmt::Display for Side {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One gripper holding the object, with what the grasp check (Eq. 4.2) needs of its arm at the
/// configuration's joint angles `q`.
///
/// - `pose`: the `<side>_gripper` frame in `base` (y: the axis the fingers close along, z: from the
///   palm to the fingertips, ARCHITECTURE §4).
/// - `jacobian`: the geometric Jacobian `J(q)` in `base` at the gripper origin, linear rows first:
///   `[v; omega] = J qdot`, so a wrench `[f; tau]` (in `base`, about the gripper origin) that the
///   gripper applies needs joint torques `J^T [f; tau]` (thesis Eq. 4.1).
/// - `effort_limit`: the URDF effort limits; a joint torque must lie in `[-limit, +limit]` (> 0).
/// - `gravity_torque`: `g(q)`, the joint torques that hold the arm itself against gravity; added to
///   `J^T f_g` only when [`CheckOptions::arm_gravity`](super::CheckOptions::arm_gravity) is set.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GripperState {
    /// Which arm.
    pub side: Side,
    /// The gripper frame in `base`.
    pub pose: Isometry3<f64>,
    /// Geometric Jacobian in `base` at the gripper origin, linear rows first.
    pub jacobian: SMatrix<f64, 6, ARM_JOINTS>,
    /// URDF effort limits, N m (> 0).
    pub effort_limit: [f64; ARM_JOINTS],
    /// Gravity torques `g(q)`, N m (used only with `arm_gravity`).
    pub gravity_torque: [f64; ARM_JOINTS],
}

/// A grasp configuration: the object's pose and the one or two grippers holding it (thesis §4.2.1,
/// Fig. 4.4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspConfiguration {
    /// The object frame in `base`.
    pub object_pose: Isometry3<f64>,
    /// One (unimanual) or two (bimanual, one per side) grippers.
    pub grippers: Vec<GripperState>,
}

/// A point contact on the object (thesis §4.2.2, Fig. 4.5), in the object frame.
///
/// `normal` points OUT of the object; the contact force on the object pushes along `-normal` and lies
/// in the Coulomb cone of half-angle `atan(friction)` about `-normal`. The normal need not be unit
/// length (it is normalised), but must not be zero.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactPoint {
    /// Contact position, object frame, m.
    pub position: Point3<f64>,
    /// Outward surface normal of the object at the contact, object frame.
    pub normal: Vector3<f64>,
    /// Coulomb friction coefficient (>= 0).
    pub friction: f64,
}

/// An environment contact region (thesis Fig. 4.5, `c_e`): the points of one environment surface
/// touching the object, already discretised.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactRegion {
    /// Name of the environment surface. Containment compares the points' positions, normals and
    /// friction coefficients, which is what the thesis' same-surface rule (§6.3.2) guards.
    pub surface: String,
    /// The discretised contact points.
    pub points: Vec<ContactPoint>,
}

/// A contact configuration (thesis §4.2.2 and §6.3): the object's pose, its environment contacts
/// `c_e` and its robot contacts `c_r` (frictional presses and grasps).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactConfiguration {
    /// The object frame in `base` (gravity acts along `base` -z).
    pub object_pose: Isometry3<f64>,
    /// Environment contact regions.
    #[serde(default)]
    pub environment: Vec<ContactRegion>,
    /// Robot presses: frictional point contacts.
    #[serde(default)]
    pub presses: Vec<ContactPoint>,
    /// Robot grasps: the `<side>_gripper` frame in the object frame; each is a wrench-box contact
    /// with the [`GripLimits`](super::GripLimits).
    #[serde(default)]
    pub grasps: Vec<(Side, Isometry3<f64>)>,
}

/// A copy of `pose` with a unit quaternion, or an error naming `field` for non-finite numbers or a
/// zero quaternion.
pub(crate) fn checked_pose(
    field: &str,
    pose: &Isometry3<f64>,
) -> Result<Isometry3<f64>, StabilityError> {
    require_finite(
        &format!("{field}.translation"),
        pose.translation.vector.as_slice(),
    )?;
    let q = pose.rotation.quaternion().coords;
    require_finite(&format!("{field}.rotation"), q.as_slice())?;
    let norm = q.norm();
    require(
        norm > 1e-12,
        || format!("{field}.rotation"),
        norm,
        "a non-zero quaternion",
    )?;
    let mut pose = *pose;
    pose.rotation.renormalize();
    Ok(pose)
}

impl GripperState {
    /// Checks every number (finite, effort limits > 0); paths are relative (`jacobian`).
    pub fn validate(&self) -> Result<(), StabilityError> {
        checked_pose("pose", &self.pose)?;
        require_finite("jacobian", self.jacobian.as_slice())?;
        require_finite("effort_limit", &self.effort_limit)?;
        require_finite("gravity_torque", &self.gravity_torque)?;
        for (i, limit) in self.effort_limit.iter().enumerate() {
            require(
                *limit > 0.0,
                || format!("effort_limit[{i}]"),
                *limit,
                "effort_limit > 0",
            )?;
        }
        Ok(())
    }
}

impl GraspConfiguration {
    /// Checks the configuration: a usable object pose, one or two valid grippers, not both on the
    /// same side.
    pub fn validate(&self) -> Result<(), StabilityError> {
        checked_pose("object_pose", &self.object_pose)?;
        let count = self.grippers.len();
        if !(1..=2).contains(&count) {
            return Err(StabilityError::GripperCount {
                field: "grippers".to_owned(),
                count,
            });
        }
        for (i, gripper) in self.grippers.iter().enumerate() {
            gripper
                .validate()
                .map_err(|e| e.within(&format!("grippers[{i}]")))?;
        }
        if count == 2 && self.grippers[0].side == self.grippers[1].side {
            return Err(StabilityError::DuplicateSide {
                field: "grippers[1].side".to_owned(),
                side: self.grippers[1].side,
            });
        }
        Ok(())
    }
}

impl ContactPoint {
    /// Checks the point (finite, non-zero normal, friction >= 0); paths are relative (`normal`).
    pub fn validate(&self) -> Result<(), StabilityError> {
        require_finite("position", self.position.coords.as_slice())?;
        require_finite("normal", self.normal.as_slice())?;
        require_finite("friction", &[self.friction])?;
        let norm = self.normal.norm();
        require(
            norm > 1e-12,
            || "normal".to_owned(),
            norm,
            "a non-zero normal",
        )?;
        require(
            self.friction >= 0.0,
            || "friction".to_owned(),
            self.friction,
            "friction >= 0",
        )
    }
}

impl ContactConfiguration {
    /// Checks every pose and point.
    pub fn validate(&self) -> Result<(), StabilityError> {
        checked_pose("object_pose", &self.object_pose)?;
        for (r, region) in self.environment.iter().enumerate() {
            for (p, point) in region.points.iter().enumerate() {
                point
                    .validate()
                    .map_err(|e| e.within(&format!("environment[{r}].points[{p}]")))?;
            }
        }
        for (p, point) in self.presses.iter().enumerate() {
            point
                .validate()
                .map_err(|e| e.within(&format!("presses[{p}]")))?;
        }
        for (g, (_, pose)) in self.grasps.iter().enumerate() {
            checked_pose(&format!("grasps[{g}]"), pose)?;
        }
        Ok(())
    }

    /// Number of point contacts (environment points and presses).
    pub fn point_count(&self) -> usize {
        let environment: usize = self.environment.iter().map(|r| r.points.len()).sum();
        environment + self.presses.len()
    }
}
