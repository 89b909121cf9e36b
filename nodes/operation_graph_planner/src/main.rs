//! operation_graph_planner: serves `/fhrc/plan`, the minimal sequence of stable configurations
//! for a forceful task (thesis chapters 5 and 6, Algorithms 1 and 2).
mod comfort_steps;
mod markers;
mod motions;
mod node;
mod plan_msg;
mod planning;
mod settings;

use clap::Parser;

/// The operation-graph planner.
#[derive(Debug, Parser)]
#[command(version, about)]
struct Cli {
    #[command(flatten)]
    node: fhrc_ros::NodeArgs,
}

#[tokio::main]
async fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    fhrc_ros::startup::exit_code("operation_graph_planner", node::run(&cli.node).await)
}
