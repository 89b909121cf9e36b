//! `fhrc bag record`, `fhrc bag play` and `fhrc bag info`: rosbag2 (MCAP) bags that `ros2 bag`
//! can read and play.
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use clap::Subcommand;
use fhrc_bag::BagReader;
use fhrc_ros::bag::{PlayOptions, TopicSpec, play, record};
use fhrc_ros::startup::shutdown_signal;
use fhrc_ros::{NodeArgs, RosNode};

/// The bag subcommands.
#[derive(Debug, Subcommand)]
pub enum BagCommand {
    /// Record topics into a new bag directory until Ctrl-C (or --duration).
    Record {
        /// Topics to record: `/topic` (a topic of the fhrc graph or of Baxter) or
        /// `/topic:pkg/msg/Type`.
        #[arg(required = true)]
        topics: Vec<String>,
        /// The bag directory to create.
        #[arg(short, long)]
        output: PathBuf,
        /// Stop after this many seconds.
        #[arg(long)]
        duration: Option<f64>,
    },
    /// Play a bag with the timing of `ros2 bag play`.
    Play {
        /// The bag directory (or a bare .mcap file).
        bag: PathBuf,
        /// Playback rate: 2 plays twice as fast.
        #[arg(short, long, default_value_t = 1.0)]
        rate: f64,
        /// Play again from the start when done, until Ctrl-C.
        #[arg(short, long = "loop")]
        loop_playback: bool,
        /// Wait up to this many seconds for a subscriber on every topic before starting.
        #[arg(long, default_value_t = 0.0)]
        wait_for_subscribers: f64,
    },
    /// Print a bag's topics, types, message counts and duration (no ROS graph needed).
    Info {
        /// The bag directory (or a bare .mcap file).
        bag: PathBuf,
    },
}

/// Runs a bag subcommand.
pub async fn run(args: &NodeArgs, command: BagCommand) -> Result<ExitCode, String> {
    match command {
        BagCommand::Record {
            topics,
            output,
            duration,
        } => run_record(args, &topics, output, duration).await,
        BagCommand::Play {
            bag,
            rate,
            loop_playback,
            wait_for_subscribers,
        } => {
            let options = PlayOptions {
                rate,
                loop_playback,
                wait_for_subscribers: seconds(wait_for_subscribers)?,
                ..PlayOptions::default()
            };
            run_play(args, bag, &options).await
        }
        BagCommand::Info { bag } => info(&bag),
    }
}

fn info(bag: &std::path::Path) -> Result<ExitCode, String> {
    let reader = BagReader::open(bag).map_err(|e| e.to_string())?;
    let messages = reader.messages().map_err(|e| e.to_string())?;
    let first = messages.first().map_or(0, |m| m.log_time);
    let last = messages.last().map_or(0, |m| m.log_time);
    println!(
        "{}: {} messages over {:.3} s",
        bag.display(),
        messages.len(),
        (last - first) as f64 * 1e-9
    );
    for topic in reader.topics().map_err(|e| e.to_string())? {
        println!(
            "  {} [{}] {} messages",
            topic.name, topic.type_name, topic.message_count
        );
    }
    Ok(ExitCode::SUCCESS)
}

fn seconds(value: f64) -> Result<Duration, String> {
    Duration::try_from_secs_f64(value).map_err(|_| format!("{value} is not a number of seconds"))
}

async fn run_record(
    args: &NodeArgs,
    topics: &[String],
    output: PathBuf,
    duration: Option<f64>,
) -> Result<ExitCode, String> {
    let specs = topics
        .iter()
        .map(|t| TopicSpec::parse(t))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| e.to_string())?;
    let duration = duration.map(seconds).transpose()?;
    let mut ros = RosNode::start(args, &format!("fhrc_bag_recorder_{}", std::process::id()))
        .map_err(|e| e.to_string())?;
    println!("recording {} topics into {}", specs.len(), output.display());
    let result = record(&mut ros, &specs, &output, duration, shutdown_signal()).await;
    ros.shutdown().await;
    let summary = result.map_err(|e| e.to_string())?;
    println!(
        "recorded {} messages into {}",
        summary.info.message_count,
        summary.dir.display()
    );
    Ok(ExitCode::SUCCESS)
}

async fn run_play(
    args: &NodeArgs,
    bag: PathBuf,
    options: &PlayOptions,
) -> Result<ExitCode, String> {
    let mut ros = RosNode::start(args, &format!("fhrc_bag_player_{}", std::process::id()))
        .map_err(|e| e.to_string())?;
    let result = play(&mut ros, &bag, options, shutdown_signal()).await;
    ros.shutdown().await;
    let published = result.map_err(|e| e.to_string())?;
    println!("played {published} messages from {}", bag.display());
    Ok(ExitCode::SUCCESS)
}
