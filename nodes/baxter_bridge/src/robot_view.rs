//! What the bridge knows of the robot: the newest arm joint positions and when they arrived,
//! the enable state, and each gripper's state.
use std::time::Instant;

use fhrc_msgs::baxter_core_msgs::{AssemblyState, EndEffectorState};
use fhrc_msgs::sensor_msgs::JointState;

use crate::limits::ArmJoints;
use crate::script::ArmPositions;

/// The robot's state as last received.
#[derive(Debug, Clone)]
pub struct RobotView {
    positions: ArmPositions,
    joints_at: Option<Instant>,
    /// `/robot/state`, once received.
    pub assembly: Option<AssemblyState>,
    /// `/robot/end_effector/<side>_gripper/state` (left, right), once received.
    pub grippers: [Option<EndEffectorState>; 2],
}

impl Default for RobotView {
    fn default() -> Self {
        Self {
            positions: [f64::NAN; 14],
            joints_at: None,
            assembly: None,
            grippers: [None, None],
        }
    }
}

impl RobotView {
    /// Takes the arm joints of a `/robot/joint_states` message (other joints are ignored; a
    /// message with a non-finite arm position or mismatched lengths is refused).
    pub fn on_joint_state(&mut self, state: &JointState, now: Instant) -> Result<(), String> {
        if state.name.len() != state.position.len() {
            return Err(format!(
                "joint state has {} names but {} positions",
                state.name.len(),
                state.position.len()
            ));
        }
        let mut updated = self.positions;
        let mut any = false;
        for (name, q) in state.name.iter().zip(&state.position) {
            if let Some(j) = ArmJoints::index_of(name) {
                if !q.is_finite() {
                    return Err(format!("joint state: {name} is {q}"));
                }
                updated[j] = *q;
                any = true;
            }
        }
        if any {
            self.positions = updated;
            if self.positions.iter().all(|q| q.is_finite()) {
                self.joints_at = Some(now);
            }
        }
        Ok(())
    }

    /// Sets the arm positions directly (the dry run's own feedback).
    pub fn set_positions(&mut self, positions: &ArmPositions, now: Instant) {
        self.positions = *positions;
        self.joints_at = Some(now);
    }

    /// The arm positions, once every arm joint has been received.
    pub fn positions(&self) -> Option<&ArmPositions> {
        self.joints_at.map(|_| &self.positions)
    }

    /// How old the arm positions are, s (`None` before the first complete state).
    pub fn joints_age(&self, now: Instant) -> Option<f64> {
        self.joints_at
            .map(|at| now.saturating_duration_since(at).as_secs_f64())
    }

    /// Whether the robot reports itself enabled and not stopped.
    pub fn enabled(&self) -> bool {
        self.assembly
            .as_ref()
            .is_some_and(|a| a.enabled && !a.stopped && !a.error)
    }
}
