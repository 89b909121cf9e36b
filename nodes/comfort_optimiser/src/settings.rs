//! The node's settings (`config/comfort_optimiser.yaml`).
use std::path::PathBuf;

use fhrc_core::comfort::ComfortSettings;
use fhrc_ros::config::GripLimitsSetting;
use serde::Deserialize;

/// Settings of comfort_optimiser.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Settings {
    /// The planners' search (starts, iterations, attempts, the random planner's region).
    pub search: ComfortSettings,
    /// The body model; empty: `config/human_model.yaml`.
    pub human_model_file: PathBuf,
    /// The strength data; empty: `config/human_strength.yaml`.
    pub strength_file: PathBuf,
    /// The person of requests whose person has height and mass 0.
    pub default_person: PersonSetting,
    /// Most starts a request may ask for.
    pub max_starts: u32,
    /// Most operations in `also_stable_for`.
    pub max_operations: usize,
    /// Grip wrench limits in the gripper frame (as stability_service's).
    pub grip_limits: GripLimitsSetting,
}

/// A person as it appears in YAML.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PersonSetting {
    /// m.
    pub height: f64,
    /// kg.
    pub mass: f64,
    /// `right` or `left`.
    pub hand: fhrc_core::comfort::Hand,
    /// Lower corner of the standing area in `base` (z: the floor), m.
    pub standing_area_min: [f64; 3],
    /// Upper corner.
    pub standing_area_max: [f64; 3],
}

impl Default for Settings {
    fn default() -> Self {
        let person = fhrc_core::comfort::Person::average();
        Self {
            search: ComfortSettings::default(),
            human_model_file: PathBuf::new(),
            strength_file: PathBuf::new(),
            default_person: PersonSetting {
                height: person.height,
                mass: person.mass,
                hand: person.hand,
                standing_area_min: person.area_min.coords.into(),
                standing_area_max: person.area_max.coords.into(),
            },
            max_starts: 50,
            max_operations: 500,
            grip_limits: GripLimitsSetting::default(),
        }
    }
}

impl PersonSetting {
    /// As the library's type.
    pub fn person(&self) -> fhrc_core::comfort::Person {
        fhrc_core::comfort::Person {
            height: self.height,
            mass: self.mass,
            hand: self.hand,
            area_min: self.standing_area_min.into(),
            area_max: self.standing_area_max.into(),
        }
    }
}
