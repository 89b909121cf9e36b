//! Human comfort in forceful collaboration (thesis chapter 7): the person's arm model
//! ([`HumanArm`], Fig. 7.2, Eq. 7.4-7.6), configuration- and direction-dependent joint strength
//! ([`HumanStrength`], Eq. 7.8), muscular comfort ([`muscular_comfort`], Eq. 7.7-7.10),
//! peripersonal-space comfort ([`peripersonal_comfort`], Eq. 7.13-7.14), and the planners of
//! Eq. 7.1 and 7.3 and table 7.1 ([`plan_comfort`]).
//!
//! # Conventions
//! - Poses in Baxter's `base` frame (z up); the person stands on the floor at
//!   [`Person::floor`], their body frame x forward, y to their left, z up.
//! - Human joint angles are anatomical: positive = shoulder horizontal abduction, flexion,
//!   external rotation, elbow flexion, supination, wrist flexion, ulnar deviation.
//! - Muscular comfort is `1 / ||alpha||_2` (dimensionless); peripersonal-space comfort is a
//!   weighted distance in metres.
//!
//! Typical use: [`HumanArm::new`] for a [`Person`], [`ComfortScene::new`] with Baxter and the
//! object, then [`plan_comfort`] per operation.

mod cma;
mod error;
mod human;
mod muscular;
mod peripersonal;
mod planner;
mod scene;
mod strength;

pub use error::ComfortError;
pub use human::{
    BODY_FRAME, BodyPoints, BodyPose, GRIP_FRAME, HUMAN_ARM_DOF, HUMAN_JOINTS, Hand, HumanArm,
    HumanModelSettings, Person, PointSegment, RangeOfMotion, RobotPoints, Segment, Segments, Tool,
    Tools, human_arm_urdf, human_ik_settings,
};
pub use muscular::{
    CeilingSettings, Muscular, RankedPosture, ToolLoad, hand_wrench, muscular_ceiling,
    muscular_comfort, posture_comfort, ranked_postures,
};
pub use peripersonal::{
    minimum_distance, nearest_distance, peripersonal_comfort, spread_along, weighted_mean_distance,
};
pub use planner::{
    ComfortPlan, ComfortPlannerKind, ComfortQuery, ComfortSettings, ComfortWeights, Dropped,
    HeldGrasps, StartConfiguration, plan_comfort, start_of,
};
pub use scene::{ComfortScene, robot_ik_settings};
pub use strength::{HumanStrength, JointStrength, ScaledStrength, StrengthCurve};
