//! The experiment of thesis §4.4.2, "Effect of Conic Model in Stability Check": for each operation
//! type, operations spread evenly over a board's top surface; for each operation, grasp
//! configurations sampled until enough are stable under the idealized model (§4.1.1); then how many
//! of them stay stable under the conic model (§4.1.2), and what each check costs.
//!
//! The thesis found 39, 41 and 49 of 50 configurations remaining stable for cutting, drilling and
//! puncturing (20 operations each). Typical use: [`run`] with [`Settings::default`], then
//! [`format_table`].

use std::fmt::Write as _;
use std::time::{Duration, Instant};

use nalgebra::{Point2, Point3, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::collision_filter::CollisionFilter;
use super::error::ExperimentError;
use super::grasp_configurations::{
    GraspSampler, GraspSamplingSettings, SampledConfiguration, sample_grasp_configuration,
};
use crate::stability::{
    CheckOptions, GraspConfiguration, GripLimits, PreparedGrasp, operation_wrenches,
};
use crate::task::patterns::{Board, cutting_pose, pose_into_surface};
use crate::task::{
    ForceModel, ForcefulOperation, ForcefulTask, ModelledOperation, ObjectDescription,
    OperationLibrary, OperationType, model_task,
};

/// The thesis' result (§4.4.2): configurations of 50 remaining stable under the conic model, on
/// average over 20 operations; `None` for types the thesis did not test.
pub fn thesis_value(kind: OperationType) -> Option<u32> {
    match kind {
        OperationType::Cutting => Some(39),
        OperationType::Drilling => Some(41),
        OperationType::Puncturing => Some(49),
        _ => None,
    }
}

/// The cutting directions of [`board_operations`] (tool +z, tangential to the top surface).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CuttingDirections {
    /// Straight cuts along board x, alternately +x and -x from one grid row to the next (a
    /// back-and-forth path), so both directions appear (the default).
    #[default]
    AlongX,
    /// Straight cuts along board y, alternately +y and -y from one grid column to the next.
    AlongY,
    /// Along the counter-clockwise circle about the board centre through each point (board +x at the
    /// centre): every direction in the plane.
    Circular,
}

/// Settings of [`run`]. Serde type with defaults (the thesis' set-up); unknown keys are errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Settings {
    /// Seed of every random choice (default 1); each operation draws from its own ChaCha8 stream.
    pub seed: u64,
    /// The operation types, one row each (default: cutting, drilling, puncturing).
    pub operation_types: Vec<OperationType>,
    /// Operations per type as a grid of `[columns along x, rows along y]` (default 5 x 4 = 20).
    pub grid: [usize; 2],
    /// The cutting directions (default: along board x, which is `base` y with the default pose).
    /// Two grippers on opposite edges resist a 45 N cut only along the line between them: one
    /// palm pushes (up to 100 N) while the grip holds at most 13 N along an edge or pulling out of
    /// the palm. With the default pose the collision-free grasps hold the board's short edges, on
    /// Baxter's left and right, so cuts towards or away from Baxter find few stable configurations.
    pub cutting: CuttingDirections,
    /// Configurations stable under the idealized model wanted per operation (default 50).
    pub configurations_per_operation: usize,
    /// Cap on configurations sampled per operation, reachable or not (default 100 000, about 30 s;
    /// with the default pose the hardest operation needs about 25 000).
    pub max_samples_per_operation: usize,
    /// The board, its pose, the grasp sampling and the IK settings.
    pub sampling: GraspSamplingSettings,
    /// The grip wrench limits (default: the thesis' Baxter limits).
    pub limits: GripLimits,
    /// Gravity options of the checks; `force_model` is ignored (each check sets its own).
    pub options: CheckOptions,
    /// How often the timed checks are repeated, to average out timer noise (default 5).
    pub timing_repeats: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            seed: 1,
            operation_types: vec![
                OperationType::Cutting,
                OperationType::Drilling,
                OperationType::Puncturing,
            ],
            grid: [5, 4],
            cutting: CuttingDirections::AlongX,
            configurations_per_operation: 50,
            max_samples_per_operation: 100_000,
            sampling: GraspSamplingSettings::default(),
            limits: GripLimits::thesis(),
            options: CheckOptions::default(),
            timing_repeats: 5,
        }
    }
}

impl Settings {
    /// Checks the counts (grid, configurations, samples and repeats at least 1, at most 10 000
    /// operations), the sampling settings, the grip limits and the check options.
    pub fn validate(&self) -> Result<(), ExperimentError> {
        let counts = [
            ("grid[0]", self.grid[0]),
            ("grid[1]", self.grid[1]),
            (
                "configurations_per_operation",
                self.configurations_per_operation,
            ),
            ("max_samples_per_operation", self.max_samples_per_operation),
            ("timing_repeats", self.timing_repeats),
        ];
        for (field, count) in counts {
            if count == 0 {
                return Err(ExperimentError::bad_setting(field, "must be at least 1"));
            }
        }
        if self.grid[0].saturating_mul(self.grid[1]) > 10_000 {
            return Err(ExperimentError::bad_setting(
                "grid",
                "more than 10 000 operations",
            ));
        }
        self.sampling.validate()?;
        self.limits.validate()?;
        self.options.validate()?;
        Ok(())
    }
}

/// One row of the experiment: one operation type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// The operation type.
    pub operation_type: OperationType,
    /// Operations of this type.
    pub operations: usize,
    /// Configurations stable under the idealized model wanted per operation.
    pub configurations_per_operation: usize,
    /// Mean over the operations of the configurations still stable under the conic model.
    pub mean_stable_under_conic: f64,
    /// Fewest configurations still stable under the conic model, over the operations.
    pub min: usize,
    /// Most configurations still stable under the conic model, over the operations.
    pub max: usize,
    /// Mean time of one idealized-model check (one LP), µs; `None` when nothing was checked.
    pub ideal_check_time_us_per_check: Option<f64>,
    /// Mean time of one conic-model check (up to `nF` LPs, stopping at the first failure), µs.
    pub conic_check_time_us_per_check: Option<f64>,
    /// Mean time of preparing one configuration for checks ([`PreparedGrasp::new`]), µs; shared by
    /// both models and not included in the check times.
    pub preparation_time_us_per_configuration: Option<f64>,
    /// The thesis' mean (§4.4.2): 39 cutting, 41 drilling, 49 puncturing.
    pub thesis_value: Option<u32>,
    /// Mean over the operations of the configurations found stable under the idealized model (below
    /// `configurations_per_operation` only when the sample cap was hit).
    pub mean_stable_under_ideal: f64,
    /// Operations whose sample cap was hit before enough idealized-stable configurations were found.
    pub incomplete_operations: usize,
    /// Mean configurations sampled per operation (reachable or not).
    pub mean_samples_per_operation: f64,
    /// Per operation: configurations stable under the idealized model.
    pub ideal_stable_per_operation: Vec<usize>,
    /// Per operation: of those, configurations stable under the conic model.
    pub conic_stable_per_operation: Vec<usize>,
    /// Whether sampled configurations in collision were rejected.
    pub collision_checked: bool,
}

/// What one operation gave.
#[derive(Debug, Clone, Copy, Default)]
struct OperationOutcome {
    ideal_stable: usize,
    conic_stable: usize,
    samples: usize,
    ideal_time: Duration,
    conic_time: Duration,
    preparation_time: Duration,
}

/// Runs the experiment (thesis §4.4.2): [`run_filtered`] keeping the reachable samples that
/// `collision` finds collision-free (every reachable sample when `None`).
pub fn run(
    settings: &Settings,
    collision: Option<&CollisionFilter>,
) -> Result<Vec<Row>, ExperimentError> {
    let mut rows = match collision {
        Some(filter) => run_filtered(settings, &mut |s| filter.is_collision_free(s))?,
        None => run_filtered(settings, &mut |_| Ok(true))?,
    };
    for row in &mut rows {
        row.collision_checked = collision.is_some();
    }
    Ok(rows)
}

/// Runs the experiment (thesis §4.4.2): one [`Row`] per operation type, in the order of
/// `settings.operation_types`. A reachable sample is used only if `accept` says so (e.g.
/// [`CollisionFilter::is_collision_free`]); a rejected sample counts as drawn. Deterministic from
/// `settings.seed` (and `accept`) except for the times; `collision_checked` is left false.
///
/// # Complexity
/// Per operation, up to `max_samples_per_operation` samples (one or two IK solves, `accept`, one
/// idealized check each), then `timing_repeats x (1 + nF)` checks of each stable configuration.
pub fn run_filtered(
    settings: &Settings,
    accept: &mut impl FnMut(&SampledConfiguration) -> Result<bool, ExperimentError>,
) -> Result<Vec<Row>, ExperimentError> {
    settings.validate()?;
    let sampler = GraspSampler::baxter(settings.sampling)?;
    let object = settings.sampling.board.object();
    let mut rows = Vec::with_capacity(settings.operation_types.len());
    for &kind in &settings.operation_types {
        let board = &settings.sampling.board;
        let operations = board_operations(board, kind, settings.grid, settings.cutting)?;
        let outcomes = operations
            .iter()
            .map(|op| run_operation(&sampler, &object, op, settings, accept))
            .collect::<Result<Vec<_>, _>>()?;
        rows.push(summarise(kind, settings, &outcomes));
    }
    Ok(rows)
}

/// The operations of `kind` on the board's top surface at the centres of a `grid` (`[columns along
/// x, rows along y]`) laid over the region at least [`EDGE_MARGIN`](crate::task::patterns::EDGE_MARGIN)
/// from the edges, row by row, modelled with [`OperationLibrary::thesis`] (thesis §4.4.1-§4.4.2).
///
/// Tool frames as the task module defines them: drilling, puncturing and inserting push into the top
/// surface (tool x along board x); a cutting tool frame is tangential, its +z along `cutting`.
pub fn board_operations(
    board: &Board,
    kind: OperationType,
    grid: [usize; 2],
    cutting: CuttingDirections,
) -> Result<Vec<ModelledOperation>, ExperimentError> {
    board.check()?;
    let operations = grid_points(board, grid)
        .iter()
        .enumerate()
        .map(|(k, (cell, p))| {
            let pose = top_pose(board, kind, p, cutting_direction(cutting, *cell, p));
            ForcefulOperation::new(kind, format!("{kind}_{}", k + 1), pose)
        })
        .collect();
    let task = ForcefulTask {
        id: format!("conic_vs_ideal_{kind}"),
        description: format!("thesis §4.4.2: {kind} operations spread over the board"),
        object: board.object(),
        operations,
    };
    Ok(model_task(&task, &OperationLibrary::thesis())?.operations)
}

/// The grid's cell centres, row by row, with their `(row, column)`.
fn grid_points(board: &Board, [columns, rows]: [usize; 2]) -> Vec<((usize, usize), Point2<f64>)> {
    let half = board.usable_half_extents();
    let centre = |i: usize, n: usize, h: f64| -h + (i as f64 + 0.5) * 2.0 * h / n as f64;
    (0..rows)
        .flat_map(|r| (0..columns).map(move |c| (r, c)))
        .map(|(r, c)| {
            (
                (r, c),
                Point2::new(centre(c, columns, half.x), centre(r, rows, half.y)),
            )
        })
        .collect()
}

fn cutting_direction(
    cutting: CuttingDirections,
    (row, column): (usize, usize),
    p: &Point2<f64>,
) -> Vector3<f64> {
    let alternate = |k: usize, axis: Vector3<f64>| if k.is_multiple_of(2) { axis } else { -axis };
    match cutting {
        CuttingDirections::AlongX => alternate(row, Vector3::x()),
        CuttingDirections::AlongY => alternate(column, Vector3::y()),
        CuttingDirections::Circular => {
            let tangent = Vector3::new(-p.y, p.x, 0.0);
            if tangent.norm() > 1e-9 {
                tangent
            } else {
                Vector3::x()
            }
        }
    }
}

fn top_pose(
    board: &Board,
    kind: OperationType,
    p: &Point2<f64>,
    tangent: Vector3<f64>,
) -> nalgebra::Isometry3<f64> {
    let point = Point3::new(p.x, p.y, board.top_z());
    match kind {
        OperationType::Cutting => cutting_pose(&point, &tangent, &Vector3::z()),
        _ => pose_into_surface(&point, &Vector3::z(), &Vector3::x()),
    }
}

/// The operation's own random stream: the same seed gives the same configurations for it whatever
/// the other operations and types run.
fn operation_rng(seed: u64, operation: &ModelledOperation) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let kind = u64::from(operation.operation.kind.code());
    rng.set_stream((kind << 32) | operation.index as u64);
    rng
}

/// The settings' options under `force_model`, without the weight-alone check: §4.4.2 compares
/// the two operation models alone, on configurations chosen by the idealized one.
fn options(settings: &Settings, force_model: ForceModel) -> CheckOptions {
    CheckOptions {
        force_model,
        at_rest: false,
        ..settings.options
    }
}

fn run_operation(
    sampler: &GraspSampler,
    object: &ObjectDescription,
    operation: &ModelledOperation,
    settings: &Settings,
    accept: &mut impl FnMut(&SampledConfiguration) -> Result<bool, ExperimentError>,
) -> Result<OperationOutcome, ExperimentError> {
    let (stable, samples) =
        ideal_stable_configurations(sampler, object, operation, settings, accept)?;
    let mut outcome = time_checks(&stable, object, operation, settings)?;
    outcome.samples = samples;
    Ok(outcome)
}

/// Samples configurations until `configurations_per_operation` are stable under the idealized
/// model or the sample cap is hit; returns them and the number of samples drawn.
fn ideal_stable_configurations(
    sampler: &GraspSampler,
    object: &ObjectDescription,
    operation: &ModelledOperation,
    settings: &Settings,
    accept: &mut impl FnMut(&SampledConfiguration) -> Result<bool, ExperimentError>,
) -> Result<(Vec<GraspConfiguration>, usize), ExperimentError> {
    let mut rng = operation_rng(settings.seed, operation);
    let ideal = options(settings, ForceModel::Idealized);
    let wanted = settings.configurations_per_operation;
    let (mut stable, mut samples) = (Vec::with_capacity(wanted.min(1024)), 0);
    while stable.len() < wanted && samples < settings.max_samples_per_operation {
        samples += 1;
        let Some(sample) = sample_grasp_configuration(sampler, &mut rng)? else {
            continue;
        };
        if !accept(&sample)? {
            continue;
        }
        let prepared = PreparedGrasp::new(&sample.configuration, object, &settings.limits, &ideal)?;
        if prepared.check_operation(operation)?.is_stable() {
            stable.push(sample.configuration);
        }
    }
    Ok((stable, samples))
}

/// Prepares each configuration (all stable under the idealized model) once, then times the
/// idealized and the conic checks of all of them (`timing_repeats` times each) and counts those
/// stable under the conic model.
fn time_checks(
    configurations: &[GraspConfiguration],
    object: &ObjectDescription,
    operation: &ModelledOperation,
    settings: &Settings,
) -> Result<OperationOutcome, ExperimentError> {
    let conic = options(settings, ForceModel::Conic);
    let start = Instant::now();
    let prepared = configurations
        .iter()
        .map(|c| PreparedGrasp::new(c, object, &settings.limits, &conic))
        .collect::<Result<Vec<_>, _>>()?;
    let preparation_time = start.elapsed();
    let ideal_wrenches = operation_wrenches(operation, ForceModel::Idealized, false);
    let conic_wrenches = operation_wrenches(operation, ForceModel::Conic, false);
    let (_, ideal_time) = timed_count(&prepared, &ideal_wrenches, settings.timing_repeats)?;
    let (conic_stable, conic_time) =
        timed_count(&prepared, &conic_wrenches, settings.timing_repeats)?;
    Ok(OperationOutcome {
        ideal_stable: configurations.len(),
        conic_stable,
        samples: 0,
        ideal_time,
        conic_time,
        preparation_time,
    })
}

/// Checks every prepared configuration against `wrenches`, `repeats` times; the number found stable
/// (in one pass) and the total time.
fn timed_count(
    prepared: &[PreparedGrasp],
    wrenches: &[nalgebra::Vector6<f64>],
    repeats: usize,
) -> Result<(usize, Duration), ExperimentError> {
    let mut stable = 0;
    let start = Instant::now();
    for repeat in 0..repeats {
        for grasp in prepared {
            let verdict = grasp.check_wrenches(wrenches)?;
            stable += usize::from(repeat == 0 && verdict.is_stable());
        }
    }
    Ok((stable, start.elapsed()))
}

fn summarise(kind: OperationType, settings: &Settings, outcomes: &[OperationOutcome]) -> Row {
    let n = outcomes.len().max(1) as f64;
    let mean = |f: fn(&OperationOutcome) -> usize| outcomes.iter().map(f).sum::<usize>() as f64 / n;
    let conic: Vec<usize> = outcomes.iter().map(|o| o.conic_stable).collect();
    let checked: usize = outcomes.iter().map(|o| o.ideal_stable).sum();
    let per_check = |f: fn(&OperationOutcome) -> Duration, repeats: usize| {
        let total: Duration = outcomes.iter().map(f).sum();
        (checked > 0).then(|| total.as_secs_f64() * 1e6 / (checked as f64 * repeats as f64))
    };
    let repeats = settings.timing_repeats;
    Row {
        operation_type: kind,
        operations: outcomes.len(),
        configurations_per_operation: settings.configurations_per_operation,
        mean_stable_under_conic: mean(|o| o.conic_stable),
        min: conic.iter().copied().min().unwrap_or(0),
        max: conic.iter().copied().max().unwrap_or(0),
        ideal_check_time_us_per_check: per_check(|o| o.ideal_time, repeats),
        conic_check_time_us_per_check: per_check(|o| o.conic_time, repeats),
        preparation_time_us_per_configuration: per_check(|o| o.preparation_time, 1),
        thesis_value: thesis_value(kind),
        mean_stable_under_ideal: mean(|o| o.ideal_stable),
        incomplete_operations: outcomes
            .iter()
            .filter(|o| o.ideal_stable < settings.configurations_per_operation)
            .count(),
        mean_samples_per_operation: mean(|o| o.samples),
        ideal_stable_per_operation: outcomes.iter().map(|o| o.ideal_stable).collect(),
        conic_stable_per_operation: conic,
        collision_checked: false,
    }
}

/// The rows as a markdown table beside the thesis' numbers (thesis §4.4.2).
pub fn format_table(rows: &[Row]) -> String {
    let mut table = String::from(
        "| operation | operations | stable under conic, mean (min-max) | thesis | ideal check, µs | conic check, µs | conic / ideal | samples per operation |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for row in rows {
        let _ = writeln!(table, "{}", table_line(row));
    }
    table
}

fn table_line(row: &Row) -> String {
    let of = row.configurations_per_operation;
    let time = |t: Option<f64>| t.map_or_else(|| "-".to_owned(), |t| format!("{t:.2}"));
    let ratio = match (
        row.ideal_check_time_us_per_check,
        row.conic_check_time_us_per_check,
    ) {
        (Some(i), Some(c)) if i > 0.0 => format!("{:.2}", c / i),
        _ => "-".to_owned(),
    };
    let thesis = row
        .thesis_value
        .map_or_else(|| "-".to_owned(), |t| format!("{t} of 50"));
    let incomplete = match row.incomplete_operations {
        0 => String::new(),
        n => format!(" ({n} short of {of} idealized-stable)"),
    };
    format!(
        "| {} | {}{incomplete} | {:.1} of {of} ({}-{}) | {thesis} | {} | {} | {ratio} | {:.0} |",
        row.operation_type,
        row.operations,
        row.mean_stable_under_conic,
        row.min,
        row.max,
        time(row.ideal_check_time_us_per_check),
        time(row.conic_check_time_us_per_check),
        row.mean_samples_per_operation,
    )
}

#[cfg(test)]
mod tests {
    use std::sync::OnceLock;

    use super::*;
    use crate::experiments::{GraspSamplingSettings, sample_grasp_configuration};

    /// 3 types x 5 operations x 5 configurations.
    fn small_settings() -> Settings {
        Settings {
            grid: [5, 1],
            configurations_per_operation: 5,
            max_samples_per_operation: 4_000,
            timing_repeats: 1,
            ..Settings::default()
        }
    }

    fn small_run() -> &'static [Row] {
        static ROWS: OnceLock<Vec<Row>> = OnceLock::new();
        ROWS.get_or_init(|| run(&small_settings(), None).unwrap())
    }

    /// The row without its times.
    fn counts(row: &Row) -> (Vec<usize>, Vec<usize>, f64) {
        let (ideal, conic) = (
            row.ideal_stable_per_operation.clone(),
            row.conic_stable_per_operation.clone(),
        );
        (ideal, conic, row.mean_samples_per_operation)
    }

    #[test]
    fn small_run_is_reproducible_from_a_seed() {
        let again = run(&small_settings(), None).unwrap();
        let first: Vec<_> = small_run().iter().map(counts).collect();
        assert_eq!(first, again.iter().map(counts).collect::<Vec<_>>());
    }

    #[test]
    fn ideal_stable_counts_never_exceed_the_target() {
        for row in small_run() {
            assert_eq!(row.operations, 5);
            assert!(
                row.ideal_stable_per_operation.iter().all(|n| *n <= 5),
                "{row:?}"
            );
            assert!(row.mean_stable_under_ideal <= 5.0);
        }
    }

    #[test]
    fn conic_count_never_exceeds_the_ideal_count() {
        for row in small_run() {
            let pairs = row
                .ideal_stable_per_operation
                .iter()
                .zip(&row.conic_stable_per_operation);
            assert!(
                pairs.into_iter().all(|(ideal, conic)| conic <= ideal),
                "{row:?}"
            );
            assert!(row.min as f64 <= row.mean_stable_under_conic);
            assert!(row.mean_stable_under_conic <= row.max as f64);
        }
    }

    #[test]
    fn rows_follow_the_operation_types_with_the_thesis_values() {
        let kinds: Vec<_> = small_run()
            .iter()
            .map(|r| (r.operation_type, r.thesis_value))
            .collect();
        let expected = [
            (OperationType::Cutting, Some(39)),
            (OperationType::Drilling, Some(41)),
            (OperationType::Puncturing, Some(49)),
        ];
        assert_eq!(kinds, expected);
    }

    #[test]
    fn conic_stable_configurations_are_ideal_stable() {
        let sampling = GraspSamplingSettings::default();
        let sampler = GraspSampler::baxter(sampling).unwrap();
        let (object, limits) = (sampling.board.object(), GripLimits::thesis());
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let samples: Vec<_> = (0..400)
            .filter_map(|_| sample_grasp_configuration(&sampler, &mut rng).unwrap())
            .collect();
        let (mut conic_stable, mut checked) = (0, 0);
        for kind in [
            OperationType::Cutting,
            OperationType::Drilling,
            OperationType::Puncturing,
        ] {
            for operation in
                board_operations(&sampling.board, kind, [5, 4], CuttingDirections::AlongX).unwrap()
            {
                for sample in &samples {
                    let options = CheckOptions::default();
                    let grasp =
                        PreparedGrasp::new(&sample.configuration, &object, &limits, &options)
                            .unwrap();
                    let verdict = |model| {
                        grasp
                            .check_wrenches(&operation_wrenches(&operation, model, false))
                            .unwrap()
                    };
                    let conic = verdict(ForceModel::Conic).is_stable();
                    assert!(!conic || verdict(ForceModel::Idealized).is_stable());
                    (conic_stable, checked) = (conic_stable + usize::from(conic), checked + 1);
                }
            }
        }
        assert!(
            conic_stable > 0 && checked > 1000,
            "{conic_stable} of {checked}"
        );
    }

    #[test]
    fn grid_operations_lie_on_the_top_surface_within_the_margin() {
        let board = Board::default();
        let half = board.usable_half_extents();
        for kind in [OperationType::Cutting, OperationType::Drilling] {
            let operations =
                board_operations(&board, kind, [5, 4], CuttingDirections::Circular).unwrap();
            assert_eq!(operations.len(), 20);
            for op in &operations {
                let p = op.operation.pose.translation.vector;
                assert!(
                    p.x.abs() < half.x && p.y.abs() < half.y && (p.z - board.top_z()).abs() < 1e-12
                );
            }
        }
    }

    #[test]
    fn circular_cutting_frames_are_tangential_to_circles_about_the_centre() {
        let board = Board::default();
        let circular = CuttingDirections::Circular;
        for op in board_operations(&board, OperationType::Cutting, [5, 4], circular).unwrap() {
            let pose = op.operation.pose;
            let radial = pose.translation.vector.xy();
            let z = pose.rotation * Vector3::z();
            assert!(z.z.abs() < 1e-12 && z.xy().dot(&radial).abs() < 1e-9);
            assert!((pose.rotation * Vector3::y() + Vector3::z()).norm() < 1e-12);
        }
    }

    #[test]
    fn straight_cuts_alternate_from_row_to_row() {
        let board = Board::default();
        let along_x = CuttingDirections::AlongX;
        let operations = board_operations(&board, OperationType::Cutting, [5, 4], along_x).unwrap();
        for (k, op) in operations.iter().enumerate() {
            let sign: f64 = if k / 5 % 2 == 0 { 1.0 } else { -1.0 };
            let z = op.operation.pose.rotation * Vector3::z();
            assert!((z - sign * Vector3::x()).norm() < 1e-12, "{k}: {z}");
        }
    }

    #[test]
    fn drilling_frames_push_down_into_the_top_surface() {
        let board = Board::default();
        let columns = CuttingDirections::AlongX;
        for op in board_operations(&board, OperationType::Drilling, [5, 4], columns).unwrap() {
            assert!((op.operation.pose.rotation * Vector3::z() + Vector3::z()).norm() < 1e-12);
        }
    }

    #[test]
    fn zero_configurations_per_operation_is_rejected() {
        let settings = Settings {
            configurations_per_operation: 0,
            ..Settings::default()
        };
        let error = run(&settings, None).unwrap_err();
        assert!(
            matches!(error, ExperimentError::BadSetting { field, .. } if field == "configurations_per_operation")
        );
    }

    #[test]
    fn table_has_one_line_per_row_beside_the_thesis_value() {
        let table = format_table(small_run());
        assert_eq!(table.lines().count(), 2 + small_run().len());
        assert!(table.contains("| cutting |") && table.contains("39 of 50"));
        assert!(table.contains("| puncturing |") && table.contains("49 of 50"));
    }
}
