//! `fhrc plan`: call `/fhrc/plan` on a published task or an inline one, print the plan, and
//! optionally draw it (SVG, like thesis figures 5.7 and 5.9).
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use clap::{Args, ValueEnum};
use fhrc_core::task::{ModelledOperation, ObjectDescription, OperationLibrary, model_task};
use fhrc_msgs::srv::{
    GetTaskRequest, GetTaskResponse, PlanTaskRequest as Request, PlanTaskResponse as Response,
};
use fhrc_ros::convert::{modelled_operation_from_msg, object_from_msg, task_from_msg, task_to_msg};
use fhrc_ros::service::{CallOptions, call, create_client};
use fhrc_ros::{NodeArgs, RosNode, config, names};

use crate::commands::TaskSource;

/// Which planner `fhrc plan` asks for.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum PlannerArg {
    /// Dijkstra on the operation graph: fewest regrasps / configuration changes.
    MinChanges,
    /// Operations revealed one by one.
    Greedy,
    /// Random sampling (thesis table 5.1's baseline).
    Random,
    /// The first stable candidate per operation (table 6.1's baseline).
    FirstStable,
}

/// Which candidates `fhrc plan` asks for.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ContactsArg {
    /// Grasps only, the board held in the air (chapter 5).
    Grasps,
    /// Environment and robot contacts (chapter 6).
    Environment,
}

/// Options of `fhrc plan`.
#[derive(Debug, Args)]
pub struct PlanArgs {
    /// A task file (YAML) to plan inline; or use --id or --pattern.
    #[arg(conflicts_with_all = ["id", "pattern"])]
    pub file: Option<PathBuf>,
    /// Plan the accepted task with this id (published on /fhrc/task).
    #[arg(long)]
    pub id: Option<String>,
    /// Generate the inline task from a pattern (see `fhrc task patterns`).
    #[arg(long)]
    pub pattern: Option<String>,
    /// A pattern parameter, e.g. `--param radius=0.12` (repeatable).
    #[arg(long = "param", value_name = "KEY=VALUE")]
    pub params: Vec<String>,
    /// Seed of random patterns.
    #[arg(long, default_value_t = 0)]
    pub pattern_seed: u64,
    /// The planner.
    #[arg(long, value_enum, default_value = "min-changes")]
    pub planner: PlannerArg,
    /// The candidate configurations.
    #[arg(long, value_enum, default_value = "grasps")]
    pub contacts: ContactsArg,
    /// The environment (config/environments/<name>.yaml); default: none for grasps, flat_table
    /// for environment contacts.
    #[arg(long)]
    pub environment: Option<String>,
    /// Candidate configurations (0: the planner's default).
    #[arg(long, default_value_t = 0)]
    pub samples: u32,
    /// Seed of the planner's random choices.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Move each step's configuration to the pose most comfortable for the person (needs the
    /// comfort_optimiser node; thesis chapter 7).
    #[arg(long)]
    pub comfort: bool,
    /// Plan every transition's motion: joint trajectories for both arms and gripper events (in-air
    /// regrasps need the regrasp_planner node; thesis Algorithms 1 and 2).
    #[arg(long, conflicts_with = "comfort")]
    pub motions: bool,
    /// The person's height (m) for --comfort (with --mass; default: the optimiser's person).
    #[arg(long, requires = "mass")]
    pub height: Option<f64>,
    /// The person's body mass (kg) for --comfort.
    #[arg(long, requires = "height")]
    pub mass: Option<f64>,
    /// The person works with the left hand (--comfort).
    #[arg(long)]
    pub left_handed: bool,
    /// Write a picture of the plan here (SVG).
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Print the reply as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Seconds to wait for the plan.
    #[arg(long, default_value_t = 120.0)]
    pub timeout: f64,
    /// Running the plan on the robot (`--execute` plans the motions too).
    #[command(flatten)]
    pub run: crate::execute::ExecuteArgs,
}

/// The task the picture needs: its object and modelled operations.
#[derive(Clone)]
struct TaskView {
    object: ObjectDescription,
    operations: Vec<ModelledOperation>,
}

/// `fhrc plan`: exit 0 with a plan, 1 with an error reply, 2 when the planner did not answer.
pub async fn run(args: &NodeArgs, plan: &PlanArgs) -> Result<ExitCode, String> {
    let mut request = request_options(plan);
    let inline = match &plan.id {
        Some(id) => {
            request.task_id = id.clone();
            None
        }
        None => Some(inline_task(plan)?),
    };
    if let Some((msg, _)) = &inline {
        request.use_inline_task = true;
        request.task_id = msg.id.clone();
        request.task = msg.clone();
    }
    let mut ros = RosNode::start(args, &format!("fhrc_cli_{}", std::process::id()))
        .map_err(|e| e.to_string())?;
    let client = create_client::<Request, Response>(&mut ros.node, ros.mapping, names::PLAN)
        .map_err(|e| e.to_string())?;
    let options = CallOptions {
        discovery_timeout: Duration::from_secs(15),
        attempt_timeout: Duration::from_secs_f64(plan.timeout.max(1.0)),
        attempts: 1,
        ..CallOptions::default()
    };
    let get_task = create_client::<GetTaskRequest, GetTaskResponse>(
        &mut ros.node,
        ros.mapping,
        names::GET_TASK,
    )
    .map_err(|e| e.to_string())?;
    let reply = call(&ros.node, &client, request, options).await;
    let view = match (&inline, reply.as_ref().ok(), plan.svg.is_some()) {
        (Some((_, view)), _, _) => Some(Ok(view.clone())),
        (None, Some(r), true) if r.error_code == Response::ERROR_NONE => {
            let id = plan.id.as_deref().unwrap_or_default();
            Some(published_task(&ros.node, &get_task, id).await)
        }
        _ => None,
    };
    drop((client, get_task));
    let reply = match reply {
        Ok(reply) => reply,
        Err(e) => {
            ros.shutdown().await;
            return Err(format!(
                "{}: {e}: is operation_graph_planner running?",
                names::PLAN
            ));
        }
    };
    let code = report(&reply, plan, view.transpose()?);
    let code = match code {
        Ok(_) if plan.run.execute && reply.error_code == Response::ERROR_NONE => {
            crate::execute::run(&mut ros, reply.plan, &plan.run)
                .await
                .map(|result| {
                    if result.error_code == 0 {
                        ExitCode::SUCCESS
                    } else {
                        ExitCode::from(1)
                    }
                })
        }
        other => other,
    };
    ros.shutdown().await;
    code
}

fn request_options(plan: &PlanArgs) -> Request {
    Request {
        planner: match plan.planner {
            PlannerArg::MinChanges => Request::PLANNER_MIN_CHANGES,
            PlannerArg::Greedy => Request::PLANNER_GREEDY,
            PlannerArg::Random => Request::PLANNER_RANDOM,
            PlannerArg::FirstStable => Request::PLANNER_FIRST_STABLE,
        },
        contact_mode: match plan.contacts {
            ContactsArg::Grasps => Request::CONTACTS_GRASPS,
            ContactsArg::Environment => Request::CONTACTS_ENVIRONMENT,
        },
        environment: plan.environment.clone().unwrap_or_default(),
        sample_count: plan.samples,
        seed: plan.seed,
        timeout: plan.timeout,
        optimise_comfort: plan.comfort,
        plan_motions: plan.motions || plan.run.execute,
        person: person(plan),
        ..Default::default()
    }
}

/// The person of `--height`, `--mass` and `--left-handed`, standing where the optimiser's default
/// person stands; height and mass 0 (the optimiser's default person) without them.
fn person(plan: &PlanArgs) -> fhrc_msgs::msg::Person {
    let (Some(height), Some(mass)) = (plan.height, plan.mass) else {
        return fhrc_msgs::msg::Person::default();
    };
    let average = fhrc_core::comfort::Person::average();
    fhrc_msgs::msg::Person {
        height,
        mass,
        handedness: if plan.left_handed {
            fhrc_msgs::msg::Person::HAND_LEFT
        } else {
            fhrc_msgs::msg::Person::HAND_RIGHT
        },
        standing_area_min: fhrc_ros::convert::point_to_msg(&average.area_min),
        standing_area_max: fhrc_ros::convert::point_to_msg(&average.area_max),
    }
}

fn inline_task(plan: &PlanArgs) -> Result<(fhrc_msgs::msg::ForcefulTask, TaskView), String> {
    let source = TaskSource {
        file: plan.file.clone(),
        pattern: plan.pattern.clone(),
        params: plan.params.clone(),
        seed: plan.pattern_seed,
    };
    let msg = crate::commands::load_task(&source)?;
    let task =
        task_from_msg(&msg, &fhrc_core::task::TaskLimits::default()).map_err(|e| e.to_string())?;
    let library = config::operation_library(std::path::Path::new(""))
        .unwrap_or_else(|_| OperationLibrary::thesis());
    let modelled = model_task(&task, &library).map_err(|e| e.to_string())?;
    let view = TaskView {
        object: task.object.clone(),
        operations: modelled.operations,
    };
    Ok((task_to_msg(&task, Default::default()), view))
}

async fn published_task(
    node: &ros2_client::Node,
    client: &ros2_client::Client<GetTaskRequest, GetTaskResponse>,
    id: &str,
) -> Result<TaskView, String> {
    let reply = call(
        node,
        client,
        GetTaskRequest {
            task_id: id.to_owned(),
        },
        CallOptions::default(),
    )
    .await
    .map_err(|e| format!("{}: {e}", names::GET_TASK))?;
    if !reply.found {
        return Err(reply.message);
    }
    let object = object_from_msg(&reply.task.object).map_err(|e| e.to_string())?;
    let operations = reply
        .task
        .operations
        .iter()
        .enumerate()
        .map(|(i, op)| modelled_operation_from_msg(op, &format!("operations[{i}]")))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| e.to_string())?;
    Ok(TaskView { object, operations })
}

fn report(reply: &Response, plan: &PlanArgs, view: Option<TaskView>) -> Result<ExitCode, String> {
    if plan.json {
        println!(
            "{}",
            serde_json::to_string_pretty(reply).map_err(|e| e.to_string())?
        );
    } else {
        print_plan(reply);
    }
    if reply.error_code != Response::ERROR_NONE {
        return Ok(ExitCode::from(1));
    }
    if let (Some(path), Some(view)) = (&plan.svg, view) {
        let svg = fhrc_ros::plan_picture::plan_svg(&reply.plan, &view.object, &view.operations)?;
        std::fs::write(path, svg).map_err(|e| format!("writing {}: {e}", path.display()))?;
        if !plan.json {
            println!("picture: {}", path.display());
        }
    }
    Ok(ExitCode::SUCCESS)
}

fn print_plan(reply: &Response) {
    if reply.error_code != Response::ERROR_NONE {
        println!(
            "no plan (error_code {}): {}",
            reply.error_code, reply.message
        );
        return;
    }
    let plan = &reply.plan;
    println!("task {}: {}", plan.task_id, reply.message);
    for (k, step) in plan.steps.iter().enumerate() {
        let configuration = &plan.configurations[step.configuration_index as usize];
        println!(
            "  q{} [{}] operations {:?}",
            k + 1,
            configuration.id,
            step.operation_indices
        );
        println!("      {}", step.instruction);
        if step.comfort_optimised {
            let body = &step.human_body_pose.position;
            println!(
                "      comfort: muscular {:.2}, peripersonal {:.3} m; the person stands at ({:.2}, {:.2})",
                step.muscular_comfort, step.peripersonal_comfort, body.x, body.y
            );
        }
    }
    for t in &plan.transitions {
        let from = if t.from_start {
            "start".to_owned()
        } else {
            format!("q{}", t.from_step + 1)
        };
        println!(
            "  {from} -> q{}: {} gripper moves, {} contact changes{}",
            t.to_step + 1,
            t.gripper_moves,
            t.contact_changes,
            motion_summary(t)
        );
    }
    let layers: Vec<String> = plan
        .layer_names
        .iter()
        .zip(&plan.layer_times)
        .map(|(n, t)| format!("{n} {t:.3} s"))
        .collect();
    println!(
        "  regrasps {}, configuration changes {}; {}",
        plan.regrasp_count,
        plan.configuration_changes,
        layers.join(", ")
    );
}

/// ", motion 4.2 s (43 points, 2 gripper events)" for a transition with a trajectory.
fn motion_summary(t: &fhrc_msgs::msg::Transition) -> String {
    let Some(last) = t.trajectory.points.last() else {
        return String::new();
    };
    let seconds =
        f64::from(last.time_from_start.sec) + f64::from(last.time_from_start.nanosec) * 1e-9;
    format!(
        ", motion {seconds:.1} s ({} points, {} gripper events)",
        t.trajectory.points.len(),
        t.gripper_events.len()
    )
}
