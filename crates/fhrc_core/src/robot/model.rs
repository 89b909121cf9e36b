//! The kinematic tree of a robot loaded from URDF: links, joints, limits, inertials and collision
//! geometry, with lookups by name. Robot-agnostic: Baxter is only one URDF it loads.

use std::path::Path;

use nalgebra::{Isometry3, Matrix3, Point3, Unit, Vector3};

use super::error::{RobotError, check_configuration};
use super::serial_chain::SerialChain;

/// The kind of a joint. Floating, planar and spherical URDF joints are not supported (loading fails
/// with [`RobotError::Urdf`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// Rotation about the axis, within position limits.
    Revolute,
    /// Rotation about the axis without position limits.
    Continuous,
    /// Translation along the axis, within position limits.
    Prismatic,
    /// No motion.
    Fixed,
}

impl JointKind {
    /// Whether the joint has a configuration variable.
    pub fn is_movable(self) -> bool {
        self != Self::Fixed
    }

    /// Whether the joint rotates (revolute or continuous).
    pub fn is_rotational(self) -> bool {
        matches!(self, Self::Revolute | Self::Continuous)
    }
}

/// Limits of one joint, from its URDF `<limit>`: position (rad or m), velocity (rad/s or m/s), effort
/// (N m or N). Continuous joints have infinite position limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLimits {
    /// Lower position limit.
    pub lower: f64,
    /// Upper position limit.
    pub upper: f64,
    /// Maximum speed (absolute).
    pub velocity: f64,
    /// Maximum effort (absolute).
    pub effort: f64,
}

impl JointLimits {
    /// Whether `value` lies within `[lower, upper]`.
    pub fn contains(&self, value: f64) -> bool {
        (self.lower..=self.upper).contains(&value)
    }

    /// `value` clamped into `[lower, upper]`.
    pub fn clamp(&self, value: f64) -> f64 {
        value.clamp(self.lower, self.upper)
    }

    /// The middle of the position range (0 for continuous joints).
    pub fn middle(&self) -> f64 {
        if self.lower.is_finite() && self.upper.is_finite() {
            0.5 * (self.lower + self.upper)
        } else {
            0.0
        }
    }

    /// The finite range random configurations are drawn from: the position limits, or `[-pi, pi]`
    /// for continuous joints.
    pub fn sampling_range(&self) -> (f64, f64) {
        use std::f64::consts::PI;
        (
            if self.lower.is_finite() {
                self.lower
            } else {
                -PI
            },
            if self.upper.is_finite() {
                self.upper
            } else {
                PI
            },
        )
    }
}

/// A URDF `<mimic>` relation: `value = multiplier * value(joint) + offset`. Recorded only; the model
/// treats a mimic joint as an independent configuration variable (as Pinocchio does by default).
#[derive(Debug, Clone, PartialEq)]
pub struct Mimic {
    /// The joint this one follows.
    pub joint: String,
    /// Multiplier (default 1).
    pub multiplier: f64,
    /// Offset (default 0).
    pub offset: f64,
}

/// One joint of the tree.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// Joint name.
    pub name: String,
    /// Kind of motion.
    pub kind: JointKind,
    /// Index of the parent link in [`RobotModel::links`].
    pub parent_link: usize,
    /// Index of the child link in [`RobotModel::links`].
    pub child_link: usize,
    /// Pose of the joint frame (= the child link frame at zero motion) in the parent link frame:
    /// URDF `<origin xyz rpy>`, rpy as fixed-axis roll, pitch, yaw (`R = Rz(y) Ry(p) Rx(r)`).
    pub origin: Isometry3<f64>,
    /// Unit axis of motion in the joint frame (URDF default `1 0 0`).
    pub axis: Unit<Vector3<f64>>,
    /// Position, velocity and effort limits.
    pub limits: JointLimits,
    /// The mimic relation, if the URDF declares one.
    pub mimic: Option<Mimic>,
    /// Index of this joint's value in a model configuration, `None` for fixed joints.
    pub configuration_index: Option<usize>,
}

/// Mass properties of a link, from its URDF `<inertial>` (zero mass when absent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertial {
    /// Mass, kg.
    pub mass: f64,
    /// Pose of the inertial frame in the link frame; its origin is the centre of mass.
    pub origin: Isometry3<f64>,
    /// Rotational inertia about the centre of mass, in the inertial frame, kg m².
    pub inertia: Matrix3<f64>,
}

impl Inertial {
    /// The centre of mass in the link frame.
    pub fn center_of_mass(&self) -> Point3<f64> {
        Point3::from(self.origin.translation.vector)
    }
}

/// A collision primitive of a URDF `<collision>` element, in its own frame (URDF conventions: box
/// centred at the origin, cylinder along z centred at the origin).
#[derive(Debug, Clone, PartialEq)]
pub enum CollisionShape {
    /// Box with full side lengths `size` (m).
    Box {
        /// Side lengths along x, y, z.
        size: Vector3<f64>,
    },
    /// Cylinder along z.
    Cylinder {
        /// Radius, m.
        radius: f64,
        /// Full length, m.
        length: f64,
    },
    /// Sphere.
    Sphere {
        /// Radius, m.
        radius: f64,
    },
    /// A mesh file, kept by name only (never loaded here).
    Mesh {
        /// The URDF file name, e.g. `package://pkg/meshes/part.stl`.
        filename: String,
        /// Scale along x, y, z (default 1).
        scale: Vector3<f64>,
    },
}

/// One `<collision>` element of a link: a shape and its pose in the link frame.
#[derive(Debug, Clone, PartialEq)]
pub struct CollisionGeometry {
    /// The element's `name` attribute, if any.
    pub name: Option<String>,
    /// Pose of the shape frame in the link frame.
    pub origin: Isometry3<f64>,
    /// The shape.
    pub shape: CollisionShape,
}

/// One link (frame) of the tree.
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    /// Link name; also the name of its frame.
    pub name: String,
    /// Index of the joint whose child this link is, `None` for the root.
    pub parent_joint: Option<usize>,
    /// Indices of the joints whose parent this link is.
    pub child_joints: Vec<usize>,
    /// Mass properties.
    pub inertial: Inertial,
    /// Collision geometry, in URDF order.
    pub collisions: Vec<CollisionGeometry>,
}

/// A robot's kinematic tree (thesis §3.2: the arm configuration spaces `C_l`, `C_r` are the
/// configurations of its movable joints).
///
/// Links and joints keep their URDF document order. A *model configuration* holds one value per
/// movable joint (revolute, continuous, prismatic) in URDF document order: see
/// [`RobotModel::movable_joints`] and [`Joint::configuration_index`]. Mimic joints count as
/// independent joints.
#[derive(Debug, Clone)]
pub struct RobotModel {
    pub(crate) name: String,
    pub(crate) links: Vec<Link>,
    pub(crate) joints: Vec<Joint>,
    pub(crate) movable: Vec<usize>,
    pub(crate) root: usize,
    /// Links in topological order (every parent before its children), root first.
    pub(crate) topological: Vec<usize>,
}

impl RobotModel {
    /// Loads a model from URDF text (any robot: revolute, continuous, prismatic and fixed joints).
    ///
    /// Fails with [`RobotError::Urdf`] on malformed XML, non-finite numbers, duplicate names, links
    /// that are missing or have two parents, more than one root, cycles, zero joint axes, inverted
    /// limits, negative masses, capsules and unsupported joint kinds.
    pub fn from_urdf_str(text: &str) -> Result<Self, RobotError> {
        let robot = urdf_rs::read_from_string(text)
            .map_err(|error| RobotError::urdf(format!("cannot parse: {error}")))?;
        super::urdf_import::build_model(&robot)
    }

    /// Loads a model from a URDF file (the one file read of `fhrc_core`; see
    /// [`RobotModel::from_urdf_str`]).
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Self, RobotError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|error| {
            RobotError::urdf(format!("cannot read {}: {error}", path.display()))
        })?;
        Self::from_urdf_str(&text)
    }

    /// The robot's name (`<robot name>`).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// All links, in URDF document order; a link's index is its position here.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// All joints, in URDF document order.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// The root link (the one without a parent joint).
    pub fn root_link(&self) -> &Link {
        &self.links[self.root]
    }

    /// The link called `name`.
    pub fn link(&self, name: &str) -> Option<&Link> {
        self.links.iter().find(|link| link.name == name)
    }

    /// Index of the link (frame) called `name`, or [`RobotError::UnknownFrame`].
    pub fn link_index(&self, name: &str) -> Result<usize, RobotError> {
        self.links
            .iter()
            .position(|link| link.name == name)
            .ok_or_else(|| RobotError::UnknownFrame {
                name: name.to_owned(),
            })
    }

    /// The joint called `name`.
    pub fn joint(&self, name: &str) -> Option<&Joint> {
        self.joints.iter().find(|joint| joint.name == name)
    }

    /// Index of the joint called `name`, or [`RobotError::UnknownJoint`].
    pub fn joint_index(&self, name: &str) -> Result<usize, RobotError> {
        self.joints
            .iter()
            .position(|joint| joint.name == name)
            .ok_or_else(|| RobotError::UnknownJoint {
                name: name.to_owned(),
            })
    }

    /// Indices (into [`RobotModel::joints`]) of the movable joints, in configuration order.
    pub fn movable_joints(&self) -> &[usize] {
        &self.movable
    }

    /// Names of the movable joints, in configuration order.
    pub fn movable_joint_names(&self) -> impl ExactSizeIterator<Item = &str> + '_ {
        self.movable.iter().map(|&j| self.joints[j].name.as_str())
    }

    /// Number of movable joints: the length of a model configuration.
    pub fn dof(&self) -> usize {
        self.movable.len()
    }

    /// Limits of the movable joints, in configuration order.
    pub fn limits(&self) -> impl ExactSizeIterator<Item = &JointLimits> + '_ {
        self.movable.iter().map(|&j| &self.joints[j].limits)
    }

    /// The all-zero configuration.
    pub fn zero_configuration(&self) -> Vec<f64> {
        vec![0.0; self.dof()]
    }

    /// Checks that `q` is a finite model configuration of the right length.
    pub fn check_configuration(&self, q: &[f64]) -> Result<(), RobotError> {
        check_configuration(self.movable_joint_names(), q)
    }

    /// Checks that `q` is a finite model configuration within every position limit; the error
    /// names the first offending joint ([`RobotError::OutOfLimit`]).
    pub fn check_limits(&self, q: &[f64]) -> Result<(), RobotError> {
        self.check_configuration(q)?;
        let joints = self.movable.iter().map(|&j| &self.joints[j]);
        match joints
            .zip(q)
            .find(|(joint, value)| !joint.limits.contains(**value))
        {
            Some((joint, &value)) => Err(RobotError::OutOfLimit {
                joint: joint.name.clone(),
                value,
                lower: joint.limits.lower,
                upper: joint.limits.upper,
            }),
            None => Ok(()),
        }
    }

    /// The serial chain of movable joints from frame `root` down to frame `tip`
    /// (e.g. `base` to `left_gripper`).
    pub fn chain(&self, root: &str, tip: &str) -> Result<SerialChain, RobotError> {
        SerialChain::new(self, root, tip)
    }

    /// Link indices from `link` up to the root, `link` first.
    pub(crate) fn ancestors(&self, link: usize) -> impl Iterator<Item = usize> + '_ {
        std::iter::successors(Some(link), |&l| {
            self.links[l]
                .parent_joint
                .map(|j| self.joints[j].parent_link)
        })
    }
}
