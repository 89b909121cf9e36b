//! `fhrc experiment ...`: the thesis' experiments, printed as tables beside the thesis' numbers.
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Subcommand, ValueEnum};
use fhrc_core::comfort::ComfortSettings;
use fhrc_core::experiments::conic_vs_ideal::{Settings, format_table, run};
use fhrc_core::experiments::{
    CollisionFilter, GraspMode, comfort, config_changes, containment_timing, motion_peer,
    planning_time, regrasps,
};
use fhrc_core::regrasp::HangingPivot;
use fhrc_core::robot::RobotModel;
use fhrc_core::robot::collision::AllowedCollisions;

/// The experiments.
#[derive(Debug, Subcommand)]
pub enum ExperimentCommand {
    /// Thesis 4.4.2: configurations stable under the idealized model that stay stable under the
    /// conic model (thesis: 39, 41 and 49 of 50 for cutting, drilling, puncturing), and the cost.
    ConicVsIdeal(ConicVsIdealArgs),
    /// Thesis table 5.1: regrasps of the random, greedy and min-regrasp planners on random-
    /// puncturing, V-puncturing and drilling & cutting tasks.
    Regrasps(RegraspsArgs),
    /// Thesis table 6.1: configuration changes of the baseline and proposed planners on tasks 1-4.
    ConfigChanges(ConfigChangesArgs),
    /// Thesis tables 6.2 and 6.3: naive vs containment-based stability tables, containment-graph
    /// and operation-graph build times.
    Containment(ContainmentArgs),
    /// Thesis table 7.1: muscular and peripersonal comfort of the comfort, muscular, peripersonal
    /// and random planners on 16 cuts on a circle and 9 drillings on a grid; figure 7.5 as SVG.
    Comfort(ComfortArgs),
    /// Thesis table 5.2: StabSeq, SampInt and Connect times of Algorithm 1 for heavy and light
    /// boards on the three task families of chapter 5, with success rates.
    PlanningTime(PlanningTimeArgs),
    /// Single-arm MotionPlan queries (a Baxter arm, a table, a board) planned by ours; with
    /// --export, the queries and the results as JSON for the OMPL peer
    /// (experiments/motion_peer/run plans them with OMPL's RRTConnect and prints both).
    MotionPeer(MotionPeerArgs),
}

/// Options of `planning-time`.
#[derive(Debug, Args)]
pub struct PlanningTimeArgs {
    /// Print the rows as JSON.
    #[arg(long)]
    json: bool,
    /// Seed of every random choice.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Random tasks per family and weight (the thesis: 100).
    #[arg(long, default_value_t = 2)]
    tasks: usize,
    /// Grasp candidates sampled per task.
    #[arg(long, default_value_t = 1200)]
    samples: usize,
    /// The heavy and light boards' masses, kg.
    #[arg(long, value_delimiter = ',', default_values_t = [planning_time::HEAVY_MASS, planning_time::LIGHT_MASS])]
    masses: Vec<f64>,
    /// Time budget of each regrasp, s.
    #[arg(long, default_value_t = planning_time::REGRASP_BUDGET)]
    regrasp_budget: f64,
    /// Time budget of all the regrasps of one task, s (then it counts as not planned).
    #[arg(long, default_value_t = planning_time::TASK_BUDGET)]
    task_budget: f64,
    /// Operation-graph searches per task at most (each failed transition removes its links).
    #[arg(long, default_value_t = planning_time::MAX_SEARCHES)]
    max_searches: usize,
    /// Task patterns, one row per weight each (default: the three of table 5.2; any pattern on
    /// the chapter-5 board).
    #[arg(long, value_delimiter = ',')]
    families: Vec<String>,
    /// What a heavy board's hanging pose turns about: centre_of_mass, kept_gripper or either
    /// (the regrasp planner's `intersection.hanging_pivot`; default its default, either).
    #[arg(long, value_parser = hanging_pivot)]
    hanging_pivot: Option<HangingPivot>,
}

/// A [`HangingPivot`] from its configuration name.
fn hanging_pivot(name: &str) -> Result<HangingPivot, String> {
    serde_json::from_value(serde_json::Value::String(name.to_owned()))
        .map_err(|_| format!("{name:?}: expected centre_of_mass, kept_gripper or either"))
}

/// Options of `motion-peer`.
#[derive(Debug, Args)]
pub struct MotionPeerArgs {
    /// Seed of the queries and of our planner.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Queries.
    #[arg(long, default_value_t = 50)]
    queries: usize,
    /// Time budget per query, s (both planners).
    #[arg(long, default_value_t = 5.0)]
    budget: f64,
    /// Write the queries, the settings and our results to this JSON file.
    #[arg(long)]
    export: Option<PathBuf>,
}

/// Options of `comfort`.
#[derive(Debug, Args)]
pub struct ComfortArgs {
    /// Print the rows as JSON.
    #[arg(long)]
    json: bool,
    /// Seed of every random choice.
    #[arg(long, default_value_t = 7)]
    seed: u64,
    /// Operations per family (0: all 16 cuts and 9 drillings).
    #[arg(long, default_value_t = 0)]
    operations: usize,
    /// Multi-start count of the comfort planners.
    #[arg(long, default_value_t = ComfortSettings::default().starts)]
    starts: usize,
    /// Runs of the random planner per operation, whose mean is the baseline.
    #[arg(long, default_value_t = comfort::Settings::default().random_runs)]
    random_runs: usize,
    /// Write figure 7.5 (muscular comfort along the circle, best and worst posture) to this SVG.
    #[arg(long)]
    svg: Option<PathBuf>,
}

/// Options of `regrasps`.
#[derive(Debug, Args)]
pub struct RegraspsArgs {
    /// Print the rows as JSON.
    #[arg(long)]
    json: bool,
    /// Seed of every random choice.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Random tasks per family (the thesis: 100).
    #[arg(long, default_value_t = 100)]
    tasks: usize,
    /// Grasp candidates sampled per task.
    #[arg(long, default_value_t = 4000)]
    samples: usize,
    /// The board's turns about base z at its task pose, rad, comma-separated: its short edges on
    /// Baxter's left and right (pi/2), then its long edges (0).
    #[arg(long, value_delimiter = ',', default_values_t = [std::f64::consts::FRAC_PI_2, 0.0])]
    object_yaws: Vec<f64>,
    /// Reachable grasps sampled per arm (0: 2 sqrt(samples)).
    #[arg(long, default_value_t = 0)]
    grasps_per_arm: usize,
    /// The board's mass, kg (the thesis does not give it; the default is table 5.2's heavy board).
    #[arg(long, default_value_t = regrasps::BOARD_MASS)]
    mass: f64,
    /// Write the first task's min-regrasp plan of each family as SVG into this directory.
    #[arg(long)]
    svg_dir: Option<PathBuf>,
}

/// Options of `config-changes`.
#[derive(Debug, Args)]
pub struct ConfigChangesArgs {
    /// Print the rows as JSON.
    #[arg(long)]
    json: bool,
    /// Seed of every random choice.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Candidate set sizes |Qs|, comma-separated.
    #[arg(long, value_delimiter = ',', default_values_t = [144, 560, 1172])]
    sizes: Vec<usize>,
    /// Tasks (1-4), comma-separated.
    #[arg(long, value_delimiter = ',', default_values_t = [1, 2, 3, 4])]
    tasks: Vec<usize>,
}

/// Options of `containment`.
#[derive(Debug, Args)]
pub struct ContainmentArgs {
    /// Print the rows as JSON.
    #[arg(long)]
    json: bool,
    /// Seed of every random choice (the same sets as `config-changes` with the same seed).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Candidate set sizes |Qs|, comma-separated.
    #[arg(long, value_delimiter = ',', default_values_t = [144, 560, 1172])]
    sizes: Vec<usize>,
    /// Tasks (1-4), comma-separated.
    #[arg(long, value_delimiter = ',', default_values_t = [1, 2, 3, 4])]
    tasks: Vec<usize>,
    /// Timed runs averaged per task and size (the thesis: 50).
    #[arg(long, default_value_t = 1)]
    repeats: usize,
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
        ExperimentCommand::Regrasps(args) => regrasps(&args),
        ExperimentCommand::ConfigChanges(args) => config_changes(&args),
        ExperimentCommand::Containment(args) => containment(&args),
        ExperimentCommand::Comfort(args) => comfort_table(&args),
        ExperimentCommand::PlanningTime(args) => planning_time_table(&args),
        ExperimentCommand::MotionPeer(args) => motion_peer_run(&args),
    }
}

fn print_rows<T: serde::Serialize>(
    json: bool,
    rows: &T,
    table: impl FnOnce() -> String,
) -> Result<(), String> {
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(rows).map_err(|e| e.to_string())?
        );
    } else {
        print!("{}", table());
    }
    Ok(())
}

fn regrasps(args: &RegraspsArgs) -> Result<ExitCode, String> {
    let mut settings = regrasps::Settings {
        seed: args.seed,
        tasks_per_family: args.tasks,
        pictures: args.svg_dir.is_some(),
        ..regrasps::Settings::default()
    };
    settings.candidates.count = args.samples;
    settings
        .candidates
        .object_yaws
        .clone_from(&args.object_yaws);
    settings.candidates.grasps_per_arm = args.grasps_per_arm;
    settings.candidates.sampling.board.mass = args.mass;
    let outcome = regrasps::run(&settings).map_err(|e| e.to_string())?;
    if let Some(dir) = &args.svg_dir {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        for picture in &outcome.pictures {
            let path = dir.join(format!("{}.svg", picture.name));
            std::fs::write(&path, &picture.svg)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            eprintln!("wrote {}", path.display());
        }
    }
    print_rows(args.json, &outcome.rows, || {
        regrasps::format_table(&outcome.rows)
    })?;
    Ok(ExitCode::SUCCESS)
}

fn planning_time_table(args: &PlanningTimeArgs) -> Result<ExitCode, String> {
    let mut settings = planning_time::Settings {
        seed: args.seed,
        tasks_per_family: args.tasks,
        ..planning_time::Settings::default()
    };
    settings.candidates.count = args.samples;
    settings.regrasp.time_budget = args.regrasp_budget;
    settings.task_budget = args.task_budget;
    settings.max_searches = args.max_searches;
    if let Some(pivot) = args.hanging_pivot {
        settings.regrasp.intersection.hanging_pivot = pivot;
    }
    if !args.families.is_empty() {
        settings.families.clone_from(&args.families);
    }
    if args.masses.len() != 2 {
        return Err("--masses: give two, heavy then light (kg)".into());
    }
    for (weight, mass) in settings.weights.iter_mut().zip(&args.masses) {
        weight.mass = *mass;
    }
    let rows = planning_time::run(&settings).map_err(|e| e.to_string())?;
    print_rows(args.json, &rows, || planning_time::format_table(&rows))?;
    Ok(ExitCode::SUCCESS)
}

fn motion_peer_run(args: &MotionPeerArgs) -> Result<ExitCode, String> {
    let mut settings = motion_peer::Settings {
        seed: args.seed,
        queries: args.queries,
        ..motion_peer::Settings::default()
    };
    settings.rrt.time_budget = args.budget;
    let export = motion_peer::run(&settings).map_err(|e| e.to_string())?;
    print!("{}", motion_peer::format_ours(&export));
    if let Some(path) = &args.export {
        let text = serde_json::to_string_pretty(&export).map_err(|e| e.to_string())?;
        std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        println!("queries and results written to {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}

fn config_changes(args: &ConfigChangesArgs) -> Result<ExitCode, String> {
    let settings = config_changes::Settings {
        seed: args.seed,
        sizes: args.sizes.clone(),
        tasks: args.tasks.clone(),
        ..config_changes::Settings::default()
    };
    let rows = config_changes::run(&settings).map_err(|e| e.to_string())?;
    print_rows(args.json, &rows, || config_changes::format_table(&rows))?;
    Ok(ExitCode::SUCCESS)
}

fn containment(args: &ContainmentArgs) -> Result<ExitCode, String> {
    let settings = containment_timing::Settings {
        sets: config_changes::Settings {
            seed: args.seed,
            sizes: args.sizes.clone(),
            tasks: args.tasks.clone(),
            ..config_changes::Settings::default()
        },
        repeats: args.repeats,
    };
    let rows = containment_timing::run(&settings).map_err(|e| e.to_string())?;
    print_rows(args.json, &rows, || containment_timing::format_table(&rows))?;
    Ok(ExitCode::SUCCESS)
}

fn comfort_table(args: &ComfortArgs) -> Result<ExitCode, String> {
    let mut settings = comfort::Settings {
        seed: args.seed,
        operations: args.operations,
        random_runs: args.random_runs,
        ..comfort::Settings::default()
    };
    settings.search.starts = args.starts;
    let rows = comfort::run(&settings).map_err(|e| e.to_string())?;
    print_rows(args.json, &rows, || comfort::format_table(&rows))?;
    if let Some(path) = &args.svg {
        let curve = comfort::comfort_curve(&settings).map_err(|e| e.to_string())?;
        std::fs::write(path, comfort::curve_svg(&curve))
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        if !args.json {
            println!("figure 7.5 written to {}", path.display());
        }
    }
    Ok(ExitCode::SUCCESS)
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
