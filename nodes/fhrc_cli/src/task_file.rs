//! Task files: either a pattern (`pattern: circular_cut`, its parameters, optional `seed`, `id`,
//! `description`) or a whole `fhrc_msgs/ForcefulTask` written as YAML, as `ros2 topic pub` takes it.
use std::path::Path;

use fhrc_core::task::TaskPattern;
use fhrc_msgs::msg::ForcefulTask;
use fhrc_msgs::std_msgs::Header;
use fhrc_ros::convert::task_to_msg;
use serde_norway::Value;

/// Keys of a pattern file that are not the pattern's own parameters.
const PATTERN_FILE_KEYS: [&str; 3] = ["seed", "id", "description"];

/// Reads a task file into a message.
pub fn read(path: &Path) -> Result<ForcefulTask, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    parse(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// Parses task-file text.
pub fn parse(text: &str) -> Result<ForcefulTask, String> {
    let mut tree: Value = serde_norway::from_str(text).map_err(|e| e.to_string())?;
    let is_pattern = tree.get("pattern").is_some();
    if !is_pattern {
        return serde_norway::from_value(tree).map_err(|e| e.to_string());
    }
    let extras = take_keys(&mut tree);
    let seed = extras.get("seed").and_then(Value::as_u64).unwrap_or(0);
    let pattern: TaskPattern = serde_norway::from_value(tree).map_err(|e| e.to_string())?;
    let mut msg = from_pattern(&pattern, seed)?;
    if let Some(id) = extras.get("id").and_then(Value::as_str) {
        msg.id = id.to_string();
    }
    if let Some(description) = extras.get("description").and_then(Value::as_str) {
        msg.description = description.to_string();
    }
    Ok(msg)
}

fn take_keys(tree: &mut Value) -> std::collections::HashMap<&'static str, Value> {
    let mut extras = std::collections::HashMap::new();
    if let Some(map) = tree.as_mapping_mut() {
        for key in PATTERN_FILE_KEYS {
            if let Some(value) = map.remove(key) {
                extras.insert(key, value);
            }
        }
    }
    extras
}

/// Generates a pattern task as a message.
pub fn from_pattern(pattern: &TaskPattern, seed: u64) -> Result<ForcefulTask, String> {
    let task = pattern.generate(seed).map_err(|e| e.to_string())?;
    Ok(task_to_msg(&task, Header::now("base")))
}

/// Builds a pattern from its name and `key=value` parameters.
pub fn pattern_from_args(name: &str, params: &[String]) -> Result<TaskPattern, String> {
    let mut map = serde_norway::Mapping::new();
    map.insert(Value::String("pattern".into()), Value::String(name.into()));
    for param in params {
        let (key, raw) = param
            .split_once('=')
            .ok_or_else(|| format!("parameter {param:?} is not KEY=VALUE"))?;
        let value = serde_norway::from_str(raw).unwrap_or_else(|_| Value::String(raw.to_string()));
        map.insert(Value::String(key.into()), value);
    }
    serde_norway::from_value(Value::Mapping(map)).map_err(|e| format!("pattern {name}: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pattern_file_takes_seed_id_and_description() {
        let msg =
            parse("pattern: random_puncturing\nseed: 4\nid: mine\ndescription: holes\n").unwrap();
        assert_eq!(
            (
                msg.id.as_str(),
                msg.description.as_str(),
                msg.operations.len()
            ),
            ("mine", "holes", 10)
        );
        let again = parse("pattern: random_puncturing\nseed: 4\n").unwrap();
        assert_eq!(
            again.operations, msg.operations,
            "the same seed gives the same task"
        );
    }

    #[test]
    fn whole_message_file_keeps_a_nan_for_the_intake_to_reject() {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../config/tasks/bad_nan_force.yaml"
        ))
        .unwrap();
        let msg = parse(&text).unwrap();
        assert!(msg.operations[0].model.fz.is_nan());
    }

    #[test]
    fn every_example_task_file_parses_and_validates() {
        use fhrc_core::task::{OperationLibrary, TaskLimits, validate_task};
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../config/tasks");
        let mut checked = 0;
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            let msg = read(&path).unwrap();
            let parsed = fhrc_ros::convert::task_from_msg(&msg, &TaskLimits::default());
            let is_bad_example = path
                .file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("bad_"));
            let valid = parsed.is_ok_and(|task| {
                validate_task(&task, &OperationLibrary::thesis(), &TaskLimits::default()).is_ok()
            });
            assert_eq!(valid, !is_bad_example, "{}", path.display());
            checked += 1;
        }
        assert!(checked >= 5);
    }

    #[test]
    fn unknown_pattern_is_an_error_that_names_it() {
        let error = parse("pattern: spiral_cut\n").unwrap_err();
        assert!(error.contains("spiral_cut"), "{error}");
    }

    #[test]
    fn pattern_parameters_from_the_command_line_are_typed() {
        let pattern = pattern_from_args("circular_cut", &["count=12".into()]).unwrap();
        assert_eq!(from_pattern(&pattern, 0).unwrap().operations.len(), 12);
    }
}
