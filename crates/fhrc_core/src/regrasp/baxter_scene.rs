//! Baxter's joint spaces for MotionPlan (thesis Algorithm 1, §5.2.4): one arm (7 joints) or both
//! (14, left then right), with validity = within the position limits and collision-free against
//! the environment, the other arm and the held object.

use nalgebra::Isometry3;

use super::error::RegraspError;
use super::gravity_hold::GravityHold;
use super::rrt_connect::JointBounds;
use crate::robot::collision::{CollisionChecker, Environment};
use crate::robot::{ARM_DOF, Arm, FixedChain, RobotModel};
use crate::stability::Side;

/// Both arms' configuration, left then right.
pub type BimanualConfiguration = [f64; 2 * ARM_DOF];

/// Where the held object is while one arm moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ObjectPlacement {
    /// No object held.
    None,
    /// Held still by the other arm (the moving arm is free, e.g. on its way to a new grasp).
    Static(Isometry3<f64>),
    /// Carried by the moving arm: the pose of its gripper frame in the object frame.
    Carried(Isometry3<f64>),
}

/// Baxter in a scene: the collision checker (with the held object attached when there is one),
/// optionally a more conservative one for the search (padded obstacles, see
/// [`padded_environment`]), both arm chains, and the model configuration of the joints not planned
/// (the other arm, the head, the fingers).
#[derive(Debug, Clone)]
pub struct BaxterScene {
    checker: CollisionChecker,
    search_checker: Option<CollisionChecker>,
    chains: [FixedChain<ARM_DOF>; 2],
    configuration: Vec<f64>,
}

fn index(arm: Arm) -> usize {
    usize::from(arm == Arm::Right)
}

/// The stability module's name of an arm.
pub fn side_of(arm: Arm) -> Side {
    match arm {
        Arm::Left => Side::Left,
        Arm::Right => Side::Right,
    }
}

impl BaxterScene {
    /// The scene of `checker` (its model must be Baxter's) with the other joints at
    /// `configuration` (a model configuration; the planned arm's values in it are ignored).
    ///
    /// Errors: a model without Baxter's arm chains; a configuration of the wrong length or
    /// not finite.
    pub fn new(checker: CollisionChecker, configuration: Vec<f64>) -> Result<Self, RegraspError> {
        let model = checker.model();
        model.check_configuration(&configuration)?;
        let chains = [Arm::Left.chain(model)?, Arm::Right.chain(model)?];
        Ok(Self {
            checker,
            search_checker: None,
            chains,
            configuration,
        })
    }

    /// The same scene searched with `checker` (the same robot and held object, padded
    /// obstacles): the search and the shortcuts check [`arm_is_valid`](Self::arm_is_valid) and
    /// [`bimanual_is_valid`](Self::bimanual_is_valid) with it, the final trajectory is verified
    /// with the exact checker ([`arm_is_valid_exact`](Self::arm_is_valid_exact)).
    pub fn with_search_checker(mut self, checker: CollisionChecker) -> Self {
        self.search_checker = Some(checker);
        self
    }

    /// The robot model.
    pub fn model(&self) -> &RobotModel {
        self.checker.model()
    }

    /// The exact collision checker.
    pub fn checker(&self) -> &CollisionChecker {
        &self.checker
    }

    /// The checker of the search (the exact one unless another was given).
    pub fn search_checker(&self) -> &CollisionChecker {
        self.search_checker.as_ref().unwrap_or(&self.checker)
    }

    /// The `base` -> `<side>_gripper` chain of `arm`.
    pub fn chain(&self, arm: Arm) -> &FixedChain<ARM_DOF> {
        &self.chains[index(arm)]
    }

    /// The model configuration with the joints of the arms not given at their scene values.
    pub fn model_configuration(&self, arms: &[(Arm, &[f64; ARM_DOF])]) -> Vec<f64> {
        let mut q = self.configuration.clone();
        for (arm, values) in arms {
            let indices = self.chain(*arm).chain().configuration_indices();
            for (&i, &v) in indices.iter().zip(values.iter()) {
                q[i] = v;
            }
        }
        q
    }

    /// The position limits of `arm` as sampling bounds.
    pub fn bounds(&self, arm: Arm) -> JointBounds<ARM_DOF> {
        let limits = self.chain(arm).limits();
        JointBounds {
            lower: limits.map(|l| l.lower),
            upper: limits.map(|l| l.upper),
        }
    }

    /// The position limits of both arms, left then right.
    pub fn bimanual_bounds(&self) -> JointBounds<{ 2 * ARM_DOF }> {
        let (left, right) = (self.bounds(Arm::Left), self.bounds(Arm::Right));
        JointBounds {
            lower: concat(&left.lower, &right.lower),
            upper: concat(&left.upper, &right.upper),
        }
    }

    /// The URDF velocity limits of `arm`, rad/s.
    pub fn velocity_limits(&self, arm: Arm) -> [f64; ARM_DOF] {
        self.chain(arm).limits().map(|l| l.velocity)
    }

    /// The URDF velocity limits of both arms, left then right.
    pub fn bimanual_velocity_limits(&self) -> [f64; 2 * ARM_DOF] {
        concat(
            &self.velocity_limits(Arm::Left),
            &self.velocity_limits(Arm::Right),
        )
    }

    /// Whether `arm` at `q` is within its limits and collision-free (in the search checker) with
    /// the object placed as `placement`, and, when `hold` is given and the arm carries the object,
    /// whether it holds the object against gravity. Bad input (a NaN) counts as invalid.
    pub fn arm_is_valid(
        &self,
        arm: Arm,
        q: &[f64; ARM_DOF],
        placement: &ObjectPlacement,
        hold: Option<&GravityHold>,
    ) -> bool {
        self.arm_valid_in(self.search_checker(), arm, q, placement, hold)
    }

    /// [`arm_is_valid`](Self::arm_is_valid) with the exact checker.
    pub fn arm_is_valid_exact(
        &self,
        arm: Arm,
        q: &[f64; ARM_DOF],
        placement: &ObjectPlacement,
        hold: Option<&GravityHold>,
    ) -> bool {
        self.arm_valid_in(&self.checker, arm, q, placement, hold)
    }

    fn arm_valid_in(
        &self,
        checker: &CollisionChecker,
        arm: Arm,
        q: &[f64; ARM_DOF],
        placement: &ObjectPlacement,
        hold: Option<&GravityHold>,
    ) -> bool {
        if !self.bounds(arm).contains(q) {
            return false;
        }
        let object_pose = match placement {
            ObjectPlacement::None => None,
            ObjectPlacement::Static(pose) => Some(*pose),
            ObjectPlacement::Carried(grasp) => {
                Some(self.chain(arm).pose_unchecked(q) * grasp.inverse())
            }
        };
        let model_q = self.model_configuration(&[(arm, q)]);
        let free = checker.is_collision_free(&model_q, object_pose.as_ref());
        if !free.unwrap_or(false) {
            return false;
        }
        match (placement, hold, object_pose) {
            (ObjectPlacement::Carried(_), Some(hold), Some(pose)) => hold
                .arms_hold(&pose, &[(self.chain(arm), side_of(arm), q)])
                .unwrap_or(false),
            _ => true,
        }
    }

    /// Whether both arms at `q` (left then right) are within their limits and collision-free (in
    /// the search checker) with the object at `object_pose` (when given). Bad input counts as
    /// invalid.
    pub fn bimanual_is_valid(
        &self,
        q: &BimanualConfiguration,
        object_pose: Option<&Isometry3<f64>>,
    ) -> bool {
        self.bimanual_valid_in(self.search_checker(), q, object_pose)
    }

    /// [`bimanual_is_valid`](Self::bimanual_is_valid) with the exact checker.
    pub fn bimanual_is_valid_exact(
        &self,
        q: &BimanualConfiguration,
        object_pose: Option<&Isometry3<f64>>,
    ) -> bool {
        self.bimanual_valid_in(&self.checker, q, object_pose)
    }

    fn bimanual_valid_in(
        &self,
        checker: &CollisionChecker,
        q: &BimanualConfiguration,
        object_pose: Option<&Isometry3<f64>>,
    ) -> bool {
        if !self.bimanual_bounds().contains(q) {
            return false;
        }
        let (left, right) = split(q);
        let model_q = self.model_configuration(&[(Arm::Left, &left), (Arm::Right, &right)]);
        checker
            .is_collision_free(&model_q, object_pose)
            .unwrap_or(false)
    }
}

/// `environment` with every box grown by `padding` on each side (its surfaces kept): the planner's
/// safety margin. Planning checks motions at discrete configurations
/// ([`motion_is_valid`](super::motion_is_valid)); with the obstacles padded by more than half the
/// largest distance a robot point moves between two checked configurations (about `resolution` x
/// the arm's reach, 1.2 m for Baxter), nothing between them touches the real obstacles. Check the
/// result against the real environment ([`validate_trajectory`](super::validate_trajectory)).
pub fn padded_environment(environment: &Environment, padding: f64) -> Environment {
    let mut padded = environment.clone();
    for b in &mut padded.boxes {
        b.size = b.size.add_scalar(2.0 * padding);
    }
    padded
}

/// `[a, b]` as one array (left then right).
pub fn concat(a: &[f64; ARM_DOF], b: &[f64; ARM_DOF]) -> BimanualConfiguration {
    std::array::from_fn(|i| if i < ARM_DOF { a[i] } else { b[i - ARM_DOF] })
}

/// The left and right halves of a bimanual configuration.
pub fn split(q: &BimanualConfiguration) -> ([f64; ARM_DOF], [f64; ARM_DOF]) {
    (
        std::array::from_fn(|i| q[i]),
        std::array::from_fn(|i| q[ARM_DOF + i]),
    )
}
