//! Answering `/fhrc/check_stability`: convert the batch, run the grasp LPs (Eq. 4.2) and the
//! contact QPs (Eq. 4.3, with or without containment, Algorithms 3 and 4), and flatten the matrix.
use std::time::Instant;

use fhrc_core::stability::{
    CheckOptions, ContactConfiguration, ContainmentTolerance, DEFAULT_PYRAMID_SIDES, FindStrategy,
    FrictionModel, GraspConfiguration, GripLimits, StabilityMatrix, check_batch,
    check_contact_batch,
};
use fhrc_core::task::{ForceModel, ModelledOperation, ObjectDescription, TaskLimits};
use fhrc_msgs::srv::{CheckStabilityRequest as Request, CheckStabilityResponse as Response};
use fhrc_ros::convert::{
    BaxterArms, ConversionError, ConversionErrorKind, StabilityInput, modelled_operation_from_msg,
    object_from_msg, stability_input_from_msg,
};
use rand::SeedableRng;

use crate::settings::Settings;

/// The seed of Algorithm 4's random choices (the verdicts do not depend on it).
const CONTAINMENT_SEED: u64 = 0x5eed;

/// The service's state: the arm chains and the settings.
#[derive(Debug)]
pub struct StabilityService {
    arms: BaxterArms,
    limits: GripLimits,
    settings: Settings,
}

struct Batch {
    object: ObjectDescription,
    operations: Vec<ModelledOperation>,
    grasps: Vec<(usize, GraspConfiguration)>,
    contacts: Vec<(usize, ContactConfiguration)>,
    options: CheckOptions,
}

impl StabilityService {
    /// The service for these arms and settings.
    pub fn new(arms: BaxterArms, settings: Settings) -> Self {
        Self {
            arms,
            limits: settings.grip_limits.limits(),
            settings,
        }
    }

    /// Answers one request; bad input gets an error code and a message naming the field.
    pub fn answer(&self, request: &Request) -> Response {
        let started = Instant::now();
        let result = self
            .check_size(request)
            .and_then(|()| self.batch(request))
            .and_then(|batch| self.run(&batch, request));
        let mut response = match result {
            Ok(response) => response,
            Err((code, message)) => Response {
                error_code: code,
                message,
                ..Default::default()
            },
        };
        response.solve_time = started.elapsed().as_secs_f64();
        response
    }

    fn check_size(&self, request: &Request) -> Result<(), (u16, String)> {
        let (c, o) = (request.configurations.len(), request.operations.len());
        let s = &self.settings;
        if c > s.max_configurations || o > s.max_operations || c.saturating_mul(o) > s.max_entries {
            return Err((
                Response::ERROR_TOO_LARGE,
                format!(
                    "{c} configurations x {o} operations exceed the limits ({} configurations, {} operations, {} entries): split the batch into several requests",
                    s.max_configurations, s.max_operations, s.max_entries
                ),
            ));
        }
        Ok(())
    }

    fn batch(&self, request: &Request) -> Result<Batch, (u16, String)> {
        let object = object_from_msg(&request.object).map_err(conversion)?;
        object
            .validate(&TaskLimits::default())
            .map_err(|e| (Response::ERROR_BAD_REQUEST, e.to_string()))?;
        let operations = request
            .operations
            .iter()
            .enumerate()
            .map(|(i, op)| modelled_operation_from_msg(op, &format!("operations[{i}]")))
            .collect::<Result<Vec<_>, _>>()
            .map_err(conversion)?;
        let (mut grasps, mut contacts) = (Vec::new(), Vec::new());
        for (i, msg) in request.configurations.iter().enumerate() {
            match stability_input_from_msg(
                msg,
                &format!("configurations[{i}]"),
                &self.arms,
                &object,
            )
            .map_err(conversion)?
            {
                StabilityInput::Grasp(config) => grasps.push((i, config)),
                StabilityInput::Contact(config) => contacts.push((i, config)),
            }
        }
        Ok(Batch {
            object,
            operations,
            grasps,
            contacts,
            options: options(request)?,
        })
    }

    fn run(&self, batch: &Batch, request: &Request) -> Result<Response, (u16, String)> {
        let stability =
            |e: fhrc_core::stability::StabilityError| (Response::ERROR_BAD_REQUEST, e.to_string());
        let grasp_configs: Vec<_> = batch.grasps.iter().map(|(_, c)| c.clone()).collect();
        let grasp = check_batch(
            &batch.object,
            &grasp_configs,
            &batch.operations,
            &self.limits,
            &batch.options,
        )
        .map_err(stability)?;
        let contact_configs: Vec<_> = batch.contacts.iter().map(|(_, c)| c.clone()).collect();
        let strategy = if request.use_containment {
            FindStrategy::Containment(ContainmentTolerance::default())
        } else {
            FindStrategy::Naive
        };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(CONTAINMENT_SEED);
        let contact = check_contact_batch(
            &batch.object,
            &contact_configs,
            &batch.operations,
            &self.limits,
            &batch.options,
            strategy,
            &mut rng,
        )
        .map_err(stability)?;
        let rows = request.configurations.len();
        Ok(merge(
            rows,
            batch.operations.len(),
            [
                (rows_of(&batch.grasps), &grasp),
                (rows_of(&batch.contacts), &contact),
            ],
        ))
    }
}

fn rows_of<T>(configs: &[(usize, T)]) -> Vec<usize> {
    configs.iter().map(|(row, _)| *row).collect()
}

fn options(request: &Request) -> Result<CheckOptions, (u16, String)> {
    let force_model = match request.force_model {
        Request::MODEL_CONIC => ForceModel::Conic,
        Request::MODEL_IDEALIZED => ForceModel::Idealized,
        other => {
            return Err((
                Response::ERROR_BAD_REQUEST,
                format!("force_model {other} is not MODEL_CONIC (0) or MODEL_IDEALIZED (1)"),
            ));
        }
    };
    let friction_model = match request.friction_model {
        Request::FRICTION_CONE => FrictionModel::Cone,
        Request::FRICTION_PYRAMID => {
            let sides = if request.pyramid_sides == 0 {
                DEFAULT_PYRAMID_SIDES
            } else {
                request.pyramid_sides as usize
            };
            FrictionModel::Pyramid { sides }
        }
        other => {
            return Err((
                Response::ERROR_BAD_REQUEST,
                format!("friction_model {other} is not FRICTION_CONE (0) or FRICTION_PYRAMID (1)"),
            ));
        }
    };
    let options = CheckOptions {
        force_model,
        include_gravity: !request.ignore_gravity,
        arm_gravity: request.arm_gravity,
        friction_model,
        ..CheckOptions::default()
    };
    options
        .validate()
        .map_err(|e| (Response::ERROR_BAD_REQUEST, e.to_string()))?;
    Ok(options)
}

fn conversion(error: ConversionError) -> (u16, String) {
    let code = match error.kind {
        ConversionErrorKind::UnknownName => Response::ERROR_UNKNOWN_FRAME,
        _ => Response::ERROR_BAD_REQUEST,
    };
    (code, error.message)
}

fn merge(rows: usize, operations: usize, parts: [(Vec<usize>, &StabilityMatrix); 2]) -> Response {
    let n = rows * operations;
    let mut response = Response {
        message: format!("checked {rows} configurations x {operations} operations"),
        num_configurations: rows as u32,
        num_operations: operations as u32,
        stable: vec![false; n],
        margin: vec![f64::NAN; n],
        failing_primitive: vec![-1; n],
        ..Default::default()
    };
    for (configs, matrix) in parts {
        for (local, row) in configs.iter().enumerate() {
            for o in 0..operations {
                let (from, to) = (local * operations + o, row * operations + o);
                response.stable[to] = matrix.stable[from];
                response.margin[to] = matrix.margin[from].unwrap_or(f64::NAN);
                response.failing_primitive[to] =
                    matrix.failing_primitive[from].map_or(-1, |p| p as i32);
            }
        }
        response.problems_solved += matrix.problems_solved as u32;
        response.activated += matrix.activated as u32;
        response.blocked += matrix.blocked as u32;
    }
    response
}
