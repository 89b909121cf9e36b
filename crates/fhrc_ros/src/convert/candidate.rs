//! Operation-graph candidates (`fhrc_core::graph::Candidate`) <-> `fhrc_msgs/Configuration`.
use fhrc_core::graph::{ArmContact, ArmState, Candidate};
use fhrc_core::robot::ARM_DOF;
use fhrc_core::stability::{ContactRegion, Side};
use fhrc_msgs::geometry_msgs::Vector3;
use fhrc_msgs::msg::{Configuration, ContactRegion as ContactRegionMsg};

use super::geometry::{point_to_msg, pose_from_msg, pose_to_msg};
use super::stability::{BaxterArms, arm_angles, region_from_msg};
use super::task::ConversionError;

/// The message of `candidate`: joint names and positions of the arms that touch the object (left
/// first), their modes and contact poses, the environment regions (one normal and friction per
/// region, its first point's).
pub fn candidate_to_msg(candidate: &Candidate, arms: &BaxterArms) -> Configuration {
    let mut msg = Configuration {
        id: candidate.id.clone(),
        object_pose: pose_to_msg(&candidate.object_pose),
        environment_contacts: candidate.environment.iter().map(region_to_msg).collect(),
        ..Default::default()
    };
    for side in [Side::Left, Side::Right] {
        let arm = candidate.arm(side);
        let (mode, pose) = match arm.contact {
            ArmContact::Free => (Configuration::ARM_FREE, None),
            ArmContact::Grasp(p) => (Configuration::ARM_GRASP, Some(p)),
            ArmContact::Press(p) => (Configuration::ARM_PRESS, Some(p)),
        };
        let pose = pose.map(|p| pose_to_msg(&p)).unwrap_or_default();
        match side {
            Side::Left => (msg.left_mode, msg.left_grasp) = (mode, pose),
            Side::Right => (msg.right_mode, msg.right_grasp) = (mode, pose),
        }
        if let Some(q) = arm.joints {
            msg.joint_names
                .extend(arms.joint_names(side).iter().cloned());
            msg.joint_positions.extend(q);
        }
    }
    msg
}

fn region_to_msg(region: &ContactRegion) -> ContactRegionMsg {
    let first = region.points.first();
    let normal = first.map(|p| p.normal.normalize()).unwrap_or_default();
    ContactRegionMsg {
        surface: region.surface.clone(),
        points: region
            .points
            .iter()
            .map(|p| point_to_msg(&p.position))
            .collect(),
        normal: Vector3 {
            x: normal.x,
            y: normal.y,
            z: normal.z,
        },
        friction: first.map_or(0.0, |p| p.friction),
    }
}

/// The candidate of message `msg` (`field` is its path for errors). An arm that grasps or presses
/// needs its seven joint positions.
pub fn candidate_from_msg(
    msg: &Configuration,
    field: &str,
    arms: &BaxterArms,
) -> Result<Candidate, ConversionError> {
    let arm = |side: Side, mode: u8, pose: &fhrc_msgs::geometry_msgs::Pose| {
        let name = format!("{field}.{side}_grasp");
        let contact = match mode {
            Configuration::ARM_FREE => return Ok(ArmState::FREE),
            Configuration::ARM_GRASP => ArmContact::Grasp(pose_from_msg(pose, &name)?),
            Configuration::ARM_PRESS => ArmContact::Press(pose_from_msg(pose, &name)?),
            other => {
                return Err(ConversionError::new(
                    super::task::ConversionErrorKind::BadObject,
                    &format!("{field}.{side}_mode"),
                    format!("{field}.{side}_mode {other} is not ARM_FREE, ARM_GRASP or ARM_PRESS"),
                ));
            }
        };
        let joints: [f64; ARM_DOF] = arm_angles(msg, field, arms, side)?;
        Ok(ArmState {
            contact,
            joints: Some(joints),
        })
    };
    let environment = msg
        .environment_contacts
        .iter()
        .enumerate()
        .map(|(i, r)| region_from_msg(r, &format!("{field}.environment_contacts[{i}]")))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Candidate {
        id: msg.id.clone(),
        object_pose: pose_from_msg(&msg.object_pose, &format!("{field}.object_pose"))?,
        left: arm(Side::Left, msg.left_mode, &msg.left_grasp)?,
        right: arm(Side::Right, msg.right_mode, &msg.right_grasp)?,
        environment,
    })
}
