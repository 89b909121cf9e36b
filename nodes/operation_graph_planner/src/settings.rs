//! The node's settings (`config/operation_graph_planner.yaml`).
use std::path::PathBuf;

use fhrc_core::graph::GraspCandidateSettings;
use fhrc_core::graph::contact_candidates::ContactCandidateSettings;
use fhrc_core::regrasp::ContactTransitionSettings;
use fhrc_core::task::TaskLimits;
use serde::Deserialize;

/// Settings of operation_graph_planner.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settings {
    /// Bounds on inline tasks (as task_intake's).
    pub limits: TaskLimits,
    /// The operation library for inline tasks; empty: `config/operations.yaml`, else the thesis'.
    pub operations_file: PathBuf,
    /// Chapter-5 grasp candidates (the board's task pose, grasp mode, IK, default count).
    pub grasp_candidates: GraspCandidateSettings,
    /// Chapter 5: the board's task pose tried when the grasps at `grasp_candidates`' pose leave
    /// an operation uncovered (see [`FallbackGraspPose`]).
    pub fallback_grasp_pose: FallbackGraspPose,
    /// Chapter-6 contact candidates (placements, presses, grasps, default count).
    pub contact_candidates: ContactCandidateSettings,
    /// The environment of chapter-6 requests that name none (a file in config/environments).
    pub default_environment: String,
    /// Most candidates one request may ask for.
    pub max_samples: usize,
    /// Random planner: most draws per operation.
    pub random_max_samples: usize,
    /// Algorithms 1 and 2: most graph searches (each after removing a failing transition).
    pub max_searches: usize,
    /// Default time limit of a request, s.
    pub timeout: f64,
    /// How long to wait for a service the planner calls to appear, s.
    pub discovery_timeout: f64,
    /// plan_motions, chapter 6: the in-process transitions (lift-off, free motion, approach).
    pub contact_transitions: ContactTransitionSettings,
    /// plan_motions, chapter 5: the time budget of one `/fhrc/plan_regrasp` call, s.
    pub regrasp_timeout: f64,
    /// plan_motions: most transitions planned per request (each failure removes a link).
    pub max_transitions: usize,
    /// plan_motions: most transitions of the best sequence planned at once (in-air regrasps are
    /// sent together on as many `/fhrc/plan_regrasp` clients, and regrasp_planner answers its
    /// `workers` of them at a time; contact transitions run on as many threads); 0 (default): one
    /// per core, as regrasp_planner's default `workers`, so that a request that times out leaves at
    /// most one regrasp per core running on the server (8 is 1.05x faster on the in-air circular
    /// cut, launch_scripts/bench_plan_motions, but may leave more).
    /// Each transition goes between two fixed configurations with its own seed, so the plan does
    /// not depend on this unless a regrasp's time budget binds; transitions planned ahead of a
    /// failure count towards `max_transitions`.
    pub motion_batch: usize,
    /// plan_motions: the reply's trajectories carry a point every `reply_period` s and one at every
    /// gripper event (the plan is timed at 100 Hz; the follower interpolates).
    pub reply_period: f64,
    /// plan_motions: the period is doubled up to this, s, while the reply is over
    /// `max_reply_bytes`; beyond it the request gets an error.
    pub max_reply_period: f64,
    /// The largest reply, bytes (default [`DEFAULT_MAX_REPLY_BYTES`]).
    pub max_reply_bytes: usize,
}

/// The default largest `/fhrc/plan` reply, bytes: 1 MB. The in-air circular cut with motions
/// (20 operations, 9-11 regrasps, a point every 0.1 s) is a 160-180 KB reply, so one datagram
/// (60 KB, [`fhrc_ros::service::MAX_REPLY_BYTES`]) is too small for plans with regrasps; the
/// patched rustdds delivers fragmented replies (vendor/README.md), and baxter_bridge takes up to
/// 100 000 points per trajectory. A peer on an unpatched rustdds 0.15.1 needs `max_reply_bytes:
/// 60000`.
pub const DEFAULT_MAX_REPLY_BYTES: usize = 1_000_000;

impl Default for Settings {
    fn default() -> Self {
        Self {
            limits: TaskLimits::default(),
            operations_file: PathBuf::new(),
            grasp_candidates: GraspCandidateSettings::default(),
            fallback_grasp_pose: FallbackGraspPose::default(),
            contact_candidates: ContactCandidateSettings::default(),
            default_environment: "flat_table".into(),
            max_samples: 5000,
            random_max_samples: 10_000,
            max_searches: 50,
            timeout: 120.0,
            discovery_timeout: 5.0,
            contact_transitions: ContactTransitionSettings::default(),
            regrasp_timeout: 10.0,
            max_transitions: 60,
            motion_batch: 0,
            reply_period: 0.1,
            max_reply_period: 0.4,
            max_reply_bytes: DEFAULT_MAX_REPLY_BYTES,
        }
    }
}

/// Where the board is held in the air when its configured task pose cannot resist every operation
/// (on by default; `object_yaws: []` turns it off). At the default task pose (short edges on
/// Baxter's left and right) two grippers resist a 45 N cut only along the line between them, so
/// most of a circular cut has no stable grasp (thesis grip limits, Eq. 4.2). At (0.7, 0, 0) m
/// turned by +-45 and +-135 deg about `base` z (`object_yaws: [0.785, -0.785, 2.356, -2.356]`)
/// Baxter holds the board by two adjacent edges and every cut direction has stable grasps (49-230
/// stable candidates per operation of the circular cut out of 1000). Trying it costs a second
/// candidate set and stability table, only for requests the configured pose cannot cover.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FallbackGraspPose {
    /// The board centre in `base`, m (default (0.7, 0, 0)).
    pub object_position: [f64; 3],
    /// The board's turns about `base` z, rad; each candidate draws one (default +-45 and +-135
    /// deg; empty: no fallback).
    pub object_yaws: Vec<f64>,
}

impl Default for FallbackGraspPose {
    fn default() -> Self {
        use std::f64::consts::{FRAC_PI_4, PI};
        Self {
            object_position: [0.7, 0.0, 0.0],
            object_yaws: vec![FRAC_PI_4, -FRAC_PI_4, PI - FRAC_PI_4, FRAC_PI_4 - PI],
        }
    }
}
