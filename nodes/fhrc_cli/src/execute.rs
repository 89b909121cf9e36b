//! Running a plan on the robot through `/fhrc/execute_plan` (baxter_bridge), with the person's
//! part played by a script (Regrasp pressed a moment after each prompt), by the keyboard, or
//! skipped, and the progress shown as it goes.
use std::time::{Duration, Instant};

use clap::{Args, ValueEnum};
use fhrc_msgs::action::{ExecutePlanFeedback, ExecutePlanGoal, ExecutePlanResult};
use fhrc_msgs::msg::{ManipulationPlan, OperatorCommand, OperatorPrompt};
use fhrc_msgs::std_msgs::Header;
use fhrc_ros::execute_client;
use fhrc_ros::startup::NodeLog;
use fhrc_ros::topics::{advertise, subscribe_with};
use fhrc_ros::{RosNode, names, qos};
use ros2_client::{Publisher, Subscription};

/// Who presses Regrasp / Next at each step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Operator {
    /// A script presses it `--operator-delay` s after each prompt.
    Scripted,
    /// You press Enter in this terminal.
    Keyboard,
    /// Nobody: the bridge does not wait (tests and dry runs).
    None,
}

/// Options of an execution.
#[derive(Debug, Clone, Args)]
pub struct ExecuteArgs {
    /// Run the plan on the robot through /fhrc/execute_plan (baxter_bridge) once it is planned.
    #[arg(long)]
    pub execute: bool,
    /// Who presses Regrasp / Next at each step.
    #[arg(long, value_enum, default_value_t = Operator::Keyboard)]
    pub operator: Operator,
    /// Seconds the scripted operator takes at each step.
    #[arg(long, default_value_t = 1.0)]
    pub operator_delay: f64,
    /// Playback speed, a fraction of the planned timing (0: the bridge's default).
    #[arg(long, default_value_t = 0.0)]
    pub speed: f64,
    /// Longest execution, s (operator waits included).
    #[arg(long, default_value_t = 600.0)]
    pub execute_timeout: f64,
}

/// Sends `plan` to the bridge from `ros`'s node, plays the operator and prints progress and the
/// result.
pub async fn run(
    ros: &mut RosNode,
    plan: ManipulationPlan,
    options: &ExecuteArgs,
) -> Result<ExecutePlanResult, String> {
    if !(options.operator_delay.is_finite() && options.operator_delay >= 0.0) {
        return Err(format!(
            "--operator-delay must be >= 0, got {}",
            options.operator_delay
        ));
    }
    let log = ros.logger();
    let client = execute_client::create(&mut ros.node, ros.mapping).map_err(|e| e.to_string())?;
    let prompts: Subscription<OperatorPrompt> =
        subscribe_with(&mut ros.node, names::OPERATOR_PROMPT, qos::latched())
            .map_err(|e| e.to_string())?;
    let buttons: Publisher<OperatorCommand> =
        advertise(&mut ros.node, names::OPERATOR).map_err(|e| e.to_string())?;
    let goal = ExecutePlanGoal {
        skip_operator_prompts: options.operator == Operator::None,
        speed_scale: options.speed,
        plan,
    };
    let task_id = goal.plan.task_id.clone();
    let total_steps = goal.plan.steps.len();
    println!("== executing {total_steps} steps of task {task_id:?} on /fhrc/execute_plan");
    let started = Instant::now();
    let mut progress = Progress::default();
    let execution = execute_client::execute(
        &ros.node,
        &client,
        goal,
        Duration::from_secs(15),
        Duration::from_secs_f64(options.execute_timeout),
        |f| progress.show(f),
    );
    let operator = play_operator(&prompts, &buttons, &task_id, options, &log);
    let result = tokio::select! {
        result = execution => result.map_err(|e| e.to_string()),
        () = operator => Err("the operator stopped".to_string()),
    };
    if let Ok(result) = &result {
        println!(
            "== execution {}: {} of {total_steps} steps in {:.1} s{}",
            if result.error_code == ExecutePlanResult::ERROR_NONE {
                "done"
            } else {
                "FAILED"
            },
            result.steps_completed,
            started.elapsed().as_secs_f64(),
            if result.message.is_empty() {
                String::new()
            } else {
                format!(" ({})", result.message)
            }
        );
    }
    drop((client, prompts, buttons, log));
    result
}

/// Prints each phase change, and every quarter of the motion.
#[derive(Debug, Default)]
struct Progress {
    last: Option<(u32, String, u32)>,
}

impl Progress {
    fn show(&mut self, feedback: &ExecutePlanFeedback) {
        let quarter = (4.0 * feedback.progress.max(0.0)).floor() as u32;
        let key = (feedback.step, feedback.phase.clone(), quarter);
        if self.last.as_ref() == Some(&key) {
            return;
        }
        self.last = Some(key);
        println!(
            "   [{:>3.0}%] step {}/{}: {}",
            100.0 * feedback.progress.max(0.0),
            feedback.step + 1,
            feedback.total_steps,
            feedback.phase.replace('_', " ")
        );
    }
}

/// Answers every prompt of `task_id` shown after now, until the execution ends.
async fn play_operator(
    prompts: &Subscription<OperatorPrompt>,
    buttons: &Publisher<OperatorCommand>,
    task_id: &str,
    options: &ExecuteArgs,
    log: &NodeLog,
) {
    let since = fhrc_msgs::builtin_interfaces::Time::now().to_nanos();
    loop {
        let Ok((prompt, _)) = prompts.async_take().await else {
            continue;
        };
        if prompt.task_id != task_id || prompt.header.stamp.to_nanos() < since {
            continue;
        }
        println!("   >> the person is asked: {}", prompt.text);
        let last = prompt.step + 1 >= prompt.total_steps;
        match options.operator {
            Operator::None => continue,
            Operator::Scripted => {
                tokio::time::sleep(Duration::from_secs_f64(options.operator_delay)).await
            }
            Operator::Keyboard => {
                println!("   press Enter when the operations are done");
                if wait_for_enter().await.is_err() {
                    return;
                }
            }
        }
        let command = OperatorCommand {
            header: Header::now(""),
            task_id: task_id.to_string(),
            command: if last {
                OperatorCommand::NEXT
            } else {
                OperatorCommand::REGRASP
            },
        };
        println!("   >> {} pressed", if last { "Next" } else { "Regrasp" });
        if let Err(e) = buttons.publish(command) {
            log.warn(&format!("could not publish the operator's press: {e:?}"));
        }
    }
}

async fn wait_for_enter() -> std::io::Result<()> {
    tokio::task::spawn_blocking(|| {
        let mut line = String::new();
        match std::io::stdin().read_line(&mut line)? {
            0 => Err(std::io::Error::new(
                std::io::ErrorKind::UnexpectedEof,
                "stdin closed",
            )),
            _ => Ok(()),
        }
    })
    .await
    .map_err(std::io::Error::other)?
}
