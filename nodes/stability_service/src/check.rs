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
        let threads = self.settings.threads;
        let grasp = by_operation_chunks(&batch.operations, threads, |operations| {
            check_batch(
                &batch.object,
                &grasp_configs,
                operations,
                &self.limits,
                &batch.options,
            )
        })
        .map_err(stability)?;
        let contact_configs: Vec<_> = batch.contacts.iter().map(|(_, c)| c.clone()).collect();
        let strategy = if request.use_containment {
            FindStrategy::Containment(ContainmentTolerance::default())
        } else {
            FindStrategy::Naive
        };
        let contact = by_configuration_chunks(&contact_configs, threads, |configs| {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(CONTAINMENT_SEED);
            check_contact_batch(
                &batch.object,
                configs,
                &batch.operations,
                &self.limits,
                &batch.options,
                strategy,
                &mut rng,
            )
        })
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

/// Runs `check` on `threads` consecutive chunks of the operations at once and joins the matrices
/// column-wise (the verdict of an entry does not depend on the other operations).
fn by_operation_chunks<E: Send>(
    operations: &[ModelledOperation],
    threads: usize,
    check: impl Fn(&[ModelledOperation]) -> Result<StabilityMatrix, E> + Sync,
) -> Result<StabilityMatrix, E> {
    Ok(join_columns(&in_parallel(operations, threads, check)?))
}

/// Runs `check` on `threads` consecutive chunks of the contact configurations at once and stacks
/// the matrices. Configurations are not split across operations, so each chunk keeps the whole
/// task's inference across operations; containment links between chunks are lost, but candidates
/// of one placement are consecutive and stay together except at a chunk boundary.
fn by_configuration_chunks<E: Send>(
    configs: &[ContactConfiguration],
    threads: usize,
    check: impl Fn(&[ContactConfiguration]) -> Result<StabilityMatrix, E> + Sync,
) -> Result<StabilityMatrix, E> {
    Ok(stack_rows(in_parallel(configs, threads, check)?))
}

/// `check` of `threads` consecutive chunks of `items`, one thread each, in chunk order.
fn in_parallel<T: Sync, E: Send>(
    items: &[T],
    threads: usize,
    check: impl Fn(&[T]) -> Result<StabilityMatrix, E> + Sync,
) -> Result<Vec<StabilityMatrix>, E> {
    let per_chunk = items.len().div_ceil(threads.max(1)).max(1);
    let parts: Vec<Result<StabilityMatrix, E>> = std::thread::scope(|scope| {
        let handles: Vec<_> = items
            .chunks(per_chunk)
            .map(|chunk| scope.spawn(|| check(chunk)))
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a stability worker panicked"))
            .collect()
    });
    parts.into_iter().collect()
}

/// Adds `part`'s problem and inference counts to `joined`.
fn add_counts(joined: &mut StabilityMatrix, part: &StabilityMatrix) {
    joined.problems_solved += part.problems_solved;
    joined.activated += part.activated;
    joined.blocked += part.blocked;
    joined.interpolated += part.interpolated;
    joined.certified += part.certified;
}

/// The matrices of consecutive configuration chunks (same operations) as one.
fn stack_rows(parts: Vec<StabilityMatrix>) -> StabilityMatrix {
    let mut joined = StabilityMatrix::default();
    for part in parts {
        add_counts(&mut joined, &part);
        joined.operations = part.operations;
        joined.configurations += part.configurations;
        joined.stable.extend(part.stable);
        joined.margin.extend(part.margin);
        joined.failing_primitive.extend(part.failing_primitive);
    }
    joined
}

/// The matrices of consecutive operation chunks (same rows) as one.
fn join_columns(parts: &[StabilityMatrix]) -> StabilityMatrix {
    let rows = parts.first().map_or(0, |p| p.configurations);
    let columns: usize = parts.iter().map(|p| p.operations).sum();
    let mut joined = StabilityMatrix {
        configurations: rows,
        operations: columns,
        ..StabilityMatrix::default()
    };
    for r in 0..rows {
        for part in parts {
            let row = r * part.operations..(r + 1) * part.operations;
            joined.stable.extend_from_slice(&part.stable[row.clone()]);
            joined.margin.extend_from_slice(&part.margin[row.clone()]);
            joined
                .failing_primitive
                .extend_from_slice(&part.failing_primitive[row]);
        }
    }
    for part in parts {
        add_counts(&mut joined, part);
    }
    joined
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

#[cfg(test)]
mod tests {
    use fhrc_core::task::{ForcefulOperation, ModelledOperation, OperationModel, OperationType};
    use nalgebra::Isometry3;

    use super::*;

    fn operations(n: usize) -> Vec<ModelledOperation> {
        (0..n)
            .map(|index| ModelledOperation {
                index,
                operation: ForcefulOperation::new(
                    OperationType::Drilling,
                    "d",
                    Isometry3::identity(),
                ),
                model: OperationModel::new(10.0, 1.0, 1.0),
                primitives_tool: Vec::new(),
                primitives_object: Vec::new(),
            })
            .collect()
    }

    /// A fake batch of 3 rows: entry (r, o) stable when r + index is even.
    fn fake(chunk: &[ModelledOperation]) -> Result<StabilityMatrix, ()> {
        let mut m = StabilityMatrix {
            configurations: 3,
            operations: chunk.len(),
            problems_solved: 1,
            ..StabilityMatrix::default()
        };
        for r in 0..3 {
            for op in chunk {
                m.stable.push((r + op.index) % 2 == 0);
                m.margin.push(Some(op.index as f64));
                m.failing_primitive.push(None);
            }
        }
        Ok(m)
    }

    #[test]
    fn configuration_chunks_stack_into_the_single_thread_matrix() {
        let configs: Vec<ContactConfiguration> = (0..7)
            .map(|i| ContactConfiguration {
                object_pose: Isometry3::translation(f64::from(i), 0.0, 0.0),
                environment: vec![],
                presses: vec![],
                grasps: vec![],
            })
            .collect();
        let rows = |chunk: &[ContactConfiguration]| -> Result<StabilityMatrix, ()> {
            let mut m = StabilityMatrix {
                configurations: chunk.len(),
                operations: 2,
                ..StabilityMatrix::default()
            };
            for c in chunk {
                let x = c.object_pose.translation.x;
                m.stable.extend([x < 3.0, x > 4.0]);
                m.margin.extend([Some(x), None]);
                m.failing_primitive.extend([None, Some(0)]);
            }
            Ok(m)
        };
        let one = by_configuration_chunks(&configs, 1, rows).unwrap();
        for threads in [2, 3, 7, 20] {
            let many = by_configuration_chunks(&configs, threads, rows).unwrap();
            assert_eq!(many.stable, one.stable, "{threads} threads");
            assert_eq!(many.margin, one.margin);
            assert_eq!(many.configurations, 7);
        }
    }

    #[test]
    fn operation_chunks_join_into_the_single_thread_matrix() {
        let ops = operations(7);
        let one = by_operation_chunks(&ops, 1, fake).unwrap();
        for threads in [2, 3, 7, 20] {
            let many = by_operation_chunks(&ops, threads, fake).unwrap();
            assert_eq!(many.stable, one.stable, "{threads} threads");
            assert_eq!(many.margin, one.margin);
            assert_eq!(many.operations, 7);
            assert_eq!(many.problems_solved, threads.min(7));
        }
    }
}
