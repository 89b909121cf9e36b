//! `fhrc robot fk|ik`: Baxter's gripper pose for joint angles, and joint angles for a gripper pose
//! (fhrc_core::robot), as text or JSON. Needs no ROS graph.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, Subcommand, ValueEnum};
use fhrc_core::robot::{Arm, BAXTER_URDF, IkSettings, IkSolution, IkSolver, RobotModel};
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde_json::{Value, json};

/// `fhrc robot ...`.
#[derive(Debug, Subcommand)]
pub enum RobotCommand {
    /// Print the gripper pose in `base` for an arm's 7 joint angles (s0 s1 e0 e1 w0 w1 w2, rad).
    Fk {
        #[command(flatten)]
        common: Common,
        /// Joint angles s0 s1 e0 e1 w0 w1 w2, rad.
        #[arg(
            num_args = 7,
            value_names = ["S0", "S1", "E0", "E1", "W0", "W1", "W2"],
            allow_negative_numbers = true,
            required = true
        )]
        angles: Vec<f64>,
    },
    /// Print joint angles that put the gripper at a pose in `base`: position (m) and quaternion.
    Ik {
        #[command(flatten)]
        common: Common,
        /// Position x y z (m) and quaternion qx qy qz qw (normalised here).
        #[arg(
            num_args = 7,
            value_names = ["X", "Y", "Z", "QX", "QY", "QZ", "QW"],
            allow_negative_numbers = true,
            required = true
        )]
        pose: Vec<f64>,
        /// Number of distinct solutions to look for.
        #[arg(long, default_value_t = 1)]
        solutions: usize,
        /// Seed of the random restarts.
        #[arg(long, default_value_t = 0)]
        seed: u64,
    },
}

/// Options shared by `fk` and `ik`.
#[derive(Debug, Args)]
pub struct Common {
    /// Which arm.
    #[arg(long, value_enum)]
    arm: ArmArg,
    /// The robot URDF (default: `urdf/baxter.urdf` beside the config directory, else the copy
    /// built into fhrc).
    #[arg(long)]
    urdf: Option<PathBuf>,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum ArmArg {
    Left,
    Right,
}

impl From<ArmArg> for Arm {
    fn from(arm: ArmArg) -> Self {
        match arm {
            ArmArg::Left => Arm::Left,
            ArmArg::Right => Arm::Right,
        }
    }
}

/// Runs a `fhrc robot` command.
pub fn run(command: RobotCommand) -> Result<ExitCode, String> {
    match command {
        RobotCommand::Fk { common, angles } => fk(&common, &angles),
        RobotCommand::Ik {
            common,
            pose,
            solutions,
            seed,
        } => ik(&common, &pose, solutions, seed),
    }
}

/// The model from `--urdf`, else `urdf/baxter.urdf` beside the config directory, else the built-in
/// copy of that file.
fn load_model(explicit: Option<&Path>) -> Result<RobotModel, String> {
    let sibling = fhrc_ros::config::config_dir()
        .parent()
        .map_or_else(|| PathBuf::from("urdf"), |p| p.join("urdf"))
        .join("baxter.urdf");
    let result = match explicit {
        Some(path) => RobotModel::from_urdf_file(path),
        None if sibling.is_file() => RobotModel::from_urdf_file(&sibling),
        None => RobotModel::from_urdf_str(BAXTER_URDF),
    };
    result.map_err(|e| e.to_string())
}

fn fk(common: &Common, angles: &[f64]) -> Result<ExitCode, String> {
    let model = load_model(common.urdf.as_deref())?;
    let arm = Arm::from(common.arm);
    let chain = arm.chain(&model).map_err(|e| e.to_string())?;
    let q: [f64; 7] = angles
        .try_into()
        .map_err(|_| format!("expected 7 joint angles, got {}", angles.len()))?;
    let pose = chain.pose(&q).map_err(|e| e.to_string())?;
    let names = chain.chain().joint_names();
    if common.json {
        let report = json!({
            "arm": arm.name(),
            "frame": arm.gripper_frame(),
            "joints": joints_json(names, &q),
            "pose": pose_json(&pose),
        });
        println!("{report}");
    } else {
        println!("{} in {}:", arm.gripper_frame(), chain.chain().root());
        print_pose(&pose);
    }
    Ok(ExitCode::SUCCESS)
}

fn ik(common: &Common, pose: &[f64], solutions: usize, seed: u64) -> Result<ExitCode, String> {
    let model = load_model(common.urdf.as_deref())?;
    let arm = Arm::from(common.arm);
    let target = parse_pose(pose)?;
    let solver = IkSolver::new(
        arm.chain(&model).map_err(|e| e.to_string())?,
        IkSettings::default(),
    );
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let found = if solutions <= 1 {
        vec![
            solver
                .solve(&target, None, &mut rng)
                .map_err(|e| e.to_string())?,
        ]
    } else {
        solver
            .solve_many(&target, solutions, &mut rng)
            .map_err(|e| e.to_string())?
    };
    let names = solver.chain().chain().joint_names();
    if common.json {
        let list: Vec<Value> = found.iter().map(|s| solution_json(names, s)).collect();
        let report = json!({
            "arm": arm.name(),
            "frame": arm.gripper_frame(),
            "target": pose_json(&target),
            "solutions": list,
        });
        println!("{report}");
    } else {
        for (i, solution) in found.iter().enumerate() {
            print_solution(i, names, solution);
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// `x y z qx qy qz qw` as a pose; the quaternion is normalised and must not be zero.
fn parse_pose(values: &[f64]) -> Result<Isometry3<f64>, String> {
    let [x, y, z, qx, qy, qz, qw]: [f64; 7] = values
        .try_into()
        .map_err(|_| format!("expected x y z qx qy qz qw, got {} numbers", values.len()))?;
    if let Some(bad) = values.iter().find(|v| !v.is_finite()) {
        return Err(format!("{bad} is not a finite number"));
    }
    let quaternion = Quaternion::new(qw, qx, qy, qz);
    if quaternion.norm() < 1e-9 {
        return Err("the quaternion qx qy qz qw is zero".into());
    }
    Ok(Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_quaternion(quaternion),
    ))
}

/// Joint names and angles as two arrays in chain order (s0 first).
fn joints_json(names: &[String], q: &[f64]) -> Value {
    json!({ "names": names, "angles": q })
}

fn pose_json(pose: &Isometry3<f64>) -> Value {
    let t = pose.translation.vector;
    let r = pose.rotation;
    json!({
        "position": [t.x, t.y, t.z],
        "orientation": [r.i, r.j, r.k, r.w],
    })
}

fn solution_json(names: &[String], solution: &IkSolution<7>) -> Value {
    json!({
        "joints": joints_json(names, &solution.q),
        "position_error": solution.position_error,
        "orientation_error": solution.orientation_error,
        "attempts": solution.attempts,
    })
}

fn print_pose(pose: &Isometry3<f64>) {
    let t = pose.translation.vector;
    let r = pose.rotation;
    let (roll, pitch, yaw) = r.euler_angles();
    println!("  position     x {:.6}  y {:.6}  z {:.6}  m", t.x, t.y, t.z);
    println!(
        "  quaternion   x {:.6}  y {:.6}  z {:.6}  w {:.6}",
        r.i, r.j, r.k, r.w
    );
    println!("  rpy          roll {roll:.6}  pitch {pitch:.6}  yaw {yaw:.6}  rad");
}

fn print_solution(index: usize, names: &[String], solution: &IkSolution<7>) {
    println!(
        "solution {} (position error {:.2e} m, orientation error {:.2e} rad):",
        index + 1,
        solution.position_error,
        solution.orientation_error
    );
    for (name, value) in names.iter().zip(&solution.q) {
        println!("  {name:<9} {value:>10.6} rad");
    }
}
