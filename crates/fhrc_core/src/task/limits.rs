//! Limits a task must respect to be accepted (input sanity, not thesis physics).

use serde::{Deserialize, Serialize};

/// Acceptance limits for [`validate_task`](super::validate_task); every field has a default, and
/// unknown YAML keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TaskLimits {
    /// Most operations in one task (default 2000; the thesis' largest task has 40, §5.3.1).
    pub max_operations: usize,
    /// Largest object extent along any axis, m (default 3, far beyond what Baxter can hold).
    pub max_dimension: f64,
    /// Heaviest object, kg (default 20).
    pub max_mass: f64,
    /// Largest distance of an operation pose's origin from the object's surface, m (default 0.005).
    pub surface_tolerance: f64,
    /// Largest operation force component `fz`, `fx` or `fy`, N (default 1000).
    pub max_force: f64,
}

impl Default for TaskLimits {
    fn default() -> Self {
        Self {
            max_operations: 2000,
            max_dimension: 3.0,
            max_mass: 20.0,
            surface_tolerance: 0.005,
            max_force: 1000.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn omitted_keys_take_defaults() {
        let limits: TaskLimits = serde_norway::from_str("max_mass: 5.0").unwrap();
        assert_eq!(
            limits,
            TaskLimits {
                max_mass: 5.0,
                ..TaskLimits::default()
            }
        );
    }

    #[test]
    fn unknown_key_is_rejected() {
        assert!(serde_norway::from_str::<TaskLimits>("max_masss: 5.0").is_err());
    }
}
