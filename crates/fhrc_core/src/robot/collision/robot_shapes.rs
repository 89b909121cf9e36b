//! The robot's collision bodies: every URDF collision element as a parry primitive on its link,
//! and their placement in `base` from the link poses of forward kinematics.

use nalgebra::Isometry3;
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::Pose;

use super::error::CollisionError;
use super::geometry::{ParryShape, Primitive, to_pose};

/// One link of a kinematic tree as collision checking sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkDescription {
    /// The link's name.
    pub name: String,
    /// Index of the parent link, `None` for the root.
    pub parent: Option<usize>,
    /// Its collision elements: pose in the link frame and primitive, or the kind of an
    /// unsupported element (`mesh`).
    pub collisions: Vec<(Isometry3<f64>, Result<Primitive, &'static str>)>,
}

/// A collision shape and the link that carries it.
#[derive(Debug, Clone)]
pub(crate) struct LinkShape {
    /// Index of the link in the model.
    pub link: usize,
    /// The parry shape in the link frame.
    pub body: ParryShape,
}

/// A shape placed in `base`: its pose and its axis-aligned bounding box there.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Placed {
    /// Pose of the parry shape in `base`.
    pub pose: Pose,
    /// Bounding box in `base`.
    pub aabb: Aabb,
}

impl Placed {
    /// Places `body` at `frame` (the pose of the frame the body is attached to).
    #[inline]
    pub fn new(frame: &Pose, body: &ParryShape) -> Self {
        let pose = *frame * body.local;
        Self {
            pose,
            aabb: body.local_aabb.transform_by(&pose),
        }
    }
}

/// The robot's collision shapes, grouped by link (the shapes of a link are contiguous).
#[derive(Debug, Clone)]
pub struct RobotShapes {
    link_names: Vec<String>,
    parents: Vec<Option<usize>>,
    shapes: Vec<LinkShape>,
    /// `link_ranges[l]` = the range of `shapes` belonging to link `l`.
    link_ranges: Vec<std::ops::Range<usize>>,
}

impl RobotShapes {
    /// Builds the shapes of a tree of links. A mesh element is an error
    /// ([`CollisionError::UnsupportedGeometry`]): skipping it would leave a part of the robot
    /// unchecked without anyone noticing. O(links + elements).
    pub fn from_links(links: &[LinkDescription]) -> Result<Self, CollisionError> {
        let mut shapes = Vec::new();
        let mut link_ranges = Vec::with_capacity(links.len());
        for (index, link) in links.iter().enumerate() {
            let start = shapes.len();
            for (element, (origin, primitive)) in link.collisions.iter().enumerate() {
                let body = link_body(&link.name, element, origin, primitive)?;
                shapes.push(LinkShape { link: index, body });
            }
            link_ranges.push(start..shapes.len());
        }
        Ok(Self {
            link_names: links.iter().map(|l| l.name.clone()).collect(),
            parents: links.iter().map(|l| l.parent).collect(),
            shapes,
            link_ranges,
        })
    }

    /// Names of all links, in model order.
    pub fn link_names(&self) -> &[String] {
        &self.link_names
    }

    /// Index of the link named `name`. O(links).
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.link_names.iter().position(|n| n == name)
    }

    /// Whether link `link` has at least one collision shape.
    pub fn has_geometry(&self, link: usize) -> bool {
        !self.link_ranges[link].is_empty()
    }

    /// Number of collision shapes.
    pub fn shape_count(&self) -> usize {
        self.shapes.len()
    }

    /// Parent link indices (`None` for the root).
    pub(crate) fn parents(&self) -> &[Option<usize>] {
        &self.parents
    }

    /// The shapes, grouped by link.
    pub(crate) fn shapes(&self) -> &[LinkShape] {
        &self.shapes
    }

    /// The range of shape indices of link `link`.
    pub(crate) fn link_range(&self, link: usize) -> std::ops::Range<usize> {
        self.link_ranges[link].clone()
    }

    /// Whether `ancestor` is `link` or one of its ancestors. O(depth).
    pub(crate) fn is_in_subtree(&self, link: usize, ancestor: usize) -> bool {
        let mut current = Some(link);
        while let Some(l) = current {
            if l == ancestor {
                return true;
            }
            current = self.parents[l];
        }
        false
    }

    /// Places every shape in `base` from the link poses (one per link, in model order),
    /// replacing the content of `out`. O(shapes).
    pub(crate) fn place_into(
        &self,
        link_poses: &[Isometry3<f64>],
        out: &mut Vec<Placed>,
    ) -> Result<(), CollisionError> {
        if link_poses.len() != self.link_names.len() {
            return Err(CollisionError::LinkPoseCount {
                expected: self.link_names.len(),
                actual: link_poses.len(),
            });
        }
        out.clear();
        for (link, range) in self.link_ranges.iter().enumerate() {
            if range.is_empty() {
                continue;
            }
            let frame = to_pose(&link_poses[link]);
            let bodies = self.shapes[range.clone()].iter();
            out.extend(bodies.map(|s| Placed::new(&frame, &s.body)));
        }
        Ok(())
    }
}

fn link_body(
    link: &str,
    element: usize,
    origin: &Isometry3<f64>,
    primitive: &Result<Primitive, &'static str>,
) -> Result<ParryShape, CollisionError> {
    match primitive {
        Ok(primitive) => primitive.to_parry(&format!("link `{link}` collision[{element}]"), origin),
        Err(kind) => Err(CollisionError::UnsupportedGeometry {
            link: link.to_owned(),
            index: element,
            kind,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere_link(name: &str, parent: Option<usize>) -> LinkDescription {
        LinkDescription {
            name: name.into(),
            parent,
            collisions: vec![(Isometry3::identity(), Ok(Primitive::Sphere { radius: 0.1 }))],
        }
    }

    #[test]
    fn mesh_collision_is_an_error_naming_the_link() {
        let mut link = sphere_link("hand", None);
        link.collisions.push((Isometry3::identity(), Err("mesh")));
        let error = RobotShapes::from_links(&[link]).unwrap_err();
        assert!(
            matches!(error, CollisionError::UnsupportedGeometry { link, index: 1, .. } if link == "hand")
        );
    }

    #[test]
    fn wrong_number_of_link_poses_is_an_error() {
        let shapes = RobotShapes::from_links(&[sphere_link("a", None)]).unwrap();
        let error = shapes.place_into(&[], &mut Vec::new()).unwrap_err();
        assert_eq!(
            error,
            CollisionError::LinkPoseCount {
                expected: 1,
                actual: 0
            }
        );
    }

    #[test]
    fn subtree_contains_descendants_only() {
        let links = [
            sphere_link("a", None),
            sphere_link("b", Some(0)),
            sphere_link("c", Some(1)),
        ];
        let shapes = RobotShapes::from_links(&links).unwrap();
        assert!(shapes.is_in_subtree(2, 1) && shapes.is_in_subtree(1, 1));
        assert!(!shapes.is_in_subtree(0, 1));
    }
}
