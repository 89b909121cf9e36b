//! The containment relation between contact configurations (thesis §6.3.2, Definition 2, with the
//! gravity condition behind ARCHITECTURE §4's same-pose rule) and the containment graph
//! (Fig. 6.4(c)).
//!
//! `q_a ⊆ q_b` iff gravity points the same way in the object frame, every environment contact point
//! of `a` is one of `b` (the same position, normal and friction coefficient), and every robot contact
//! of `a` (press or grasp) is one of `b`, all compared in the object frame as the thesis compares
//! contact regions "on the object surface". Then every wrench `a` can resist, `b` can resist too:
//! Eq. 4.3 sees the object's pose only through the weight's direction in the object frame (its
//! contacts, grasps and operation wrenches are all in that frame), and an environment contact only
//! through its position, normal and friction, so `b` has every contact force of `a` available
//! against the same external wrench, which is what Algorithm 4 relies on.
//!
//! Two refinements of the thesis' wording, both exact: (1) two placements of a board lying flat, at
//! different places on a table or turned about the vertical, are compared by their contacts (a
//! tilted board never with a flat one); requiring the whole pose to be equal, as ARCHITECTURE §4
//! words it, is sufficient too but links only profiles of one placement. (2) The thesis compares
//! environment contacts "only for the same surface ... as the friction coefficients may be
//! different"; the friction coefficient is part of each contact compared here, so contacts of equal
//! friction on two surfaces (a board on the table or on the T-shape's bar) are compared as well.
//!
//! "The same" is decided on a grid: two contacts (or gravity directions) are the same when their
//! numbers fall in the same cell of pitch [`ContainmentTolerance`] (positions in m; unit normals,
//! friction coefficients, grasp quaternions sign-fixed to `w >= 0` and gravity directions,
//! dimensionless). Near a cell boundary two nearly equal contacts may count as different: that only
//! loses pruning, never correctness.

use std::collections::HashMap;

use nalgebra::{Isometry3, Vector3};
use serde::{Deserialize, Serialize};

use super::configuration::{ContactConfiguration, ContactPoint, Side};

/// The grid pitches of "the same contact" and "the same direction of gravity".
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContainmentTolerance {
    /// Positions and translations, m (default 1e-6).
    pub position: f64,
    /// Normals, friction coefficients, quaternion components and gravity directions (default 1e-6).
    pub direction: f64,
}

impl Default for ContainmentTolerance {
    fn default() -> Self {
        Self {
            position: 1e-6,
            direction: 1e-6,
        }
    }
}

/// A contact reduced to grid cells: position, normal and friction of a point, or a grasp's pose.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
enum ContactKey {
    Environment([i64; 7]),
    Press([i64; 7]),
    Grasp(Side, [i64; 7]),
}

fn cell(value: f64, pitch: f64) -> i64 {
    (value / pitch).round() as i64
}

fn point_key(point: &ContactPoint, tol: &ContainmentTolerance) -> [i64; 7] {
    let n: Vector3<f64> = point.normal.normalize();
    let p = point.position;
    [
        cell(p.x, tol.position),
        cell(p.y, tol.position),
        cell(p.z, tol.position),
        cell(n.x, tol.direction),
        cell(n.y, tol.direction),
        cell(n.z, tol.direction),
        cell(point.friction, tol.direction),
    ]
}

fn pose_key(pose: &Isometry3<f64>, tol: &ContainmentTolerance) -> [i64; 7] {
    let t = pose.translation.vector;
    let q = pose.rotation.quaternion().coords.normalize();
    let q = if q.w < 0.0 { -q } else { q };
    [
        cell(t.x, tol.position),
        cell(t.y, tol.position),
        cell(t.z, tol.position),
        cell(q.x, tol.direction),
        cell(q.y, tol.direction),
        cell(q.z, tol.direction),
        cell(q.w, tol.direction),
    ]
}

/// The direction of gravity (`base` -z) in the object frame, on the grid: the only part of the
/// object's pose that Eq. 4.3 depends on.
fn gravity_key(pose: &Isometry3<f64>, tol: &ContainmentTolerance) -> [i64; 3] {
    let down = pose
        .rotation
        .inverse_transform_vector(&-Vector3::z())
        .normalize();
    [
        cell(down.x, tol.direction),
        cell(down.y, tol.direction),
        cell(down.z, tol.direction),
    ]
}

fn contact_keys(config: &ContactConfiguration, tol: &ContainmentTolerance) -> Vec<ContactKey> {
    let environment = config.environment.iter().flat_map(|region| {
        region
            .points
            .iter()
            .map(|p| ContactKey::Environment(point_key(p, tol)))
    });
    let presses = config
        .presses
        .iter()
        .map(|p| ContactKey::Press(point_key(p, tol)));
    let grasps = config
        .grasps
        .iter()
        .map(|(side, pose)| ContactKey::Grasp(*side, pose_key(pose, tol)));
    environment.chain(presses).chain(grasps).collect()
}

/// Definition 2: whether `b` contains `a` (`a ⊆ b`): gravity the same way in the object frame, and
/// every contact of `a` is a contact of `b` in the object frame (environment contacts of the same
/// position, normal and friction). Expects validated configurations.
///
/// # Complexity
/// O((|a| + |b|) log) with hashing.
pub fn contains(
    a: &ContactConfiguration,
    b: &ContactConfiguration,
    tol: &ContainmentTolerance,
) -> bool {
    if gravity_key(&a.object_pose, tol) != gravity_key(&b.object_pose, tol) {
        return false;
    }
    let of_b: std::collections::HashSet<ContactKey> = contact_keys(b, tol).into_iter().collect();
    contact_keys(a, tol).iter().all(|k| of_b.contains(k))
}

/// The containment graph over a set of contact configurations (thesis §6.3.2, Fig. 6.4(c)): a link
/// from `b` to `a` whenever `a ⊆ b` (`a != b`). So the predecessors of `q` are the configurations
/// that contain it (stable whenever `q` is: the activating property) and its successors those it
/// contains (unstable whenever `q` is: the blocking property). The relation is stored whole (not
/// only its transitive reduction), so one hop reaches every predecessor and successor; equal
/// configurations contain each other.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ContainmentGraph {
    predecessors: Vec<Vec<usize>>,
    successors: Vec<Vec<usize>>,
}

impl ContainmentGraph {
    /// Builds the graph: contacts are interned to ids, configurations grouped by the direction of
    /// gravity in the object frame, and each pair in a group compared as sorted id lists. Expects
    /// validated configurations.
    ///
    /// # Complexity
    /// O(n c) to intern `n` configurations of `c` contacts, then O(c) per pair within a gravity
    /// group: O(n^2 c) in the worst case (one group, e.g. a board always lying flat).
    pub fn build(configs: &[ContactConfiguration], tol: &ContainmentTolerance) -> Self {
        let mut ids: HashMap<ContactKey, u32> = HashMap::new();
        let sets: Vec<Vec<u32>> = configs
            .iter()
            .map(|c| interned(contact_keys(c, tol), &mut ids))
            .collect();
        let mut groups: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
        for (i, c) in configs.iter().enumerate() {
            groups
                .entry(gravity_key(&c.object_pose, tol))
                .or_default()
                .push(i);
        }
        let mut graph = Self {
            predecessors: vec![Vec::new(); configs.len()],
            successors: vec![Vec::new(); configs.len()],
        };
        for members in groups.values() {
            graph.link_group(members, &sets);
        }
        graph
            .predecessors
            .iter_mut()
            .for_each(|p| p.sort_unstable());
        graph.successors.iter_mut().for_each(|s| s.sort_unstable());
        graph
    }

    fn link_group(&mut self, members: &[usize], sets: &[Vec<u32>]) {
        for &a in members {
            for &b in members {
                if a != b && is_subset(&sets[a], &sets[b]) {
                    self.predecessors[a].push(b);
                    self.successors[b].push(a);
                }
            }
        }
    }

    /// Number of configurations.
    pub fn len(&self) -> usize {
        self.predecessors.len()
    }

    /// Whether the graph has no configurations.
    pub fn is_empty(&self) -> bool {
        self.predecessors.is_empty()
    }

    /// The configurations that contain `i` (its predecessors), in ascending order.
    pub fn predecessors(&self, i: usize) -> &[usize] {
        &self.predecessors[i]
    }

    /// The configurations that `i` contains (its successors), in ascending order.
    pub fn successors(&self, i: usize) -> &[usize] {
        &self.successors[i]
    }

    /// Whether `a` and `b` contain each other (the same contacts), `a != b`.
    pub fn equal(&self, a: usize, b: usize) -> bool {
        self.predecessors[a].binary_search(&b).is_ok()
            && self.successors[a].binary_search(&b).is_ok()
    }

    /// Number of containment links.
    pub fn edge_count(&self) -> usize {
        self.successors.iter().map(Vec::len).sum()
    }
}

fn interned(keys: Vec<ContactKey>, ids: &mut HashMap<ContactKey, u32>) -> Vec<u32> {
    let mut set: Vec<u32> = keys
        .into_iter()
        .map(|k| {
            let next = ids.len() as u32;
            *ids.entry(k).or_insert(next)
        })
        .collect();
    set.sort_unstable();
    set.dedup();
    set
}

/// Whether sorted, deduplicated `a` is a subset of sorted, deduplicated `b`.
fn is_subset(a: &[u32], b: &[u32]) -> bool {
    if a.len() > b.len() {
        return false;
    }
    let mut rest = b.iter();
    a.iter().all(|x| rest.by_ref().any(|y| y == x))
}

#[cfg(test)]
mod tests {
    use nalgebra::Point3;

    use super::*;
    use crate::stability::ContactRegion;

    fn point(x: f64) -> ContactPoint {
        ContactPoint {
            position: Point3::new(x, 0.0, -0.01),
            normal: -Vector3::z(),
            friction: 0.5,
        }
    }

    fn config(surface: &str, xs: &[f64], pose: Isometry3<f64>) -> ContactConfiguration {
        ContactConfiguration {
            object_pose: pose,
            environment: vec![ContactRegion {
                surface: surface.into(),
                points: xs.iter().map(|x| point(*x)).collect(),
            }],
            presses: vec![],
            grasps: vec![],
        }
    }

    #[test]
    fn more_points_on_the_same_surface_contain_fewer() {
        let tol = ContainmentTolerance::default();
        let small = config("table", &[0.0, 0.1], Isometry3::identity());
        let large = config("table", &[0.0, 0.1, 0.2], Isometry3::identity());
        assert!(contains(&small, &large, &tol));
        assert!(!contains(&large, &small, &tol));
    }

    #[test]
    fn other_friction_or_tilt_breaks_containment() {
        let tol = ContainmentTolerance::default();
        let small = config("table", &[0.0], Isometry3::identity());
        let mut slippery = config("shelf", &[0.0, 0.1], Isometry3::identity());
        slippery.environment[0].points[0].friction = 0.2;
        let tilted = Isometry3::new(Vector3::zeros(), Vector3::new(0.3, 0.0, 0.0));
        let tilted = config("table", &[0.0, 0.1], tilted);
        assert!(!contains(&small, &slippery, &tol));
        assert!(!contains(&small, &tilted, &tol));
    }

    #[test]
    fn the_same_contacts_on_another_surface_contain() {
        let tol = ContainmentTolerance::default();
        let small = config("table", &[0.0], Isometry3::identity());
        let shelf = config("shelf", &[0.0, 0.1], Isometry3::translation(0.1, 0.0, 0.3));
        assert!(contains(&small, &shelf, &tol));
    }

    #[test]
    fn moving_or_turning_about_the_vertical_keeps_containment() {
        let tol = ContainmentTolerance::default();
        let small = config("table", &[0.0], Isometry3::identity());
        let elsewhere = Isometry3::new(Vector3::new(0.4, -0.2, 0.1), Vector3::z() * 1.2);
        let large = config("table", &[0.0, 0.1], elsewhere);
        assert!(contains(&small, &large, &tol));
        assert!(!contains(&large, &small, &tol));
    }

    #[test]
    fn graph_links_supersets_as_predecessors() {
        let configs = [
            config("table", &[0.0], Isometry3::identity()),
            config("table", &[0.0, 0.1], Isometry3::identity()),
            config("table", &[0.2], Isometry3::identity()),
        ];
        let graph = ContainmentGraph::build(&configs, &ContainmentTolerance::default());
        assert_eq!(graph.predecessors(0), [1]);
        assert_eq!(graph.successors(1), [0]);
        assert!(graph.predecessors(2).is_empty());
        assert_eq!(graph.edge_count(), 1);
    }
}
