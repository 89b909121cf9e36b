//! The simulated arms: every movable joint follows its commanded position within the URDF
//! position and velocity limits (optionally through a first-order lag), and holds still when no
//! fresh command arrived within the robot's command timeout, as the real Baxter does.
use std::collections::HashMap;

use fhrc_core::robot::{JointLimits, RobotModel};
use fhrc_msgs::baxter_core_msgs::JointCommand;

/// Why a joint command was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CommandError {
    /// `names` and `command` differ in length.
    #[error("joint command has {names} names but {values} values")]
    LengthMismatch { names: usize, values: usize },
    /// A joint of the command is not one of this limb's joints.
    #[error("joint {name:?} is not a joint of the {side} limb")]
    UnknownJoint { name: String, side: String },
    /// A value is NaN or infinite.
    #[error("joint {name:?}: command {value} is not finite")]
    NonFinite { name: String, value: f64 },
    /// The mode is not one the simulation follows.
    #[error(
        "joint command mode {mode} is not POSITION_MODE (1), VELOCITY_MODE (2) or RAW_POSITION_MODE (4)"
    )]
    UnsupportedMode { mode: i32 },
}

/// What a limb was last told to do.
#[derive(Debug, Clone)]
struct LimbCommand {
    mode: i32,
    values: Vec<(usize, f64)>,
    received_at: f64,
}

/// Injected faults.
#[derive(Debug, Clone, Default)]
pub struct Faults {
    /// Joints (model indices) that no longer move.
    pub frozen: Vec<usize>,
    /// Reported-position offsets per joint (model index).
    pub offsets: HashMap<usize, f64>,
    /// Whether joint and endpoint states are withheld.
    pub drop_feedback: bool,
}

/// The simulated joint state of the whole robot.
#[derive(Debug)]
pub struct SimArms {
    names: Vec<String>,
    limits: Vec<JointLimits>,
    positions: Vec<f64>,
    velocities: Vec<f64>,
    limb_joints: HashMap<String, Vec<usize>>,
    commands: HashMap<String, LimbCommand>,
    command_timeout: f64,
    time_constant: f64,
    /// Injected faults.
    pub faults: Faults,
}

impl SimArms {
    /// A robot at `initial` (one value per movable joint of `model`) whose limbs are the joints
    /// named `<side>_*` of the arm chains `left` and `right`.
    pub fn new(
        model: &RobotModel,
        initial: &[f64],
        command_timeout: f64,
        time_constant: f64,
    ) -> Self {
        let names: Vec<String> = model.movable_joint_names().map(str::to_string).collect();
        let limits: Vec<JointLimits> = model.limits().copied().collect();
        let positions = initial
            .iter()
            .zip(&limits)
            .map(|(q, l)| l.clamp(*q))
            .collect();
        let limb_joints = ["left", "right"]
            .into_iter()
            .map(|side| (side.to_string(), arm_joints(&names, side)))
            .collect();
        Self {
            velocities: vec![0.0; names.len()],
            names,
            limits,
            positions,
            limb_joints,
            commands: HashMap::new(),
            command_timeout,
            time_constant,
            faults: Faults::default(),
        }
    }

    /// Joint names, in the order of [`SimArms::positions`].
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Positions as the sensors report them (with injected tracking offsets).
    pub fn reported_positions(&self) -> Vec<f64> {
        let offset = |i: usize| self.faults.offsets.get(&i).copied().unwrap_or(0.0);
        self.positions
            .iter()
            .enumerate()
            .map(|(i, q)| q + offset(i))
            .collect()
    }

    /// Joint velocities.
    pub fn velocities(&self) -> &[f64] {
        &self.velocities
    }

    /// The model index of joint `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// Sets finger joint positions directly (the grippers drive them).
    pub fn set_position(&mut self, index: usize, value: f64) {
        self.positions[index] = self.limits[index].clamp(value);
    }

    /// Takes a JointCommand for limb `side` received at time `now` (s).
    pub fn command(
        &mut self,
        side: &str,
        cmd: &JointCommand,
        now: f64,
    ) -> Result<(), CommandError> {
        if !matches!(
            cmd.mode,
            JointCommand::POSITION_MODE
                | JointCommand::VELOCITY_MODE
                | JointCommand::RAW_POSITION_MODE
        ) {
            return Err(CommandError::UnsupportedMode { mode: cmd.mode });
        }
        if cmd.names.len() != cmd.command.len() {
            return Err(CommandError::LengthMismatch {
                names: cmd.names.len(),
                values: cmd.command.len(),
            });
        }
        let values = self.resolve(side, cmd)?;
        self.commands.insert(
            side.to_string(),
            LimbCommand {
                mode: cmd.mode,
                values,
                received_at: now,
            },
        );
        Ok(())
    }

    fn resolve(&self, side: &str, cmd: &JointCommand) -> Result<Vec<(usize, f64)>, CommandError> {
        let limb = self
            .limb_joints
            .get(side)
            .map(Vec::as_slice)
            .unwrap_or_default();
        cmd.names
            .iter()
            .zip(&cmd.command)
            .map(|(name, &value)| {
                let index = self.index_of(name).filter(|i| limb.contains(i));
                let index = index.ok_or_else(|| CommandError::UnknownJoint {
                    name: name.clone(),
                    side: side.into(),
                })?;
                if value.is_finite() {
                    Ok((index, value))
                } else {
                    Err(CommandError::NonFinite {
                        name: name.clone(),
                        value,
                    })
                }
            })
            .collect()
    }

    /// Advances the simulation by `dt` seconds at time `now`; a disabled robot holds still.
    pub fn step(&mut self, now: f64, dt: f64, enabled: bool) {
        self.velocities.iter_mut().for_each(|v| *v = 0.0);
        if !enabled || dt <= 0.0 {
            return;
        }
        let active: Vec<LimbCommand> = self
            .commands
            .values()
            .filter(|c| now - c.received_at <= self.command_timeout)
            .cloned()
            .collect();
        for command in active {
            for &(index, value) in &command.values {
                self.move_joint(index, command.mode, value, dt);
            }
        }
    }

    fn move_joint(&mut self, index: usize, mode: i32, value: f64, dt: f64) {
        if self.faults.frozen.contains(&index) {
            return;
        }
        let limits = self.limits[index];
        let wanted_velocity = match mode {
            JointCommand::VELOCITY_MODE => value,
            _ => (limits.clamp(value) - self.positions[index]) / dt.max(self.time_constant),
        };
        let velocity = wanted_velocity.clamp(-limits.velocity, limits.velocity);
        let next = limits.clamp(self.positions[index] + velocity * dt);
        self.velocities[index] = (next - self.positions[index]) / dt;
        self.positions[index] = next;
    }
}

fn arm_joints(names: &[String], side: &str) -> Vec<usize> {
    let arm = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"].map(|j| format!("{side}_{j}"));
    names
        .iter()
        .enumerate()
        .filter(|(_, n)| arm.contains(n))
        .map(|(i, _)| i)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn arms() -> SimArms {
        let model = RobotModel::from_urdf_file(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../urdf/baxter.urdf"
        ))
        .unwrap();
        let zero = model.zero_configuration();
        SimArms::new(&model, &zero, 0.2, 0.0)
    }

    fn left_s0(target: f64) -> JointCommand {
        JointCommand {
            mode: JointCommand::POSITION_MODE,
            command: vec![target],
            names: vec!["left_s0".into()],
        }
    }

    fn run(arms: &mut SimArms, from: f64, to: f64, enabled: bool) {
        let mut t = from;
        while t < to - 1e-12 {
            t += 0.01;
            arms.step(t, 0.01, enabled);
        }
    }

    #[test]
    fn joint_moves_at_most_at_its_velocity_limit() {
        let mut arms = arms();
        let s0 = arms.index_of("left_s0").unwrap();
        arms.command("left", &left_s0(1.0), 0.0).unwrap();
        run(&mut arms, 0.0, 0.1, true);
        assert!(
            (arms.reported_positions()[s0] - 0.15).abs() < 1e-9,
            "1.5 rad/s for 0.1 s"
        );
        assert!(arms.velocities()[s0] <= 1.5 + 1e-12);
    }

    #[test]
    fn limb_holds_after_the_command_timeout() {
        let mut arms = arms();
        let s0 = arms.index_of("left_s0").unwrap();
        arms.command("left", &left_s0(1.5), 0.0).unwrap();
        run(&mut arms, 0.0, 0.5, true);
        let held = arms.reported_positions()[s0];
        assert!(
            (held - 0.3).abs() < 0.02,
            "moved only until the 0.2 s timeout: {held}"
        );
        run(&mut arms, 0.5, 1.0, true);
        assert_eq!(arms.reported_positions()[s0], held);
    }

    #[test]
    fn disabled_robot_does_not_move() {
        let mut arms = arms();
        arms.command("left", &left_s0(1.0), 0.0).unwrap();
        run(&mut arms, 0.0, 0.1, false);
        assert!(arms.reported_positions().iter().all(|q| q.abs() < 1e-12));
    }

    #[test]
    fn target_beyond_the_limit_stops_at_the_limit() {
        let mut arms = arms();
        let s0 = arms.index_of("left_s0").unwrap();
        for k in 0..300 {
            arms.command("left", &left_s0(10.0), f64::from(k) * 0.01)
                .unwrap();
            arms.step(f64::from(k) * 0.01 + 0.01, 0.01, true);
        }
        assert!((arms.reported_positions()[s0] - 1.70167993878).abs() < 1e-9);
    }

    #[test]
    fn bad_commands_are_refused_naming_the_joint() {
        let mut arms = arms();
        let mut cmd = left_s0(f64::NAN);
        assert!(matches!(
            arms.command("left", &cmd, 0.0),
            Err(CommandError::NonFinite { .. })
        ));
        cmd = JointCommand {
            mode: JointCommand::POSITION_MODE,
            command: vec![0.1],
            names: vec!["right_s0".into()],
        };
        assert_eq!(
            arms.command("left", &cmd, 0.0),
            Err(CommandError::UnknownJoint {
                name: "right_s0".into(),
                side: "left".into()
            })
        );
        cmd.names.push("left_s1".into());
        assert!(matches!(
            arms.command("left", &cmd, 0.0),
            Err(CommandError::LengthMismatch { .. })
        ));
        cmd = JointCommand {
            mode: JointCommand::TORQUE_MODE,
            ..left_s0(0.1)
        };
        assert!(matches!(
            arms.command("left", &cmd, 0.0),
            Err(CommandError::UnsupportedMode { mode: 3 })
        ));
    }

    #[test]
    fn frozen_joint_stays_and_offset_shows_only_in_the_report() {
        let mut arms = arms();
        let s0 = arms.index_of("left_s0").unwrap();
        arms.faults.frozen.push(s0);
        arms.faults.offsets.insert(s0, 0.2);
        arms.command("left", &left_s0(1.0), 0.0).unwrap();
        run(&mut arms, 0.0, 0.1, true);
        assert!((arms.reported_positions()[s0] - 0.2).abs() < 1e-12);
    }
}
