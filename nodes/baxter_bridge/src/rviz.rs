//! What RViz needs from the bridge: the robot's URDF on `/robot_description` (std_msgs/String,
//! reliable, transient-local keep-last 1, as robot_state_publisher publishes it), and, while a
//! plan runs, the frames of the step being executed on `/tf`: `base -> fhrc_object` and
//! `fhrc_object -> fhrc_grasp_<side>` (see [`fhrc_ros::tf`]).
use std::path::Path;
use std::time::{Duration, Instant};

use fhrc_msgs::builtin_interfaces::Time;
use fhrc_msgs::msg::ManipulationPlan;
use fhrc_msgs::std_msgs::StringMsg;
use fhrc_msgs::tf2_msgs::TFMessage;
use fhrc_ros::startup::{NodeLog, StartError, entity_error};
use fhrc_ros::tf::{OBJECT_FRAME, configuration_transforms, grasp_frame, step_configuration};
use fhrc_ros::topics::advertise_with;
use fhrc_ros::{names, qos};
use ros2_client::{Node, Publisher};

use crate::execution::Tick;

/// How often the executed step's frames are sent on `/tf`.
const TF_PERIOD: Duration = Duration::from_millis(100);

/// The bridge's RViz publishers.
pub struct RvizOutputs {
    /// Kept alive so that late subscribers (RViz, robot_state_publisher's peers) get the URDF.
    _description: Publisher<StringMsg>,
    tf: Publisher<TFMessage>,
}

impl RvizOutputs {
    /// Creates the publishers and publishes the URDF at `urdf_path` once (latched).
    pub fn create(node: &mut Node, urdf_path: &Path) -> Result<Self, StartError> {
        let urdf = std::fs::read_to_string(urdf_path).map_err(|e| {
            entity_error(&format!("the robot description {}", urdf_path.display()), e)
        })?;
        let description = advertise_with(node, names::ROBOT_DESCRIPTION, qos::latest_latched())?;
        description
            .publish(StringMsg { data: urdf })
            .map_err(|e| entity_error(names::ROBOT_DESCRIPTION, e))?;
        Ok(Self {
            _description: description,
            tf: advertise_with(node, names::TF, qos::tf())?,
        })
    }
}

/// The frames of a running plan: which step is being executed, and when they were last sent.
#[derive(Debug)]
pub struct PlanFrames {
    plan: ManipulationPlan,
    step: usize,
    last_sent: Option<Instant>,
}

impl PlanFrames {
    /// The frames of `plan`, starting at its first step.
    pub fn new(plan: &ManipulationPlan) -> Self {
        Self {
            plan: plan.clone(),
            step: 0,
            last_sent: None,
        }
    }

    /// Follows the step the execution reports and sends its frames every [`TF_PERIOD`].
    pub fn on_tick(&mut self, tick: &Tick, now: Instant, outputs: &RvizOutputs, log: &NodeLog) {
        self.follow(tick);
        if self
            .last_sent
            .is_some_and(|at| now.duration_since(at) < TF_PERIOD)
        {
            return;
        }
        self.last_sent = Some(now);
        if let Some(message) = self.message(Time::now())
            && let Err(e) = outputs.tf.publish(message)
        {
            log.warn(&format!("could not publish /tf: {e:?}"));
        }
    }

    /// The step the execution reports, when it reports one.
    fn follow(&mut self, tick: &Tick) {
        if let Some(feedback) = &tick.feedback {
            self.step = feedback.step as usize;
        }
    }

    /// The executed step's frames stamped `stamp`, if the plan has that step.
    pub fn message(&self, stamp: Time) -> Option<TFMessage> {
        let configuration = step_configuration(&self.plan, self.step)?;
        Some(TFMessage {
            transforms: configuration_transforms(configuration, OBJECT_FRAME, grasp_frame, stamp),
        })
    }
}

#[cfg(test)]
mod tests {
    use fhrc_msgs::action::ExecutePlanFeedback;
    use fhrc_msgs::geometry_msgs::Pose;
    use fhrc_msgs::msg::{Configuration, PlanStep};

    use super::*;

    fn at(x: f64) -> Pose {
        let mut pose = Pose::default();
        pose.position.x = x;
        pose
    }

    fn plan() -> ManipulationPlan {
        let configuration = |x: f64, left_mode| Configuration {
            object_pose: at(x),
            left_mode,
            left_grasp: at(0.1),
            right_mode: Configuration::ARM_GRASP,
            right_grasp: at(-0.1),
            ..Default::default()
        };
        ManipulationPlan {
            configurations: vec![
                configuration(0.6, Configuration::ARM_GRASP),
                configuration(0.8, Configuration::ARM_FREE),
            ],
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
    fn the_frames_follow_the_step_the_execution_reports() {
        let mut frames = PlanFrames::new(&plan());
        let first = frames.message(Time::default()).unwrap();
        let children: Vec<&str> = first
            .transforms
            .iter()
            .map(|t| t.child_frame_id.as_str())
            .collect();
        assert_eq!(
            children,
            ["fhrc_object", "fhrc_grasp_left", "fhrc_grasp_right"]
        );
        assert_eq!(first.transforms[0].header.frame_id, "base");
        assert_eq!(first.transforms[1].header.frame_id, "fhrc_object");
        frames.follow(&Tick::default());
        assert_eq!(frames.step, 0, "no feedback: the same step");
        frames.follow(&Tick {
            feedback: Some(ExecutePlanFeedback {
                step: 1,
                ..Default::default()
            }),
            ..Default::default()
        });
        let second = frames.message(Time::default()).unwrap();
        assert_eq!(second.transforms.len(), 2, "the left gripper is free");
        assert_eq!(second.transforms[0].transform.translation.x, 0.8);
    }

    #[test]
    fn a_step_the_plan_lacks_has_no_frames() {
        let mut frames = PlanFrames::new(&plan());
        frames.step = 5;
        assert!(frames.message(Time::default()).is_none());
    }
}
