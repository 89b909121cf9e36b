//! What the regrasp planner (thesis Algorithm 1, PlanRegrasp) works in: Baxter with the object
//! attached to its collision model, the obstacles padded for the search, both arms' IK and the
//! gravity-only stability check; and a state of the regrasp (object pose, both arms, grasps held).

use nalgebra::Isometry3;

use super::baxter_scene::{BaxterScene, BimanualConfiguration, padded_environment, side_of, split};
use super::error::RegraspError;
use super::gravity_hold::GravityHold;
use crate::robot::collision::{AllowedCollisions, CollisionChecker, Environment, HeldObject};
use crate::robot::{ARM_DOF, Arm, BimanualIk, IkSettings, RobotModel};
use crate::stability::Side;
use crate::task::ObjectDescription;

/// The links allowed to touch the held object: both gripper subtrees (the free gripper must close
/// on it at a regrasp).
const TOUCH_LINKS: [&str; 2] = ["left_gripper_base", "right_gripper_base"];

/// IK for sampled intersections: 20 restarts at most (the solver's default is 200), since most
/// sampled object poses are out of reach and another sample is cheaper than 180 restarts.
const IK_SETTINGS: IkSettings = IkSettings {
    max_attempts: 20,
    position_tolerance: 1e-5,
    orientation_tolerance: 1e-4,
    max_iterations: 60,
    stall_iterations: 10,
    damping: 1e-4,
    orientation_weight: 0.5,
    limit_avoidance_gain: 0.2,
    distinct_tolerance: 0.1,
};

/// A configuration of a regrasp: where the object is, both arms' joints (left then right) and
/// which grasps hold the object (`<side>_gripper` in the object frame; `None` = that gripper is
/// free).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegraspState {
    /// The object frame in `base`.
    pub object_pose: Isometry3<f64>,
    /// Both arms, left then right.
    pub joints: BimanualConfiguration,
    /// The left gripper's grasp, if it holds the object.
    pub left: Option<Isometry3<f64>>,
    /// The right gripper's grasp, if it holds the object.
    pub right: Option<Isometry3<f64>>,
}

impl RegraspState {
    /// The grasp of `side`'s gripper, if it holds the object.
    pub fn grasp(&self, side: Side) -> Option<Isometry3<f64>> {
        match side {
            Side::Left => self.left,
            Side::Right => self.right,
        }
    }

    /// The joints of `arm`.
    pub fn arm(&self, arm: Arm) -> [f64; ARM_DOF] {
        let (left, right) = split(&self.joints);
        match arm {
            Arm::Left => left,
            Arm::Right => right,
        }
    }
}

/// Baxter, the held object and the environment, prepared once per object and environment.
#[derive(Debug, Clone)]
pub struct RegraspScene {
    checker: CollisionChecker,
    search_checker: CollisionChecker,
    ik: BimanualIk<ARM_DOF>,
    hold: GravityHold,
    rest: Vec<f64>,
}

impl RegraspScene {
    /// The scene of `model` in `environment` holding `hold`'s object, searched with the boxes
    /// grown by `padding` (m, see [`padded_environment`]); the joints not planned (head, fingers)
    /// at zero.
    ///
    /// Errors: a model without Baxter's arms, a bad shape or an unknown link.
    pub fn new(
        model: &RobotModel,
        allowed: &AllowedCollisions,
        environment: &Environment,
        hold: GravityHold,
        padding: f64,
    ) -> Result<Self, RegraspError> {
        let object = HeldObject::new(
            hold.object().name.clone(),
            hold.object().shape.clone(),
            TOUCH_LINKS,
        );
        let exact = CollisionChecker::new(model, allowed, environment)?.with_object(&object)?;
        let padded = padded_environment(environment, padding);
        let search = CollisionChecker::new(model, allowed, &padded)?.with_object(&object)?;
        Ok(Self {
            checker: exact,
            search_checker: search,
            ik: BimanualIk::baxter(model, IK_SETTINGS)?,
            hold,
            rest: model.zero_configuration(),
        })
    }

    /// The exact collision checker (object attached).
    pub fn checker(&self) -> &CollisionChecker {
        &self.checker
    }

    /// Both arms' IK.
    pub fn ik(&self) -> &BimanualIk<ARM_DOF> {
        &self.ik
    }

    /// The gravity-only stability check.
    pub fn hold(&self) -> &GravityHold {
        &self.hold
    }

    /// The object.
    pub fn object(&self) -> &ObjectDescription {
        self.hold.object()
    }

    /// The model configuration with both arms at `joints` (the other joints at rest).
    pub fn model_configuration(&self, joints: &BimanualConfiguration) -> Vec<f64> {
        let mut q = self.rest.clone();
        let (left, right) = split(joints);
        for (arm, values) in [(Arm::Left, left), (Arm::Right, right)] {
            let indices = self.ik_chain(arm).chain().configuration_indices();
            for (&i, &v) in indices.iter().zip(values.iter()) {
                q[i] = v;
            }
        }
        q
    }

    fn ik_chain(&self, arm: Arm) -> &crate::robot::FixedChain<ARM_DOF> {
        match arm {
            Arm::Left => self.ik.left().chain(),
            Arm::Right => self.ik.right().chain(),
        }
    }

    /// A [`BaxterScene`] with both arms at `joints` (the planned arm's values are ignored by its
    /// planners), searched with the padded obstacles.
    pub fn baxter_scene(
        &self,
        joints: &BimanualConfiguration,
    ) -> Result<BaxterScene, RegraspError> {
        let q = self.model_configuration(joints);
        Ok(BaxterScene::new(self.checker.clone(), q)?
            .with_search_checker(self.search_checker.clone()))
    }

    /// Whether `state` is within the limits, collision-free (exact checker, the object at its
    /// pose) and its holding grippers keep the object stable under gravity. A state without a
    /// holding gripper is not valid.
    pub fn state_is_valid(&self, scene: &BaxterScene, state: &RegraspState) -> bool {
        scene.bimanual_is_valid_exact(&state.joints, Some(&state.object_pose))
            && self.holds(scene, state, &holding_sides(state))
    }

    /// Whether the grippers of `sides` alone (at `state`'s joints) keep the object at `state`'s
    /// pose stable under gravity (false for no gripper, or bad input).
    pub fn holds(&self, scene: &BaxterScene, state: &RegraspState, sides: &[Side]) -> bool {
        if sides.is_empty() {
            return false;
        }
        let (left, right) = split(&state.joints);
        let arms: Vec<_> = sides
            .iter()
            .map(|side| match side {
                Side::Left => (scene.chain(Arm::Left), side_of(Arm::Left), &left),
                Side::Right => (scene.chain(Arm::Right), side_of(Arm::Right), &right),
            })
            .collect();
        self.hold
            .arms_hold(&state.object_pose, &arms)
            .unwrap_or(false)
    }
}

/// The sides whose gripper holds the object in `state`, left first.
pub fn holding_sides(state: &RegraspState) -> Vec<Side> {
    [Side::Left, Side::Right]
        .into_iter()
        .filter(|s| state.grasp(*s).is_some())
        .collect()
}

/// The arm of a stability side.
pub fn arm_of(side: Side) -> Arm {
    match side {
        Side::Left => Arm::Left,
        Side::Right => Arm::Right,
    }
}
