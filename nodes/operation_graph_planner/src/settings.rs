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
    /// plan_motions: the reply's trajectories carry a point every `reply_period` s and one at every
    /// gripper event (the plan is timed at 100 Hz; the follower interpolates).
    pub reply_period: f64,
    /// plan_motions: the period is doubled up to this, s, while the reply is over
    /// `max_reply_bytes`; beyond it the request gets an error.
    pub max_reply_period: f64,
    /// The largest reply, bytes (one loopback datagram by default: compact replies).
    pub max_reply_bytes: usize,
}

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
            reply_period: 0.1,
            max_reply_period: 0.4,
            max_reply_bytes: fhrc_ros::service::MAX_REPLY_BYTES,
        }
    }
}

/// Where the board is held in the air when its configured task pose cannot resist every
/// operation (off by default: `object_yaws` empty). At the default task pose (short edges on
/// Baxter's left and right) two grippers resist a 45 N cut only along the line between them, so
/// most of a circular cut has no stable grasp (thesis grip limits, Eq. 4.2). At (0.7, 0, 0) m
/// turned by +-45 and +-135 deg about `base` z (`object_yaws: [0.785, -0.785, 2.356, -2.356]`)
/// Baxter holds the board by two adjacent edges and every cut direction has stable grasps; a
/// light board's regrasps there validate only when the reply keeps a point every 0.1 s (raise
/// `max_reply_bytes`): the follower's interpolation between 0.4 s points can take the carried
/// board into the torso.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FallbackGraspPose {
    /// The board centre in `base`, m (default (0.7, 0, 0)).
    pub object_position: [f64; 3],
    /// The board's turns about `base` z, rad; each candidate draws one (default none: no
    /// fallback).
    pub object_yaws: Vec<f64>,
}

impl Default for FallbackGraspPose {
    fn default() -> Self {
        Self {
            object_position: [0.7, 0.0, 0.0],
            object_yaws: Vec::new(),
        }
    }
}
