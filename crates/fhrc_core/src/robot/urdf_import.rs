//! Builds a [`RobotModel`] from a parsed urdf-rs robot: converts poses, axes, limits, inertials and
//! collision geometry, checks every number and the tree structure, and orders the links
//! topologically.

use std::collections::{HashMap, VecDeque};

use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};

use super::error::RobotError;
use super::model::{
    CollisionGeometry, CollisionShape, Inertial, Joint, JointKind, JointLimits, Link, Mimic,
    RobotModel,
};

/// Converts and validates `robot` (see [`RobotModel::from_urdf_str`] for what is rejected).
///
/// # Complexity
/// O(links + joints) with hashing of names.
pub(crate) fn build_model(robot: &urdf_rs::Robot) -> Result<RobotModel, RobotError> {
    let mut links = robot
        .links
        .iter()
        .map(convert_link)
        .collect::<Result<Vec<_>, _>>()?;
    let link_index = unique_names(links.iter().map(|l| l.name.as_str()), "link")?;
    unique_names(robot.joints.iter().map(|j| j.name.as_str()), "joint")?;
    let mut joints = robot
        .joints
        .iter()
        .map(|joint| convert_joint(joint, &link_index))
        .collect::<Result<Vec<_>, _>>()?;
    connect(&mut links, &joints)?;
    let root = single_root(&links)?;
    let topological = topological_order(&links, &joints, root)?;
    let movable = number_movable_joints(&mut joints);
    Ok(RobotModel {
        name: robot.name.clone(),
        links,
        joints,
        movable,
        root,
        topological,
    })
}

fn unique_names<'a>(
    names: impl Iterator<Item = &'a str>,
    what: &str,
) -> Result<HashMap<&'a str, usize>, RobotError> {
    let mut index = HashMap::new();
    for (i, name) in names.enumerate() {
        if index.insert(name, i).is_some() {
            return Err(RobotError::urdf(format!("two {what}s are named `{name}`")));
        }
    }
    Ok(index)
}

fn finite<const N: usize>(values: [f64; N], what: impl Fn() -> String) -> Result<(), RobotError> {
    match values.iter().find(|v| !v.is_finite()) {
        Some(value) => Err(RobotError::urdf(format!(
            "{}: {value} is not a finite number",
            what()
        ))),
        None => Ok(()),
    }
}

/// URDF `<origin xyz rpy>` as an isometry (`R = Rz(yaw) Ry(pitch) Rx(roll)`).
fn pose(origin: &urdf_rs::Pose, what: impl Fn() -> String) -> Result<Isometry3<f64>, RobotError> {
    finite(*origin.xyz, &what)?;
    finite(*origin.rpy, &what)?;
    let [x, y, z] = *origin.xyz;
    let [roll, pitch, yaw] = *origin.rpy;
    Ok(Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(roll, pitch, yaw),
    ))
}

fn convert_link(link: &urdf_rs::Link) -> Result<Link, RobotError> {
    let collisions = link
        .collision
        .iter()
        .enumerate()
        .map(|(i, c)| convert_collision(c, &format!("link {} collision[{i}]", link.name)))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Link {
        name: link.name.clone(),
        parent_joint: None,
        child_joints: Vec::new(),
        inertial: convert_inertial(&link.inertial, &link.name)?,
        collisions,
    })
}

fn convert_inertial(inertial: &urdf_rs::Inertial, link: &str) -> Result<Inertial, RobotError> {
    let what = || format!("link {link} inertial");
    let i = &inertial.inertia;
    finite(
        [
            inertial.mass.value,
            i.ixx,
            i.ixy,
            i.ixz,
            i.iyy,
            i.iyz,
            i.izz,
        ],
        what,
    )?;
    if inertial.mass.value < 0.0 {
        return Err(RobotError::urdf(format!(
            "link {link}: negative mass {}",
            inertial.mass.value
        )));
    }
    Ok(Inertial {
        mass: inertial.mass.value,
        origin: pose(&inertial.origin, what)?,
        inertia: Matrix3::new(
            i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
        ),
    })
}

fn convert_collision(
    collision: &urdf_rs::Collision,
    what: &str,
) -> Result<CollisionGeometry, RobotError> {
    Ok(CollisionGeometry {
        name: collision.name.clone(),
        origin: pose(&collision.origin, || what.to_owned())?,
        shape: convert_shape(&collision.geometry, what)?,
    })
}

fn convert_shape(geometry: &urdf_rs::Geometry, what: &str) -> Result<CollisionShape, RobotError> {
    use urdf_rs::Geometry as G;
    let shape = match geometry {
        G::Box { size } => CollisionShape::Box {
            size: Vector3::from(size.0),
        },
        G::Cylinder { radius, length } => CollisionShape::Cylinder {
            radius: *radius,
            length: *length,
        },
        G::Sphere { radius } => CollisionShape::Sphere { radius: *radius },
        G::Mesh { filename, scale } => CollisionShape::Mesh {
            filename: filename.clone(),
            scale: scale.map_or(Vector3::repeat(1.0), |s| Vector3::from(s.0)),
        },
        G::Capsule { .. } => {
            return Err(RobotError::urdf(format!(
                "{what}: capsules are not URDF 1.0 geometry and are not supported"
            )));
        }
    };
    check_dimensions(&shape, what)?;
    Ok(shape)
}

fn check_dimensions(shape: &CollisionShape, what: &str) -> Result<(), RobotError> {
    let dimensions: Vec<f64> = match shape {
        CollisionShape::Box { size } => size.iter().copied().collect(),
        CollisionShape::Cylinder { radius, length } => vec![*radius, *length],
        CollisionShape::Sphere { radius } => vec![*radius],
        CollisionShape::Mesh { scale, .. } => scale.iter().copied().collect(),
    };
    match dimensions.iter().find(|d| !(d.is_finite() && **d >= 0.0)) {
        Some(d) => Err(RobotError::urdf(format!(
            "{what}: dimension {d} is not a finite, non-negative number"
        ))),
        None => Ok(()),
    }
}

fn joint_kind(joint: &urdf_rs::Joint) -> Result<JointKind, RobotError> {
    use urdf_rs::JointType as T;
    match joint.joint_type {
        T::Revolute => Ok(JointKind::Revolute),
        T::Continuous => Ok(JointKind::Continuous),
        T::Prismatic => Ok(JointKind::Prismatic),
        T::Fixed => Ok(JointKind::Fixed),
        T::Floating | T::Planar | T::Spherical => Err(RobotError::urdf(format!(
            "joint {}: {:?} joints are not supported",
            joint.name, joint.joint_type
        ))),
    }
}

fn convert_joint(
    joint: &urdf_rs::Joint,
    link_index: &HashMap<&str, usize>,
) -> Result<Joint, RobotError> {
    let kind = joint_kind(joint)?;
    let find = |name: &str| {
        link_index.get(name).copied().ok_or_else(|| {
            RobotError::urdf(format!("joint {}: no link named `{name}`", joint.name))
        })
    };
    Ok(Joint {
        name: joint.name.clone(),
        kind,
        parent_link: find(&joint.parent.link)?,
        child_link: find(&joint.child.link)?,
        origin: pose(&joint.origin, || format!("joint {} origin", joint.name))?,
        axis: joint_axis(joint, kind)?,
        limits: joint_limits(joint, kind)?,
        mimic: joint.mimic.as_ref().map(|m| Mimic {
            joint: m.joint.clone(),
            multiplier: m.multiplier.unwrap_or(1.0),
            offset: m.offset.unwrap_or(0.0),
        }),
        configuration_index: None,
    })
}

/// The unit axis; fixed joints ignore theirs (it may be anything), movable ones need a non-zero one.
fn joint_axis(joint: &urdf_rs::Joint, kind: JointKind) -> Result<Unit<Vector3<f64>>, RobotError> {
    let axis = Vector3::from(joint.axis.xyz.0);
    if !kind.is_movable() {
        return Ok(Unit::try_new(axis, 1e-12).unwrap_or_else(Vector3::x_axis));
    }
    finite(joint.axis.xyz.0, || format!("joint {} axis", joint.name))?;
    Unit::try_new(axis, 1e-12)
        .ok_or_else(|| RobotError::urdf(format!("joint {}: zero axis", joint.name)))
}

fn joint_limits(joint: &urdf_rs::Joint, kind: JointKind) -> Result<JointLimits, RobotError> {
    let l = &joint.limit;
    if [l.lower, l.upper, l.velocity, l.effort]
        .iter()
        .any(|v| v.is_nan())
    {
        return Err(RobotError::urdf(format!(
            "joint {}: NaN in <limit>",
            joint.name
        )));
    }
    let (lower, upper) = match kind {
        JointKind::Continuous => (f64::NEG_INFINITY, f64::INFINITY),
        _ => (l.lower, l.upper),
    };
    if lower > upper {
        return Err(RobotError::urdf(format!(
            "joint {}: lower limit {lower} exceeds upper limit {upper}",
            joint.name
        )));
    }
    Ok(JointLimits {
        lower,
        upper,
        velocity: l.velocity.abs(),
        effort: l.effort.abs(),
    })
}

/// Fills `parent_joint` and `child_joints`; a link with two parents is an error.
fn connect(links: &mut [Link], joints: &[Joint]) -> Result<(), RobotError> {
    for (j, joint) in joints.iter().enumerate() {
        let child = &mut links[joint.child_link];
        if let Some(other) = child.parent_joint {
            return Err(RobotError::urdf(format!(
                "link {} is the child of two joints ({} and {})",
                child.name, joints[other].name, joint.name
            )));
        }
        child.parent_joint = Some(j);
        links[joint.parent_link].child_joints.push(j);
    }
    Ok(())
}

fn single_root(links: &[Link]) -> Result<usize, RobotError> {
    let mut roots = links
        .iter()
        .enumerate()
        .filter(|(_, l)| l.parent_joint.is_none());
    match (roots.next(), roots.next()) {
        (Some((root, _)), None) => Ok(root),
        (None, _) => Err(RobotError::urdf(
            "no root link: the joints form a cycle or there are no links",
        )),
        (Some((_, a)), Some((_, b))) => Err(RobotError::urdf(format!(
            "more than one root link (`{}` and `{}` have no parent joint)",
            a.name, b.name
        ))),
    }
}

/// Breadth-first order from the root; links it cannot reach lie on a cycle.
fn topological_order(
    links: &[Link],
    joints: &[Joint],
    root: usize,
) -> Result<Vec<usize>, RobotError> {
    let mut order = Vec::with_capacity(links.len());
    let mut queue = VecDeque::from([root]);
    while let Some(link) = queue.pop_front() {
        order.push(link);
        queue.extend(
            links[link]
                .child_joints
                .iter()
                .map(|&j| joints[j].child_link),
        );
    }
    if order.len() != links.len() {
        let unreached = (0..links.len())
            .find(|l| !order.contains(l))
            .unwrap_or(root);
        return Err(RobotError::urdf(format!(
            "link {} is not reachable from the root {}: the joints form a cycle",
            links[unreached].name, links[root].name
        )));
    }
    Ok(order)
}

fn number_movable_joints(joints: &mut [Joint]) -> Vec<usize> {
    let movable: Vec<usize> = (0..joints.len())
        .filter(|&j| joints[j].kind.is_movable())
        .collect();
    for (index, &j) in movable.iter().enumerate() {
        joints[j].configuration_index = Some(index);
    }
    movable
}
