//! `optimise_comfort` in `/fhrc/plan`: each step's configuration moved, with the same grasps, to the
//! pose most comfortable for the person applying the step's first operation, keeping every
//! operation of the step stable (thesis chapter 7 through `/fhrc/optimise_comfort`).
use fhrc_msgs::msg::{
    Configuration, ManipulationPlan, ModelledOperation, ObjectDescription, Person,
};
use fhrc_msgs::srv::{OptimiseComfortRequest, OptimiseComfortResponse};

/// The request for step `k` of `plan`, or why the step cannot be optimised.
pub fn step_request(
    plan: &ManipulationPlan,
    k: usize,
    object: &ObjectDescription,
    operations: &[ModelledOperation],
    person: &Person,
    seed: u64,
) -> Result<OptimiseComfortRequest, String> {
    let step = &plan.steps[k];
    let configuration = &plan.configurations[step.configuration_index as usize];
    let presses =
        [configuration.left_mode, configuration.right_mode].contains(&Configuration::ARM_PRESS);
    if presses || !configuration.environment_contacts.is_empty() {
        return Err(format!(
            "step {}: presses or environment contacts are kept in place",
            k + 1
        ));
    }
    let mut ops = step
        .operation_indices
        .iter()
        .map(|&i| operations[i as usize].clone());
    let Some(operation) = ops.next() else {
        return Err(format!("step {}: no operation", k + 1));
    };
    Ok(OptimiseComfortRequest {
        object: object.clone(),
        operation,
        also_stable_for: ops.collect(),
        configuration: configuration.clone(),
        person: person.clone(),
        planner: OptimiseComfortRequest::PLANNER_COMFORT,
        seed: seed.wrapping_add(k as u64),
        ..Default::default()
    })
}

/// Step `k` of `plan` moved to the optimiser's answer: its configuration appended (id suffixed
/// `-comfort`), the step pointing at it with the person's posture and comfort.
pub fn apply(plan: &mut ManipulationPlan, k: usize, reply: OptimiseComfortResponse) {
    let step = &plan.steps[k];
    let previous = &plan.configurations[step.configuration_index as usize];
    let mut configuration = reply.configuration;
    configuration.id = format!("{}-comfort", previous.id);
    plan.configurations.push(configuration);
    let step = &mut plan.steps[k];
    step.configuration_index = u32::try_from(plan.configurations.len() - 1).unwrap_or(u32::MAX);
    step.comfort_optimised = true;
    step.muscular_comfort = reply.muscular_comfort;
    step.peripersonal_comfort = reply.peripersonal_comfort;
    step.human_body_pose = reply.human_body_pose;
    step.human_joint_positions = reply.human_joint_positions;
}
