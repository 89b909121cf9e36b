//! The grasp graph `G_g` of thesis Fig. 5.6 (§5.2.2, Algorithm 1's PlanRegrasp lines 1-2 and 8):
//! bimanual and unimanual grasps of the object, a bimanual grasp linked to each unimanual grasp it
//! contains, searched for the shortest alternating sequence from a start grasp to a goal grasp.

use std::collections::HashMap;

use nalgebra::Isometry3;
use petgraph::algo::astar;
use petgraph::graph::{NodeIndex, UnGraph};

use crate::stability::Side;

/// Two gripper placements within this distance (m) and angle (rad) are the same.
pub const SAME_PLACEMENT_TOLERANCE: f64 = 1e-6;

/// A node of the grasp graph: indices into the left and right gripper placements.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GraspNode {
    /// Both grippers: left placement, right placement.
    Bimanual(usize, usize),
    /// The left gripper alone.
    Left(usize),
    /// The right gripper alone.
    Right(usize),
}

impl GraspNode {
    /// Whether both grippers hold the object.
    pub fn is_bimanual(self) -> bool {
        matches!(self, GraspNode::Bimanual(..))
    }

    /// The placement index of `side`'s gripper, `None` when it is free.
    pub fn placement(self, side: Side) -> Option<usize> {
        match (self, side) {
            (GraspNode::Bimanual(l, _), Side::Left) | (GraspNode::Left(l), Side::Left) => Some(l),
            (GraspNode::Bimanual(_, r), Side::Right) | (GraspNode::Right(r), Side::Right) => {
                Some(r)
            }
            _ => None,
        }
    }
}

/// The grasp graph: gripper placements (poses of `<side>_gripper` in the object frame) for each
/// arm, every unimanual grasp, the bimanual pairs the caller allows, and a link between a bimanual
/// grasp and each of its two unimanual grasps. The graph is bipartite, so every path alternates.
#[derive(Debug, Clone)]
pub struct GraspGraph {
    left: Vec<Isometry3<f64>>,
    right: Vec<Isometry3<f64>>,
    graph: UnGraph<GraspNode, ()>,
    nodes: HashMap<GraspNode, NodeIndex>,
}

impl GraspGraph {
    /// The graph of `left` and `right` placements, with the bimanual grasp `(l, r)` when
    /// `compatible(left[l], right[r])` (e.g. the grippers far enough apart).
    ///
    /// # Complexity
    /// O(|left| |right|) nodes and links.
    pub fn new(
        left: Vec<Isometry3<f64>>,
        right: Vec<Isometry3<f64>>,
        compatible: impl Fn(&Isometry3<f64>, &Isometry3<f64>) -> bool,
    ) -> Self {
        let mut graph = UnGraph::default();
        let mut nodes = HashMap::new();
        let mut add = |graph: &mut UnGraph<GraspNode, ()>, node| {
            *nodes.entry(node).or_insert_with(|| graph.add_node(node))
        };
        for l in 0..left.len() {
            add(&mut graph, GraspNode::Left(l));
        }
        for r in 0..right.len() {
            add(&mut graph, GraspNode::Right(r));
        }
        for (l, lp) in left.iter().enumerate() {
            for (r, rp) in right.iter().enumerate() {
                if compatible(lp, rp) {
                    let both = add(&mut graph, GraspNode::Bimanual(l, r));
                    let (a, b) = (
                        add(&mut graph, GraspNode::Left(l)),
                        add(&mut graph, GraspNode::Right(r)),
                    );
                    graph.add_edge(both, a, ());
                    graph.add_edge(both, b, ());
                }
            }
        }
        Self {
            left,
            right,
            graph,
            nodes,
        }
    }

    /// The placements of `side`'s gripper.
    pub fn placements(&self, side: Side) -> &[Isometry3<f64>] {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }

    /// The index of `pose` among `side`'s placements (within [`SAME_PLACEMENT_TOLERANCE`]).
    pub fn find_placement(&self, side: Side, pose: &Isometry3<f64>) -> Option<usize> {
        self.placements(side)
            .iter()
            .position(|p| same_placement(p, pose))
    }

    /// The node of the grasp holding with `left` and `right` (`None` = that gripper is free), if
    /// the graph has it.
    pub fn node_of(
        &self,
        left: Option<&Isometry3<f64>>,
        right: Option<&Isometry3<f64>>,
    ) -> Option<GraspNode> {
        let l = left.map(|p| self.find_placement(Side::Left, p));
        let r = right.map(|p| self.find_placement(Side::Right, p));
        let node = match (l, r) {
            (Some(Some(l)), Some(Some(r))) => GraspNode::Bimanual(l, r),
            (Some(Some(l)), None) => GraspNode::Left(l),
            (None, Some(Some(r))) => GraspNode::Right(r),
            _ => return None,
        };
        self.nodes.contains_key(&node).then_some(node)
    }

    /// The number of links.
    pub fn link_count(&self) -> usize {
        self.graph.edge_count()
    }

    /// The shortest sequence of grasps from `from` to `to` (both included; one grasp when they are
    /// the same), alternating bimanual and unimanual; `None` when they are not connected or not in
    /// the graph.
    ///
    /// # Complexity
    /// A* with unit link costs and no heuristic (breadth-first order): O(V + E log V).
    pub fn shortest_sequence(&self, from: GraspNode, to: GraspNode) -> Option<Vec<GraspNode>> {
        let (&start, &goal) = (self.nodes.get(&from)?, self.nodes.get(&to)?);
        let (_, path) = astar(&self.graph, start, |n| n == goal, |_| 1_u32, |_| 0)?;
        Some(path.into_iter().map(|n| self.graph[n]).collect())
    }

    /// Removes the link between `a` and `b` (Algorithm 1, PlanRegrasp line 8); whether there was
    /// one.
    pub fn remove_link(&mut self, a: GraspNode, b: GraspNode) -> bool {
        let (Some(&a), Some(&b)) = (self.nodes.get(&a), self.nodes.get(&b)) else {
            return false;
        };
        match self.graph.find_edge(a, b) {
            Some(edge) => self.graph.remove_edge(edge).is_some(),
            None => false,
        }
    }
}

/// Whether two placements are the same within [`SAME_PLACEMENT_TOLERANCE`].
pub fn same_placement(a: &Isometry3<f64>, b: &Isometry3<f64>) -> bool {
    (a.translation.vector - b.translation.vector).norm() <= SAME_PLACEMENT_TOLERANCE
        && a.rotation.angle_to(&b.rotation) <= SAME_PLACEMENT_TOLERANCE
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;

    fn at(x: f64) -> Isometry3<f64> {
        Isometry3::translation(x, 0.0, 0.0)
    }

    /// Two left and two right placements, every pair allowed.
    fn two_by_two() -> GraspGraph {
        GraspGraph::new(vec![at(0.0), at(1.0)], vec![at(2.0), at(3.0)], |_, _| true)
    }

    #[test]
    fn both_grippers_moving_take_two_regrasps_through_one_gripper_each() {
        let graph = two_by_two();
        let path = graph
            .shortest_sequence(GraspNode::Bimanual(0, 0), GraspNode::Bimanual(1, 1))
            .unwrap();
        assert_eq!(path.len(), 5);
        for pair in path.windows(2) {
            assert_ne!(pair[0].is_bimanual(), pair[1].is_bimanual());
        }
        assert_eq!(path[0], GraspNode::Bimanual(0, 0));
        assert_eq!(path[4], GraspNode::Bimanual(1, 1));
    }

    #[test]
    fn one_gripper_moving_releases_it_once() {
        let graph = two_by_two();
        let path = graph
            .shortest_sequence(GraspNode::Bimanual(0, 0), GraspNode::Bimanual(0, 1))
            .unwrap();
        assert_eq!(
            path,
            vec![
                GraspNode::Bimanual(0, 0),
                GraspNode::Left(0),
                GraspNode::Bimanual(0, 1)
            ]
        );
    }

    #[test]
    fn removing_the_failing_link_gives_the_other_order_then_nothing() {
        let mut graph = two_by_two();
        let (from, to) = (GraspNode::Bimanual(0, 0), GraspNode::Bimanual(1, 1));
        let first = graph.shortest_sequence(from, to).unwrap();
        assert!(graph.remove_link(first[0], first[1]));
        assert!(!graph.remove_link(first[0], first[1]));
        let second = graph.shortest_sequence(from, to).unwrap();
        assert_eq!(second.len(), 5);
        assert_ne!(first[1], second[1]);
        assert!(graph.remove_link(second[0], second[1]));
        assert_eq!(graph.shortest_sequence(from, to), None);
    }

    #[test]
    fn incompatible_pairs_are_not_nodes() {
        let graph = GraspGraph::new(vec![at(0.0)], vec![at(0.0), at(1.0)], |l, r| {
            (l.translation.vector - r.translation.vector).norm() > 0.5
        });
        assert_eq!(graph.node_of(Some(&at(0.0)), Some(&at(0.0))), None);
        assert_eq!(
            graph.node_of(Some(&at(0.0)), Some(&at(1.0))),
            Some(GraspNode::Bimanual(0, 1))
        );
        assert_eq!(
            graph.node_of(None, Some(&at(0.0))),
            Some(GraspNode::Right(0))
        );
        assert_eq!(graph.node_of(Some(&at(5.0)), None), None);
    }

    proptest! {
        /// Every sequence found alternates, starts and ends where asked, and links each bimanual
        /// grasp only to a unimanual grasp it contains.
        #[test]
        fn sequences_alternate_through_contained_grasps(
            nl in 1usize..4, nr in 1usize..4, a in (0usize..4, 0usize..4), b in (0usize..4, 0usize..4),
        ) {
            let left = (0..nl).map(|i| at(i as f64)).collect();
            let right = (0..nr).map(|i| at(10.0 + i as f64)).collect();
            let graph = GraspGraph::new(left, right, |_, _| true);
            let (from, to) = (GraspNode::Bimanual(a.0 % nl, a.1 % nr), GraspNode::Bimanual(b.0 % nl, b.1 % nr));
            let path = graph.shortest_sequence(from, to).unwrap();
            prop_assert_eq!(path[0], from);
            prop_assert_eq!(*path.last().unwrap(), to);
            let moves = usize::from(from.placement(Side::Left) != to.placement(Side::Left))
                + usize::from(from.placement(Side::Right) != to.placement(Side::Right));
            prop_assert_eq!(path.len(), 1 + 2 * moves);
            for pair in path.windows(2) {
                let (both, one) = if pair[0].is_bimanual() { (pair[0], pair[1]) } else { (pair[1], pair[0]) };
                prop_assert!(both.is_bimanual() && !one.is_bimanual());
                let contained = [Side::Left, Side::Right]
                    .into_iter()
                    .any(|s| one.placement(s).is_some() && one.placement(s) == both.placement(s));
                prop_assert!(contained);
            }
        }
    }
}
