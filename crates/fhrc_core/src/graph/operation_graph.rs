//! The operation graph (thesis §5.2.1 Fig. 5.5(b), §6.2.1 Fig. 6.3) and its search: a column per
//! operation whose nodes are the candidates stable against it, links between neighbouring columns
//! weighted by gripper moves or contact changes, and Dijkstra from a source before the first column
//! to a sink after the last (Algorithms 1 and 2, GraphSearch).

use std::collections::{HashMap, HashSet};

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
#[derive(Debug, Clone, PartialEq, Eq)]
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
    /// Between the columns of operations `operation` and `operation + 1`: the candidates whose
    /// contacts `matched` (indices into the counted components) have classes `classes`; a link
    /// through it counts every other component as changed. `matched` is `None` for the hub of
    /// one configuration class (`classes[0]`): staying costs nothing.
    Hub {
        /// The column before.
        operation: usize,
        /// The components that must match, or `None` for "the same configuration".
        matched: Option<Vec<usize>>,
        /// Their classes.
        classes: Vec<usize>,
    },
    /// After the last operation.
    Sink,
}

/// The operation graph of a task over a candidate set.
///
/// Links between neighbouring columns go through hub nodes, so that they number O(n) per column
/// instead of the n^2 of every pair: for each subset S of the counted contact components (left,
/// right, environment), a candidate links at no cost to the hub of its classes on S, and that hub
/// links to every candidate of the next column with the same classes on S at the cost of the
/// components outside S (plus the switch). The cheapest route from `a` to `b` goes through the hub
/// of exactly the components they share, so it costs exactly the link weight of Fig. 5.5(b) / 6.3;
/// the hub of their configuration class carries the zero-cost "stay". A candidate whose transition
/// to another was removed ([`Self::remove_transition`]) links directly instead.
#[derive(Debug, Clone)]
pub struct OperationGraph {
    graph: DiGraph<GraphNode, u64>,
    source: NodeIndex,
    sink: NodeIndex,
    columns: Vec<Vec<(usize, NodeIndex)>>,
    weight: LinkWeight,
    start: Option<usize>,
    /// Transitions removed: `from -> {to}`.
    forbidden: HashMap<usize, HashSet<usize>>,
    /// Entry nodes that link directly to the next column (after a removal).
    direct: HashSet<NodeIndex>,
    removed: usize,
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
    /// O(2^c (|column i| + |column i+1|)) links between neighbouring columns, c = 2 or 3 counted
    /// components.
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
        for &(c, node) in &columns[0] {
            let cost = start.map_or(0, |s| link_cost(keys, weight, s, c));
            graph.add_edge(source, node, cost);
        }
        for (operation, pair) in columns.windows(2).enumerate() {
            link_through_hubs(&mut graph, keys, weight, operation, &pair[0], &pair[1]);
        }
        for &(_, node) in columns.last().into_iter().flatten() {
            graph.add_edge(node, sink, 0);
        }
        Ok(Self {
            graph,
            source,
            sink,
            columns,
            weight,
            start,
            forbidden: HashMap::new(),
            direct: HashSet::new(),
            removed: 0,
        })
    }

    /// The number of links.
    pub fn link_count(&self) -> usize {
        self.graph.edge_count()
    }

    /// The number of nodes (source, sink and hubs included).
    pub fn node_count(&self) -> usize {
        self.graph.node_count()
    }

    /// The transitions removed so far.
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

    /// Removes the transition from configuration `from` to configuration `to` in every pair of
    /// neighbouring columns (or from the source when `from` is `None`), Algorithm 1 line 7: a
    /// transition that cannot be planned between two configurations cannot be planned in another
    /// column either, so removing only the one link would let the search find it again. Each
    /// entry of `from` then links directly to the next column, without `to`. Returns the number of
    /// columns it was removed from.
    ///
    /// # Complexity
    /// O(columns x |column|).
    pub fn remove_transition(
        &mut self,
        from: Option<usize>,
        to: usize,
        keys: &ContactKeys,
    ) -> usize {
        let mut removed = 0;
        match from {
            None => {
                let entry = self.columns[0]
                    .iter()
                    .find(|(c, _)| *c == to)
                    .map(|(_, n)| *n);
                if let Some(edge) = entry.and_then(|n| self.graph.find_edge(self.source, n)) {
                    self.graph.remove_edge(edge);
                    removed += 1;
                }
            }
            Some(from) => {
                self.forbidden.entry(from).or_default().insert(to);
                for column in 0..self.columns.len().saturating_sub(1) {
                    removed += usize::from(self.unlink(column, from, to, keys));
                }
            }
        }
        self.removed += removed;
        removed
    }

    /// Makes `from`'s entry in `column` link directly to the next column without `to`; whether
    /// it had a route to `to` there.
    fn unlink(&mut self, column: usize, from: usize, to: usize, keys: &ContactKeys) -> bool {
        let Some(&(_, node)) = self.columns[column].iter().find(|(c, _)| *c == from) else {
            return false;
        };
        let Some(&(_, target)) = self.columns[column + 1].iter().find(|(c, _)| *c == to) else {
            return false;
        };
        if self.direct.insert(node) {
            // Removing an edge moves the last one into its index: remove from the highest down.
            let mut outgoing: Vec<EdgeIndex> = self.graph.edges(node).map(|e| e.id()).collect();
            outgoing.sort_unstable_by(|a, b| b.cmp(a));
            for edge in outgoing {
                self.graph.remove_edge(edge);
            }
            let forbidden = &self.forbidden[&from];
            for &(b, next) in &self.columns[column + 1] {
                if !forbidden.contains(&b) {
                    self.graph
                        .add_edge(node, next, link_cost(keys, self.weight, from, b));
                }
            }
            return true;
        }
        match self.graph.find_edge(node, target) {
            Some(edge) => {
                self.graph.remove_edge(edge);
                true
            }
            None => false,
        }
    }

    /// The start configuration's index in the keys, when given.
    pub fn start(&self) -> Option<usize> {
        self.start
    }
}

/// The hub links between the columns `from` (operation `operation`) and `to`.
fn link_through_hubs(
    graph: &mut DiGraph<GraphNode, u64>,
    keys: &ContactKeys,
    weight: LinkWeight,
    operation: usize,
    from: &[(usize, NodeIndex)],
    to: &[(usize, NodeIndex)],
) {
    let components = keys
        .components(weight, from.first().map_or(0, |f| f.0))
        .len();
    let mut hubs: HashMap<(Option<Vec<usize>>, Vec<usize>), NodeIndex> = HashMap::new();
    for &(a, node) in from {
        for hub_key in hub_keys(keys, weight, components, a) {
            let hub = *hubs.entry(hub_key.clone()).or_insert_with(|| {
                graph.add_node(GraphNode::Hub {
                    operation,
                    matched: hub_key.0.clone(),
                    classes: hub_key.1.clone(),
                })
            });
            graph.add_edge(node, hub, 0);
        }
    }
    for &(b, node) in to {
        for hub_key in hub_keys(keys, weight, components, b) {
            if let Some(&hub) = hubs.get(&hub_key) {
                let cost = match &hub_key.0 {
                    None => 0,
                    Some(matched) => (components - matched.len()) as u64 * CHANGE_SCALE + 1,
                };
                graph.add_edge(hub, node, cost);
            }
        }
    }
}

/// The hubs candidate `c` belongs to: its configuration class, and its classes on every subset of
/// the counted components.
fn hub_keys(
    keys: &ContactKeys,
    weight: LinkWeight,
    components: usize,
    c: usize,
) -> Vec<(Option<Vec<usize>>, Vec<usize>)> {
    let classes = keys.components(weight, c);
    let mut hub_keys = vec![(None, vec![keys.configuration(c)])];
    for mask in 0..(1_usize << components) {
        let matched: Vec<usize> = (0..components).filter(|i| mask & (1 << i) != 0).collect();
        let values = matched.iter().map(|&i| classes[i]).collect();
        hub_keys.push((Some(matched), values));
    }
    hub_keys
}

/// The cost of a link from `a` to `b`.
fn link_cost(keys: &ContactKeys, weight: LinkWeight, a: usize, b: usize) -> u64 {
    let switch = u64::from(!keys.same_configuration(a, b));
    u64::from(keys.changes(weight, a, b)) * CHANGE_SCALE + switch
}
