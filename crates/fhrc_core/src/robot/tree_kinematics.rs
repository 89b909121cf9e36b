//! Forward kinematics of every link of the tree, and the geometric Jacobian of any frame over the
//! whole model configuration.

use nalgebra::{Isometry3, Matrix6xX, Point3};

use super::error::RobotError;
use super::joint_motion::{Motion, child_in_parent};
use super::model::RobotModel;

impl RobotModel {
    /// The pose in the root frame (`base` for Baxter) of every link, indexed like
    /// [`RobotModel::links`], for the model configuration `q` (one value per movable joint, in
    /// [`RobotModel::movable_joints`] order).
    ///
    /// # Complexity
    /// O(links); allocates the result (see [`RobotModel::link_poses_into`]).
    pub fn link_poses(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, RobotError> {
        let mut poses = Vec::with_capacity(self.links.len());
        self.link_poses_into(q, &mut poses)?;
        Ok(poses)
    }

    /// [`RobotModel::link_poses`] into a caller's buffer (resized to the number of links), so
    /// that a hot loop does not allocate once the buffer has grown.
    pub fn link_poses_into(
        &self,
        q: &[f64],
        poses: &mut Vec<Isometry3<f64>>,
    ) -> Result<(), RobotError> {
        self.check_configuration(q)?;
        poses.clear();
        poses.resize(self.links.len(), Isometry3::identity());
        for &link in &self.topological[1..] {
            let joint = &self.joints[self.links[link].parent_joint.unwrap_or_default()];
            let value = joint.configuration_index.map_or(0.0, |i| q[i]);
            poses[link] = poses[joint.parent_link] * child_in_parent(joint, value);
        }
        Ok(())
    }

    /// The pose of frame (link) `frame` in the root frame at configuration `q`.
    ///
    /// # Complexity
    /// O(depth of the frame).
    pub fn frame_pose(&self, q: &[f64], frame: &str) -> Result<Isometry3<f64>, RobotError> {
        self.check_configuration(q)?;
        let link = self.link_index(frame)?;
        Ok(self.pose_from_root(q, link))
    }

    /// The pose of `link` in the root frame by composing the joints from the root down.
    pub(crate) fn pose_from_root(&self, q: &[f64], link: usize) -> Isometry3<f64> {
        let path: Vec<usize> = self.ancestors(link).collect();
        path.iter().rev().fold(Isometry3::identity(), |pose, &l| {
            match self.links[l].parent_joint {
                Some(j) => {
                    let joint = &self.joints[j];
                    pose * child_in_parent(joint, joint.configuration_index.map_or(0.0, |i| q[i]))
                }
                None => pose,
            }
        })
    }

    /// The geometric Jacobian (6 x dof, linear rows first, both in the root frame) of the point
    /// `point` (in the frame's coordinates; the origin for `Point3::origin()`) of frame `frame`:
    /// `[v; w] = J(q) q_dot`. Columns of joints that do not move the frame are zero. Pinocchio calls
    /// this the `LOCAL_WORLD_ALIGNED` frame Jacobian.
    ///
    /// Column of a rotational joint with world axis `a` through `p`: `[a x (p_e - p); a]`; of a
    /// prismatic joint: `[a; 0]`.
    ///
    /// # Complexity
    /// O(links); allocates. For a fixed chain use [`super::FixedChain::jacobian`].
    pub fn frame_jacobian(
        &self,
        q: &[f64],
        frame: &str,
        point: &Point3<f64>,
    ) -> Result<Matrix6xX<f64>, RobotError> {
        let link = self.link_index(frame)?;
        let poses = self.link_poses(q)?;
        let point_world = poses[link] * point;
        let mut jacobian = Matrix6xX::zeros(self.dof());
        for l in self.ancestors(link) {
            let Some(j) = self.links[l].parent_joint else {
                continue;
            };
            let joint = &self.joints[j];
            let (Some(motion), Some(column)) = (Motion::of(joint.kind), joint.configuration_index)
            else {
                continue;
            };
            let frame_pose = &poses[joint.child_link];
            let axis = frame_pose.rotation * joint.axis.into_inner();
            let (linear, angular) = match motion {
                Motion::Rotation => (
                    axis.cross(&(point_world - frame_pose.translation.vector).coords),
                    axis,
                ),
                Motion::Translation => (axis, nalgebra::Vector3::zeros()),
            };
            jacobian
                .fixed_view_mut::<3, 1>(0, column)
                .copy_from(&linear);
            jacobian
                .fixed_view_mut::<3, 1>(3, column)
                .copy_from(&angular);
        }
        Ok(jacobian)
    }
}
