//! A simulated Rethink electric gripper speaking the robot's protocol: commands carry the id
//! from the state topic; `calibrate` is needed before `go {"position": p}` (0 closed .. 100
//! open); `configure` sets velocity, forces and dead zone (percent); `stop`, `reset`,
//! `clear_calibration`; the state echoes the last command's sender and sequence.
use fhrc_msgs::baxter_core_msgs::{EndEffectorCommand, EndEffectorState};
use fhrc_msgs::builtin_interfaces::Time;
use serde::Deserialize;

/// Full stroke speed at velocity 100 %, percent of the stroke per second.
const FULL_SPEED_PERCENT_PER_S: f64 = 200.0;

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
struct GoArgs {
    position: f64,
}

#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct ConfigureArgs {
    velocity: Option<f64>,
    moving_force: Option<f64>,
    holding_force: Option<f64>,
    dead_zone: Option<f64>,
}

/// One gripper's state.
#[derive(Debug, Clone)]
pub struct SimGripper {
    id: u32,
    calibrated: bool,
    error: bool,
    position: f64,
    target: f64,
    velocity: f64,
    moving_force: f64,
    holding_force: f64,
    dead_zone: f64,
    last_command: String,
    last_sender: String,
    last_sequence: u32,
}

impl SimGripper {
    /// An uncalibrated, open gripper with hardware id `id` and Rethink's default configuration.
    pub fn new(id: u32) -> Self {
        Self {
            id,
            calibrated: false,
            error: false,
            position: 100.0,
            target: 100.0,
            velocity: 50.0,
            moving_force: 40.0,
            holding_force: 30.0,
            dead_zone: 5.0,
            last_command: String::new(),
            last_sender: String::new(),
            last_sequence: 0,
        }
    }

    /// The opening, percent (0 closed .. 100 open).
    pub fn position(&self) -> f64 {
        self.position
    }

    /// Handles one command; commands for another id are ignored (`Ok(false)`), as on the robot.
    pub fn handle(&mut self, cmd: &EndEffectorCommand) -> Result<bool, String> {
        if cmd.id != self.id {
            return Ok(false);
        }
        self.last_command = cmd.command.clone();
        self.last_sender = cmd.sender.clone();
        self.last_sequence = cmd.sequence;
        match cmd.command.as_str() {
            EndEffectorCommand::CMD_CALIBRATE => self.calibrate(),
            EndEffectorCommand::CMD_CLEAR_CALIBRATION => self.calibrated = false,
            EndEffectorCommand::CMD_RESET => self.error = false,
            EndEffectorCommand::CMD_STOP => self.target = self.position,
            EndEffectorCommand::CMD_GO => self.go(&cmd.args)?,
            EndEffectorCommand::CMD_CONFIGURE => self.configure(&cmd.args)?,
            EndEffectorCommand::CMD_NO_OP => {}
            other => {
                return Err(format!(
                    "gripper command {other:?} is not supported by the simulated electric gripper"
                ));
            }
        }
        Ok(true)
    }

    fn calibrate(&mut self) {
        self.calibrated = true;
        self.error = false;
        self.position = 100.0;
        self.target = 100.0;
    }

    fn go(&mut self, args: &str) -> Result<(), String> {
        if !self.calibrated {
            self.error = true;
            return Err("go before calibrate: the gripper must be calibrated first".into());
        }
        let args: GoArgs =
            serde_json::from_str(args).map_err(|e| format!("go args {args:?}: {e}"))?;
        if !args.position.is_finite() {
            return Err(format!("go position {} is not finite", args.position));
        }
        self.target = args.position.clamp(0.0, 100.0);
        Ok(())
    }

    fn configure(&mut self, args: &str) -> Result<(), String> {
        let args: ConfigureArgs =
            serde_json::from_str(args).map_err(|e| format!("configure args {args:?}: {e}"))?;
        let percent = |v: Option<f64>, current: f64| {
            v.filter(|x| x.is_finite())
                .map_or(current, |x| x.clamp(0.0, 100.0))
        };
        self.velocity = percent(args.velocity, self.velocity);
        self.moving_force = percent(args.moving_force, self.moving_force);
        self.holding_force = percent(args.holding_force, self.holding_force);
        self.dead_zone = percent(args.dead_zone, self.dead_zone);
        Ok(())
    }

    /// Moves towards the target for `dt` seconds.
    pub fn step(&mut self, dt: f64) {
        let max_step = FULL_SPEED_PERCENT_PER_S * self.velocity / 100.0 * dt;
        self.position += (self.target - self.position).clamp(-max_step, max_step);
    }

    fn moving(&self) -> bool {
        (self.target - self.position).abs() > 1e-6
    }

    /// The state message.
    pub fn state(&self, stamp: Time) -> EndEffectorState {
        let flag = |b: bool| {
            if b {
                EndEffectorState::STATE_TRUE
            } else {
                EndEffectorState::STATE_FALSE
            }
        };
        EndEffectorState {
            timestamp: stamp,
            id: self.id,
            enabled: EndEffectorState::STATE_TRUE,
            calibrated: flag(self.calibrated),
            ready: flag(self.calibrated && !self.moving() && !self.error),
            moving: flag(self.moving()),
            gripping: EndEffectorState::STATE_FALSE,
            missed: EndEffectorState::STATE_FALSE,
            error: flag(self.error),
            reverse: EndEffectorState::STATE_FALSE,
            position: self.position as f32,
            force: if self.moving() {
                self.moving_force as f32
            } else {
                0.0
            },
            state: format!(
                "{{\"holding_force\": {}, \"dead_zone\": {}}}",
                self.holding_force, self.dead_zone
            ),
            command: self.last_command.clone(),
            command_sender: self.last_sender.clone(),
            command_sequence: self.last_sequence,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn command(id: u32, name: &str, args: &str, sequence: u32) -> EndEffectorCommand {
        EndEffectorCommand {
            id,
            command: name.into(),
            args: args.into(),
            sender: "test".into(),
            sequence,
        }
    }

    #[test]
    fn go_before_calibrate_is_refused() {
        let mut gripper = SimGripper::new(7);
        assert!(
            gripper
                .handle(&command(7, "go", r#"{"position": 0}"#, 1))
                .is_err()
        );
    }

    #[test]
    fn calibrated_gripper_closes_at_its_configured_speed() {
        let mut gripper = SimGripper::new(7);
        gripper.handle(&command(7, "calibrate", "", 1)).unwrap();
        gripper
            .handle(&command(7, "configure", r#"{"velocity": 100.0}"#, 2))
            .unwrap();
        gripper
            .handle(&command(7, "go", r#"{"position": 0.0}"#, 3))
            .unwrap();
        gripper.step(0.25);
        assert!((gripper.position() - 50.0).abs() < 1e-9);
        gripper.step(1.0);
        assert_eq!(gripper.position(), 0.0);
        let state = gripper.state(Time::default());
        assert_eq!(
            (
                state.command_sender.as_str(),
                state.command_sequence,
                state.ready
            ),
            ("test", 3, 1)
        );
    }

    #[test]
    fn command_for_another_id_is_ignored() {
        let mut gripper = SimGripper::new(7);
        assert_eq!(gripper.handle(&command(8, "calibrate", "", 1)), Ok(false));
        assert_eq!(
            gripper.state(Time::default()).calibrated,
            EndEffectorState::STATE_FALSE
        );
    }

    #[test]
    fn malformed_go_arguments_are_an_error() {
        let mut gripper = SimGripper::new(7);
        gripper.handle(&command(7, "calibrate", "", 1)).unwrap();
        assert!(
            gripper
                .handle(&command(7, "go", "{\"posit\": 3}", 2))
                .is_err()
        );
        assert!(gripper.handle(&command(7, "go", "not json", 3)).is_err());
    }
}
