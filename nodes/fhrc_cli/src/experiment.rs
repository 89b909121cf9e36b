//! `fhrc experiment ...`: the thesis' experiments, printed as tables beside the thesis' numbers.
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Subcommand, ValueEnum};
use fhrc_core::experiments::conic_vs_ideal::{Settings, format_table, run};
use fhrc_core::experiments::{CollisionFilter, GraspMode};
use fhrc_core::robot::RobotModel;
use fhrc_core::robot::collision::AllowedCollisions;

/// The experiments.
#[derive(Debug, Subcommand)]
pub enum ExperimentCommand {
    /// Thesis 4.4.2: configurations stable under the idealized model that stay stable under the
    /// conic model (thesis: 39, 41 and 49 of 50 for cutting, drilling, puncturing), and the cost.
    ConicVsIdeal(ConicVsIdealArgs),
}

/// Options of `conic-vs-ideal`.
#[derive(Debug, Args)]
pub struct ConicVsIdealArgs {
    /// Print the rows as JSON.
    #[arg(long)]
    json: bool,
    /// Seed of every random choice.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Idealized-stable configurations per operation (the thesis: 50).
    #[arg(long, default_value_t = 50)]
    configurations: usize,
    /// Operations per type as a COLUMNSxROWS grid on the board (the thesis: 20).
    #[arg(long, default_value = "5x4")]
    grid: String,
    /// Which grasps to sample.
    #[arg(long, value_enum, default_value_t = Mode::Bimanual)]
    mode: Mode,
    /// Keep sampled configurations that are in collision.
    #[arg(long)]
    no_collision: bool,
    /// Allowed self-collisions (default: config/robot/baxter_allowed_collisions.yaml).
    #[arg(long)]
    allowed_collisions: Option<PathBuf>,
}

/// Grasp modes.
#[derive(Debug, Clone, Copy, ValueEnum)]
enum Mode {
    Any,
    Left,
    Right,
    Bimanual,
}

/// Runs an experiment.
pub fn run_command(command: ExperimentCommand) -> Result<ExitCode, String> {
    match command {
        ExperimentCommand::ConicVsIdeal(args) => conic_vs_ideal(&args),
    }
}

fn conic_vs_ideal(args: &ConicVsIdealArgs) -> Result<ExitCode, String> {
    let mut settings = Settings {
        seed: args.seed,
        configurations_per_operation: args.configurations,
        ..Settings::default()
    };
    settings.grid = grid(&args.grid)?;
    settings.sampling.mode = match args.mode {
        Mode::Any => GraspMode::Any,
        Mode::Left => GraspMode::Left,
        Mode::Right => GraspMode::Right,
        Mode::Bimanual => GraspMode::Bimanual,
    };
    let rows = if args.no_collision {
        run(&settings, None)
    } else {
        let filter = collision_filter(&settings, args.allowed_collisions.clone())?;
        run(&settings, Some(&filter))
    }
    .map_err(|e| e.to_string())?;
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&rows).map_err(|e| e.to_string())?
        );
    } else {
        print!("{}", format_table(&rows));
    }
    Ok(ExitCode::SUCCESS)
}

fn collision_filter(
    settings: &Settings,
    allowed: Option<PathBuf>,
) -> Result<CollisionFilter, String> {
    let path = allowed.unwrap_or_else(|| {
        fhrc_ros::config::config_dir().join("robot/baxter_allowed_collisions.yaml")
    });
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let allowed =
        AllowedCollisions::from_yaml_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let model = RobotModel::baxter().map_err(|e| e.to_string())?;
    let shape = settings.sampling.board.object().shape;
    CollisionFilter::new(
        &model,
        &allowed,
        &CollisionFilter::empty_environment(),
        &shape,
    )
    .map_err(|e| e.to_string())
}

fn grid(text: &str) -> Result<[usize; 2], String> {
    let parse = |s: &str| {
        s.parse::<usize>()
            .map_err(|_| format!("--grid {text:?}: expected COLUMNSxROWS, e.g. 5x4"))
    };
    let (columns, rows) = text
        .split_once('x')
        .ok_or_else(|| format!("--grid {text:?}: expected COLUMNSxROWS, e.g. 5x4"))?;
    Ok([parse(columns)?, parse(rows)?])
}
