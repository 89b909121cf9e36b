//! The stability table of a candidate set in-process (Algorithm 1 line 1, Algorithm 2
//! BuildOperationGraph / FindStableConfigs): grasp-only candidates by the grasp check (Eq. 4.2),
//! the others by the contact check (Eq. 4.3) with the naive or containment-based strategy.

use rand::Rng;

use super::candidate::Candidate;
use super::error::GraphError;
use super::grasp_candidates::ArmChains;
use super::sequence::StableTable;
use crate::stability::{
    CheckOptions, FindStrategy, GripLimits, StabilityMatrix, check_batch, check_contact_batch,
};
use crate::task::{ModelledOperation, ObjectDescription};

/// What a stability table cost.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TableCounts {
    /// Primitive-force problems solved (LPs and QPs).
    pub problems_solved: usize,
    /// Entries inferred stable by containment.
    pub activated: usize,
    /// Entries inferred unstable by containment.
    pub blocked: usize,
    /// Entries inferred stable because the operation lies between two the candidate holds, or in
    /// the hull of the wrenches it holds.
    pub interpolated: usize,
    /// Entries inferred unstable by another operation's infeasibility certificate.
    pub certified: usize,
}

/// The checks a table is built with.
#[derive(Debug, Clone, Copy)]
pub struct TableChecks<'a> {
    /// The arm chains (grasp check).
    pub chains: &'a ArmChains,
    /// Grip limits.
    pub limits: &'a GripLimits,
    /// Check options (force model, friction model, gravity).
    pub options: &'a CheckOptions,
    /// FindStableConfigs strategy for contact candidates.
    pub strategy: FindStrategy,
}

/// Every candidate against every operation.
///
/// # Complexity
/// [`check_batch`] over the grasp-only candidates and [`check_contact_batch`] over the others.
pub fn stability_table(
    candidates: &[Candidate],
    object: &ObjectDescription,
    operations: &[ModelledOperation],
    checks: &TableChecks<'_>,
    rng: &mut impl Rng,
) -> Result<(StableTable, TableCounts), GraphError> {
    let (grasp_only, contact): (Vec<usize>, Vec<usize>) =
        (0..candidates.len()).partition(|&c| candidates[c].is_grasp_only());
    let grasps = grasp_only
        .iter()
        .map(|&c| checks.chains.grasp_configuration(&candidates[c]))
        .collect::<Result<Vec<_>, _>>()?;
    let contacts: Vec<_> = contact
        .iter()
        .map(|&c| candidates[c].contact_configuration(object.friction))
        .collect();
    let grasp_matrix = check_batch(object, &grasps, operations, checks.limits, checks.options)?;
    let contact_matrix = check_contact_batch(
        object,
        &contacts,
        operations,
        checks.limits,
        checks.options,
        checks.strategy,
        rng,
    )?;
    let n = operations.len();
    let mut stable = vec![false; candidates.len() * n];
    let mut counts = TableCounts::default();
    for (rows, matrix) in [(&grasp_only, &grasp_matrix), (&contact, &contact_matrix)] {
        copy_rows(rows, matrix, &mut stable);
        counts.problems_solved += matrix.problems_solved;
        counts.activated += matrix.activated;
        counts.blocked += matrix.blocked;
        counts.interpolated += matrix.interpolated;
        counts.certified += matrix.certified;
    }
    Ok((StableTable::new(candidates.len(), n, stable)?, counts))
}

fn copy_rows(rows: &[usize], matrix: &StabilityMatrix, stable: &mut [bool]) {
    let n = matrix.operations;
    for (r, &c) in rows.iter().enumerate() {
        for o in 0..n {
            stable[c * n + o] = matrix.is_stable(r, o);
        }
    }
}
