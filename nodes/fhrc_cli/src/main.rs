//! `fhrc`: the command-line tool for people. `fhrc task publish`, `fhrc task list`,
//! `fhrc task patterns`, `fhrc plan`, `fhrc robot fk|ik`, `fhrc experiment ...`,
//! `fhrc bag record|play|info`.
mod bag;
mod check_stability;
mod commands;
mod execute;
mod experiment;
mod launch;
mod plan;
mod robot;
mod task_file;

use std::path::PathBuf;

use clap::{Parser, Subcommand};

/// fhrc: plan and drive forceful human-robot collaboration on Baxter.
#[derive(Debug, Parser)]
#[command(version, about)]
struct Cli {
    #[command(flatten)]
    node: fhrc_ros::NodeArgs,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Forceful tasks.
    #[command(subcommand)]
    Task(TaskCommand),
    /// Baxter's kinematics: gripper poses for joint angles and back (no ROS graph needed).
    #[command(subcommand)]
    Robot(robot::RobotCommand),
    /// Plan a task with /fhrc/plan and print the plan (operation_graph_planner must run).
    Plan(plan::PlanArgs),
    /// The thesis' experiments.
    #[command(subcommand)]
    Experiment(experiment::ExperimentCommand),
    /// Record and play rosbag2 (MCAP) bags.
    #[command(subcommand)]
    Bag(bag::BagCommand),
    /// Start the whole suite from config/launch.yaml and supervise it (no ROS install needed).
    Launch(launch::LaunchArgs),
    /// Offline stability verdicts for the cases of a JSON file, one JSON line each (no ROS graph).
    CheckStability {
        /// The cases (format: README, "Checking stability offline").
        cases: PathBuf,
        /// The robot model (default: the built-in urdf/baxter.urdf).
        #[arg(long)]
        urdf: Option<PathBuf>,
    },
}

#[derive(Debug, Subcommand)]
enum TaskCommand {
    /// Publish a task on /fhrc/task and wait for its status.
    Publish {
        /// A task file (YAML): a pattern or a whole ForcefulTask.
        #[arg(required_unless_present = "pattern", conflicts_with = "pattern")]
        file: Option<PathBuf>,
        /// Generate the task from a pattern instead (see `fhrc task patterns`).
        #[arg(long)]
        pattern: Option<String>,
        /// A pattern parameter, e.g. `--param radius=0.12` (repeatable).
        #[arg(long = "param", value_name = "KEY=VALUE")]
        params: Vec<String>,
        /// Seed of random patterns.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Task id (default: from the file, else a fresh one).
        #[arg(long)]
        id: Option<String>,
        /// Seconds to wait for the status.
        #[arg(long, default_value_t = 15.0)]
        timeout: f64,
    },
    /// List the accepted tasks, or show one.
    List {
        /// Show this task's operations.
        #[arg(long)]
        id: Option<String>,
        /// Seconds to wait for task_intake.
        #[arg(long, default_value_t = 15.0)]
        timeout: f64,
    },
    /// List the task patterns.
    Patterns,
}

#[tokio::main]
async fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Task(TaskCommand::Publish {
            file,
            pattern,
            params,
            seed,
            id,
            timeout,
        }) => {
            let source = commands::TaskSource {
                file,
                pattern,
                params,
                seed,
            };
            commands::publish(&cli.node, &source, id, timeout).await
        }
        Command::Task(TaskCommand::List { id, timeout }) => {
            commands::list(&cli.node, id, timeout).await
        }
        Command::Task(TaskCommand::Patterns) => commands::patterns(),
        Command::Robot(command) => robot::run(command),
        Command::Plan(args) => plan::run(&cli.node, &args).await,
        Command::Experiment(command) => experiment::run_command(command),
        Command::Bag(command) => bag::run(&cli.node, command).await,
        Command::Launch(args) => launch::run(args).await,
        Command::CheckStability { cases, urdf } => check_stability::run(&cases, urdf.as_deref()),
    };
    match result {
        Ok(code) => code,
        Err(message) => {
            eprintln!("fhrc: {message}");
            std::process::ExitCode::from(2)
        }
    }
}
