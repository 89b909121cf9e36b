//! task_console: the web page where a person draws a forceful task on the board, confirms it,
//! plans it and performs it with the robot, pressing Regrasp when the operations in hand are done
//! (thesis §4.3, Fig. 4.6). Open http://127.0.0.1:8080 once it runs.
mod node;
mod ros;
mod settings;
mod state;
mod web;

use clap::Parser;

/// Serves the task console on localhost.
#[derive(Debug, Parser)]
#[command(version, about)]
struct Cli {
    #[command(flatten)]
    node: fhrc_ros::NodeArgs,
}

#[tokio::main]
async fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    fhrc_ros::startup::exit_code("task_console", node::run(&cli.node).await)
}
