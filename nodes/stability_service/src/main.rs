//! stability_service: serves `/fhrc/check_stability`, batch stability checks of configurations x
//! operations (thesis 4.2, 6.3).
mod check;
mod node;
mod settings;

use clap::Parser;

/// Batch stability checks.
#[derive(Debug, Parser)]
#[command(version, about)]
struct Cli {
    #[command(flatten)]
    node: fhrc_ros::NodeArgs,
}

#[tokio::main]
async fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    fhrc_ros::startup::exit_code("stability_service", node::run(&cli.node).await)
}
