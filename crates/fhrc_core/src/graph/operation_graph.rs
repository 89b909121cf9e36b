//! The operation graph (thesis §5.2.1 Fig. 5.5(b), §6.2.1 Fig. 6.3) and its search: a column per
//! operation whose nodes are the candidates stable against it, links between neighbouring columns
//! weighted by gripper moves or contact changes, and Dijkstra from a source before the first column
//! to a sink after the last (Algorithms 1 and 2, GraphSearch).

use petgraph::algo::astar;
use petgraph::graph::{DiGraph, EdgeIndex, NodeIndex};
use petgraph::visit::EdgeRef;

use super::error::GraphError;
use super::keys::{ContactKeys, LinkWeight};
use super::sequence::{StableSequence, StableTable};

/// A link's cost: its changes scaled by this, plus one when it switches to another configuration
/// with the same contacts, so that among minimal-change sequences the fewest configurations win.
const CHANGE_SCALE: u64 = 1 << 32;

/// A node of the operation graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GraphNode {
    /// Before the first operation: the start configuration (or none).
    Source,
    /// Candidate `candidate` in the column of operation `operation`.
    Entry {
        /// The operation (column).
        operation: usize,
        /// The candidate.
        candidate: usize,
    },
    /// After the last operation.
    Sink,
}

/// The operation graph of a task over a candidate set.
#[derive(Debug, Clone)]
pub struct OperationGraph {
    graph: DiGraph<GraphNode, u64>,
    source: NodeIndex,
    sink: NodeIndex,
    weight: LinkWeight,
    start: Option<usize>,
    removed: usize,
}

/// What [`OperationGraph::remove_link`] names: the link into `operation`'s column at `to` from the
/// previous column at `from` (`from` is `None` for the source's link into the first column).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Link {
    /// The operation entered.
    pub operation: usize,
    /// The candidate before (`None`: the start configuration).
    pub from: Option<usize>,
    /// The candidate after.
    pub to: usize,
}

impl OperationGraph {
    /// Builds the graph from the stability table (Algorithm 1 line 1, Algorithm 2
    /// BuildOperationGraph). `start`, when given, is the start configuration's index in `keys`
    /// (its last entry, [`ContactKeys::new`]); the source's links then cost the changes from it.
    ///
    /// Errors: [`GraphError::NoOperations`], [`GraphError::NoStableConfiguration`] naming the
    /// first operation with an empty column.
    ///
    /// # Complexity
    /// O(sum over neighbouring columns of |column i| x |column i+1|) links.
    pub fn build(
        table: &StableTable,
        keys: &ContactKeys,
        weight: LinkWeight,
        start: Option<usize>,
    ) -> Result<Self, GraphError> {
        if table.operations == 0 {
            return Err(GraphError::NoOperations);
        }
        if let Some(operation) = table.first_uncovered() {
            return Err(GraphError::NoStableConfiguration { operation });
        }
        let mut graph = DiGraph::new();
        let source = graph.add_node(GraphNode::Source);
        let columns: Vec<Vec<(usize, NodeIndex)>> = (0..table.operations)
            .map(|operation| {
                table
                    .column(operation)
                    .map(|candidate| {
                        let node = GraphNode::Entry {
                            operation,
                            candidate,
                        };
                        (candidate, graph.add_node(node))
                    })
                    .collect()
            })
            .collect();
        let sink = graph.add_node(GraphNode::Sink);
        let cost = |a: usize, b: usize| link_cost(keys, weight, a, b);
        for &(c, node) in &columns[0] {
            graph.add_edge(source, node, start.map_or(0, |s| cost(s, c)));
        }
        for pair in columns.windows(2) {
            for &(a, from) in &pair[0] {
                for &(b, to) in &pair[1] {
                    graph.add_edge(from, to, cost(a, b));
                }
            }
        }
        for &(_, node) in columns.last().into_iter().flatten() {
            graph.add_edge(node, sink, 0);
        }
        Ok(Self {
            graph,
            source,
            sink,
            weight,
            start,
            removed: 0,
        })
    }

    /// The number of links.
    pub fn link_count(&self) -> usize {
        self.graph.edge_count()
    }

    /// The number of nodes (source and sink included).
    pub fn node_count(&self) -> usize {
        self.graph.node_count()
    }

    /// The links removed so far.
    pub fn removed_links(&self) -> usize {
        self.removed
    }

    /// The min-change sequence (Dijkstra; the min-regrasp planner of §5.2.1), or `None` when no
    /// path is left.
    ///
    /// # Complexity
    /// O((V + E) log V).
    pub fn shortest_sequence(&self, keys: &ContactKeys) -> Option<StableSequence> {
        let sink = self.sink;
        let (_, path) = astar(
            &self.graph,
            self.source,
            |n| n == sink,
            |e| *e.weight(),
            |_| 0,
        )?;
        let chosen: Vec<usize> = path
            .iter()
            .filter_map(|n| match self.graph[*n] {
                GraphNode::Entry { candidate, .. } => Some(candidate),
                _ => None,
            })
            .collect();
        Some(StableSequence::from_choices(&chosen, keys, self.start))
    }

    /// Removes `link` (Algorithm 1 line 7); `false` when there is no such link.
    pub fn remove_link(&mut self, link: Link) -> bool {
        let Some(edge) = self.find(link) else {
            return false;
        };
        self.graph.remove_edge(edge);
        self.removed += 1;
        true
    }

    /// Removes every link from configuration `from` to configuration `to` in any pair of
    /// neighbouring columns (or from the source when `from` is `None`): a transition that cannot be
    /// planned between two configurations cannot be planned in another column either, so removing
    /// only the one link of Algorithm 1 line 7 would let the search find it again. Returns the
    /// number of links removed.
    ///
    /// # Complexity
    /// O(E).
    pub fn remove_transition(&mut self, from: Option<usize>, to: usize) -> usize {
        let matches = |g: &DiGraph<GraphNode, u64>, e: EdgeIndex| {
            let (a, b) = g.edge_endpoints(e).expect("edge index in range");
            let from_matches = match (g[a], from) {
                (GraphNode::Source, None) => true,
                (GraphNode::Entry { candidate, .. }, Some(f)) => candidate == f,
                _ => false,
            };
            from_matches && matches!(g[b], GraphNode::Entry { candidate, .. } if candidate == to)
        };
        let mut removed = 0;
        // Removing an edge moves the last edge into its index: walk from the end.
        for index in (0..self.graph.edge_count()).rev() {
            let edge = EdgeIndex::new(index);
            if matches(&self.graph, edge) {
                self.graph.remove_edge(edge);
                removed += 1;
            }
        }
        self.removed += removed;
        removed
    }

    fn entry(&self, operation: usize, candidate: usize) -> Option<NodeIndex> {
        let wanted = GraphNode::Entry {
            operation,
            candidate,
        };
        self.graph.node_indices().find(|n| self.graph[*n] == wanted)
    }

    fn find(&self, link: Link) -> Option<EdgeIndex> {
        let to = self.entry(link.operation, link.to)?;
        let from = match link.from {
            None if link.operation == 0 => self.source,
            None => return None,
            Some(from) => self.entry(link.operation.checked_sub(1)?, from)?,
        };
        self.graph
            .edges_directed(to, petgraph::Direction::Incoming)
            .find(|e| e.source() == from)
            .map(|e| e.id())
    }

    /// The start configuration's index in the keys, when given.
    pub fn start(&self) -> Option<usize> {
        self.start
    }

    /// The weight the links count.
    pub fn weight(&self) -> LinkWeight {
        self.weight
    }
}

/// The cost of a link from `a` to `b`.
fn link_cost(keys: &ContactKeys, weight: LinkWeight, a: usize, b: usize) -> u64 {
    let switch = u64::from(!keys.same_configuration(a, b));
    u64::from(keys.changes(weight, a, b)) * CHANGE_SCALE + switch
}
