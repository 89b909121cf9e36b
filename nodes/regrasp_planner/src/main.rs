//! regrasp_planner: serves `/fhrc/plan_regrasp`, the in-air motion of both arms from one grasp
//! configuration to the next through the grasp graph and stable manifold intersections (thesis
//! §5.2.2-5.2.4, Algorithm 1's PlanRegrasp, Connect and SampleIntersection).
mod node;
mod regrasp;
mod settings;

use clap::Parser;

/// Regrasp planning.
#[derive(Debug, Parser)]
#[command(version, about)]
struct Cli {
    #[command(flatten)]
    node: fhrc_ros::NodeArgs,
}

#[tokio::main]
async fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    fhrc_ros::startup::exit_code("regrasp_planner", node::run(&cli.node).await)
}
