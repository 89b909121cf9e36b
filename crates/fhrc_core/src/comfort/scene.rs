//! What the comfort planner prepares once per person and object: the person's arm, Baxter's arms
//! with their inverse kinematics and collision checkers, the object's shape, and the point sets of
//! the peripersonal-space metric.

use nalgebra::{Isometry3, Point3};

use super::error::ComfortError;
use super::human::{BodyPose, HUMAN_ARM_DOF, Hand, HumanArm};
use super::peripersonal::spread_along;
use crate::robot::collision::{AllowedCollisions, CollisionChecker, Environment, HeldObject};
use crate::robot::{ARM_DOF, Arm, FixedChain, IkSettings, IkSolver, ReachBound, RobotModel};
use crate::stability::{CheckOptions, GripLimits, Side};
use crate::task::{ObjectDescription, PreparedShape, TaskLimits};

/// Baxter's link frames along each arm, shoulder to gripper (`{side}_` prefixed).
const ARM_FRAMES: [&str; 9] = [
    "upper_shoulder",
    "lower_shoulder",
    "upper_elbow",
    "lower_elbow",
    "upper_forearm",
    "lower_forearm",
    "wrist",
    "hand",
    "gripper",
];

/// Baxter's torso frames for the torso points.
const TORSO_FRAMES: [&str; 2] = ["torso", "head"];

/// One Baxter arm: its chain, inverse kinematics and the link indices of its frames.
#[derive(Debug, Clone)]
pub(crate) struct RobotArm {
    pub(crate) chain: FixedChain<ARM_DOF>,
    pub(crate) ik: IkSolver<ARM_DOF>,
    reach: Option<ReachBound>,
    frames: Vec<usize>,
}

impl RobotArm {
    /// Whether the gripper may reach `target` ([`ReachBound`]): the search drops a pose out of
    /// reach without running the inverse kinematics, whose failures cost the most.
    pub(crate) fn may_reach(&self, target: &Isometry3<f64>) -> bool {
        self.reach
            .is_none_or(|r| r.may_reach(&Point3::from(target.translation.vector)))
    }
}

/// The prepared scene of comfort planning: one person, Baxter, one held object.
#[derive(Debug, Clone)]
pub struct ComfortScene {
    pub(crate) human: HumanArm,
    pub(crate) robot: RobotModel,
    pub(crate) arms: [RobotArm; 2],
    torso: Vec<usize>,
    /// Collision checkers holding the object with the left, the right and both grippers.
    checkers: [CollisionChecker; 3],
    pub(crate) object: ObjectDescription,
    pub(crate) shape: PreparedShape,
    pub(crate) limits: GripLimits,
    pub(crate) options: CheckOptions,
    /// Body points in the body frame (the working arm's come from its joints).
    body_points: Vec<Point3<f64>>,
}

/// Inverse kinematics settings of Baxter's arms while searching: few restarts, a candidate pose
/// that needs many is dropped.
pub fn robot_ik_settings() -> IkSettings {
    IkSettings {
        max_attempts: 4,
        ..IkSettings::default()
    }
}

impl ComfortScene {
    /// Prepares the scene (Baxter `robot` with its allowed self-collisions, the person's arm, the
    /// object held in the air, the grip limits and check options of the stability check).
    pub fn new(
        robot: &RobotModel,
        allowed: &AllowedCollisions,
        human: HumanArm,
        object: &ObjectDescription,
        limits: GripLimits,
        options: CheckOptions,
    ) -> Result<Self, ComfortError> {
        let shape = object
            .shape
            .prepare_within(&TaskLimits::default())
            .map_err(|e| ComfortError::invalid("object", &e.to_string()))?;
        let arms = [
            robot_arm(robot, Side::Left)?,
            robot_arm(robot, Side::Right)?,
        ];
        let torso = link_indices(robot, TORSO_FRAMES.iter().map(|f| (*f).to_owned()))?;
        let checkers = collision_checkers(robot, allowed, object)?;
        let body_points = fixed_body_points(&human);
        Ok(Self {
            human,
            robot: robot.clone(),
            arms,
            torso,
            checkers,
            object: object.clone(),
            shape,
            limits,
            options,
            body_points,
        })
    }

    /// The person's arm.
    pub fn human(&self) -> &HumanArm {
        &self.human
    }

    /// The held object.
    pub fn object(&self) -> &ObjectDescription {
        &self.object
    }

    /// The arm on `side`.
    pub(crate) fn arm(&self, side: Side) -> &RobotArm {
        &self.arms[usize::from(side == Side::Right)]
    }

    /// Baxter's model configuration with the given arm joints (other joints at zero).
    pub(crate) fn robot_configuration(
        &self,
        joints: &[(Side, [f64; ARM_DOF])],
    ) -> Result<Vec<f64>, ComfortError> {
        let mut q = vec![0.0; self.robot.dof()];
        for (side, arm_q) in joints {
            self.arm(*side)
                .chain
                .chain()
                .write_into_model_configuration(arm_q, &mut q)?;
        }
        Ok(q)
    }

    /// The robot's points (per arm along its frames, and along the torso) from link poses.
    pub(crate) fn robot_points(&self, link_poses: &[Isometry3<f64>]) -> Vec<Point3<f64>> {
        let settings = &self.human.settings().robot_points;
        let at = |links: &[usize]| -> Vec<Point3<f64>> {
            links
                .iter()
                .map(|&l| Point3::from(link_poses[l].translation.vector))
                .collect()
        };
        let mut points = Vec::with_capacity(2 * settings.per_arm + settings.torso);
        for arm in &self.arms {
            points.extend(spread_along(&at(&arm.frames), settings.per_arm));
        }
        points.extend(spread_along(&at(&self.torso), settings.torso));
        points
    }

    /// The person's points in `base` at body pose `body` and arm joints `q`, with how many of
    /// them (the last ones) are on the hand.
    pub(crate) fn person_points(
        &self,
        body: &BodyPose,
        q: &[f64; HUMAN_ARM_DOF],
    ) -> Result<(Vec<Point3<f64>>, usize), ComfortError> {
        let frame = body.isometry(self.human.person().floor());
        let [shoulder, elbow, wrist, fingertip] = self.human.joint_positions(q)?;
        let [upper, fore, hand] = self.human.settings().body_points.working_arm;
        let mut points: Vec<Point3<f64>> = self.body_points.iter().map(|p| frame * p).collect();
        for (ends, count) in [([shoulder, elbow], upper), ([elbow, wrist], fore)] {
            points.extend(spread_along(&ends, count).into_iter().map(|p| frame * p));
        }
        points.extend(
            spread_along(&[wrist, fingertip], hand)
                .into_iter()
                .map(|p| frame * p),
        );
        Ok((points, hand))
    }

    /// The collision checker for the object held by `sides`.
    pub(crate) fn checker(&self, sides: &[Side]) -> &CollisionChecker {
        match sides {
            [Side::Left] => &self.checkers[0],
            [Side::Right] => &self.checkers[1],
            _ => &self.checkers[2],
        }
    }
}

fn robot_arm(robot: &RobotModel, side: Side) -> Result<RobotArm, ComfortError> {
    let arm = match side {
        Side::Left => Arm::Left,
        Side::Right => Arm::Right,
    };
    let chain = arm.chain(robot)?;
    let prefix = side.name();
    let frames = link_indices(robot, ARM_FRAMES.iter().map(|f| format!("{prefix}_{f}")))?;
    Ok(RobotArm {
        ik: IkSolver::new(chain.clone(), robot_ik_settings()),
        reach: chain.reach_bound(),
        chain,
        frames,
    })
}

fn link_indices(
    robot: &RobotModel,
    names: impl Iterator<Item = String>,
) -> Result<Vec<usize>, ComfortError> {
    names
        .map(|name| robot.link_index(&name).map_err(ComfortError::from))
        .collect()
}

fn collision_checkers(
    robot: &RobotModel,
    allowed: &AllowedCollisions,
    object: &ObjectDescription,
) -> Result<[CollisionChecker; 3], ComfortError> {
    let air = Environment {
        name: "none".to_owned(),
        description: "the object is held in the air".to_owned(),
        boxes: Vec::new(),
    };
    let checker = CollisionChecker::new(robot, allowed, &air)
        .map_err(|e| ComfortError::invalid("robot", &e.to_string()))?;
    let held = |links: &[&str]| {
        let held = HeldObject::new(&object.name, object.shape.clone(), links.iter().copied());
        checker
            .clone()
            .with_object(&held)
            .map_err(|e| ComfortError::invalid("object", &e.to_string()))
    };
    Ok([
        held(&["left_gripper_base"])?,
        held(&["right_gripper_base"])?,
        held(&["left_gripper_base", "right_gripper_base"])?,
    ])
}

/// The fixed body points in the body frame, mirrored across the sagittal plane for a left hand.
fn fixed_body_points(human: &HumanArm) -> Vec<Point3<f64>> {
    let height = human.person().height;
    let mirror = if human.person().hand == Hand::Left {
        -1.0
    } else {
        1.0
    };
    let scaled = |p: [f64; 3]| Point3::new(p[0] * height, mirror * p[1] * height, p[2] * height);
    human
        .settings()
        .body_points
        .segments
        .iter()
        .flat_map(|s| spread_along(&[scaled(s.from), scaled(s.to)], s.count))
        .collect()
}
