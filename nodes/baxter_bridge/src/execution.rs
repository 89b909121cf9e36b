//! One plan's execution as a state machine stepped once per command period (thesis 4.3): get
//! the robot ready (enabled, grippers calibrated and configured), then for each stage follow the
//! motion, actuate a gripper, settle, or wait for the person; every period the safety checks
//! (fresh joint states, robot enabled, tracking error) run first and any failure holds the robot.
use std::time::Instant;

use fhrc_msgs::action::{ExecutePlanFeedback, ExecutePlanResult as Outcome};
use fhrc_msgs::baxter_core_msgs::{EndEffectorCommand, EndEffectorState};

use crate::limits::{ARM_JOINTS, ArmJoints, CommandLimiter};
use crate::robot_view::RobotView;
use crate::script::{Action, ArmPositions, Script};
use crate::settings::Settings;

/// The sender name on gripper commands.
pub const SENDER: &str = "fhrc_baxter_bridge";
/// The least time a gripper command is given before its state is trusted, s.
const GRIPPER_SETTLE: f64 = 0.1;

/// What one period asks the node to send.
#[derive(Debug, Default)]
pub struct Tick {
    /// Joint positions to command (`None`: send nothing, the robot holds after its timeout).
    pub command: Option<ArmPositions>,
    /// Gripper commands (side, command).
    pub grippers: Vec<(usize, EndEffectorCommand)>,
    /// Ask the robot to enable itself.
    pub enable: bool,
    /// Show this step's prompt to the person.
    pub prompt: Option<usize>,
    /// Feedback to publish.
    pub feedback: Option<ExecutePlanFeedback>,
    /// The end of the execution.
    pub outcome: Option<Outcome>,
}

/// Where the execution is.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// Waiting for joint states and an enabled robot since `since`.
    WaitRobot { since: Instant, asked_enable: bool },
    /// Getting gripper `side` calibrated and configured.
    PrepareGripper {
        side: usize,
        since: Instant,
        sent: Option<u32>,
    },
    /// Running stage `stage` since `since`; `plan_time` into a move, `sent` a gripper command.
    Stage {
        stage: usize,
        since: Instant,
        plan_time: f64,
        sent: Option<u32>,
        entered: bool,
    },
    /// Finished.
    Done,
}

/// A running plan.
#[derive(Debug)]
pub struct Execution {
    script: Script,
    joints: ArmJoints,
    settings: Settings,
    speed_scale: f64,
    skip_prompts: bool,
    limiter: Option<CommandLimiter>,
    phase: Phase,
    operator_go: bool,
    sequence: u32,
    steps_completed: u32,
    last_feedback: Option<(usize, &'static str, f32)>,
}

impl Execution {
    /// Starts executing `script`; `speed_scale` 0 takes the settings' default.
    pub fn new(
        script: Script,
        joints: ArmJoints,
        settings: Settings,
        speed_scale: f64,
        skip_prompts: bool,
        now: Instant,
    ) -> Result<Self, Outcome> {
        let speed_scale = if speed_scale == 0.0 {
            settings.default_speed_scale
        } else {
            speed_scale
        };
        if !(speed_scale > 0.0 && speed_scale <= 1.0) {
            return Err(failure(
                Outcome::ERROR_BAD_PLAN,
                format!("speed_scale must be in (0, 1], got {speed_scale}"),
                0,
            ));
        }
        Ok(Self {
            script,
            joints,
            settings,
            speed_scale,
            skip_prompts,
            limiter: None,
            phase: Phase::WaitRobot {
                since: now,
                asked_enable: false,
            },
            operator_go: false,
            sequence: 0,
            steps_completed: 0,
            last_feedback: None,
        })
    }

    /// The plan's steps and their operations, for prompts.
    pub fn script(&self) -> &Script {
        &self.script
    }

    /// Whether the person is being waited for.
    pub fn waiting_for_operator(&self) -> bool {
        matches!(self.phase, Phase::Stage { stage, entered: true, .. }
            if matches!(self.script.stages[stage].action, Action::Prompt))
    }

    /// The person pressed Next or Regrasp: honoured only while waiting for them.
    pub fn operator_next(&mut self) -> bool {
        if self.waiting_for_operator() {
            self.operator_go = true;
        }
        self.operator_go
    }

    /// Ends the execution at once (stop topic, ABORT, cancel): the robot holds.
    pub fn stop(&mut self, code: u16, message: String) -> Outcome {
        self.phase = Phase::Done;
        failure(code, message, self.steps_completed)
    }

    /// One command period.
    pub fn tick(&mut self, view: &RobotView, now: Instant) -> Tick {
        let mut tick = Tick::default();
        let result = match self.phase {
            Phase::Done => return tick,
            Phase::WaitRobot {
                since,
                asked_enable,
            } => self.wait_robot(view, now, since, asked_enable, &mut tick),
            Phase::PrepareGripper { side, since, sent } => self
                .safety(view, now)
                .and_then(|()| self.prepare_gripper(view, now, side, since, sent, &mut tick)),
            Phase::Stage { .. } => self
                .safety(view, now)
                .and_then(|()| self.run_stage(view, now, &mut tick)),
        };
        if let Err(outcome) = result {
            self.phase = Phase::Done;
            tick.command = None;
            tick.outcome = Some(outcome);
        }
        tick
    }

    fn fail(&self, code: u16, message: String) -> Result<(), Outcome> {
        Err(failure(code, message, self.steps_completed))
    }

    fn wait_robot(
        &mut self,
        view: &RobotView,
        now: Instant,
        since: Instant,
        asked_enable: bool,
        tick: &mut Tick,
    ) -> Result<(), Outcome> {
        let waited = now.saturating_duration_since(since).as_secs_f64();
        let ready_joints = view.positions().is_some();
        let enabled = self.settings.dry_run || view.enabled();
        if ready_joints && enabled {
            let start = *view.positions().expect("ready");
            self.limiter = Some(CommandLimiter::new(
                &self.joints,
                &start,
                self.settings.position_margin,
                self.settings.velocity_fraction,
                self.settings.period(),
            ));
            self.phase = self.first_gripper_phase(0, now);
            return Ok(());
        }
        if ready_joints && view.assembly.is_some() && self.settings.enable_robot && !asked_enable {
            tick.enable = true;
            self.phase = Phase::WaitRobot {
                since,
                asked_enable: true,
            };
        }
        if waited < self.settings.robot_timeout {
            return Ok(());
        }
        if !ready_joints {
            return self.fail(
                Outcome::ERROR_STALE_STATE,
                format!(
                    "no complete /robot/joint_states within {} s: is the robot (or sim_baxter) running?",
                    self.settings.robot_timeout
                ),
            );
        }
        let why = match &view.assembly {
            None => "no /robot/state received".to_string(),
            Some(a) if a.stopped => "the robot is e-stopped: release the e-stop and reset".into(),
            Some(a) if a.error => "the robot reports an error".into(),
            Some(_) => {
                "publish std_msgs/Bool true on /robot/set_super_enable, or set enable_robot: true"
                    .into()
            }
        };
        self.fail(
            Outcome::ERROR_ROBOT_NOT_ENABLED,
            format!("the robot is not enabled: {why}"),
        )
    }

    /// The first gripper from `side` on that the plan uses, or the first stage.
    fn first_gripper_phase(&self, side: usize, now: Instant) -> Phase {
        match (side..2).find(|s| self.script.grippers_used[*s] && !self.settings.dry_run) {
            Some(side) => Phase::PrepareGripper {
                side,
                since: now,
                sent: None,
            },
            None => Phase::Stage {
                stage: 0,
                since: now,
                plan_time: 0.0,
                sent: None,
                entered: false,
            },
        }
    }

    /// Calibrates the gripper when it is not, then configures its forces.
    fn prepare_gripper(
        &mut self,
        view: &RobotView,
        now: Instant,
        side: usize,
        since: Instant,
        sent: Option<u32>,
        tick: &mut Tick,
    ) -> Result<(), Outcome> {
        tick.command = Some(self.hold());
        let Some(state) = &view.grippers[side] else {
            return self.gripper_timeout(now, since, side, "no gripper state received");
        };
        if state.error == EndEffectorState::STATE_TRUE {
            return self.fail(
                Outcome::ERROR_GRIPPER,
                format!("the {} gripper reports an error", side_name(side)),
            );
        }
        if state.calibrated == EndEffectorState::STATE_TRUE {
            let configure = serde_json::json!({
                "moving_force": self.settings.gripper_moving_force,
                "holding_force": self.settings.gripper_holding_force,
            });
            let command =
                self.gripper_command(state.id, EndEffectorCommand::CMD_CONFIGURE, configure);
            tick.grippers.push((side, command));
            self.phase = self.first_gripper_phase(side + 1, now);
            return Ok(());
        }
        if sent.is_none() {
            let command = self.gripper_command(
                state.id,
                EndEffectorCommand::CMD_CALIBRATE,
                serde_json::json!({}),
            );
            let sequence = command.sequence;
            tick.grippers.push((side, command));
            self.phase = Phase::PrepareGripper {
                side,
                since,
                sent: Some(sequence),
            };
        }
        self.gripper_timeout(now, since, side, "it did not calibrate")
    }

    fn gripper_timeout(
        &self,
        now: Instant,
        since: Instant,
        side: usize,
        why: &str,
    ) -> Result<(), Outcome> {
        if now.saturating_duration_since(since).as_secs_f64() > self.settings.gripper_timeout {
            return self.fail(
                Outcome::ERROR_GRIPPER,
                format!(
                    "the {} gripper: {why} within {} s",
                    side_name(side),
                    self.settings.gripper_timeout
                ),
            );
        }
        Ok(())
    }

    fn gripper_command(
        &mut self,
        id: u32,
        command: &str,
        args: serde_json::Value,
    ) -> EndEffectorCommand {
        self.sequence = self.sequence % 0x7FFF_FFFF + 1;
        EndEffectorCommand {
            id,
            command: command.to_string(),
            args: if args.as_object().is_some_and(|o| o.is_empty()) {
                String::new()
            } else {
                args.to_string()
            },
            sender: SENDER.to_string(),
            sequence: self.sequence,
        }
    }

    /// The per-period checks: fresh joint states, an enabled robot, commands tracked.
    fn safety(&self, view: &RobotView, now: Instant) -> Result<(), Outcome> {
        let age = view.joints_age(now).unwrap_or(f64::INFINITY);
        if age > self.settings.state_timeout {
            return self.fail(
                Outcome::ERROR_STALE_STATE,
                format!(
                    "no /robot/joint_states for {age:.2} s (limit {} s): holding",
                    self.settings.state_timeout
                ),
            );
        }
        if !self.settings.dry_run && !view.enabled() {
            return self.fail(
                Outcome::ERROR_ROBOT_NOT_ENABLED,
                "the robot was disabled or e-stopped during the execution".into(),
            );
        }
        let (Some(limiter), Some(measured)) = (&self.limiter, view.positions()) else {
            return Ok(());
        };
        let (joint, error) = worst_joint(limiter.last(), measured);
        if error > self.settings.max_tracking_error {
            return self.fail(
                Outcome::ERROR_TRACKING,
                format!(
                    "tracking error: {} is {error:.3} rad from its command (limit {} rad): holding and aborting",
                    ARM_JOINTS[joint], self.settings.max_tracking_error
                ),
            );
        }
        Ok(())
    }

    fn hold(&mut self) -> ArmPositions {
        let limiter = self
            .limiter
            .as_mut()
            .expect("the limiter starts with the robot");
        let last = limiter.last().to_vec();
        to_positions(limiter.limit(&last))
    }

    fn command_towards(&mut self, target: &ArmPositions) -> ArmPositions {
        let limiter = self
            .limiter
            .as_mut()
            .expect("the limiter starts with the robot");
        to_positions(limiter.limit(target))
    }

    fn run_stage(
        &mut self,
        view: &RobotView,
        now: Instant,
        tick: &mut Tick,
    ) -> Result<(), Outcome> {
        let Phase::Stage {
            stage,
            since,
            plan_time,
            sent,
            entered,
        } = self.phase
        else {
            return Ok(());
        };
        if stage >= self.script.stages.len() {
            tick.command = Some(self.hold());
            self.phase = Phase::Done;
            tick.feedback = Some(self.feedback(self.script.stages.len().saturating_sub(1), "done"));
            tick.outcome = Some(Outcome {
                error_code: Outcome::ERROR_NONE,
                message: format!("executed {} steps", self.script.total_steps()),
                steps_completed: self.steps_completed,
            });
            return Ok(());
        }
        let measured = *view.positions().expect("checked by safety");
        let elapsed = now.saturating_duration_since(since).as_secs_f64();
        let action = self.script.stages[stage].action.clone();
        let finished = match action {
            Action::CheckStart(target) => {
                tick.command = Some(self.hold());
                self.check_start(&measured, &target, "the plan's first configuration")?;
                true
            }
            Action::Move { path, from, to } => {
                if !entered && self.limiter_is_fresh() {
                    self.check_start(
                        &measured,
                        &path.sample(from),
                        "the start of the plan's first motion",
                    )?;
                }
                let plan_time = plan_time + self.settings.period() * self.speed_scale;
                let target = path.sample((from + plan_time).min(to));
                tick.command = Some(self.command_towards(&target));
                self.set_stage_state(plan_time, sent);
                self.emit_feedback(tick, stage, "moving");
                from + plan_time >= to
            }
            Action::Settle(target) => {
                tick.command = Some(self.command_towards(&target));
                self.emit_feedback(tick, stage, "moving");
                self.settled(&measured, &target, elapsed, stage)?
            }
            Action::Gripper { side, position } => {
                tick.command = Some(self.hold());
                self.emit_feedback(tick, stage, "gripper");
                self.run_gripper(view, side, position, sent, elapsed, tick)?
            }
            Action::Prompt => {
                tick.command = Some(self.hold());
                if !entered {
                    tick.prompt = Some(self.script.stages[stage].step);
                    self.operator_go = false;
                }
                self.emit_feedback(tick, stage, "waiting_for_operator");
                self.set_entered();
                let go = self.skip_prompts || self.operator_go;
                if go {
                    self.steps_completed += 1;
                }
                go
            }
        };
        if finished {
            self.phase = Phase::Stage {
                stage: stage + 1,
                since: now,
                plan_time: 0.0,
                sent: None,
                entered: false,
            };
        } else {
            self.set_entered();
        }
        Ok(())
    }

    fn limiter_is_fresh(&self) -> bool {
        !matches!(self.phase, Phase::Stage { stage, .. } if self.script.stages[..stage]
            .iter()
            .any(|s| matches!(s.action, Action::Move { .. } | Action::Settle(_))))
    }

    fn set_stage_state(&mut self, new_plan_time: f64, new_sent: Option<u32>) {
        if let Phase::Stage {
            plan_time, sent, ..
        } = &mut self.phase
        {
            *plan_time = new_plan_time;
            *sent = new_sent;
        }
    }

    fn set_entered(&mut self) {
        if let Phase::Stage { entered, .. } = &mut self.phase {
            *entered = true;
        }
    }

    fn check_start(
        &self,
        measured: &ArmPositions,
        target: &ArmPositions,
        what: &str,
    ) -> Result<(), Outcome> {
        let (joint, distance) = worst_joint(measured, target);
        if distance > self.settings.start_tolerance {
            return self.fail(
                Outcome::ERROR_BAD_PLAN,
                format!(
                    "the robot is {distance:.3} rad from {what} at {} (tolerance {} rad): plan from the \
                     robot's current joints (PlanTask.start)",
                    ARM_JOINTS[joint], self.settings.start_tolerance
                ),
            );
        }
        Ok(())
    }

    /// Whether the robot is at `target`: commanded there (as close as the position margin
    /// allows) and measured within the settle tolerance.
    fn settled(
        &self,
        measured: &ArmPositions,
        target: &ArmPositions,
        elapsed: f64,
        stage: usize,
    ) -> Result<bool, Outcome> {
        let limiter = self
            .limiter
            .as_ref()
            .expect("the limiter starts with the robot");
        let reachable = limiter.reachable(target);
        let commanded = limiter.distance_to(&reachable) < 1e-9;
        let (joint, distance) = worst_joint(measured, &reachable);
        if commanded && distance <= self.settings.settle_tolerance {
            return Ok(true);
        }
        if elapsed > self.settings.settle_timeout {
            self.fail(
                Outcome::ERROR_TRACKING,
                format!(
                    "the robot did not reach step {}'s configuration within {} s: {} is {distance:.3} rad away",
                    self.script.stages[stage].step + 1,
                    self.settings.settle_timeout,
                    ARM_JOINTS[joint]
                ),
            )?;
        }
        Ok(false)
    }

    fn run_gripper(
        &mut self,
        view: &RobotView,
        side: usize,
        position: f64,
        sent: Option<u32>,
        elapsed: f64,
        tick: &mut Tick,
    ) -> Result<bool, Outcome> {
        let Some(state) = view.grippers[side].clone() else {
            if self.settings.dry_run {
                return Ok(true);
            }
            return self
                .fail(
                    Outcome::ERROR_GRIPPER,
                    format!("no state from the {} gripper", side_name(side)),
                )
                .map(|()| false);
        };
        let Some(sequence) = sent else {
            let command = self.gripper_command(
                state.id,
                EndEffectorCommand::CMD_GO,
                serde_json::json!({ "position": position }),
            );
            let sequence = command.sequence;
            tick.grippers.push((side, command));
            self.set_stage_state(0.0, Some(sequence));
            return Ok(self.settings.dry_run);
        };
        if state.error == EndEffectorState::STATE_TRUE {
            return self
                .fail(
                    Outcome::ERROR_GRIPPER,
                    format!("the {} gripper reports an error", side_name(side)),
                )
                .map(|()| false);
        }
        let acknowledged = state.command_sequence == sequence && elapsed >= GRIPPER_SETTLE;
        let arrived = (f64::from(state.position) - position).abs()
            <= self.settings.gripper_tolerance
            || state.gripping == EndEffectorState::STATE_TRUE;
        if acknowledged && state.moving != EndEffectorState::STATE_TRUE && arrived {
            return Ok(true);
        }
        if elapsed > self.settings.gripper_timeout {
            return self
                .fail(
                    Outcome::ERROR_GRIPPER,
                    format!(
                        "the {} gripper did not reach {position:.0} % within {} s (at {:.0} %)",
                        side_name(side),
                        self.settings.gripper_timeout,
                        state.position
                    ),
                )
                .map(|()| false);
        }
        Ok(false)
    }

    /// Feedback when the stage or phase changes, or progress moved on by 5 %.
    fn emit_feedback(&mut self, tick: &mut Tick, stage: usize, phase: &'static str) {
        let feedback = self.feedback(stage, phase);
        let due = match self.last_feedback {
            Some((s, p, progress)) => {
                s != stage || p != phase || feedback.progress >= progress + 0.05
            }
            None => true,
        };
        if due {
            self.last_feedback = Some((stage, phase, feedback.progress));
            tick.feedback = Some(feedback);
        }
    }

    fn feedback(&self, stage: usize, phase: &str) -> ExecutePlanFeedback {
        let step = self.script.stages.get(stage).map_or(0, |s| s.step);
        let total = self.script.motion_time.max(1e-9);
        let within = match self.phase {
            Phase::Stage {
                stage: current,
                plan_time,
                ..
            } if current == stage => plan_time,
            _ => 0.0,
        };
        ExecutePlanFeedback {
            step: step as u32,
            total_steps: self.script.total_steps() as u32,
            operation_indices: self.script.step_operations[step].clone(),
            phase: phase.to_string(),
            progress: ((self.script.motion_time_before(stage) + within) / total).clamp(0.0, 1.0)
                as f32,
        }
    }
}

fn failure(code: u16, message: String, steps_completed: u32) -> Outcome {
    Outcome {
        error_code: code,
        message,
        steps_completed,
    }
}

fn worst_joint(a: &[f64], b: &[f64]) -> (usize, f64) {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .enumerate()
        .fold(
            (0, 0.0),
            |best, (j, d)| if d > best.1 { (j, d) } else { best },
        )
}

fn to_positions(values: &[f64]) -> ArmPositions {
    let mut out = [0.0; 14];
    out.copy_from_slice(&values[..14]);
    out
}

/// "left" or "right".
pub fn side_name(side: usize) -> &'static str {
    if side == 0 { "left" } else { "right" }
}

#[cfg(test)]
#[path = "execution_tests.rs"]
mod tests;
