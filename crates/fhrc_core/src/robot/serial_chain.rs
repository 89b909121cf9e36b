//! A serial chain cut from the tree: the movable joints from a root frame down to a tip frame
//! (e.g. `base` to `left_gripper`), with the fixed transforms between them folded in.

use nalgebra::{DVector, Isometry3, Matrix6xX, Point3, Vector3};

use super::chain_kinematics::{
    ChainJoint, GravityScratch, SegmentMass, chain_gravity, chain_jacobian, chain_pose,
};
use super::error::{RobotError, check_configuration};
use super::fixed_chain::FixedChain;
use super::joint_motion::Motion;
use super::model::{JointLimits, RobotModel};

/// The movable joints from `root` down to `tip`, in order from the root: one arm's configuration
/// space (`C_l` or `C_r` of thesis §3.2) when `root` is `base` and `tip` a `<side>_gripper`.
///
/// Poses and Jacobians are expressed in the `root` frame. Gravity torques assume `root` is
/// gravity-aligned (z up) and hold every joint off the chain (e.g. gripper fingers) at zero.
/// For allocation-free hot paths convert it with [`SerialChain::fixed`].
#[derive(Debug, Clone)]
pub struct SerialChain {
    root: String,
    tip: String,
    joint_names: Vec<String>,
    limits: Vec<JointLimits>,
    configuration_indices: Vec<usize>,
    pub(crate) joints: Vec<ChainJoint>,
    pub(crate) tip_offset: Isometry3<f64>,
    pub(crate) segments: Vec<SegmentMass>,
}

impl SerialChain {
    /// The chain from frame `root` to frame `tip` of `model`; [`RobotError::UnknownFrame`] for a
    /// name that is not a link, [`RobotError::NotAChain`] when `root` is not an ancestor of `tip`.
    ///
    /// # Complexity
    /// O(links x depth) (segment masses), once.
    pub fn new(model: &RobotModel, root: &str, tip: &str) -> Result<Self, RobotError> {
        let root_link = model.link_index(root)?;
        let tip_link = model.link_index(tip)?;
        let mut path: Vec<usize> = model.ancestors(tip_link).collect();
        let Some(root_position) = path.iter().position(|&l| l == root_link) else {
            return Err(RobotError::NotAChain {
                root: root.to_owned(),
                tip: tip.to_owned(),
            });
        };
        path.truncate(root_position);
        path.reverse();
        let chain_joint_indices: Vec<usize> = path
            .iter()
            .filter_map(|&l| model.links[l].parent_joint)
            .filter(|&j| model.joints[j].kind.is_movable())
            .collect();
        let (joints, tip_offset) = fold_fixed_transforms(model, &path);
        Ok(Self {
            root: root.to_owned(),
            tip: tip.to_owned(),
            joint_names: names(model, &chain_joint_indices),
            limits: chain_joint_indices
                .iter()
                .map(|&j| model.joints[j].limits)
                .collect(),
            configuration_indices: chain_joint_indices
                .iter()
                .filter_map(|&j| model.joints[j].configuration_index)
                .collect(),
            joints,
            tip_offset,
            segments: segment_masses(model, &chain_joint_indices),
        })
    }

    /// The root frame's name.
    pub fn root(&self) -> &str {
        &self.root
    }

    /// The tip frame's name.
    pub fn tip(&self) -> &str {
        &self.tip
    }

    /// Number of movable joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Names of the movable joints, root first: the order of a chain configuration.
    pub fn joint_names(&self) -> &[String] {
        &self.joint_names
    }

    /// Limits of the movable joints, root first.
    pub fn limits(&self) -> &[JointLimits] {
        &self.limits
    }

    /// For each chain joint, the index of its value in a model configuration
    /// ([`RobotModel::movable_joints`] order).
    pub fn configuration_indices(&self) -> &[usize] {
        &self.configuration_indices
    }

    /// Copies the chain configuration `q` into the model configuration `model_q`.
    pub fn write_into_model_configuration(
        &self,
        q: &[f64],
        model_q: &mut [f64],
    ) -> Result<(), RobotError> {
        self.check_configuration(q)?;
        for (&index, &value) in self.configuration_indices.iter().zip(q) {
            let len = model_q.len();
            *model_q.get_mut(index).ok_or(RobotError::WrongJointCount {
                expected: index + 1,
                got: len,
            })? = value;
        }
        Ok(())
    }

    /// The chain configuration inside the model configuration `model_q`.
    pub fn read_from_model_configuration(&self, model_q: &[f64]) -> Result<Vec<f64>, RobotError> {
        self.configuration_indices
            .iter()
            .map(|&index| {
                model_q
                    .get(index)
                    .copied()
                    .ok_or(RobotError::WrongJointCount {
                        expected: index + 1,
                        got: model_q.len(),
                    })
            })
            .collect()
    }

    /// Checks that `q` has one finite value per chain joint; the error names the joint.
    pub fn check_configuration(&self, q: &[f64]) -> Result<(), RobotError> {
        check_configuration(self.joint_names.iter().map(String::as_str), q)
    }

    /// Checks `q` and that every value lies within its position limits
    /// ([`RobotError::OutOfLimit`] names the first joint that does not).
    pub fn check_limits(&self, q: &[f64]) -> Result<(), RobotError> {
        self.check_configuration(q)?;
        let joints = self.joint_names.iter().zip(&self.limits);
        match joints
            .zip(q)
            .find(|((_, limits), value)| !limits.contains(**value))
        {
            Some(((name, limits), &value)) => Err(RobotError::OutOfLimit {
                joint: name.clone(),
                value,
                lower: limits.lower,
                upper: limits.upper,
            }),
            None => Ok(()),
        }
    }

    /// Pose of the tip in the root frame (forward kinematics).
    ///
    /// # Complexity
    /// O(n), no allocation.
    pub fn pose(&self, q: &[f64]) -> Result<Isometry3<f64>, RobotError> {
        self.check_configuration(q)?;
        Ok(chain_pose(&self.joints, &self.tip_offset, q))
    }

    /// Pose of the tip and the geometric Jacobian (6 x n, linear rows first, in the root frame) of
    /// the tip point `point` (tip coordinates; `Point3::origin()` for the frame origin).
    ///
    /// # Complexity
    /// O(n); allocates the matrix (see [`FixedChain::jacobian`] for the allocation-free form).
    pub fn jacobian(
        &self,
        q: &[f64],
        point: &Point3<f64>,
    ) -> Result<(Isometry3<f64>, Matrix6xX<f64>), RobotError> {
        self.check_configuration(q)?;
        let mut jacobian = Matrix6xX::zeros(self.dof());
        let pose = chain_jacobian(&self.joints, &self.tip_offset, q, point, &mut jacobian);
        Ok((pose, jacobian))
    }

    /// Gravity torques of the chain joints (see [`FixedChain::gravity_torques`]).
    ///
    /// # Complexity
    /// O(n); allocates.
    pub fn gravity_torques(&self, q: &[f64]) -> Result<DVector<f64>, RobotError> {
        self.check_configuration(q)?;
        let n = self.dof();
        let (mut axes, mut origins, mut moments) = (
            vec![Vector3::zeros(); n],
            vec![Vector3::zeros(); n],
            vec![Vector3::zeros(); n],
        );
        let mut torques = DVector::zeros(n);
        let scratch = GravityScratch {
            axes: &mut axes,
            origins: &mut origins,
            moments: &mut moments,
        };
        chain_gravity(
            &self.joints,
            &self.segments,
            q,
            scratch,
            torques.as_mut_slice(),
        );
        Ok(torques)
    }

    /// This chain with its length fixed at compile time, for allocation-free kinematics and
    /// inverse kinematics; [`RobotError::WrongJointCount`] unless `N == self.dof()`.
    pub fn fixed<const N: usize>(&self) -> Result<FixedChain<N>, RobotError> {
        FixedChain::new(self.clone())
    }
}

fn names(model: &RobotModel, joints: &[usize]) -> Vec<String> {
    joints
        .iter()
        .map(|&j| model.joints[j].name.clone())
        .collect()
}

/// Walks `path` (links below the root, root side first) and folds each run of fixed joints into the
/// next movable joint's `before` transform; what follows the last movable joint is the tip offset.
fn fold_fixed_transforms(model: &RobotModel, path: &[usize]) -> (Vec<ChainJoint>, Isometry3<f64>) {
    let mut pending = Isometry3::identity();
    let mut joints = Vec::new();
    for &link in path {
        let Some(j) = model.links[link].parent_joint else {
            continue;
        };
        let joint = &model.joints[j];
        pending *= joint.origin;
        if let Some(motion) = Motion::of(joint.kind) {
            joints.push(ChainJoint {
                before: pending,
                axis: joint.axis,
                motion,
            });
            pending = Isometry3::identity();
        }
    }
    (joints, pending)
}

/// For each chain joint, the mass and first moment (in its child frame) of every link whose nearest
/// chain-joint ancestor it is. Relative poses come from the zero configuration, which is exact
/// because only non-chain joints (held at zero) lie between such a link and the child frame.
fn segment_masses(model: &RobotModel, chain_joints: &[usize]) -> Vec<SegmentMass> {
    let zero_poses = model
        .link_poses(&model.zero_configuration())
        .unwrap_or_default();
    let mut segments = vec![
        SegmentMass {
            mass: 0.0,
            first_moment: Vector3::zeros(),
        };
        chain_joints.len()
    ];
    for (link_index, link) in model.links.iter().enumerate() {
        let Some(k) = nearest_chain_joint(model, chain_joints, link_index) else {
            continue;
        };
        let child_frame = zero_poses[model.joints[chain_joints[k]].child_link];
        let com_world = zero_poses[link_index] * link.inertial.center_of_mass();
        let com = child_frame.inverse_transform_point(&com_world);
        segments[k].mass += link.inertial.mass;
        segments[k].first_moment += com.coords * link.inertial.mass;
    }
    segments
}

fn nearest_chain_joint(model: &RobotModel, chain_joints: &[usize], link: usize) -> Option<usize> {
    model.ancestors(link).find_map(|l| {
        let j = model.links[l].parent_joint?;
        chain_joints.iter().position(|&c| c == j)
    })
}
