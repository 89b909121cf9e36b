//! Gravity torques of the whole tree: the generalized gravity `g(q)` over every movable joint.

use nalgebra::{DVector, Vector3};

use super::chain_kinematics::STANDARD_GRAVITY;
use super::error::RobotError;
use super::joint_motion::Motion;
use super::model::RobotModel;

impl RobotModel {
    /// Gravity torques `g(q)` over the model configuration: the joint torques (or forces, for
    /// prismatic joints) that hold every link still against gravity `-9.81 z` of the root frame,
    /// `g = -sum_links J_com^T m g_vec` from the URDF inertials. This is Pinocchio's
    /// `computeGeneralizedGravity`, and the `g_i(q)` of ARCHITECTURE §4 (`tau = J^T f + g(q)`).
    ///
    /// Each joint carries its child subtree: with mass `M` and first moment `S` (in the root), a
    /// rotational joint with world axis `a` through `p` needs `-a . ((S - M p) x g_vec)`.
    ///
    /// # Complexity
    /// O(links): forward kinematics, then one pass accumulating subtrees leaves-first.
    pub fn gravity_torques(&self, q: &[f64]) -> Result<DVector<f64>, RobotError> {
        let poses = self.link_poses(q)?;
        let n = self.links.len();
        let mut mass = vec![0.0; n];
        let mut moment = vec![Vector3::zeros(); n];
        for (l, link) in self.links.iter().enumerate() {
            let com = poses[l] * link.inertial.center_of_mass();
            mass[l] = link.inertial.mass;
            moment[l] = com.coords * link.inertial.mass;
        }
        let mut torques = DVector::zeros(self.dof());
        for &link in self.topological.iter().rev() {
            let Some(j) = self.links[link].parent_joint else {
                continue;
            };
            let joint = &self.joints[j];
            if let (Some(motion), Some(index)) = (Motion::of(joint.kind), joint.configuration_index)
            {
                let frame = &poses[link];
                let axis = frame.rotation * joint.axis.into_inner();
                torques[index] = match motion {
                    Motion::Rotation => {
                        let arm = moment[link] - frame.translation.vector * mass[link];
                        STANDARD_GRAVITY * (axis.x * arm.y - axis.y * arm.x)
                    }
                    Motion::Translation => STANDARD_GRAVITY * mass[link] * axis.z,
                };
            }
            let parent = joint.parent_link;
            mass[parent] += mass[link];
            let carried = moment[link];
            moment[parent] += carried;
        }
        Ok(torques)
    }
}
