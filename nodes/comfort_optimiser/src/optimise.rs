//! One `/fhrc/optimise_comfort` request: convert and check the message, plan with
//! `fhrc_core::comfort::plan_comfort`, and answer with the pose, the configuration, the person's
//! posture, the comfort values and the stability verdict.
use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::Instant;

use fhrc_core::comfort::{
    ComfortError, ComfortPlan, ComfortPlannerKind, ComfortQuery, ComfortScene, ComfortWeights,
    HUMAN_JOINTS, Hand, HeldGrasps, HumanArm, HumanModelSettings, HumanStrength, Person,
    plan_comfort, start_of,
};
use fhrc_core::graph::Candidate;
use fhrc_core::robot::RobotModel;
use fhrc_core::robot::collision::AllowedCollisions;
use fhrc_core::stability::{CheckOptions, GripLimits, Side};
use fhrc_core::task::{ModelledOperation, ObjectDescription};
use fhrc_msgs::msg::Person as PersonMsg;
use fhrc_msgs::srv::{OptimiseComfortRequest as Request, OptimiseComfortResponse as Response};
use fhrc_ros::config;
use fhrc_ros::convert::{
    BaxterArms, candidate_from_msg, candidate_to_msg, modelled_operation_from_msg, object_from_msg,
    point_from_msg, pose_to_msg,
};
use fhrc_ros::startup::{StartError, entity_error};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::settings::Settings;

/// An error reply: code and message.
type Failure = (u16, String);

/// The scene of the last request, reused while the object and the person stay the same.
struct CachedScene {
    object: ObjectDescription,
    person: Person,
    scene: Arc<ComfortScene>,
}

/// What the node prepares once: Baxter, its collision pairs, the body model and strength data.
pub struct ComfortService {
    model: RobotModel,
    allowed: AllowedCollisions,
    arms: BaxterArms,
    human_model: HumanModelSettings,
    strength: HumanStrength,
    limits: GripLimits,
    settings: Settings,
    cache: Mutex<Option<CachedScene>>,
}

impl ComfortService {
    /// Loads the robot, the body model and the strength data named by `settings`.
    pub fn new(settings: Settings) -> Result<Self, StartError> {
        let limits = settings.grip_limits.limits();
        limits
            .validate()
            .map_err(|e| entity_error("grip_limits", e))?;
        settings
            .search
            .validate()
            .map_err(|e| entity_error("search", e))?;
        let model = RobotModel::baxter().map_err(|e| entity_error("the robot model", e))?;
        let arms = BaxterArms::new(&model).map_err(|e| entity_error("the arm chains", e))?;
        let allowed = config::allowed_collisions()?;
        let human_model = load(&settings.human_model_file, "human_model.yaml", |text| {
            HumanModelSettings::from_yaml_str(text)
        })?;
        let strength = load(&settings.strength_file, "human_strength.yaml", |text| {
            HumanStrength::from_yaml_str(text)
        })?;
        settings
            .default_person
            .person()
            .validate()
            .map_err(|e| entity_error("default_person", e))?;
        Ok(Self {
            model,
            allowed,
            arms,
            human_model,
            strength,
            limits,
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
        let operation =
            modelled_operation_from_msg(&request.operation, "operation").map_err(bad)?;
        let also = self.also_stable(request)?;
        let candidate =
            candidate_from_msg(&request.configuration, "configuration", &self.arms).map_err(bad)?;
        let grasps = HeldGrasps::of_candidate(&candidate).map_err(failure)?;
        let person = self.person(&request.person)?;
        let weights = weights(request)?;
        let planner = ComfortPlannerKind::from_code(request.planner).ok_or_else(|| {
            bad_request(format!(
                "planner {} is not PLANNER_COMFORT, PLANNER_MUSCULAR, PLANNER_PERIPERSONAL or PLANNER_RANDOM",
                request.planner
            ))
        })?;
        let scene = self.scene(&object, &person)?;
        let mut search = self.settings.search.clone();
        if request.starts > 0 {
            search.starts = request.starts.min(self.settings.max_starts) as usize;
        }
        let query = ComfortQuery {
            operation: &operation,
            also_stable: &also,
            grasps,
            start: Some(start_of(&candidate)),
            weights,
            planner,
        };
        let mut rng = ChaCha8Rng::seed_from_u64(request.seed);
        let plan = plan_comfort(&scene, &query, &search, &mut rng).map_err(failure)?;
        Ok(self.response(&plan, &candidate, &person, planner))
    }

    fn also_stable(&self, request: &Request) -> Result<Vec<ModelledOperation>, Failure> {
        if request.also_stable_for.len() > self.settings.max_operations {
            return Err(bad_request(format!(
                "also_stable_for has {} operations, at most {} are accepted",
                request.also_stable_for.len(),
                self.settings.max_operations
            )));
        }
        request
            .also_stable_for
            .iter()
            .enumerate()
            .map(|(i, op)| modelled_operation_from_msg(op, &format!("also_stable_for[{i}]")))
            .collect::<Result<_, _>>()
            .map_err(bad)
    }

    /// The person of the message; height and mass 0 mean the configured default person.
    fn person(&self, msg: &PersonMsg) -> Result<Person, Failure> {
        if msg.height == 0.0 && msg.mass == 0.0 {
            return Ok(self.settings.default_person.person());
        }
        let hand = match msg.handedness {
            PersonMsg::HAND_RIGHT => Hand::Right,
            PersonMsg::HAND_LEFT => Hand::Left,
            other => {
                return Err(bad_request(format!(
                    "person.handedness {other} is not HAND_RIGHT (0) or HAND_LEFT (1)"
                )));
            }
        };
        let person = Person {
            height: msg.height,
            mass: msg.mass,
            hand,
            area_min: point_from_msg(&msg.standing_area_min, "person.standing_area_min")
                .map_err(bad)?,
            area_max: point_from_msg(&msg.standing_area_max, "person.standing_area_max")
                .map_err(bad)?,
        };
        person.validate().map_err(failure)?;
        Ok(person)
    }

    fn scene(
        &self,
        object: &ObjectDescription,
        person: &Person,
    ) -> Result<Arc<ComfortScene>, Failure> {
        let mut cache = self.cache.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(cached) = cache.as_ref()
            && cached.object == *object
            && cached.person == *person
        {
            return Ok(Arc::clone(&cached.scene));
        }
        let human = HumanArm::new(person, &self.human_model, &self.strength).map_err(failure)?;
        let scene = ComfortScene::new(
            &self.model,
            &self.allowed,
            human,
            object,
            self.limits,
            CheckOptions::default(),
        )
        .map_err(failure)?;
        let scene = Arc::new(scene);
        *cache = Some(CachedScene {
            object: object.clone(),
            person: person.clone(),
            scene: Arc::clone(&scene),
        });
        Ok(scene)
    }

    fn response(
        &self,
        plan: &ComfortPlan,
        candidate: &Candidate,
        person: &Person,
        planner: ComfortPlannerKind,
    ) -> Response {
        let mut moved = candidate.clone();
        moved.object_pose = plan.object_pose;
        for (side, q) in &plan.joints {
            match side {
                Side::Left => moved.left.joints = Some(*q),
                Side::Right => moved.right.joints = Some(*q),
            }
        }
        Response {
            error_code: Response::ERROR_NONE,
            message: format!(
                "{} planner: muscular comfort {:.2}, peripersonal {:.3} m, comfort {:.2}, {} ({} candidates; {})",
                planner.name(),
                plan.muscular,
                plan.peripersonal,
                plan.comfort,
                if plan.verdict.is_stable() {
                    "stable"
                } else {
                    "NOT stable"
                },
                plan.evaluations,
                plan.dropped
            ),
            object_pose: pose_to_msg(&plan.object_pose),
            configuration: candidate_to_msg(&moved, &self.arms),
            human_body_pose: pose_to_msg(&plan.body.isometry(person.floor())),
            human_joint_names: HUMAN_JOINTS.iter().map(|n| (*n).to_owned()).collect(),
            human_joint_positions: plan.human_joints.to_vec(),
            tool_roll: plan.tool_roll,
            muscular_comfort: plan.muscular,
            peripersonal_comfort: plan.peripersonal,
            comfort: plan.comfort,
            stable: plan.verdict.is_stable(),
            stability_margin: plan.verdict.margin().unwrap_or(f64::NAN),
            evaluations: u32::try_from(plan.evaluations).unwrap_or(u32::MAX),
            planning_time: 0.0,
        }
    }
}

fn weights(request: &Request) -> Result<ComfortWeights, Failure> {
    let weights = if request.muscular_weight == 0.0 && request.peripersonal_weight == 0.0 {
        ComfortWeights::default()
    } else {
        ComfortWeights {
            muscular: request.muscular_weight,
            peripersonal: request.peripersonal_weight,
        }
    };
    weights.validate().map_err(failure)?;
    Ok(weights)
}

fn load<T>(
    file: &Path,
    default_name: &str,
    parse: impl Fn(&str) -> Result<T, ComfortError>,
) -> Result<T, StartError> {
    let path = if file.as_os_str().is_empty() {
        config::config_dir().join(default_name)
    } else {
        file.to_path_buf()
    };
    let text = config::read_text(&path)?;
    parse(&text).map_err(|e| entity_error(&path.display().to_string(), e))
}

fn failure(error: ComfortError) -> Failure {
    let code = match error {
        ComfortError::Infeasible(_) => Response::ERROR_INFEASIBLE,
        ComfortError::Invalid { .. } | ComfortError::Robot(_) | ComfortError::Stability(_) => {
            Response::ERROR_BAD_REQUEST
        }
    };
    (code, error.to_string())
}

fn bad(error: impl std::fmt::Display) -> Failure {
    bad_request(error.to_string())
}

fn bad_request(message: String) -> Failure {
    (Response::ERROR_BAD_REQUEST, message)
}
