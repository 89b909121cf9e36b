//! The tf2 frames of a plan, for RViz and any tf2 listener (tf2_msgs/TFMessage of
//! geometry_msgs/TransformStamped). tf2 frame names carry no leading slash.
//!
//! - `/tf_static` (operation_graph_planner, the latest plan): for each step `k` (0-based, the index
//!   into `ManipulationPlan.steps`) `base -> fhrc_step<k>_object` (the object frame at the step's
//!   pose) and `fhrc_step<k>_object -> fhrc_step<k>_grasp_<left|right>` (the `<side>_gripper`
//!   frame of each gripper that grasps or presses the object);
//! - `/tf` (baxter_bridge, while it executes a plan): `base -> fhrc_object` and
//!   `fhrc_object -> fhrc_grasp_<side>` for the step being executed.
use fhrc_msgs::builtin_interfaces::Time;
use fhrc_msgs::geometry_msgs::{Pose, Transform, TransformStamped, Vector3};
use fhrc_msgs::msg::{Configuration, ManipulationPlan};
use fhrc_msgs::std_msgs::Header;
use fhrc_msgs::tf2_msgs::TFMessage;

/// The robot's base frame, the parent of every fhrc frame.
pub const BASE_FRAME: &str = "base";
/// The object frame of the step being executed (baxter_bridge, `/tf`).
pub const OBJECT_FRAME: &str = "fhrc_object";

/// The gripper frame of `side` (`left` or `right`) at the step being executed.
pub fn grasp_frame(side: &str) -> String {
    format!("fhrc_grasp_{side}")
}

/// The object frame at plan step `step` (`/tf_static`).
pub fn step_object_frame(step: usize) -> String {
    format!("fhrc_step{step}_object")
}

/// The gripper frame of `side` at plan step `step` (`/tf_static`).
pub fn step_grasp_frame(step: usize, side: &str) -> String {
    format!("fhrc_step{step}_grasp_{side}")
}

/// The transform that places a frame at `pose` in its parent.
pub fn transform_from_pose(pose: &Pose) -> Transform {
    Transform {
        translation: Vector3 {
            x: pose.position.x,
            y: pose.position.y,
            z: pose.position.z,
        },
        rotation: pose.orientation,
    }
}

/// `child` at `pose` in `parent`, stamped `stamp`.
pub fn transform_stamped(parent: &str, child: &str, pose: &Pose, stamp: Time) -> TransformStamped {
    TransformStamped {
        header: Header {
            stamp,
            frame_id: parent.to_owned(),
        },
        child_frame_id: child.to_owned(),
        transform: transform_from_pose(pose),
    }
}

/// The frames of one configuration: `base -> object` and `object -> grasp(side)` for each gripper
/// that touches the object (grasp or press; a free gripper has no frame).
pub fn configuration_transforms(
    configuration: &Configuration,
    object: &str,
    grasp: impl Fn(&str) -> String,
    stamp: Time,
) -> Vec<TransformStamped> {
    let mut transforms = vec![transform_stamped(
        BASE_FRAME,
        object,
        &configuration.object_pose,
        stamp,
    )];
    let arms = [
        ("left", configuration.left_mode, &configuration.left_grasp),
        (
            "right",
            configuration.right_mode,
            &configuration.right_grasp,
        ),
    ];
    for (side, mode, pose) in arms {
        if mode != Configuration::ARM_FREE {
            transforms.push(transform_stamped(object, &grasp(side), pose, stamp));
        }
    }
    transforms
}

/// The configuration of plan step `step`, if the plan has that step and its configuration.
pub fn step_configuration(plan: &ManipulationPlan, step: usize) -> Option<&Configuration> {
    let index = plan.steps.get(step)?.configuration_index as usize;
    plan.configurations.get(index)
}

/// Every step's frames of `plan` (`fhrc_step<k>_object`, `fhrc_step<k>_grasp_<side>`), one
/// message as tf2's static broadcaster sends them.
pub fn plan_static_transforms(plan: &ManipulationPlan, stamp: Time) -> TFMessage {
    let transforms = (0..plan.steps.len())
        .filter_map(|k| {
            let configuration = step_configuration(plan, k)?;
            let object = step_object_frame(k);
            Some(configuration_transforms(
                configuration,
                &object,
                |side| step_grasp_frame(k, side),
                stamp,
            ))
        })
        .flatten()
        .collect();
    TFMessage { transforms }
}

#[cfg(test)]
mod tests {
    use fhrc_msgs::geometry_msgs::{Point, Quaternion};
    use fhrc_msgs::msg::PlanStep;

    use super::*;

    fn pose(x: f64) -> Pose {
        Pose {
            position: Point { x, y: 0.5, z: -0.1 },
            orientation: Quaternion {
                x: 0.0,
                y: 0.0,
                z: 0.0,
                w: 1.0,
            },
        }
    }

    fn plan() -> ManipulationPlan {
        let held = Configuration {
            object_pose: pose(0.7),
            left_mode: Configuration::ARM_GRASP,
            left_grasp: pose(0.1),
            right_mode: Configuration::ARM_PRESS,
            right_grasp: pose(-0.1),
            ..Default::default()
        };
        let one_hand = Configuration {
            object_pose: pose(0.8),
            right_mode: Configuration::ARM_GRASP,
            right_grasp: pose(0.2),
            ..Default::default()
        };
        ManipulationPlan {
            configurations: vec![held, one_hand],
            steps: (0..2)
                .map(|k| PlanStep {
                    configuration_index: k,
                    ..Default::default()
                })
                .collect(),
            ..Default::default()
        }
    }

    #[test]
    fn every_step_has_its_object_frame_and_one_frame_per_touching_gripper() {
        let message = plan_static_transforms(&plan(), Time::default());
        let edges: Vec<(&str, &str)> = message
            .transforms
            .iter()
            .map(|t| (t.header.frame_id.as_str(), t.child_frame_id.as_str()))
            .collect();
        assert_eq!(
            edges,
            [
                ("base", "fhrc_step0_object"),
                ("fhrc_step0_object", "fhrc_step0_grasp_left"),
                ("fhrc_step0_object", "fhrc_step0_grasp_right"),
                ("base", "fhrc_step1_object"),
                ("fhrc_step1_object", "fhrc_step1_grasp_right"),
            ]
        );
        assert_eq!(message.transforms[0].transform.translation.x, 0.7);
        assert_eq!(message.transforms[4].transform.translation.x, 0.2);
    }

    #[test]
    fn frame_names_have_no_leading_slash() {
        let message = plan_static_transforms(&plan(), Time::default());
        let names = message
            .transforms
            .iter()
            .flat_map(|t| [&t.header.frame_id, &t.child_frame_id]);
        assert!(
            names
                .chain([&grasp_frame("left")])
                .all(|n| !n.starts_with('/'))
        );
        assert!(!OBJECT_FRAME.starts_with('/'));
    }
}
