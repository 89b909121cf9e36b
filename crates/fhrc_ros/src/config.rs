//! YAML configuration with command-line overrides.
//!
//! A node's settings are a serde struct with defaults and `deny_unknown_fields`; the file is
//! optional, and `--set a.b=value` replaces one value (parsed as YAML) before the struct is built,
//! so a typo in a key is an error that names it.
use std::path::{Path, PathBuf};

use fhrc_core::robot::collision::{AllowedCollisions, Environment};
use fhrc_core::stability::GripLimits;
use fhrc_core::task::OperationLibrary;
use serde::Deserialize;
use serde::de::DeserializeOwned;
use serde_norway::Value;

/// Why a configuration could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("cannot read {path}: {reason}")]
    Read { path: PathBuf, reason: String },
    /// The YAML does not fit the settings (unknown key, wrong type, ...).
    #[error("invalid configuration {source_name}: {reason}")]
    Invalid { source_name: String, reason: String },
    /// An override is not of the form `key=value`.
    #[error("invalid override {text:?}: expected KEY=VALUE, e.g. max_operations=500")]
    Override { text: String },
}

/// Loads settings from an optional YAML file, then applies `key=value` overrides.
pub fn load<T: DeserializeOwned>(
    path: Option<&Path>,
    overrides: &[String],
) -> Result<T, ConfigError> {
    let mut tree = match path {
        Some(path) => read_tree(path)?,
        None => Value::Mapping(Default::default()),
    };
    for text in overrides {
        apply_override(&mut tree, text)?;
    }
    let source_name = path.map_or_else(|| "(defaults)".to_string(), |p| p.display().to_string());
    serde_norway::from_value(tree).map_err(|e| ConfigError::Invalid {
        source_name,
        reason: e.to_string(),
    })
}

fn read_tree(path: &Path) -> Result<Value, ConfigError> {
    let text = std::fs::read_to_string(path).map_err(|e| ConfigError::Read {
        path: path.to_path_buf(),
        reason: e.to_string(),
    })?;
    if text.trim().is_empty() {
        return Ok(Value::Mapping(Default::default()));
    }
    serde_norway::from_str(&text).map_err(|e| ConfigError::Invalid {
        source_name: path.display().to_string(),
        reason: e.to_string(),
    })
}

fn apply_override(tree: &mut Value, text: &str) -> Result<(), ConfigError> {
    let (key, raw) = text.split_once('=').ok_or_else(|| ConfigError::Override {
        text: text.to_string(),
    })?;
    if key.trim().is_empty() {
        return Err(ConfigError::Override {
            text: text.to_string(),
        });
    }
    let value: Value =
        serde_norway::from_str(raw).unwrap_or_else(|_| Value::String(raw.to_string()));
    let mut slot = tree;
    for part in key.trim().split('.') {
        if !slot.is_mapping() {
            *slot = Value::Mapping(Default::default());
        }
        let map = slot.as_mapping_mut().ok_or_else(|| ConfigError::Override {
            text: text.to_string(),
        })?;
        slot = map
            .entry(Value::String(part.to_string()))
            .or_insert(Value::Null);
    }
    *slot = value;
    Ok(())
}

/// The project's `config/` directory: `$FHRC_CONFIG_DIR`, else `config/` next to the working
/// directory or above the executable (so `target/release/<node>` finds the checkout's config).
pub fn config_dir() -> PathBuf {
    if let Ok(dir) = std::env::var("FHRC_CONFIG_DIR") {
        return PathBuf::from(dir);
    }
    let candidates = std::iter::once(PathBuf::from("config")).chain(
        std::env::current_exe().ok().into_iter().flat_map(|exe| {
            exe.ancestors()
                .skip(1)
                .take(4)
                .map(|d| d.join("config"))
                .collect::<Vec<_>>()
        }),
    );
    candidates
        .into_iter()
        .find(|d| d.is_dir())
        .unwrap_or_else(|| PathBuf::from("config"))
}

/// The robot model a node loads: `setting` when it is not empty, else `urdf/baxter.urdf` beside
/// the config directory.
pub fn robot_urdf_path(setting: &Path) -> PathBuf {
    if !setting.as_os_str().is_empty() {
        return setting.to_path_buf();
    }
    config_dir()
        .parent()
        .map_or_else(|| PathBuf::from("urdf"), |root| root.join("urdf"))
        .join("baxter.urdf")
}

/// The node's config file: `--config`, else `config/<file_name>` when it exists.
pub fn node_config_path(explicit: Option<&Path>, file_name: &str) -> Option<PathBuf> {
    explicit
        .map(Path::to_path_buf)
        .or_else(|| Some(config_dir().join(file_name)).filter(|p| p.is_file()))
}

/// The text of `path`, or [`ConfigError::Read`] naming it.
pub fn read_text(path: &Path) -> Result<String, ConfigError> {
    std::fs::read_to_string(path).map_err(|e| ConfigError::Read {
        path: path.to_path_buf(),
        reason: e.to_string(),
    })
}

/// The operation library: `file` when not empty, else `config/operations.yaml` when it exists,
/// else the thesis' built-in models.
pub fn operation_library(file: &Path) -> Result<OperationLibrary, ConfigError> {
    let path = if file.as_os_str().is_empty() {
        Some(config_dir().join("operations.yaml")).filter(|p| p.is_file())
    } else {
        Some(file.to_path_buf())
    };
    let Some(path) = path else {
        return Ok(OperationLibrary::thesis());
    };
    OperationLibrary::from_yaml_str(&read_text(&path)?).map_err(|e| ConfigError::Invalid {
        source_name: path.display().to_string(),
        reason: e.to_string(),
    })
}

/// The environment `name` from `config/environments/<name>.yaml` (names: letters, digits, `_`,
/// `-`); [`ConfigError::Read`] when there is no such file.
pub fn environment(name: &str) -> Result<Environment, ConfigError> {
    let valid = !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
    let path = config_dir()
        .join("environments")
        .join(format!("{name}.yaml"));
    if !valid {
        return Err(ConfigError::Invalid {
            source_name: "environment".into(),
            reason: format!("{name:?} is not an environment name (letters, digits, _ and -)"),
        });
    }
    Environment::from_yaml_str(&read_text(&path)?).map_err(|e| ConfigError::Invalid {
        source_name: path.display().to_string(),
        reason: e.to_string(),
    })
}

/// Baxter's allowed self-collision pairs, `config/robot/baxter_allowed_collisions.yaml`.
pub fn allowed_collisions() -> Result<AllowedCollisions, ConfigError> {
    let path = config_dir()
        .join("robot")
        .join("baxter_allowed_collisions.yaml");
    AllowedCollisions::from_yaml_str(&read_text(&path)?).map_err(|e| ConfigError::Invalid {
        source_name: path.display().to_string(),
        reason: e.to_string(),
    })
}

/// Grip wrench limits as they appear in a node's YAML (`grip_limits: {upper, lower}`), in the
/// gripper frame; the default is the thesis' (5.3: Baxter's grippers on foam boards).
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GripLimitsSetting {
    /// `f+` = [Px, Py, Pz, Rx, Ry, Rz], N and N m.
    pub upper: [f64; 6],
    /// `f-`.
    pub lower: [f64; 6],
}

impl Default for GripLimitsSetting {
    fn default() -> Self {
        let thesis = GripLimits::thesis();
        Self {
            upper: std::array::from_fn(|i| thesis.upper[i]),
            lower: std::array::from_fn(|i| thesis.lower[i]),
        }
    }
}

impl GripLimitsSetting {
    /// As the library's type.
    pub fn limits(&self) -> GripLimits {
        GripLimits {
            upper: self.upper.into(),
            lower: self.lower.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, serde::Deserialize, PartialEq)]
    #[serde(deny_unknown_fields, default)]
    struct Settings {
        limit: u32,
        nested: Nested,
    }

    #[derive(Debug, serde::Deserialize, PartialEq, Default)]
    #[serde(deny_unknown_fields, default)]
    struct Nested {
        name: String,
    }

    impl Default for Settings {
        fn default() -> Self {
            Self {
                limit: 7,
                nested: Nested::default(),
            }
        }
    }

    #[test]
    fn defaults_apply_without_a_file() {
        let settings: Settings = load(None, &[]).unwrap();
        assert_eq!(settings, Settings::default());
    }

    #[test]
    fn overrides_set_nested_values() {
        let settings: Settings = load(None, &["limit=3".into(), "nested.name=abc".into()]).unwrap();
        assert_eq!(settings.limit, 3);
        assert_eq!(settings.nested.name, "abc");
    }

    #[test]
    fn unknown_key_is_an_error_that_names_it() {
        let error = load::<Settings>(None, &["limt=3".into()]).unwrap_err();
        assert!(error.to_string().contains("limt"), "{error}");
    }

    #[test]
    fn override_without_equals_is_an_error() {
        assert!(matches!(
            load::<Settings>(None, &["limit".into()]),
            Err(ConfigError::Override { .. })
        ));
    }
}
