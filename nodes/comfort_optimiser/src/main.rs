//! comfort_optimiser: serves `/fhrc/optimise_comfort`, the object pose and robot configuration
//! that keep a grasp stable under an operation while the person applying it is most comfortable
//! (thesis chapter 7, Eq. 7.1-7.14).
mod node;
mod optimise;
mod settings;

use clap::Parser;

/// Comfort optimisation.
#[derive(Debug, Parser)]
#[command(version, about)]
struct Cli {
    #[command(flatten)]
    node: fhrc_ros::NodeArgs,
}

#[tokio::main]
async fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    fhrc_ros::startup::exit_code("comfort_optimiser", node::run(&cli.node).await)
}
