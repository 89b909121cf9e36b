//! Random unimanual or bimanual grasp configurations of a board at a fixed pose, solved by inverse
//! kinematics (thesis §4.4.2, §5.2.1), as inputs of the grasp check (Eq. 4.2,
//! [`GripperState::from_arm`]).

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use super::board_grasps::{EdgeGrasp, EdgeGraspSettings, sample_edge_grasp};
use super::error::{ExperimentError, require_in};
use crate::robot::{
    ARM_DOF, BimanualGrasp, BimanualIk, IkSettings, IkSolver, RobotError, RobotModel,
};
use crate::stability::{GraspConfiguration, GripperState, Side};
use crate::task::patterns::Board;

/// Which grippers hold the board in a sampled configuration.
///
/// The default is bimanual: with the thesis' grip limits (0.5 N m about the edge, 0.15 N m about the
/// approach axis) one gripper cannot even hold the default 0.5 kg board against its own weight
/// (about 4.9 N x 0.2-0.3 m = 1-1.5 N m about the grasp), so unimanual samples are never stable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GraspMode {
    /// The left gripper alone.
    Left,
    /// The right gripper alone.
    Right,
    /// Both grippers (the default).
    #[default]
    Bimanual,
    /// Left, right or bimanual, each with probability 1/3.
    Any,
}

/// Settings of [`sample_grasp_configuration`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GraspSamplingSettings {
    /// The board (default: [`Board::default`], 0.60 x 0.40 x 0.02 m, 0.5 kg).
    pub board: Board,
    /// The board centre in `base`, m (default (0.55, 0.0, 0.15), see [`Self::object_yaw`]).
    pub object_position: [f64; 3],
    /// The board's turn about `base` z, rad; the board lies flat (default pi/2: its length along
    /// `base` y, its short edges on Baxter's left and right).
    ///
    /// The default pose is where every part of the default 0.60 x 0.40 m board can be held: the
    /// collision-free grasps hold two opposite edges from Baxter's left and right (a palm facing
    /// away from Baxter on the near edge folds the arm into the torso, the far edge is out of
    /// reach), and those grasps reach about 0.35-0.75 m in front of `base`. Lengthwise (yaw 0) the
    /// board spans 0.6 m in x, and at (0.75, 0, 0.15) no grasp reaches its far half.
    pub object_yaw: f64,
    /// Which grippers hold the board (default: bimanual).
    pub mode: GraspMode,
    /// Where on the edges grasps are sampled.
    pub edge: EdgeGraspSettings,
    /// Smallest distance between the two gripper origins of a bimanual grasp, m (default 0.15): a
    /// stand-in for a gripper-gripper collision check; closer samples are skipped.
    pub min_gripper_separation: f64,
    /// Inverse kinematics settings. The default caps restarts at 20 (the solver's own default is
    /// 200): many sampled edge grasps are out of reach, and a sample is cheaper than 180 restarts.
    pub ik: IkSettings,
}

impl Default for GraspSamplingSettings {
    fn default() -> Self {
        Self {
            board: Board::default(),
            object_position: [0.55, 0.0, 0.15],
            object_yaw: std::f64::consts::FRAC_PI_2,
            mode: GraspMode::Bimanual,
            edge: EdgeGraspSettings::default(),
            min_gripper_separation: 0.15,
            ik: IkSettings {
                max_attempts: 20,
                ..IkSettings::default()
            },
        }
    }
}

impl GraspSamplingSettings {
    /// Checks the board, the edge settings, the object position, the separation and the IK
    /// tolerances and caps.
    pub fn validate(&self) -> Result<(), ExperimentError> {
        self.edge.validate(&self.board)?;
        for (axis, value) in ["x", "y", "z"].iter().zip(self.object_position) {
            require_in(&format!("object_position.{axis}"), value, -1e3, 1e3)?;
        }
        require_in(
            "min_gripper_separation",
            self.min_gripper_separation,
            0.0,
            1e3,
        )?;
        require_in(
            "ik.position_tolerance",
            self.ik.position_tolerance,
            f64::MIN_POSITIVE,
            1.0,
        )?;
        let orientation = self.ik.orientation_tolerance;
        require_in(
            "ik.orientation_tolerance",
            orientation,
            f64::MIN_POSITIVE,
            1.0,
        )?;
        if self.ik.max_attempts == 0 || self.ik.max_iterations == 0 {
            let reason = "max_attempts and max_iterations must be at least 1";
            return Err(ExperimentError::bad_setting("ik", reason));
        }
        Ok(())
    }

    /// The board's pose in `base`: at [`Self::object_position`], turned by [`Self::object_yaw`]
    /// about `base` z.
    pub fn object_pose(&self) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::from(Vector3::from(self.object_position)),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), self.object_yaw),
        )
    }
}

/// Baxter's two arms' inverse kinematics with validated [`GraspSamplingSettings`]: what
/// [`sample_grasp_configuration`] draws from.
#[derive(Debug, Clone)]
pub struct GraspSampler {
    ik: BimanualIk<ARM_DOF>,
    settings: GraspSamplingSettings,
}

impl GraspSampler {
    /// A sampler for Baxter ([`RobotModel::baxter`]) with `settings` (validated).
    pub fn baxter(settings: GraspSamplingSettings) -> Result<Self, ExperimentError> {
        settings.validate()?;
        let model = RobotModel::baxter()?;
        let ik = BimanualIk::baxter(&model, settings.ik)?;
        Ok(Self { ik, settings })
    }

    /// Its settings.
    pub fn settings(&self) -> &GraspSamplingSettings {
        &self.settings
    }

    /// The inverse kinematics of the arm on `side`.
    pub fn solver(&self, side: Side) -> &IkSolver<ARM_DOF> {
        match side {
            Side::Left => self.ik.left(),
            Side::Right => self.ik.right(),
        }
    }
}

/// One gripper of a sampled configuration: its arm, its grasp on the board and its joint angles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ArmGrasp {
    /// Which arm.
    pub side: Side,
    /// The grasp, `<side>_gripper` in the object frame.
    pub grasp: EdgeGrasp,
    /// The arm's joint angles (s0, s1, e0, e1, w0, w1, w2), within the URDF limits.
    pub joints: [f64; ARM_DOF],
}

/// A sampled grasp configuration: the stability check's input and how the robot realises it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SampledConfiguration {
    /// The object pose and gripper states, for the grasp check (Eq. 4.2).
    pub configuration: GraspConfiguration,
    /// The grippers, in the same order as `configuration.grippers`.
    pub arms: Vec<ArmGrasp>,
}

/// A random grasp configuration of the board at the sampler's object pose (thesis §4.4.2, §5.2.1):
/// one grasp (unimanual) or two (bimanual) drawn by [`sample_edge_grasp`], then inverse kinematics
/// from random seeds within the joint limits ([`IkSolver::solve`], [`BimanualIk::solve`]).
///
/// `Ok(None)` is a skipped sample: an arm cannot reach its grasp, or the two grippers are closer than
/// `min_gripper_separation`. No collision check is made (arms, board and environment).
///
/// # Complexity
/// One or two IK solves: at most `max_attempts x max_iterations` Levenberg-Marquardt steps each.
pub fn sample_grasp_configuration(
    sampler: &GraspSampler,
    rng: &mut impl Rng,
) -> Result<Option<SampledConfiguration>, ExperimentError> {
    let mode = match sampler.settings.mode {
        GraspMode::Any => {
            [GraspMode::Left, GraspMode::Right, GraspMode::Bimanual][rng.random_range(0..3_usize)]
        }
        mode => mode,
    };
    match mode {
        GraspMode::Left => sample_unimanual(sampler, Side::Left, rng),
        GraspMode::Right => sample_unimanual(sampler, Side::Right, rng),
        _ => sample_bimanual(sampler, rng),
    }
}

fn sample_unimanual(
    sampler: &GraspSampler,
    side: Side,
    rng: &mut impl Rng,
) -> Result<Option<SampledConfiguration>, ExperimentError> {
    let settings = &sampler.settings;
    let grasp = sample_edge_grasp(&settings.board, &settings.edge, rng)?;
    let solver = sampler.solver(side);
    let seed = solver.random_configuration(rng);
    let target = settings.object_pose() * grasp.pose;
    let Some(solution) = reachable(solver.solve(&target, Some(&seed), rng))? else {
        return Ok(None);
    };
    assemble(sampler, &[(side, grasp, solution.q)]).map(Some)
}

fn sample_bimanual(
    sampler: &GraspSampler,
    rng: &mut impl Rng,
) -> Result<Option<SampledConfiguration>, ExperimentError> {
    let settings = &sampler.settings;
    let left = sample_edge_grasp(&settings.board, &settings.edge, rng)?;
    let right = sample_edge_grasp(&settings.board, &settings.edge, rng)?;
    let separation = (left.pose.translation.vector - right.pose.translation.vector).norm();
    if separation < settings.min_gripper_separation {
        return Ok(None);
    }
    let seeds = (
        sampler.ik.left().random_configuration(rng),
        sampler.ik.right().random_configuration(rng),
    );
    let grasp = BimanualGrasp {
        left: left.pose,
        right: right.pose,
    };
    let solved = sampler.ik.solve(
        &settings.object_pose(),
        &grasp,
        Some((&seeds.0, &seeds.1)),
        rng,
    );
    let Some(solution) = reachable(solved)? else {
        return Ok(None);
    };
    let arms = [
        (Side::Left, left, solution.left.q),
        (Side::Right, right, solution.right.q),
    ];
    assemble(sampler, &arms).map(Some)
}

/// `Ok(None)` for [`RobotError::Unreachable`], other errors passed on.
fn reachable<T>(result: Result<T, RobotError>) -> Result<Option<T>, RobotError> {
    match result {
        Ok(value) => Ok(Some(value)),
        Err(RobotError::Unreachable { .. }) => Ok(None),
        Err(error) => Err(error),
    }
}

fn assemble(
    sampler: &GraspSampler,
    arms: &[(Side, EdgeGrasp, [f64; ARM_DOF])],
) -> Result<SampledConfiguration, ExperimentError> {
    let grippers = arms
        .iter()
        .map(|(side, _, q)| GripperState::from_arm(sampler.solver(*side).chain(), *side, q))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(SampledConfiguration {
        configuration: GraspConfiguration {
            object_pose: sampler.settings.object_pose(),
            grippers,
        },
        arms: arms
            .iter()
            .map(|&(side, grasp, joints)| ArmGrasp {
                side,
                grasp,
                joints,
            })
            .collect(),
    })
}

#[cfg(test)]
mod tests {
    use nalgebra::{SMatrix, Vector6};
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::robot::{Arm, FixedChain};

    const Q: [f64; ARM_DOF] = [0.3, -0.4, 0.2, 1.1, -0.3, 0.8, 0.5];

    /// Central differences of the chain pose: linear rows from the origin, angular rows from the
    /// rotation vector of `R(q + h) R(q - h)^T`.
    fn finite_difference_jacobian(chain: &FixedChain<ARM_DOF>) -> SMatrix<f64, 6, ARM_DOF> {
        let h = 1e-6;
        let mut jacobian = SMatrix::<f64, 6, ARM_DOF>::zeros();
        for j in 0..ARM_DOF {
            let (mut plus, mut minus) = (Q, Q);
            plus[j] += h;
            minus[j] -= h;
            let (a, b) = (chain.pose(&plus).unwrap(), chain.pose(&minus).unwrap());
            let linear = (a.translation.vector - b.translation.vector) / (2.0 * h);
            let angular = (a.rotation * b.rotation.inverse()).scaled_axis() / (2.0 * h);
            let column = Vector6::new(
                linear.x, linear.y, linear.z, angular.x, angular.y, angular.z,
            );
            jacobian.set_column(j, &column);
        }
        jacobian
    }

    fn sampler(mode: GraspMode) -> GraspSampler {
        GraspSampler::baxter(GraspSamplingSettings {
            mode,
            ..GraspSamplingSettings::default()
        })
        .unwrap()
    }

    fn samples(mode: GraspMode, attempts: usize) -> Vec<SampledConfiguration> {
        let (sampler, mut rng) = (sampler(mode), ChaCha8Rng::seed_from_u64(3));
        (0..attempts)
            .filter_map(|_| sample_grasp_configuration(&sampler, &mut rng).unwrap())
            .collect()
    }

    #[test]
    fn gripper_state_jacobian_matches_finite_differences_of_the_pose() {
        let chain = Arm::Left.chain(&RobotModel::baxter().unwrap()).unwrap();
        let state = GripperState::from_arm(&chain, Side::Left, &Q).unwrap();
        let error = (state.jacobian - finite_difference_jacobian(&chain))
            .abs()
            .max();
        assert!(error < 1e-6, "max Jacobian error {error}");
        assert_eq!(state.pose, chain.pose(&Q).unwrap());
    }

    #[test]
    fn gripper_state_carries_urdf_efforts_and_gravity_torques() {
        let chain = Arm::Right.chain(&RobotModel::baxter().unwrap()).unwrap();
        let state = GripperState::from_arm(&chain, Side::Right, &Q).unwrap();
        let gravity = chain.gravity_torques(&Q).unwrap();
        assert_eq!(state.effort_limit, chain.limits().map(|l| l.effort));
        assert!(state.effort_limit.iter().all(|e| *e > 0.0));
        assert_eq!(state.gravity_torque.as_slice(), gravity.as_slice());
        assert_eq!(state.validate(), Ok(()));
    }

    #[test]
    fn gripper_state_rejects_out_of_limit_joints() {
        let chain = Arm::Left.chain(&RobotModel::baxter().unwrap()).unwrap();
        let mut q = Q;
        q[3] = 10.0;
        let error = GripperState::from_arm(&chain, Side::Left, &q).unwrap_err();
        assert!(matches!(error, RobotError::OutOfLimit { .. }));
    }

    #[test]
    fn sampled_configurations_respect_joint_limits() {
        let (configurations, sampler) = (samples(GraspMode::Any, 60), sampler(GraspMode::Any));
        assert!(
            configurations.len() >= 10,
            "{} reachable",
            configurations.len()
        );
        for sample in &configurations {
            for arm in &sample.arms {
                let limits = sampler.solver(arm.side).chain().limits();
                for (value, limit) in arm.joints.iter().zip(limits) {
                    assert!(limit.contains(*value), "{value} outside {limit:?}");
                }
            }
        }
    }

    #[test]
    fn sampled_grippers_reach_their_grasps_on_the_board() {
        for sample in samples(GraspMode::Bimanual, 30) {
            let object_pose = sample.configuration.object_pose;
            for (arm, gripper) in sample.arms.iter().zip(&sample.configuration.grippers) {
                let target = object_pose * arm.grasp.pose;
                assert_eq!(arm.side, gripper.side);
                assert!(
                    (gripper.pose.translation.vector - target.translation.vector).norm() < 1e-4
                );
                assert!(gripper.pose.rotation.angle_to(&target.rotation) < 1e-3);
            }
            assert_eq!(sample.configuration.validate(), Ok(()));
        }
    }

    #[test]
    fn unimanual_mode_uses_one_gripper_on_its_side() {
        for sample in samples(GraspMode::Right, 20) {
            assert_eq!(sample.arms.len(), 1);
            assert_eq!(sample.configuration.grippers[0].side, Side::Right);
        }
    }

    #[test]
    fn bad_object_position_is_rejected() {
        let settings = GraspSamplingSettings {
            object_position: [f64::NAN, 0.0, 0.0],
            ..GraspSamplingSettings::default()
        };
        let error = GraspSampler::baxter(settings).unwrap_err();
        assert!(
            matches!(error, ExperimentError::BadSetting { field, .. } if field == "object_position.x")
        );
    }
}
