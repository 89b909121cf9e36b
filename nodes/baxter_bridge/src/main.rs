//! baxter_bridge: runs manipulation plans on Baxter (action `/fhrc/execute_plan`, thesis 4.3):
//! streams position commands on the robot's joint-command topics at 100 Hz through a safety
//! filter, drives the grippers with the robot's protocol, and waits for the person at each
//! configuration.
mod display;
mod execution;
mod limits;
mod node;
mod robot_view;
mod rviz;
mod script;
mod settings;

use clap::Parser;

/// Plan execution on Baxter.
#[derive(Debug, Parser)]
#[command(version, about)]
struct Cli {
    #[command(flatten)]
    node: fhrc_ros::NodeArgs,
}

#[tokio::main]
async fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    fhrc_ros::startup::exit_code("baxter_bridge", node::run(&cli.node).await)
}
