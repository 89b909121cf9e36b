//! sim_baxter: a simulated Baxter on the real robot's topics (`/robot/limb/<side>/joint_command`
//! in, `/robot/joint_states`, endpoint, gripper and assembly states out), with the robot's enable
//! switch, its 0.2 s command timeout and injectable faults (`/fhrc/sim/fault`).
mod arms;
mod gripper;
mod node;
mod robot;
mod settings;

use clap::Parser;

/// A simulated Baxter.
#[derive(Debug, Parser)]
#[command(version, about)]
struct Cli {
    #[command(flatten)]
    node: fhrc_ros::NodeArgs,
}

#[tokio::main]
async fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    fhrc_ros::startup::exit_code("sim_baxter", node::run(&cli.node).await)
}
