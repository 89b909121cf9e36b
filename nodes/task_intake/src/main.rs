//! task_intake: subscribes `/fhrc/task`, validates and models each forceful task, publishes
//! `/fhrc/task_status` and `/fhrc/tasks` (transient-local), serves `/fhrc/get_task`.
mod intake;
mod node;
mod settings;
mod store;

use clap::Parser;

/// Validates and models forceful tasks.
#[derive(Debug, Parser)]
#[command(version, about)]
struct Cli {
    #[command(flatten)]
    node: fhrc_ros::NodeArgs,
}

#[tokio::main]
async fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    fhrc_ros::startup::exit_code("task_intake", node::run(&cli.node).await)
}
