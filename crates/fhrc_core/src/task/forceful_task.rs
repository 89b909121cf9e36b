//! A forceful task: a sequence of forceful operations on one object (thesis §3.1, Eq. 3.2).

use serde::{Deserialize, Serialize};

use super::object::ObjectDescription;
use super::operation::ForcefulOperation;

/// A forceful task `{F_i}, i = 1..m` (thesis Eq. 3.2): operations applied, in order, to one object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForcefulTask {
    /// Identifier, e.g. `v_puncturing-7`.
    pub id: String,
    /// Human-readable description.
    #[serde(default)]
    pub description: String,
    /// The object the operations are applied to.
    pub object: ObjectDescription,
    /// The operations, in the order they are applied.
    pub operations: Vec<ForcefulOperation>,
}
