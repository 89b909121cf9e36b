//! Stable sequences: the output of the stable-configuration layer (thesis §5.1.1, Definition 1): a
//! sequence of configurations that covers the operations in order.

use std::ops::Range;

use serde::{Deserialize, Serialize};

use super::error::GraphError;
use super::keys::{ContactKeys, LinkWeight};

/// Which candidates are stable against which operations, row-major `candidate x operation`.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct StableTable {
    /// Number of candidates (rows).
    pub candidates: usize,
    /// Number of operations (columns).
    pub operations: usize,
    /// `stable[c * operations + o]`: candidate `c` is stable against operation `o`.
    pub stable: Vec<bool>,
}

impl StableTable {
    /// A table from its row-major entries; an error when the size does not match.
    pub fn new(
        candidates: usize,
        operations: usize,
        stable: Vec<bool>,
    ) -> Result<Self, GraphError> {
        if candidates.checked_mul(operations) != Some(stable.len()) {
            return Err(GraphError::BadTable {
                candidates,
                operations,
                entries: stable.len(),
            });
        }
        Ok(Self {
            candidates,
            operations,
            stable,
        })
    }

    /// Whether candidate `c` is stable against operation `o`.
    pub fn is_stable(&self, c: usize, o: usize) -> bool {
        self.stable[c * self.operations + o]
    }

    /// The candidates stable against operation `o`, in index order.
    pub fn column(&self, o: usize) -> impl Iterator<Item = usize> + '_ {
        (0..self.candidates).filter(move |&c| self.is_stable(c, o))
    }

    /// The first operation with no stable candidate, if any.
    pub fn first_uncovered(&self) -> Option<usize> {
        (0..self.operations).find(|&o| self.column(o).next().is_none())
    }
}

/// One configuration of a sequence and the operations applied while in it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct SequenceStep {
    /// Index into the candidates.
    pub candidate: usize,
    /// The operations it covers, consecutive.
    pub operations: Range<usize>,
}

/// A sequence of configurations stable against a task's operations, in order, with its counts.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct StableSequence {
    /// The steps, in order; together they cover every operation once.
    pub steps: Vec<SequenceStep>,
    /// Gripper moves (regrasps) summed over the transitions, from the start configuration when
    /// given (thesis table 5.1).
    pub regrasps: u32,
    /// Environment and robot contact changes summed over the transitions (thesis table 6.1).
    pub configuration_changes: u32,
}

impl StableSequence {
    /// The sequence that applies operation `o` in configuration `chosen[o]`, with its counts
    /// (`start` is the start configuration's index in `keys`, when given).
    pub fn from_choices(chosen: &[usize], keys: &ContactKeys, start: Option<usize>) -> Self {
        let mut steps: Vec<SequenceStep> = Vec::new();
        for (o, &c) in chosen.iter().enumerate() {
            match steps.last_mut() {
                Some(step) if step.candidate == c => step.operations.end = o + 1,
                _ => steps.push(SequenceStep {
                    candidate: c,
                    operations: o..o + 1,
                }),
            }
        }
        let mut sequence = Self {
            steps,
            ..Self::default()
        };
        let visited: Vec<usize> = start
            .into_iter()
            .chain(sequence.steps.iter().map(|s| s.candidate))
            .collect();
        for pair in visited.windows(2) {
            sequence.regrasps += keys.changes(LinkWeight::GripperMoves, pair[0], pair[1]);
            sequence.configuration_changes +=
                keys.changes(LinkWeight::ContactChanges, pair[0], pair[1]);
        }
        sequence
    }

    /// The configuration chosen for each operation.
    pub fn choices(&self) -> Vec<usize> {
        self.steps
            .iter()
            .flat_map(|s| s.operations.clone().map(move |_| s.candidate))
            .collect()
    }

    /// The count the planner minimised under `weight`.
    pub fn changes(&self, weight: LinkWeight) -> u32 {
        match weight {
            LinkWeight::GripperMoves => self.regrasps,
            LinkWeight::ContactChanges => self.configuration_changes,
        }
    }
}
