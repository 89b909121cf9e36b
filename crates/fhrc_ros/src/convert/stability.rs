//! `fhrc_msgs/Configuration` -> the stability checks' inputs (thesis 4.2): a configuration whose
//! arms only grasp (or are free) is a grasp configuration for Eq. 4.2, with each grasping arm's
//! gripper pose, Jacobian, effort limits and gravity torques from its joint angles; one with
//! environment contacts or presses is a contact configuration for Eq. 4.3.
use fhrc_core::robot::{ARM_DOF, Arm, FixedChain, RobotError, RobotModel};
use fhrc_core::stability::{
    ContactConfiguration, ContactPoint, ContactRegion, GraspConfiguration, GripperState, Side,
};
use fhrc_core::task::ObjectDescription as CoreObject;
use fhrc_msgs::msg::{Configuration, ContactRegion as ContactRegionMsg};
use nalgebra::{Isometry3, Point3, Vector3};

use super::geometry::{finite, point_from_msg, pose_from_msg};
use super::task::{ConversionError, ConversionErrorKind};

/// Most contact points one configuration may carry.
pub const MAX_CONTACT_POINTS: usize = 1000;

/// One configuration, classified.
#[derive(Debug, Clone)]
pub enum StabilityInput {
    /// Only grasps: the grasp LP (Eq. 4.2).
    Grasp(GraspConfiguration),
    /// Environment contacts or presses: the contact QP (Eq. 4.3).
    Contact(ContactConfiguration),
}

/// Both Baxter arm chains, for the grasp inputs.
#[derive(Debug, Clone)]
pub struct BaxterArms {
    left: FixedChain<ARM_DOF>,
    right: FixedChain<ARM_DOF>,
}

impl BaxterArms {
    /// The arm chains `base` -> `<side>_gripper` of `model`.
    pub fn new(model: &RobotModel) -> Result<Self, RobotError> {
        Ok(Self {
            left: Arm::Left.chain(model)?,
            right: Arm::Right.chain(model)?,
        })
    }

    fn chain(&self, side: Side) -> &FixedChain<ARM_DOF> {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }

    /// The gripper state of arm `side` at joint angles `q` (root first, s0..w2).
    pub fn gripper_state(
        &self,
        side: Side,
        q: &[f64; ARM_DOF],
    ) -> Result<GripperState, RobotError> {
        GripperState::from_arm(self.chain(side), side, q)
    }

    /// The joint names of arm `side`, root first.
    pub fn joint_names(&self, side: Side) -> &[String] {
        self.chain(side).chain().joint_names()
    }
}

/// Classifies and converts configuration `msg` (`field` is its path, e.g. `configurations[3]`).
pub fn stability_input_from_msg(
    msg: &Configuration,
    field: &str,
    arms: &BaxterArms,
    object: &CoreObject,
) -> Result<StabilityInput, ConversionError> {
    let object_pose = pose_from_msg(&msg.object_pose, &format!("{field}.object_pose"))?;
    let modes = [(Side::Left, msg.left_mode), (Side::Right, msg.right_mode)];
    for (side, mode) in modes {
        if mode > Configuration::ARM_PRESS {
            return Err(bad(
                &format!("{field}.{side}_mode"),
                format!("{field}.{side}_mode {mode} is not ARM_FREE, ARM_GRASP or ARM_PRESS"),
            ));
        }
    }
    let presses = modes.iter().any(|(_, m)| *m == Configuration::ARM_PRESS);
    if msg.environment_contacts.is_empty() && !presses {
        grasp_input(msg, field, arms, object_pose).map(StabilityInput::Grasp)
    } else {
        contact_input(msg, field, object, object_pose).map(StabilityInput::Contact)
    }
}

fn grasp_input(
    msg: &Configuration,
    field: &str,
    arms: &BaxterArms,
    object_pose: Isometry3<f64>,
) -> Result<GraspConfiguration, ConversionError> {
    let mut grippers = Vec::new();
    for (side, mode) in [(Side::Left, msg.left_mode), (Side::Right, msg.right_mode)] {
        if mode == Configuration::ARM_GRASP {
            let q = arm_angles(msg, field, arms, side)?;
            let state = arms
                .gripper_state(side, &q)
                .map_err(|e| bad(&format!("{field}.joint_positions"), e.to_string()))?;
            grippers.push(state);
        }
    }
    if grippers.is_empty() {
        return Err(bad(
            &format!("{field}.left_mode"),
            format!("{field} has no grasp and no contact: nothing holds the object"),
        ));
    }
    Ok(GraspConfiguration {
        object_pose,
        grippers,
    })
}

pub(crate) fn arm_angles(
    msg: &Configuration,
    field: &str,
    arms: &BaxterArms,
    side: Side,
) -> Result<[f64; ARM_DOF], ConversionError> {
    if msg.joint_names.len() != msg.joint_positions.len() {
        return Err(ConversionError::new(
            ConversionErrorKind::WrongSize,
            &format!("{field}.joint_positions"),
            format!(
                "{field} has {} joint names but {} positions",
                msg.joint_names.len(),
                msg.joint_positions.len()
            ),
        ));
    }
    for name in &msg.joint_names {
        let known = arms.joint_names(Side::Left).contains(name)
            || arms.joint_names(Side::Right).contains(name);
        if !known {
            return Err(ConversionError::new(
                ConversionErrorKind::UnknownName,
                &format!("{field}.joint_names"),
                format!("{field}: unknown joint {name:?}"),
            ));
        }
    }
    let mut q = [0.0; ARM_DOF];
    for (slot, name) in q.iter_mut().zip(arms.joint_names(side)) {
        let index = msg
            .joint_names
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| {
                ConversionError::new(
                    ConversionErrorKind::UnknownName,
                    &format!("{field}.joint_names"),
                    format!("{field}: the {side} arm grasps but joint {name} is missing"),
                )
            })?;
        *slot = finite(
            msg.joint_positions[index],
            &format!("{field}.joint_positions[{index}]"),
        )?;
    }
    Ok(q)
}

fn contact_input(
    msg: &Configuration,
    field: &str,
    object: &CoreObject,
    object_pose: Isometry3<f64>,
) -> Result<ContactConfiguration, ConversionError> {
    let environment = msg
        .environment_contacts
        .iter()
        .enumerate()
        .map(|(i, region)| region_from_msg(region, &format!("{field}.environment_contacts[{i}]")))
        .collect::<Result<Vec<_>, _>>()?;
    let total: usize = environment.iter().map(|r| r.points.len()).sum();
    if total > MAX_CONTACT_POINTS {
        return Err(bad(
            &format!("{field}.environment_contacts"),
            format!("{field} has {total} contact points, more than {MAX_CONTACT_POINTS}"),
        ));
    }
    let mut config = ContactConfiguration {
        object_pose,
        environment,
        presses: vec![],
        grasps: vec![],
    };
    for (side, mode, grasp, name) in [
        (Side::Left, msg.left_mode, &msg.left_grasp, "left_grasp"),
        (Side::Right, msg.right_mode, &msg.right_grasp, "right_grasp"),
    ] {
        let pose = || pose_from_msg(grasp, &format!("{field}.{name}"));
        match mode {
            Configuration::ARM_GRASP => config.grasps.push((side, pose()?)),
            Configuration::ARM_PRESS => config
                .presses
                .push(press_contact(&pose()?, object.friction)),
            _ => {}
        }
    }
    Ok(config)
}

/// A press: a frictional point contact at the gripper origin; the gripper pushes along its +z, so
/// the object's outward normal there is the gripper's -z.
fn press_contact(gripper_in_object: &Isometry3<f64>, friction: f64) -> ContactPoint {
    ContactPoint {
        position: Point3::from(gripper_in_object.translation.vector),
        normal: -(gripper_in_object.rotation * Vector3::z()),
        friction,
    }
}

pub(crate) fn region_from_msg(
    msg: &ContactRegionMsg,
    field: &str,
) -> Result<ContactRegion, ConversionError> {
    let normal = Vector3::new(
        finite(msg.normal.x, &format!("{field}.normal.x"))?,
        finite(msg.normal.y, &format!("{field}.normal.y"))?,
        finite(msg.normal.z, &format!("{field}.normal.z"))?,
    );
    if normal.norm() < 1e-9 {
        return Err(bad(
            &format!("{field}.normal"),
            format!("{field}.normal is zero"),
        ));
    }
    let friction = finite(msg.friction, &format!("{field}.friction"))?;
    let points = msg
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            Ok(ContactPoint {
                position: point_from_msg(p, &format!("{field}.points[{i}]"))?,
                normal,
                friction,
            })
        })
        .collect::<Result<Vec<_>, ConversionError>>()?;
    Ok(ContactRegion {
        surface: msg.surface.clone(),
        points,
    })
}

fn bad(field: &str, message: String) -> ConversionError {
    ConversionError::new(ConversionErrorKind::BadObject, field, message)
}
