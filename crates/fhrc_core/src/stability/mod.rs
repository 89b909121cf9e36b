//! Stability checks of forceful operations (thesis §4.2, §6.3; ARCHITECTURE §4): the grasp LP
//! (Eq. 4.2), the contact QP (Eq. 4.3), the conic model over primitive forces (§4.1.2), batch checks,
//! and the containment relation with FindStableConfigs (Definition 2, Algorithms 3 and 4).
//!
//! # Conventions (ARCHITECTURE §4)
//! - Wrenches `[fx, fy, fz, tx, ty, tz]`. Operation wrenches come in the object frame about its
//!   origin (`ModelledOperation::primitives_object`); the external wrench is taken about the object's
//!   centre of mass: `w_ext = Ad(p) f_primitive + w_gravity`, gravity along `base` -z.
//! - Grasp check: `f_g,i` is the wrench applied BY gripper `i` ON the object, in `base` about the
//!   gripper origin; `sum_i G_i f_g,i = -w_ext`; `tau_i = J_i^T f_g,i (+ g_i)` within the effort
//!   limits; `f- <= blockdiag(R_i^T, R_i^T) f_g,i <= f+` in the gripper frame (+z: the palm pushes).
//! - Contact check: contact forces act ON the object, pushing against the outward normal.
//! - Outcomes are [`Verdict`]s; [`StabilityError`] is for bad input only.
//!
//! Typical use: [`PreparedGrasp::new`] per configuration, then [`PreparedGrasp::check_operation`] per
//! operation, or [`check_batch`] / [`check_contact_batch`] for a whole matrix.

mod batch;
mod clarabel_lp;
mod configuration;
mod conic_model;
mod contact_qp;
mod containment;
mod error;
mod external_wrench;
mod find_stable;
mod from_arm;
mod grasp_lp;
mod hull;
mod interpolation;
mod minimax_lp;
mod options;
mod verdict;

pub use batch::{FindStrategy, StabilityMatrix, check_batch, check_contact_batch};
pub use clarabel_lp::grasp_margin_clarabel;
pub use configuration::{
    ARM_JOINTS, ContactConfiguration, ContactPoint, ContactRegion, GraspConfiguration,
    GripperState, Side,
};
pub use conic_model::{check_grasp, operation_wrenches};
pub use contact_qp::{PreparedContacts, check_contacts, reduce_coplanar_points};
pub use containment::{ContainmentGraph, ContainmentTolerance, contains};
pub use error::StabilityError;
pub use external_wrench::ExternalWrench;
pub use find_stable::{
    FoundStable, fewest_containment_solves, find_stable_configs_containment,
    find_stable_configs_guided, find_stable_configs_guided_batch, find_stable_configs_guided_known,
    find_stable_configs_naive,
};
pub use grasp_lp::{PreparedGrasp, QUANTITIES, WrenchMargin};
pub use interpolation::{InterpolationOrder, interpolation_order};
pub use options::{CheckOptions, DEFAULT_PYRAMID_SIDES, FrictionModel, GripLimits};
pub use verdict::{Bound, MARGIN_TOLERANCE, UnstableReason, Verdict};
