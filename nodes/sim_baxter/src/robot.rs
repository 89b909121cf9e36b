//! The whole simulated robot: arms, grippers, the enable switch, and the messages it publishes.
use fhrc_core::robot::RobotModel;
use fhrc_msgs::baxter_core_msgs::{
    AssemblyState, EndEffectorCommand, EndEffectorState, EndpointState, JointCommand,
};
use fhrc_msgs::builtin_interfaces::Time;
use fhrc_msgs::geometry_msgs::{Twist, Vector3};
use fhrc_msgs::msg::SimFault;
use fhrc_msgs::sensor_msgs::JointState;
use fhrc_msgs::std_msgs::Header;
use fhrc_ros::convert::pose_to_msg;
use nalgebra::Isometry3;

use crate::arms::{CommandError, SimArms};
use crate::gripper::SimGripper;
use crate::settings::Settings;

/// The sides, in the order of the per-side arrays.
pub const SIDES: [&str; 2] = ["left", "right"];

/// Finger stroke of the electric gripper per finger, m (URDF prismatic limit).
const FINGER_STROKE: f64 = 0.020833;

/// The simulated Baxter.
#[derive(Debug)]
pub struct SimRobot {
    model: RobotModel,
    /// Joint state.
    pub arms: SimArms,
    grippers: [SimGripper; 2],
    enabled: bool,
    previous_endpoints: [Option<(f64, Isometry3<f64>)>; 2],
}

impl SimRobot {
    /// A robot from `model` in the settings' initial pose.
    pub fn new(model: RobotModel, settings: &Settings) -> Self {
        let mut initial = model.zero_configuration();
        for (name, q) in model.movable_joint_names().zip(initial.iter_mut()) {
            if let Some(value) = initial_value(name, &settings.initial_arm) {
                *q = value;
            }
        }
        let arms = SimArms::new(
            &model,
            &initial,
            settings.command_timeout,
            settings.time_constant,
        );
        let grippers = settings.gripper_ids.map(SimGripper::new);
        Self {
            model,
            arms,
            grippers,
            enabled: settings.start_enabled,
            previous_endpoints: [None, None],
        }
    }

    /// Whether the robot is enabled.
    pub fn enabled(&self) -> bool {
        self.enabled
    }

    /// `/robot/set_super_enable`.
    pub fn set_enabled(&mut self, enabled: bool) {
        self.enabled = enabled;
    }

    /// A joint command for limb `side` (index into [`SIDES`]).
    pub fn joint_command(
        &mut self,
        side: usize,
        cmd: &JointCommand,
        now: f64,
    ) -> Result<(), CommandError> {
        self.arms.command(SIDES[side], cmd, now)
    }

    /// A gripper command; `Ok(false)` when its id is another gripper's.
    pub fn gripper_command(
        &mut self,
        side: usize,
        cmd: &EndEffectorCommand,
    ) -> Result<bool, String> {
        self.grippers[side].handle(cmd)
    }

    /// Applies a fault message.
    pub fn fault(&mut self, fault: &SimFault) -> Result<(), String> {
        let joint = || {
            self.arms
                .index_of(&fault.joint)
                .ok_or_else(|| format!("unknown joint {:?}", fault.joint))
        };
        match fault.fault {
            SimFault::FAULT_CLEAR => self.arms.faults = Default::default(),
            SimFault::FAULT_DROP_FEEDBACK => self.arms.faults.drop_feedback = true,
            SimFault::FAULT_FREEZE_JOINT => {
                let index = joint()?;
                self.arms.faults.frozen.push(index);
            }
            SimFault::FAULT_TRACKING_OFFSET if fault.value.is_finite() => {
                let index = joint()?;
                self.arms.faults.offsets.insert(index, fault.value);
            }
            SimFault::FAULT_TRACKING_OFFSET => {
                return Err(format!("tracking offset {} is not finite", fault.value));
            }
            other => return Err(format!("unknown fault {other}")),
        }
        Ok(())
    }

    /// Advances everything by `dt` at time `now`.
    pub fn step(&mut self, now: f64, dt: f64) {
        self.arms.step(now, dt, self.enabled);
        if self.enabled {
            self.grippers.iter_mut().for_each(|g| g.step(dt));
        }
        self.place_fingers();
    }

    fn place_fingers(&mut self) {
        for (prefix, gripper) in ["l", "r"].iter().zip(&self.grippers) {
            let opening = gripper.position() / 100.0 * FINGER_STROKE;
            for (finger, sign) in [("l", 1.0), ("r", -1.0)] {
                if let Some(index) = self
                    .arms
                    .index_of(&format!("{prefix}_gripper_{finger}_finger_joint"))
                {
                    self.arms.set_position(index, sign * opening);
                }
            }
        }
    }

    /// `/robot/joint_states`, or `None` while feedback is dropped.
    pub fn joint_state(&self, stamp: Time) -> Option<JointState> {
        (!self.arms.faults.drop_feedback).then(|| JointState {
            header: Header {
                stamp,
                frame_id: String::new(),
            },
            name: self.arms.names().to_vec(),
            position: self.arms.reported_positions(),
            velocity: self.arms.velocities().to_vec(),
            effort: vec![0.0; self.arms.names().len()],
        })
    }

    /// `/robot/limb/<side>/endpoint_state`: the `<side>_gripper` frame in `base`, its twist by
    /// finite differences; `None` while feedback is dropped.
    pub fn endpoint_state(&mut self, side: usize, stamp: Time, now: f64) -> Option<EndpointState> {
        if self.arms.faults.drop_feedback {
            return None;
        }
        let pose = self
            .model
            .frame_pose(
                &self.arms.reported_positions(),
                &format!("{}_gripper", SIDES[side]),
            )
            .ok()?;
        let twist = self.previous_endpoints[side]
            .map(|(t, previous)| twist_between(&previous, &pose, now - t))
            .unwrap_or_default();
        self.previous_endpoints[side] = Some((now, pose));
        Some(EndpointState {
            header: Header {
                stamp,
                frame_id: "base".into(),
            },
            pose: pose_to_msg(&pose),
            twist,
            wrench: Default::default(),
        })
    }

    /// `/robot/end_effector/<side>_gripper/state`.
    pub fn gripper_state(&self, side: usize, stamp: Time) -> EndEffectorState {
        self.grippers[side].state(stamp)
    }

    /// `/robot/state`.
    pub fn assembly_state(&self) -> AssemblyState {
        AssemblyState {
            ready: self.enabled,
            enabled: self.enabled,
            stopped: false,
            error: false,
            estop_button: AssemblyState::ESTOP_BUTTON_UNPRESSED,
            estop_source: AssemblyState::ESTOP_SOURCE_NONE,
        }
    }
}

fn initial_value(joint: &str, arm: &[f64; 7]) -> Option<f64> {
    let (side, name) = joint.split_once('_')?;
    let index = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"]
        .iter()
        .position(|j| *j == name)?;
    let mirrored = matches!(index, 0 | 2 | 4 | 6) && side == "right";
    match side {
        "left" | "right" => Some(if mirrored { -arm[index] } else { arm[index] }),
        _ => None,
    }
}

fn twist_between(a: &Isometry3<f64>, b: &Isometry3<f64>, dt: f64) -> Twist {
    if dt <= 0.0 {
        return Twist::default();
    }
    let linear = (b.translation.vector - a.translation.vector) / dt;
    let angular = (b.rotation * a.rotation.inverse()).scaled_axis() / dt;
    Twist {
        linear: Vector3 {
            x: linear.x,
            y: linear.y,
            z: linear.z,
        },
        angular: Vector3 {
            x: angular.x,
            y: angular.y,
            z: angular.z,
        },
    }
}
