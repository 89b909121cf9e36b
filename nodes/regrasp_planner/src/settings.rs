//! The node's settings (`config/regrasp_planner.yaml`).
use fhrc_core::regrasp::RegraspSettings;
use serde::Deserialize;

/// Settings of regrasp_planner.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settings {
    /// PlanRegrasp's defaults (attempts, k, motion planning, time budget).
    pub regrasp: RegraspSettings,
    /// Requests answered at once, each on its own thread (0: one per core): the plan service
    /// sends the transitions of a sequence together (its `motion_batch`); the others wait in
    /// arrival order.
    pub workers: usize,
    /// The search's margin around the environment's boxes, m.
    pub padding: f64,
    /// Largest time budget a request may ask for, s.
    pub max_timeout: f64,
    /// Most attempts a request may ask for.
    pub max_attempts: u32,
    /// Most intersection samples (k) a request may ask for.
    pub max_intersection_samples: u32,
    /// The reply's trajectory is sampled at least this far apart, s, and at every gripper event
    /// (the plan is timed at 100 Hz; the follower interpolates, and the reply stays compact).
    pub reply_period: f64,
    /// Most points in the reply's trajectory (the period grows for long regrasps).
    pub max_reply_points: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            regrasp: RegraspSettings::default(),
            workers: 0,
            padding: 0.01,
            max_timeout: 60.0,
            max_attempts: 20,
            max_intersection_samples: 200,
            reply_period: 0.1,
            max_reply_points: 150,
        }
    }
}
