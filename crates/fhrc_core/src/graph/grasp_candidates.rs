//! Chapter-5 candidates: grasps sampled uniformly over the board's graspable edges, solved by
//! inverse kinematics with the board at its task pose, collision-free (thesis §5.2.1).

use rand::{Rng, RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::candidate::{ArmContact, ArmState, Candidate};
use super::error::GraphError;
use crate::experiments::CollisionFilter;
use crate::experiments::{
    GraspMode, GraspSampler, GraspSamplingSettings, SampledConfiguration,
    sample_grasp_configuration,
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
    /// Bimanual mode: reachable grasps sampled per arm (0, the default: `2 sqrt(count)`, at least
    /// 10). Each bimanual candidate pairs one of the left arm's with one of the right arm's, so
    /// candidates share grasps and a regrasp can move one gripper only (a link of weight 1, thesis
    /// Fig. 5.5(b)); with both grasps drawn afresh for every candidate no two candidates would share
    /// one. The arms' IK problems are independent with the board at a fixed pose, so pairing loses
    /// nothing.
    pub grasps_per_arm: usize,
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
            grasps_per_arm: 0,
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
    let shape = settings.sampling.board.object().shape;
    let filter = CollisionFilter::new(model, allowed, environment, &shape)?;
    if settings.sampling.mode == GraspMode::Bimanual {
        return paired_candidates(&filter, settings, rng);
    }
    let samplers = samplers(settings, settings.sampling.mode)?;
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

/// Bimanual candidates from pairs of unimanual grasps, per object yaw (see
/// [`GraspCandidateSettings::grasps_per_arm`]).
fn paired_candidates(
    filter: &CollisionFilter,
    settings: &GraspCandidateSettings,
    rng: &mut impl Rng,
) -> Result<Vec<Candidate>, GraphError> {
    let per_arm = match settings.grasps_per_arm {
        0 => ((2.0 * (settings.count as f64).sqrt()).ceil() as usize).max(10),
        n => n,
    };
    let attempts = per_arm.saturating_mul(settings.attempts_per_candidate);
    let lefts = samplers(settings, GraspMode::Left)?;
    let rights = samplers(settings, GraspMode::Right)?;
    // Each arm and yaw draws its grasps from its own generator, seeded from `rng` in order, so the
    // searches run in parallel and the set does not depend on the number of threads.
    let jobs: Vec<(&GraspSampler, u64)> = lefts
        .iter()
        .zip(&rights)
        .flat_map(|(left, right)| [left, right])
        .map(|sampler| (sampler, rng.random::<u64>()))
        .collect();
    let grasps = jobs
        .par_iter()
        .map(|(sampler, seed)| {
            let mut own = ChaCha8Rng::seed_from_u64(*seed);
            arm_grasps(sampler, filter, per_arm, attempts, &mut own)
        })
        .collect::<Result<Vec<_>, GraphError>>()?;
    let mut pairs = Vec::new();
    for (yaw, both) in grasps.chunks(2).enumerate() {
        let (l, r) = (&both[0], &both[1]);
        for (i, a) in l.iter().enumerate() {
            pairs.extend(
                r.iter()
                    .enumerate()
                    .map(|(j, b)| (yaw, i, j, a.clone(), b.clone())),
            );
        }
    }
    shuffle(&mut pairs, rng);
    let separation = settings.sampling.min_gripper_separation;
    let mut candidates = Vec::with_capacity(settings.count);
    for (yaw, i, j, left, right) in pairs {
        if candidates.len() == settings.count {
            break;
        }
        let distance = (left.arms[0].grasp.pose.translation.vector
            - right.arms[0].grasp.pose.translation.vector)
            .norm();
        let both = SampledConfiguration {
            configuration: GraspConfiguration {
                object_pose: left.configuration.object_pose,
                grippers: [left.configuration.grippers, right.configuration.grippers].concat(),
            },
            arms: vec![left.arms[0], right.arms[0]],
        };
        if distance >= separation && filter.is_collision_free(&both)? {
            let id = format!("grasp-y{yaw}-l{i}-r{j}");
            candidates.push(candidate_from_sample(&both, id));
        }
    }
    if candidates.len() < settings.count {
        return Err(GraphError::BadSetting {
            field: "count".into(),
            reason: format!(
                "only {} collision-free pairs of reachable grasps ({per_arm} per arm); ask for fewer, raise grasps_per_arm or move the object",
                candidates.len()
            ),
        });
    }
    Ok(candidates)
}

/// `wanted` collision-free reachable unimanual grasps of one arm (fewer when `attempts` run out).
fn arm_grasps(
    sampler: &GraspSampler,
    filter: &CollisionFilter,
    wanted: usize,
    attempts: usize,
    rng: &mut impl Rng,
) -> Result<Vec<SampledConfiguration>, GraphError> {
    let mut grasps = Vec::with_capacity(wanted);
    for _ in 0..attempts {
        if grasps.len() == wanted {
            break;
        }
        if let Some(sample) = sample_grasp_configuration(sampler, rng)?
            && filter.is_collision_free(&sample)?
        {
            grasps.push(sample);
        }
    }
    Ok(grasps)
}

/// Fisher-Yates with `rng`.
fn shuffle<T>(items: &mut [T], rng: &mut impl Rng) {
    for i in (1..items.len()).rev() {
        items.swap(i, rng.random_range(0..=i));
    }
}

/// One sampler per object yaw, drawing grasps for `mode`.
fn samplers(
    settings: &GraspCandidateSettings,
    mode: GraspMode,
) -> Result<Vec<GraspSampler>, GraphError> {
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
                mode,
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

#[cfg(test)]
mod tests {
    use super::*;

    const BAXTER_ALLOWED: &str =
        include_str!("../../../../config/robot/baxter_allowed_collisions.yaml");

    fn bimanual_set(threads: usize, yaws: Vec<f64>) -> Vec<Candidate> {
        let model = RobotModel::baxter().unwrap();
        let allowed = AllowedCollisions::from_yaml_str(BAXTER_ALLOWED).unwrap();
        let mut settings = GraspCandidateSettings {
            count: 60,
            object_yaws: yaws,
            ..GraspCandidateSettings::default()
        };
        settings.sampling.mode = GraspMode::Bimanual;
        let environment = CollisionFilter::empty_environment();
        crate::test_support::on_threads(threads, || {
            let mut rng = ChaCha8Rng::seed_from_u64(3);
            grasp_candidates(&model, &allowed, &environment, &settings, &mut rng).unwrap()
        })
    }

    #[test]
    fn bimanual_sets_do_not_depend_on_the_number_of_threads() {
        for yaws in [vec![], vec![0.0, std::f64::consts::FRAC_PI_2]] {
            let one = bimanual_set(1, yaws.clone());
            assert_eq!(one.len(), 60);
            assert_eq!(bimanual_set(3, yaws), one);
        }
    }
}
