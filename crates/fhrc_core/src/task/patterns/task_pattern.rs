//! The catalogue of the thesis' forceful tasks as parametrised patterns (thesis §3.1, §5.3.1, §6.4).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::assembly::{ChairAssembly, StoolFabrication, TableAssembly};
use super::cutting::{CircularCut, CrossCut, RectangularCut, SquareCut, WaveCut};
use super::drilling::{DrillingAndCutting, DrillingGrid};
use super::puncturing::{CircularPuncturing, RandomPuncturing, VPuncturing};
use crate::task::error::TaskError;
use crate::task::forceful_task::ForcefulTask;

/// A forceful task pattern with its parameters. In YAML the variant is the `pattern` key
/// (snake_case) and every parameter may be omitted, e.g. `{pattern: circular_cut, radius: 0.1}`.
///
/// Random patterns (`v_puncturing`, `random_puncturing`, `drilling_and_cutting`) draw from
/// `ChaCha8Rng::seed_from_u64(seed)`, so a seed always gives the same task; the others ignore it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "pattern", rename_all = "snake_case")]
pub enum TaskPattern {
    /// Thesis Fig. 3.1: 20 cuts tangential to a circle.
    CircularCut(CircularCut),
    /// Thesis §6.4 Task 1: 20 cuts along a rectangle.
    RectangularCut(RectangularCut),
    /// 20 cuts along a square.
    SquareCut(SquareCut),
    /// Two crossing straight cuts, 20 operations.
    CrossCut(CrossCut),
    /// Thesis §6.4 Task 4: 20 cuts along a wave.
    WaveCut(WaveCut),
    /// Thesis §5.3.1: 40 punctures along a random V (random).
    VPuncturing(VPuncturing),
    /// Thesis §5.3.1: 10 random punctures (random).
    RandomPuncturing(RandomPuncturing),
    /// Thesis §5.3.1, Fig. 5.10: 40 punctures on a circle on a round board.
    CircularPuncturing(CircularPuncturing),
    /// A 3 x 3 drilling grid.
    DrillingGrid(DrillingGrid),
    /// Thesis §5.3.1, Fig. 5.12: 4 random drillings and a random straight cut (random).
    DrillingAndCutting(DrillingAndCutting),
    /// Thesis Fig. 3.2: 8 drillings, leg cuts, 4 peg and 4 leg insertions.
    TableAssembly(TableAssembly),
    /// Thesis §6.4 Task 3: 20 drillings and insertions.
    ChairAssembly(ChairAssembly),
    /// Thesis §6.4 Task 2: 20 leg cuts, 4 drillings, 4 leg insertions.
    StoolFabrication(StoolFabrication),
}

const NAMES: [&str; 13] = [
    "circular_cut",
    "rectangular_cut",
    "square_cut",
    "cross_cut",
    "wave_cut",
    "v_puncturing",
    "random_puncturing",
    "circular_puncturing",
    "drilling_grid",
    "drilling_and_cutting",
    "table_assembly",
    "chair_assembly",
    "stool_fabrication",
];

impl TaskPattern {
    /// The snake_case names of all patterns, as used in YAML's `pattern` key.
    pub fn names() -> &'static [&'static str] {
        &NAMES
    }

    /// Every pattern with its default parameters, in [`TaskPattern::names`] order.
    pub fn defaults() -> [Self; 13] {
        [
            Self::CircularCut(CircularCut::default()),
            Self::RectangularCut(RectangularCut::default()),
            Self::SquareCut(SquareCut::default()),
            Self::CrossCut(CrossCut::default()),
            Self::WaveCut(WaveCut::default()),
            Self::VPuncturing(VPuncturing::default()),
            Self::RandomPuncturing(RandomPuncturing::default()),
            Self::CircularPuncturing(CircularPuncturing::default()),
            Self::DrillingGrid(DrillingGrid::default()),
            Self::DrillingAndCutting(DrillingAndCutting::default()),
            Self::TableAssembly(TableAssembly::default()),
            Self::ChairAssembly(ChairAssembly::default()),
            Self::StoolFabrication(StoolFabrication::default()),
        ]
    }

    /// The pattern called `name` with default parameters; `None` for an unknown name.
    pub fn from_name(name: &str) -> Option<Self> {
        NAMES
            .iter()
            .position(|known| *known == name)
            .map(|i| Self::defaults()[i])
    }

    /// Parses a pattern from YAML, e.g. `pattern: wave_cut\namplitude: 0.05`.
    pub fn from_yaml_str(text: &str) -> Result<Self, TaskError> {
        serde_norway::from_str(text).map_err(|e| TaskError::from_yaml(&e))
    }

    /// The pattern's snake_case name.
    pub fn name(&self) -> &'static str {
        NAMES[self.index()]
    }

    fn index(&self) -> usize {
        match self {
            Self::CircularCut(_) => 0,
            Self::RectangularCut(_) => 1,
            Self::SquareCut(_) => 2,
            Self::CrossCut(_) => 3,
            Self::WaveCut(_) => 4,
            Self::VPuncturing(_) => 5,
            Self::RandomPuncturing(_) => 6,
            Self::CircularPuncturing(_) => 7,
            Self::DrillingGrid(_) => 8,
            Self::DrillingAndCutting(_) => 9,
            Self::TableAssembly(_) => 10,
            Self::ChairAssembly(_) => 11,
            Self::StoolFabrication(_) => 12,
        }
    }

    /// Whether the task depends on the seed.
    pub fn is_random(&self) -> bool {
        matches!(
            self,
            Self::VPuncturing(_) | Self::RandomPuncturing(_) | Self::DrillingAndCutting(_)
        )
    }

    /// Generates the task. Random patterns use `ChaCha8Rng::seed_from_u64(seed)` and get the id
    /// `{name}-{seed}`; deterministic ones ignore `seed` and get the id `{name}`.
    /// `BadPattern` (naming the parameter) when the parameters do not fit the board.
    pub fn generate(&self, seed: u64) -> Result<ForcefulTask, TaskError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut task = match self {
            Self::CircularCut(p) => p.generate(),
            Self::RectangularCut(p) => p.generate(),
            Self::SquareCut(p) => p.generate(),
            Self::CrossCut(p) => p.generate(),
            Self::WaveCut(p) => p.generate(),
            Self::VPuncturing(p) => p.generate(&mut rng),
            Self::RandomPuncturing(p) => p.generate(&mut rng),
            Self::CircularPuncturing(p) => p.generate(),
            Self::DrillingGrid(p) => p.generate(),
            Self::DrillingAndCutting(p) => p.generate(&mut rng),
            Self::TableAssembly(p) => p.generate(),
            Self::ChairAssembly(p) => p.generate(),
            Self::StoolFabrication(p) => p.generate(),
        }?;
        if self.is_random() {
            task.id = format!("{}-{seed}", self.name());
        }
        Ok(task)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_match_serde_tags_and_defaults() {
        for (name, pattern) in TaskPattern::names().iter().zip(TaskPattern::defaults()) {
            assert_eq!(pattern.name(), *name);
            let yaml = serde_norway::to_string(&pattern).unwrap();
            assert!(yaml.starts_with(&format!("pattern: {name}\n")), "{yaml}");
            assert_eq!(TaskPattern::from_name(name), Some(pattern));
        }
    }

    #[test]
    fn omitted_parameters_take_defaults() {
        let pattern = TaskPattern::from_yaml_str("pattern: circular_cut\nradius: 0.1\n").unwrap();
        assert_eq!(
            pattern,
            TaskPattern::CircularCut(CircularCut {
                radius: 0.1,
                ..CircularCut::default()
            })
        );
    }

    #[test]
    fn nested_board_parameters_take_defaults() {
        let pattern =
            TaskPattern::from_yaml_str("pattern: drilling_grid\nboard: {mass: 0.8}\n").unwrap();
        let TaskPattern::DrillingGrid(grid) = pattern else {
            panic!("wrong variant")
        };
        assert_eq!((grid.board.mass, grid.board.length), (0.8, 0.60));
    }

    #[test]
    fn unknown_parameter_is_rejected() {
        let error = TaskPattern::from_yaml_str("pattern: circular_cut\nradios: 0.1\n").unwrap_err();
        assert_eq!(error.kind(), crate::task::TaskErrorKind::Parse);
    }

    #[test]
    fn unknown_pattern_is_rejected() {
        assert!(TaskPattern::from_yaml_str("pattern: spiral_cut\n").is_err());
        assert_eq!(TaskPattern::from_name("spiral_cut"), None);
    }
}
