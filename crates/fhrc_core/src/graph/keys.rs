//! Contact keys: each candidate's contacts reduced to small integers once, so that a link weight
//! of the operation graph is a few integer comparisons instead of pose comparisons.

use std::collections::HashMap;

use super::candidate::{ArmContact, Candidate, environment_changes, same_configuration};

/// The link weights the operation graph can use.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "snake_case")]
pub enum LinkWeight {
    /// The number of grippers that move: 0, 1 or 2 (thesis §5.2.1, chapter 5).
    #[default]
    GripperMoves,
    /// The number of environment and robot contact changes (thesis §6.2.1, Fig. 6.3).
    ContactChanges,
}

/// The contact classes of one candidate: equal numbers mean the same contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ContactKey {
    left: usize,
    right: usize,
    environment: usize,
    configuration: usize,
}

/// The contact keys of a candidate set (and of an optional start configuration, the last entry).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ContactKeys {
    keys: Vec<ContactKey>,
}

/// Assigns class numbers: `same(a, b)` must be an equivalence (it is, up to the tolerance).
fn classes<T>(items: &[T], same: impl Fn(&T, &T) -> bool) -> Vec<usize> {
    let mut representatives: Vec<usize> = Vec::new();
    let mut class = Vec::with_capacity(items.len());
    for (i, item) in items.iter().enumerate() {
        match representatives.iter().position(|&r| same(&items[r], item)) {
            Some(k) => class.push(k),
            None => {
                class.push(representatives.len());
                representatives.push(i);
            }
        }
    }
    class
}

/// Configuration classes, comparing joints and poses only within a group of equal contacts.
fn configuration_classes(all: &[&Candidate], contacts: &[(usize, usize, usize)]) -> Vec<usize> {
    let mut groups: HashMap<(usize, usize, usize), Vec<usize>> = HashMap::new();
    let mut class = vec![0; all.len()];
    let mut next = 0;
    for (i, key) in contacts.iter().enumerate() {
        let group = groups.entry(*key).or_default();
        match group.iter().find(|&&r| same_configuration(all[r], all[i])) {
            Some(&r) => class[i] = class[r],
            None => {
                class[i] = next;
                next += 1;
                group.push(i);
            }
        }
    }
    class
}

impl ContactKeys {
    /// Keys of `candidates` followed by `start` (when given).
    ///
    /// # Complexity
    /// O(n k) contact comparisons for n candidates with k distinct contacts of each kind.
    pub fn new(candidates: &[Candidate], start: Option<&Candidate>) -> Self {
        let all: Vec<&Candidate> = candidates.iter().chain(start).collect();
        let arm = |pick: fn(&Candidate) -> &ArmContact| {
            classes(&all, |a: &&Candidate, b: &&Candidate| {
                pick(a).same_as(pick(b))
            })
        };
        let left = arm(|c| &c.left.contact);
        let right = arm(|c| &c.right.contact);
        let environment = classes(&all, |a, b| !environment_changes(a, b));
        let contacts: Vec<(usize, usize, usize)> = (0..all.len())
            .map(|i| (left[i], right[i], environment[i]))
            .collect();
        let configuration = configuration_classes(&all, &contacts);
        let keys = (0..all.len())
            .map(|i| ContactKey {
                left: left[i],
                right: right[i],
                environment: environment[i],
                configuration: configuration[i],
            })
            .collect();
        Self { keys }
    }

    /// The number of keyed configurations.
    pub fn len(&self) -> usize {
        self.keys.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.keys.is_empty()
    }

    /// Grippers whose contact differs between configurations `a` and `b` (0, 1 or 2).
    pub fn gripper_moves(&self, a: usize, b: usize) -> u32 {
        let (a, b) = (&self.keys[a], &self.keys[b]);
        u32::from(a.left != b.left) + u32::from(a.right != b.right)
    }

    /// Contact changes between `a` and `b`: gripper moves plus one for an environment change.
    pub fn contact_changes(&self, a: usize, b: usize) -> u32 {
        let environment = self.keys[a].environment != self.keys[b].environment;
        self.gripper_moves(a, b) + u32::from(environment)
    }

    /// The weight of a link from `a` to `b` under `weight`.
    pub fn changes(&self, weight: LinkWeight, a: usize, b: usize) -> u32 {
        match weight {
            LinkWeight::GripperMoves => self.gripper_moves(a, b),
            LinkWeight::ContactChanges => self.contact_changes(a, b),
        }
    }

    /// The contact classes that `weight` counts changes of (left, right; and the environment for
    /// contact changes).
    pub(crate) fn components(&self, weight: LinkWeight, i: usize) -> Vec<usize> {
        let k = &self.keys[i];
        match weight {
            LinkWeight::GripperMoves => vec![k.left, k.right],
            LinkWeight::ContactChanges => vec![k.left, k.right, k.environment],
        }
    }

    /// The configuration class of `i` (equal: the same configuration).
    pub(crate) fn configuration(&self, i: usize) -> usize {
        self.keys[i].configuration
    }

    /// Whether `a` and `b` are the same configuration (contacts, pose and joints).
    pub fn same_configuration(&self, a: usize, b: usize) -> bool {
        self.keys[a].configuration == self.keys[b].configuration
    }
}
