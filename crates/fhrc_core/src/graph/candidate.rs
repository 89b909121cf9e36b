//! Candidate configurations: the nodes of the operation graph (thesis §5.2.1, §6.2.1). A candidate
//! is a composite configuration `q = (q_l, q_r, p_o)` with its object contacts: each gripper free,
//! grasping or pressing, and the environment contact regions of the object at its pose.

use nalgebra::{Isometry3, Point3, Vector3};
use serde::{Deserialize, Serialize};

use crate::robot::ARM_DOF;
use crate::stability::{ContactConfiguration, ContactPoint, ContactRegion, Side};

/// Two poses within this distance (m) and angle (rad) are the same contact.
pub const SAME_CONTACT_TOLERANCE: f64 = 1e-6;

/// What one gripper does to the object in a candidate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ArmContact {
    /// The gripper does not touch the object.
    Free,
    /// A parallel-plate grasp; the `<side>_gripper` frame in the object frame.
    Grasp(Isometry3<f64>),
    /// The gripper presses on the object at its origin, pushing along its +z (a frictional point
    /// contact); the `<side>_gripper` frame in the object frame.
    Press(Isometry3<f64>),
}

impl ArmContact {
    /// Whether the gripper touches the object.
    pub fn touches(&self) -> bool {
        !matches!(self, ArmContact::Free)
    }

    /// Whether `self` and `other` are the same contact (same kind, poses within
    /// [`SAME_CONTACT_TOLERANCE`]).
    pub fn same_as(&self, other: &ArmContact) -> bool {
        match (self, other) {
            (ArmContact::Free, ArmContact::Free) => true,
            (ArmContact::Grasp(a), ArmContact::Grasp(b))
            | (ArmContact::Press(a), ArmContact::Press(b)) => same_pose(a, b),
            _ => false,
        }
    }
}

/// One arm of a candidate: its contact and its joint angles (`None` for a free arm, which the robot
/// keeps where it is, out of the way).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ArmState {
    /// What the gripper does to the object.
    pub contact: ArmContact,
    /// The arm's joint angles (s0, s1, e0, e1, w0, w1, w2), rad, when it touches the object.
    pub joints: Option<[f64; ARM_DOF]>,
}

impl ArmState {
    /// A free arm.
    pub const FREE: ArmState = ArmState {
        contact: ArmContact::Free,
        joints: None,
    };
}

/// A candidate configuration of the operation graph.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Candidate {
    /// A name unique within its candidate set, e.g. `grasp-17` or `table_top-3-press-2`.
    pub id: String,
    /// The object frame in `base`.
    pub object_pose: Isometry3<f64>,
    /// The left arm.
    pub left: ArmState,
    /// The right arm.
    pub right: ArmState,
    /// The object's environment contacts (object frame), empty when it is held in the air.
    pub environment: Vec<ContactRegion>,
}

impl Candidate {
    /// The arm on `side`.
    pub fn arm(&self, side: Side) -> &ArmState {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }

    /// The grippers that touch the object, left first.
    pub fn touching_arms(&self) -> impl Iterator<Item = (Side, &ArmState)> {
        [(Side::Left, &self.left), (Side::Right, &self.right)]
            .into_iter()
            .filter(|(_, arm)| arm.contact.touches())
    }

    /// Whether only grasps hold the object (no environment contact, no press): the grasp check
    /// (Eq. 4.2) applies; otherwise the contact check (Eq. 4.3).
    pub fn is_grasp_only(&self) -> bool {
        self.environment.is_empty()
            && self
                .touching_arms()
                .all(|(_, arm)| matches!(arm.contact, ArmContact::Grasp(_)))
    }

    /// The contact configuration of Eq. 4.3: environment regions, presses as frictional point
    /// contacts with `friction` (the object's), grasps as wrench boxes.
    pub fn contact_configuration(&self, friction: f64) -> ContactConfiguration {
        let mut config = ContactConfiguration {
            object_pose: self.object_pose,
            environment: self.environment.clone(),
            presses: Vec::new(),
            grasps: Vec::new(),
        };
        for (side, arm) in self.touching_arms() {
            match arm.contact {
                ArmContact::Grasp(pose) => config.grasps.push((side, pose)),
                ArmContact::Press(pose) => config.presses.push(press_point(&pose, friction)),
                ArmContact::Free => {}
            }
        }
        config
    }
}

/// A press at the gripper origin: the gripper pushes along its +z, so the object's outward normal
/// there is the gripper's -z.
pub fn press_point(gripper_in_object: &Isometry3<f64>, friction: f64) -> ContactPoint {
    ContactPoint {
        position: Point3::from(gripper_in_object.translation.vector),
        normal: -(gripper_in_object.rotation * Vector3::z()),
        friction,
    }
}

fn same_pose(a: &Isometry3<f64>, b: &Isometry3<f64>) -> bool {
    (a.translation.vector - b.translation.vector).norm() <= SAME_CONTACT_TOLERANCE
        && a.rotation.angle_to(&b.rotation) <= SAME_CONTACT_TOLERANCE
}

fn same_regions(a: &[ContactRegion], b: &[ContactRegion]) -> bool {
    let same_point = |p: &ContactPoint, q: &ContactPoint| {
        (p.position - q.position).norm() <= SAME_CONTACT_TOLERANCE
            && (p.normal.normalize() - q.normal.normalize()).norm() <= SAME_CONTACT_TOLERANCE
    };
    a.len() == b.len()
        && a.iter().zip(b).all(|(r, s)| {
            r.surface == s.surface
                && r.points.len() == s.points.len()
                && r.points
                    .iter()
                    .zip(&s.points)
                    .all(|(p, q)| same_point(p, q))
        })
}

/// The number of grippers whose contact on the object changes from `a` to `b`: 0, 1 or 2 (the
/// operation graph's link weight of thesis §5.2.1).
pub fn gripper_moves(a: &Candidate, b: &Candidate) -> u32 {
    [Side::Left, Side::Right]
        .into_iter()
        .filter(|side| !a.arm(*side).contact.same_as(&b.arm(*side).contact))
        .count() as u32
}

/// Whether the object's environment contact changes from `a` to `b`: its regions differ, or it
/// touches the environment in both and its pose differs (it slides or is moved to another place).
pub fn environment_changes(a: &Candidate, b: &Candidate) -> bool {
    let touches = !a.environment.is_empty() || !b.environment.is_empty();
    !same_regions(&a.environment, &b.environment)
        || (touches && !same_pose(&a.object_pose, &b.object_pose))
}

/// The number of contact changes from `a` to `b` (thesis §6.2.1, Fig. 6.3): one for a change of the
/// environment contact, plus one per gripper whose contact changes (added, removed or moved).
pub fn contact_changes(a: &Candidate, b: &Candidate) -> u32 {
    gripper_moves(a, b) + u32::from(environment_changes(a, b))
}

/// Whether two candidates are the same configuration: same contacts, same object pose and the same
/// joint angles (within [`SAME_CONTACT_TOLERANCE`]).
pub fn same_configuration(a: &Candidate, b: &Candidate) -> bool {
    let same_joints = |x: &ArmState, y: &ArmState| match (x.joints, y.joints) {
        (None, None) => true,
        (Some(p), Some(q)) => p
            .iter()
            .zip(q)
            .all(|(u, v)| (u - v).abs() <= SAME_CONTACT_TOLERANCE),
        _ => false,
    };
    contact_changes(a, b) == 0
        && same_pose(&a.object_pose, &b.object_pose)
        && same_joints(&a.left, &b.left)
        && same_joints(&a.right, &b.right)
}

#[cfg(test)]
mod tests {
    use nalgebra::{Translation3, UnitQuaternion};

    use super::*;

    fn pose(x: f64) -> Isometry3<f64> {
        Isometry3::from_parts(Translation3::new(x, 0.0, 0.0), UnitQuaternion::identity())
    }

    fn grasp(x: f64) -> ArmState {
        ArmState {
            contact: ArmContact::Grasp(pose(x)),
            joints: Some([0.0; ARM_DOF]),
        }
    }

    fn candidate(left: ArmState, right: ArmState, environment: Vec<ContactRegion>) -> Candidate {
        Candidate {
            id: "c".into(),
            object_pose: pose(0.5),
            left,
            right,
            environment,
        }
    }

    fn region(x: f64) -> ContactRegion {
        ContactRegion {
            surface: "table_top".into(),
            points: vec![ContactPoint {
                position: Point3::new(x, 0.0, -0.01),
                normal: -Vector3::z(),
                friction: 0.5,
            }],
        }
    }

    #[test]
    fn gripper_moves_count_the_grippers_that_change() {
        let a = candidate(grasp(0.1), grasp(-0.1), vec![]);
        assert_eq!(gripper_moves(&a, &a), 0);
        assert_eq!(
            gripper_moves(&a, &candidate(grasp(0.2), grasp(-0.1), vec![])),
            1
        );
        assert_eq!(
            gripper_moves(&a, &candidate(grasp(0.2), grasp(-0.2), vec![])),
            2
        );
        assert_eq!(
            gripper_moves(&a, &candidate(ArmState::FREE, grasp(-0.1), vec![])),
            1
        );
    }

    #[test]
    fn fig_6_3_adding_a_gripper_and_changing_the_region_weighs_two() {
        let qa = candidate(ArmState::FREE, grasp(-0.1), vec![region(0.0)]);
        let qb = candidate(grasp(0.1), grasp(-0.1), vec![region(0.1)]);
        assert_eq!(contact_changes(&qa, &qb), 2);
        assert_eq!(contact_changes(&qa, &qa), 0);
        assert!(same_configuration(&qa, &qa));
        assert!(!same_configuration(&qa, &qb));
    }

    #[test]
    fn moving_an_object_that_touches_the_environment_changes_its_contact() {
        let qa = candidate(ArmState::FREE, grasp(-0.1), vec![region(0.0)]);
        let mut qb = qa.clone();
        qb.object_pose = pose(0.6);
        assert_eq!(contact_changes(&qa, &qb), 1);
    }

    #[test]
    fn presses_become_point_contacts_pushing_along_the_gripper_z() {
        let down = Isometry3::from_parts(
            Translation3::new(0.1, 0.0, 0.01),
            UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0),
        );
        let press = ArmState {
            contact: ArmContact::Press(down),
            joints: Some([0.0; ARM_DOF]),
        };
        let c = candidate(press, grasp(-0.1), vec![region(0.0)]);
        let config = c.contact_configuration(0.4);
        assert_eq!(config.presses.len(), 1);
        assert!((config.presses[0].normal - Vector3::z()).norm() < 1e-12);
        assert_eq!(config.grasps.len(), 1);
        assert!(!c.is_grasp_only());
    }
}
