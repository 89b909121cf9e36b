//! A ManipulationPlan drawn on its board (thesis figures 5.7 and 5.9) as SVG: for `fhrc plan
//! --svg` and the task console.
use fhrc_core::graph::picture::PictureStyle;
use fhrc_core::graph::{SequenceStep, StableSequence, plan_picture};
use fhrc_core::robot::RobotModel;
use fhrc_core::task::{ModelledOperation, ObjectDescription};
use fhrc_msgs::msg::ManipulationPlan;

use crate::convert::{BaxterArms, candidate_from_msg};

/// The plan's picture: its configurations as candidates, its steps as a sequence, each
/// operation coloured by the step that covers it, the gripper contacts and the regrasps.
pub fn plan_svg(
    plan: &ManipulationPlan,
    object: &ObjectDescription,
    operations: &[ModelledOperation],
) -> Result<String, String> {
    let model = RobotModel::baxter().map_err(|e| e.to_string())?;
    let arms = BaxterArms::new(&model).map_err(|e| e.to_string())?;
    let candidates = plan
        .configurations
        .iter()
        .enumerate()
        .map(|(i, c)| candidate_from_msg(c, &format!("plan.configurations[{i}]"), &arms))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| e.to_string())?;
    let sequence = plan_sequence(plan);
    let title = format!("{}: {} operations", plan.task_id, operations.len());
    let picture = plan_picture(&title, object, operations, &candidates, &sequence);
    picture
        .to_svg(&PictureStyle::default())
        .map_err(|e| e.to_string())
}

/// The plan's steps as a [`StableSequence`] (each step's operations are consecutive).
pub fn plan_sequence(plan: &ManipulationPlan) -> StableSequence {
    let steps = plan
        .steps
        .iter()
        .map(|s| {
            let first = s.operation_indices.first().copied().unwrap_or(0) as usize;
            SequenceStep {
                candidate: s.configuration_index as usize,
                operations: first..first + s.operation_indices.len(),
            }
        })
        .collect();
    StableSequence {
        steps,
        regrasps: plan.regrasp_count,
        configuration_changes: plan.configuration_changes,
    }
}
