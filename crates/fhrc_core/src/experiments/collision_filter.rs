//! Collision-free sampled configurations (the thesis' planners rejected colliding configurations
//! with FCL, §6.4): robot self-collision, the robot against the held board (the grasping grippers
//! excepted) and against a static environment, with [`CollisionChecker`].

use nalgebra::Isometry3;

use super::error::ExperimentError;
use super::grasp_configurations::SampledConfiguration;
use crate::robot::collision::{AllowedCollisions, CollisionChecker, Environment, HeldObject};
use crate::robot::{BASE_FRAME, RobotModel, SerialChain};
use crate::stability::Side;
use crate::task::ObjectShape;

/// Collision checkers for a board held by the left gripper, the right gripper or both.
#[derive(Debug, Clone)]
pub struct CollisionFilter {
    dof: usize,
    /// The `base` -> `<side>_gripper` chains, left then right.
    chains: [SerialChain; 2],
    left: CollisionChecker,
    right: CollisionChecker,
    both: CollisionChecker,
}

impl CollisionFilter {
    /// Checkers for `model` (Baxter) in `environment` holding a board of `shape`, skipping the
    /// self-collision pairs of `allowed` (`config/robot/baxter_allowed_collisions.yaml`).
    ///
    /// Errors: the collision checker's (a mesh collision element, an unknown link, a bad shape).
    pub fn new(
        model: &RobotModel,
        allowed: &AllowedCollisions,
        environment: &Environment,
        shape: &ObjectShape,
    ) -> Result<Self, ExperimentError> {
        let checker = CollisionChecker::new(model, allowed, environment)?;
        let held = |links: &[&str]| {
            let object = HeldObject::new("board", shape.clone(), links.iter().copied());
            checker.clone().with_object(&object)
        };
        let chain = |side: Side| model.chain(BASE_FRAME, side.gripper_frame());
        Ok(Self {
            dof: model.dof(),
            chains: [chain(Side::Left)?, chain(Side::Right)?],
            left: held(&["left_gripper_base"])?,
            right: held(&["right_gripper_base"])?,
            both: held(&["left_gripper_base", "right_gripper_base"])?,
        })
    }

    /// An empty environment: the board is held in the air (thesis chapter 5).
    pub fn empty_environment() -> Environment {
        Environment {
            name: "none".to_owned(),
            description: "no obstacles: the board is held in the air".to_owned(),
            boxes: Vec::new(),
        }
    }

    /// Whether `sample` is free of collisions, with the joints of arms not in the sample at zero
    /// and the board at the sample's object pose.
    ///
    /// # Complexity
    /// One forward kinematics of the whole robot and one collision query.
    pub fn is_collision_free(
        &self,
        sample: &SampledConfiguration,
    ) -> Result<bool, ExperimentError> {
        let mut q = vec![0.0; self.dof];
        for arm in &sample.arms {
            let chain = &self.chains[usize::from(arm.side == Side::Right)];
            chain.write_into_model_configuration(&arm.joints, &mut q)?;
        }
        let object_pose: Isometry3<f64> = sample.configuration.object_pose;
        Ok(self
            .checker(sample)
            .is_collision_free(&q, Some(&object_pose))?)
    }

    fn checker(&self, sample: &SampledConfiguration) -> &CollisionChecker {
        match sample.arms.as_slice() {
            [one] if one.side == Side::Left => &self.left,
            [_] => &self.right,
            _ => &self.both,
        }
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::Isometry3;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::experiments::{GraspSampler, GraspSamplingSettings, sample_grasp_configuration};

    const ALLOWED: &str = include_str!("../../../../config/robot/baxter_allowed_collisions.yaml");

    fn filter(settings: &GraspSamplingSettings) -> CollisionFilter {
        let allowed = AllowedCollisions::from_yaml_str(ALLOWED).unwrap();
        let environment = CollisionFilter::empty_environment();
        let shape = settings.board.object().shape;
        CollisionFilter::new(
            &RobotModel::baxter().unwrap(),
            &allowed,
            &environment,
            &shape,
        )
        .unwrap()
    }

    fn samples(settings: GraspSamplingSettings, attempts: usize) -> Vec<SampledConfiguration> {
        let (sampler, mut rng) = (
            GraspSampler::baxter(settings).unwrap(),
            ChaCha8Rng::seed_from_u64(2),
        );
        (0..attempts)
            .filter_map(|_| sample_grasp_configuration(&sampler, &mut rng).unwrap())
            .collect()
    }

    #[test]
    fn sampled_configurations_are_sorted_into_free_and_colliding() {
        let settings = GraspSamplingSettings::default();
        let (filter, samples) = (filter(&settings), samples(settings, 1500));
        let free = samples
            .iter()
            .filter(|s| filter.is_collision_free(s).unwrap())
            .count();
        assert!(
            free > 0 && free < samples.len(),
            "{free} of {}",
            samples.len()
        );
    }

    #[test]
    fn board_moved_into_the_torso_is_a_collision() {
        let settings = GraspSamplingSettings::default();
        let filter = filter(&settings);
        let mut sample = samples(settings, 1500)
            .into_iter()
            .find(|s| filter.is_collision_free(s).unwrap())
            .unwrap();
        sample.configuration.object_pose = Isometry3::translation(0.0, 0.0, 0.4);
        assert!(!filter.is_collision_free(&sample).unwrap());
    }

    #[test]
    fn unimanual_grasps_are_checked_with_only_their_gripper_touching() {
        let settings = GraspSamplingSettings {
            mode: crate::experiments::GraspMode::Left,
            ..GraspSamplingSettings::default()
        };
        let filter = filter(&settings);
        for sample in samples(settings, 300) {
            assert!(std::ptr::eq(filter.checker(&sample), &filter.left));
        }
    }
}
