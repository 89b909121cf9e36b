//! One `/fhrc/plan_regrasp` request: convert and check the message, plan with
//! `fhrc_core::regrasp::plan_regrasp`, and answer with the trajectory of both arms, the gripper
//! events and the manifold intersections passed through, or an error code that says why not.
use std::sync::{Arc, Mutex};
use std::time::Instant;

use fhrc_core::experiments::CollisionFilter;
use fhrc_core::regrasp::{
    GravityHold, RegraspError, RegraspPlan, RegraspScene, RegraspSettings, RegraspState, concat,
    plan_regrasp, split,
};
use fhrc_core::robot::collision::{AllowedCollisions, Environment};
use fhrc_core::robot::{ARM_DOF, RobotModel};
use fhrc_core::stability::Side;
use fhrc_core::task::ObjectDescription;
use fhrc_msgs::msg::Configuration;
use fhrc_msgs::srv::{PlanRegraspRequest as Request, PlanRegraspResponse as Response};
use fhrc_ros::config;
use fhrc_ros::convert::{
    BaxterArms, Thinning, bimanual_joint_names, gripper_event_to_msg, object_from_msg,
    pose_from_msg, pose_to_msg, trajectory_to_msg,
};
use fhrc_ros::startup::{StartError, entity_error};
use nalgebra::Isometry3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::settings::Settings;

/// An error reply: code and message.
type Failure = (u16, String);

/// Baxter's neutral arm pose: where a free arm given without joints is taken to be.
const NEUTRAL: [f64; ARM_DOF] = fhrc_core::regrasp::NEUTRAL_ARM;

/// The scene of the last request, reused while the object and the environment stay the same.
struct CachedScene {
    object: ObjectDescription,
    environment: String,
    scene: Arc<RegraspScene>,
}

/// What the node prepares once: Baxter and its collision pairs.
pub struct RegraspService {
    model: RobotModel,
    allowed: AllowedCollisions,
    arms: BaxterArms,
    settings: Settings,
    cache: Mutex<Option<CachedScene>>,
}

impl RegraspService {
    /// Loads the robot and checks `settings`.
    pub fn new(settings: Settings) -> Result<Self, StartError> {
        settings
            .regrasp
            .validate()
            .map_err(|e| entity_error("regrasp", e))?;
        let model = RobotModel::baxter().map_err(|e| entity_error("the robot model", e))?;
        let arms = BaxterArms::new(&model).map_err(|e| entity_error("the arm chains", e))?;
        let allowed = config::allowed_collisions()?;
        Ok(Self {
            model,
            allowed,
            arms,
            settings,
            cache: Mutex::new(None),
        })
    }

    /// The reply to `request` (never panics on bad input: an error code and message instead).
    pub fn answer(&self, request: &Request) -> Response {
        let started = Instant::now();
        let mut response = self
            .solve(request)
            .unwrap_or_else(|(code, message)| Response {
                error_code: code,
                message,
                ..Default::default()
            });
        response.planning_time = started.elapsed().as_secs_f64();
        response
    }

    fn solve(&self, request: &Request) -> Result<Response, Failure> {
        let object = object_from_msg(&request.object).map_err(bad)?;
        let settings = self.request_settings(request)?;
        let scene = self.scene(&object, &request.environment)?;
        let mut rng = ChaCha8Rng::seed_from_u64(request.seed);
        let start = self.state_from_msg(&scene, &request.start, "start", &mut rng)?;
        let goal = self.state_from_msg(&scene, &request.goal, "goal", &mut rng)?;
        let plan = plan_regrasp(&scene, &start, &goal, &settings, &mut rng).map_err(failure)?;
        Ok(self.response(&plan))
    }

    /// The configured settings with the request's non-zero fields.
    fn request_settings(&self, request: &Request) -> Result<RegraspSettings, Failure> {
        let limits = &self.settings;
        let mut settings = limits.regrasp;
        if request.max_attempts > 0 {
            settings.max_attempts = request.max_attempts.min(limits.max_attempts) as usize;
        }
        if request.intersection_samples > 0 {
            let k = request
                .intersection_samples
                .min(limits.max_intersection_samples);
            settings.intersection.samples = k as usize;
        }
        let timeout = request.timeout;
        if timeout != 0.0 {
            if !(timeout.is_finite() && timeout > 0.0 && timeout <= limits.max_timeout) {
                return Err(bad_request(format!(
                    "timeout {timeout} s: must be 0 (the default) or in (0, {}] s",
                    limits.max_timeout
                )));
            }
            settings.time_budget = timeout;
        }
        Ok(settings)
    }

    fn scene(
        &self,
        object: &ObjectDescription,
        environment: &str,
    ) -> Result<Arc<RegraspScene>, Failure> {
        let mut cache = self.cache.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(cached) = cache.as_ref()
            && cached.object == *object
            && cached.environment == environment
        {
            return Ok(Arc::clone(&cached.scene));
        }
        let obstacles: Environment = if environment.is_empty() {
            CollisionFilter::empty_environment()
        } else {
            config::environment(environment)
                .map_err(|e| bad_request(format!("environment {environment:?}: {e}")))?
        };
        let hold = GravityHold::thesis(object.clone());
        let scene = RegraspScene::new(
            &self.model,
            &self.allowed,
            &obstacles,
            hold,
            self.settings.padding,
        )
        .map_err(failure)?;
        let scene = Arc::new(scene);
        *cache = Some(CachedScene {
            object: object.clone(),
            environment: environment.to_owned(),
            scene: Arc::clone(&scene),
        });
        Ok(scene)
    }

    /// The regrasp state of `msg`: grasps only (no press, no environment contact), each grasping
    /// arm's joints given or solved by IK, each free arm's given or neutral; the grippers on
    /// their grasps.
    fn state_from_msg(
        &self,
        scene: &RegraspScene,
        msg: &Configuration,
        field: &str,
        rng: &mut ChaCha8Rng,
    ) -> Result<RegraspState, Failure> {
        if !msg.environment_contacts.is_empty() {
            return Err(unknown_grasp(format!(
                "{field}: environment contacts; regrasps are planned in the air, grasps only"
            )));
        }
        let object_pose =
            pose_from_msg(&msg.object_pose, &format!("{field}.object_pose")).map_err(bad)?;
        let left = grasp_of(msg.left_mode, &msg.left_grasp, &format!("{field}.left"))?;
        let right = grasp_of(msg.right_mode, &msg.right_grasp, &format!("{field}.right"))?;
        if left.is_none() && right.is_none() {
            return Err(unknown_grasp(format!(
                "{field}: no gripper grasps the object"
            )));
        }
        let given = self.joints_of(msg, field)?;
        let mut arms = [NEUTRAL; 2];
        for (i, (side, grasp)) in [(Side::Left, left), (Side::Right, right)]
            .into_iter()
            .enumerate()
        {
            arms[i] = match (given[i], grasp) {
                (Some(q), _) => q,
                (None, None) => NEUTRAL,
                (None, Some(g)) => solve_arm(scene, side, &(object_pose * g), field, rng)?,
            };
        }
        let state = RegraspState {
            object_pose,
            joints: concat(&arms[0], &arms[1]),
            left,
            right,
        };
        self.check_on_grasps(&state, field)?;
        Ok(state)
    }

    /// Each arm's seven joints when all are given, `None` when none are.
    fn joints_of(
        &self,
        msg: &Configuration,
        field: &str,
    ) -> Result<[Option<[f64; ARM_DOF]>; 2], Failure> {
        if msg.joint_names.len() != msg.joint_positions.len() {
            return Err(bad_request(format!(
                "{field}: {} joint names but {} positions",
                msg.joint_names.len(),
                msg.joint_positions.len()
            )));
        }
        for (name, value) in msg.joint_names.iter().zip(&msg.joint_positions) {
            let known = [Side::Left, Side::Right]
                .iter()
                .any(|s| self.arms.joint_names(*s).contains(name));
            if !known {
                return Err(bad_request(format!("{field}: unknown joint {name:?}")));
            }
            if !value.is_finite() {
                return Err(bad_request(format!("{field}: joint {name} is not finite")));
            }
        }
        let arm = |side: Side| -> Result<Option<[f64; ARM_DOF]>, Failure> {
            let names = self.arms.joint_names(side);
            let found: Vec<f64> = names
                .iter()
                .filter_map(|n| {
                    let i = msg.joint_names.iter().position(|m| m == n)?;
                    Some(msg.joint_positions[i])
                })
                .collect();
            match found.len() {
                0 => Ok(None),
                ARM_DOF => Ok(Some(std::array::from_fn(|i| found[i]))),
                n => Err(bad_request(format!(
                    "{field}: {n} of the {} arm's {ARM_DOF} joints",
                    side.name()
                ))),
            }
        };
        Ok([arm(Side::Left)?, arm(Side::Right)?])
    }

    /// Every grasping gripper within the planner's tolerance of its grasp.
    fn check_on_grasps(&self, state: &RegraspState, field: &str) -> Result<(), Failure> {
        let (left, right) = split(&state.joints);
        let tolerance = self.settings.regrasp.grasp_tolerance;
        for (side, q) in [(Side::Left, left), (Side::Right, right)] {
            let Some(grasp) = state.grasp(side) else {
                continue;
            };
            let gripper = self
                .arms
                .gripper_state(side, &q)
                .map_err(|e| bad_request(format!("{field}: {e}")))?;
            let target = state.object_pose * grasp;
            let error = (gripper.pose.translation.vector - target.translation.vector).norm();
            if error > tolerance {
                return Err(unknown_grasp(format!(
                    "{field}: the {} gripper is {error:.4} m from its grasp (at most {tolerance} m)",
                    side.name()
                )));
            }
        }
        Ok(())
    }

    fn response(&self, plan: &RegraspPlan) -> Response {
        let names = bimanual_joint_names(&self.arms);
        let thinning = Thinning {
            period: self.settings.reply_period,
            max_points: self.settings.max_reply_points,
            accelerations: true,
        };
        let trajectory = trajectory_to_msg(&plan.trajectory, &plan.events, &names, &thinning);
        let waypoints = plan
            .waypoints
            .iter()
            .enumerate()
            .map(|(i, w)| state_to_msg(w, &format!("waypoint-{i}"), &names))
            .collect();
        let times = plan.times;
        Response {
            error_code: Response::ERROR_NONE,
            message: format!(
                "regrasp planned: {} grasps, {} gripper events, {:.2} s of motion; attempts {}, planning {:.3} s (graph {:.4} s, sampling {:.3} s, motion {:.3} s)",
                plan.grasps.len(),
                plan.events.len(),
                plan.trajectory.duration(),
                plan.attempts,
                times.total,
                times.graph,
                times.sampling,
                times.motion
            ),
            trajectory,
            gripper_events: plan.events.iter().map(gripper_event_to_msg).collect(),
            waypoints,
            planning_time: 0.0,
        }
    }
}

fn grasp_of(
    mode: u8,
    pose: &fhrc_msgs::geometry_msgs::Pose,
    field: &str,
) -> Result<Option<Isometry3<f64>>, Failure> {
    match mode {
        Configuration::ARM_FREE => Ok(None),
        Configuration::ARM_GRASP => pose_from_msg(pose, &format!("{field}_grasp"))
            .map(Some)
            .map_err(bad),
        Configuration::ARM_PRESS => Err(unknown_grasp(format!(
            "{field}_mode: a press; regrasps are planned between grasps only"
        ))),
        other => Err(bad_request(format!(
            "{field}_mode {other} is not ARM_FREE, ARM_GRASP or ARM_PRESS"
        ))),
    }
}

fn solve_arm(
    scene: &RegraspScene,
    side: Side,
    target: &Isometry3<f64>,
    field: &str,
    rng: &mut ChaCha8Rng,
) -> Result<[f64; ARM_DOF], Failure> {
    let solver = match side {
        Side::Left => scene.ik().left(),
        Side::Right => scene.ik().right(),
    };
    solver
        .solve(target, Some(&NEUTRAL), rng)
        .map(|s| s.q)
        .map_err(|e| {
            (
                Response::ERROR_UNREACHABLE,
                format!(
                    "{field}: the {} gripper cannot reach its grasp: {e}",
                    side.name()
                ),
            )
        })
}

fn state_to_msg(state: &RegraspState, id: &str, names: &[String]) -> Configuration {
    let mode =
        |g: Option<Isometry3<f64>>| g.map_or(Configuration::ARM_FREE, |_| Configuration::ARM_GRASP);
    let pose = |g: Option<Isometry3<f64>>| g.map(|g| pose_to_msg(&g)).unwrap_or_default();
    Configuration {
        id: id.to_owned(),
        object_pose: pose_to_msg(&state.object_pose),
        joint_names: names.to_vec(),
        joint_positions: state.joints.to_vec(),
        left_mode: mode(state.left),
        right_mode: mode(state.right),
        left_grasp: pose(state.left),
        right_grasp: pose(state.right),
        environment_contacts: Vec::new(),
    }
}

fn failure(error: RegraspError) -> Failure {
    let code = match &error {
        RegraspError::StartInvalid => Response::ERROR_START_INVALID,
        RegraspError::GoalInvalid => Response::ERROR_GOAL_INVALID,
        RegraspError::StartMismatch { .. } => Response::ERROR_UNKNOWN_GRASP,
        RegraspError::NoGraspSequence => Response::ERROR_NO_GRASP_SEQUENCE,
        RegraspError::NoRegrasp { reason, .. } if reason.contains("intersection") => {
            Response::ERROR_NO_INTERSECTION
        }
        RegraspError::NoRegrasp { .. } => Response::ERROR_MOTION_FAILED,
        RegraspError::Timeout { .. } => Response::ERROR_TIMEOUT,
        RegraspError::BadInput { .. }
        | RegraspError::BadSetting { .. }
        | RegraspError::Robot(_)
        | RegraspError::Collision(_)
        | RegraspError::Stability(_) => Response::ERROR_BAD_REQUEST,
        _ => Response::ERROR_INTERNAL,
    };
    (code, error.to_string())
}

fn bad(error: impl std::fmt::Display) -> Failure {
    bad_request(error.to_string())
}

fn bad_request(message: String) -> Failure {
    (Response::ERROR_BAD_REQUEST, message)
}

fn unknown_grasp(message: String) -> Failure {
    (Response::ERROR_UNKNOWN_GRASP, message)
}
