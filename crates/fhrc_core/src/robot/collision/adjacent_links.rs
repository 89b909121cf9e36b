//! Adjacent links: the pairs joined by a joint, looking through links without collision
//! geometry (as MoveIt's setup assistant does), so `right_upper_shoulder` is adjacent to `torso`
//! across the geometry-less `right_arm_mount`.

use super::robot_shapes::RobotShapes;

/// Every pair `(child, ancestor)` where `ancestor` is the nearest ancestor of `child` that has
/// collision geometry, for every link `child` with geometry. Indices are model link indices,
/// each pair ordered `(smaller, larger)`. O(links * depth).
pub fn adjacent_link_pairs(shapes: &RobotShapes) -> Vec<(usize, usize)> {
    let parents = shapes.parents();
    let with_geometry = (0..parents.len()).filter(|&l| shapes.has_geometry(l));
    let mut pairs: Vec<(usize, usize)> = with_geometry
        .filter_map(|link| {
            let mut current = parents[link];
            while let Some(p) = current {
                if shapes.has_geometry(p) {
                    return Some((link.min(p), link.max(p)));
                }
                current = parents[p];
            }
            None
        })
        .collect();
    pairs.sort_unstable();
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::collision::geometry::Primitive;
    use crate::robot::collision::robot_shapes::LinkDescription;
    use nalgebra::Isometry3;

    fn link(name: &str, parent: Option<usize>, geometry: bool) -> LinkDescription {
        let sphere = (Isometry3::identity(), Ok(Primitive::Sphere { radius: 0.1 }));
        LinkDescription {
            name: name.into(),
            parent,
            collisions: if geometry { vec![sphere] } else { vec![] },
        }
    }

    #[test]
    fn adjacency_skips_links_without_geometry() {
        let links = [
            link("base", None, false),
            link("torso", Some(0), true),
            link("mount", Some(1), false),
            link("shoulder", Some(2), true),
            link("head", Some(0), true),
        ];
        let shapes = RobotShapes::from_links(&links).unwrap();
        assert_eq!(adjacent_link_pairs(&shapes), vec![(1, 3)]);
    }
}
