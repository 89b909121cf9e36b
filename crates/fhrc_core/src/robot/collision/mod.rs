//! Collision checking with parry (issue 3 item 4; the thesis' planners used FCL in OpenRAVE, §6.4).
//!
//! - [`RobotShapes`]: the URDF collision elements (boxes, cylinders, spheres; meshes rejected) as
//!   parry shapes on their links, placed in `base` by forward kinematics.
//! - [`AllowedCollisions`]: the self-collision pairs not checked (adjacent, in contact in a
//!   default pose, always or never in contact), made by [`sample_allowed_collisions`] and committed as
//!   `config/robot/<robot>_allowed_collisions.yaml`.
//! - [`Environment`]: named boxes with named surfaces, from `config/environments/*.yaml`.
//! - [`HeldObject`]: an object attached to the grippers, which may touch it.
//! - [`CollisionChecker`]: `is_collision_free`, `colliding_pairs`, `clearance`.
//!
//! parry 0.31 works in glam-based types; conversions from nalgebra happen at the boundary, in
//! `geometry.rs`. Every query has an `_at` variant taking link poses already computed.

mod adjacent_links;
mod allowed;
mod allowed_sampling;
mod checker;
mod clearance;
mod collision_query;
mod environment;
mod error;
mod geometry;
mod held_object;
mod model_view;
mod naive;
mod report;
mod robot_shapes;

pub use adjacent_links::adjacent_link_pairs;
pub use allowed::{
    AllowedCollisions, AllowedPair, AllowedReason, NamedConfiguration, SamplingSettings,
};
pub use allowed_sampling::{
    CollisionStatistics, PairCount, sample_allowed_collisions, sample_collision_statistics,
};
pub use checker::{CollisionChecker, CollisionSettings};
pub use environment::{Environment, EnvironmentBox, Face, Placement, Surface, SurfacePatch};
pub use error::CollisionError;
pub use geometry::Primitive;
pub use held_object::HeldObject;
pub use report::{Body, Clearance, CollidingPair, PairDistance};
pub use robot_shapes::{LinkDescription, RobotShapes};
