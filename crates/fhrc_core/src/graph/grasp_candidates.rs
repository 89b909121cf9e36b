//! Chapter-5 candidates: grasps sampled uniformly over the board's graspable edges, solved by
//! inverse kinematics with the board at its task pose, collision-free (thesis §5.2.1).

use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use super::candidate::{ArmContact, ArmState, Candidate};
use super::error::GraphError;
use crate::experiments::CollisionFilter;
use crate::experiments::{
    GraspSampler, GraspSamplingSettings, SampledConfiguration, sample_grasp_configuration,
};
use crate::robot::collision::{AllowedCollisions, Environment};
use crate::robot::{ARM_DOF, Arm, FixedChain, RobotError, RobotModel};
use crate::stability::{GraspConfiguration, GripperState, Side};

/// Settings of [`grasp_candidates`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GraspCandidateSettings {
    /// Candidates wanted (default 300).
    pub count: usize,
    /// The board's turns about `base` z at its task position, rad; each candidate draws one
    /// (default: only `sampling.object_yaw`). Baxter reaches the board's edges on its left and
    /// right, and two grippers there resist in-plane forces only along the line between them, so
    /// cuts in other directions of the board need it turned (e.g. `[pi/2, 0, pi/4, -pi/4]`).
    /// Empty: `sampling.object_yaw`.
    pub object_yaws: Vec<f64>,
    /// Sampling attempts allowed per candidate wanted before giving up (default 40): an attempt
    /// fails when an arm cannot reach its grasp, the grippers are too close or something collides.
    pub attempts_per_candidate: usize,
    /// The board, its task pose, the grasp mode and the IK settings.
    pub sampling: GraspSamplingSettings,
}

impl Default for GraspCandidateSettings {
    fn default() -> Self {
        Self {
            count: 300,
            object_yaws: Vec::new(),
            attempts_per_candidate: 40,
            sampling: GraspSamplingSettings::default(),
        }
    }
}

/// A candidate from a sampled grasp configuration (`id` given).
pub fn candidate_from_sample(sample: &SampledConfiguration, id: String) -> Candidate {
    let mut candidate = Candidate {
        id,
        object_pose: sample.configuration.object_pose,
        left: ArmState::FREE,
        right: ArmState::FREE,
        environment: Vec::new(),
    };
    for arm in &sample.arms {
        let state = ArmState {
            contact: ArmContact::Grasp(arm.grasp.pose),
            joints: Some(arm.joints),
        };
        match arm.side {
            Side::Left => candidate.left = state,
            Side::Right => candidate.right = state,
        }
    }
    candidate
}

/// `count` collision-free grasp candidates of the board at its task pose (thesis §5.2.1): grasps
/// drawn uniformly over the graspable edges, IK from random seeds, then [`CollisionFilter`] in
/// `environment` (empty for a board held in the air).
///
/// Errors: bad settings; [`GraphError::BadSetting`] for `count` when fewer than `count` candidates
/// were found in `count x attempts_per_candidate` attempts.
///
/// # Complexity
/// At most `count x attempts_per_candidate` samples, each one or two IK solves and a collision
/// query.
pub fn grasp_candidates(
    model: &RobotModel,
    allowed: &AllowedCollisions,
    environment: &Environment,
    settings: &GraspCandidateSettings,
    rng: &mut impl Rng,
) -> Result<Vec<Candidate>, GraphError> {
    let samplers = samplers(settings)?;
    let shape = settings.sampling.board.object().shape;
    let filter = CollisionFilter::new(model, allowed, environment, &shape)?;
    let attempts = settings
        .count
        .saturating_mul(settings.attempts_per_candidate);
    let mut candidates = Vec::with_capacity(settings.count);
    for _ in 0..attempts {
        if candidates.len() == settings.count {
            break;
        }
        let sampler = &samplers[rng.random_range(0..samplers.len())];
        let Some(sample) = sample_grasp_configuration(sampler, rng)? else {
            continue;
        };
        if filter.is_collision_free(&sample)? {
            let id = format!("grasp-{}", candidates.len());
            candidates.push(candidate_from_sample(&sample, id));
        }
    }
    if candidates.len() < settings.count {
        return Err(GraphError::BadSetting {
            field: "count".into(),
            reason: format!(
                "only {} collision-free reachable grasps found in {attempts} attempts; ask for fewer or move the object",
                candidates.len()
            ),
        });
    }
    Ok(candidates)
}

/// One sampler per object yaw.
fn samplers(settings: &GraspCandidateSettings) -> Result<Vec<GraspSampler>, GraphError> {
    let yaws = if settings.object_yaws.is_empty() {
        vec![settings.sampling.object_yaw]
    } else {
        settings.object_yaws.clone()
    };
    yaws.iter()
        .enumerate()
        .map(|(i, &object_yaw)| {
            if !object_yaw.is_finite() {
                return Err(GraphError::BadSetting {
                    field: format!("object_yaws[{i}]"),
                    reason: format!("{object_yaw} is not a finite angle"),
                });
            }
            let sampling = GraspSamplingSettings {
                object_yaw,
                ..settings.sampling
            };
            Ok(GraspSampler::baxter(sampling)?)
        })
        .collect()
}

/// Baxter's two arm chains, for the grasp check's gripper states.
#[derive(Debug, Clone)]
pub struct ArmChains {
    left: FixedChain<ARM_DOF>,
    right: FixedChain<ARM_DOF>,
}

impl ArmChains {
    /// The chains of `model` (Baxter).
    pub fn new(model: &RobotModel) -> Result<Self, RobotError> {
        Ok(Self {
            left: Arm::Left.chain(model)?,
            right: Arm::Right.chain(model)?,
        })
    }

    /// The chain of the arm on `side`.
    pub fn chain(&self, side: Side) -> &FixedChain<ARM_DOF> {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }

    /// The grasp check's input for a grasp-only candidate (Eq. 4.2): each grasping arm's gripper
    /// state at its joints. Errors: a grasping arm without joints, or joints out of limits.
    pub fn grasp_configuration(
        &self,
        candidate: &Candidate,
    ) -> Result<GraspConfiguration, GraphError> {
        let grippers = candidate
            .touching_arms()
            .map(|(side, arm)| {
                let q = arm.joints.ok_or_else(|| GraphError::BadSetting {
                    field: format!("{}.{side}.joints", candidate.id),
                    reason: "a grasping arm needs its joint angles".into(),
                })?;
                Ok(GripperState::from_arm(self.chain(side), side, &q)?)
            })
            .collect::<Result<Vec<_>, GraphError>>()?;
        Ok(GraspConfiguration {
            object_pose: candidate.object_pose,
            grippers,
        })
    }
}
