//! What the queries report: the bodies involved, colliding pairs and distances.

use std::fmt;

/// A body of the scene, by name.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Body {
    /// A robot link.
    Link(String),
    /// A box of the environment.
    Environment(String),
    /// The held object.
    Object(String),
}

impl fmt::Display for Body {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Link(name) => write!(f, "link `{name}`"),
            Self::Environment(name) => write!(f, "environment `{name}`"),
            Self::Object(name) => write!(f, "object `{name}`"),
        }
    }
}

/// Two bodies in collision.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct CollidingPair {
    /// The first body (a robot link, or the object for object–environment pairs).
    pub a: Body,
    /// The second body.
    pub b: Body,
}

impl fmt::Display for CollidingPair {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} collides with {}", self.a, self.b)
    }
}

/// The closest pair of a category and its signed distance.
#[derive(Debug, Clone, PartialEq)]
pub struct PairDistance {
    /// The first body.
    pub a: Body,
    /// The second body.
    pub b: Body,
    /// Distance between the two, m; negative: penetration depth.
    pub distance: f64,
}

/// Clearance of a configuration: the closest pair of each category, `None` where the
/// category has no checked pair (no environment, no object, nothing to self-check).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Clearance {
    /// Robot links to environment boxes.
    pub robot_environment: Option<PairDistance>,
    /// Robot links (other than the grasping grippers) to the held object.
    pub robot_object: Option<PairDistance>,
    /// Robot links to robot links, over the self-collision pairs checked.
    pub self_collision: Option<PairDistance>,
    /// The held object to environment boxes.
    pub object_environment: Option<PairDistance>,
}

impl Clearance {
    /// The closest pair over the robot categories (environment, object, self), leaving out
    /// object–environment, which is often a deliberate contact.
    pub fn robot_minimum(&self) -> Option<&PairDistance> {
        let categories = [
            &self.robot_environment,
            &self.robot_object,
            &self.self_collision,
        ];
        let present = categories.into_iter().flatten();
        present.min_by(|x, y| x.distance.total_cmp(&y.distance))
    }
}
