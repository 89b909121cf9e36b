//! `ros2msg` schema text of the mirrored message types, built from the `fhrc_msgs` reflection the
//! way rosbag2 concatenates a message definition with its dependencies:
//!
//! ```text
//! <root definition>
//! ================================================================================
//! MSG: std_msgs/Header
//! <Header definition>
//! ...
//! ```
//!
//! Each dependency appears once, depth-first in field order; nested types are named `pkg/Name`.
//! Like rosbags, the text is normalised: constants first, then fields, no comments.
use std::collections::{BTreeMap, BTreeSet};

use fhrc_msgs::InterfaceInfo;

const SEPARATOR: &str =
    "================================================================================";

/// The `ros2msg` definition of `type_name` (`pkg/msg/Name`, or `pkg/Name`) with its dependencies,
/// or `None` when `fhrc_msgs` does not mirror that message.
pub fn message_definition(type_name: &str) -> Option<String> {
    let interfaces = message_interfaces();
    let root = interfaces.get(&short_name(type_name)?)?;
    let mut text = own_definition(root);
    let mut seen = BTreeSet::new();
    let mut order = Vec::new();
    collect_dependencies(root, &interfaces, &mut seen, &mut order);
    for dependency in order {
        let info = &interfaces[&dependency];
        text.push_str(SEPARATOR);
        text.push_str("\nMSG: ");
        text.push_str(&dependency);
        text.push('\n');
        text.push_str(&own_definition(info));
    }
    Some(text)
}

/// Whether `fhrc_msgs` mirrors the message `type_name` (`pkg/msg/Name`).
pub fn is_known_message(type_name: &str) -> bool {
    short_name(type_name).is_some_and(|name| message_interfaces().contains_key(&name))
}

/// `pkg/msg/Name` or `pkg/Name` -> `pkg/Name`.
fn short_name(type_name: &str) -> Option<String> {
    let parts: Vec<&str> = type_name.split('/').collect();
    match parts.as_slice() {
        [package, "msg", name] | [package, name] => Some(format!("{package}/{name}")),
        _ => None,
    }
}

fn message_interfaces() -> BTreeMap<String, InterfaceInfo> {
    fhrc_msgs::all_interfaces()
        .into_iter()
        .filter(|info| info.kind == "msg")
        .map(|info| (format!("{}/{}", info.package, info.name), info))
        .collect()
}

/// The definition of one message without its dependencies: constants, then fields.
fn own_definition(info: &InterfaceInfo) -> String {
    let constants = info
        .constants
        .iter()
        .map(|c| format!("{} {}={}\n", c.ros_type, c.name, c.value));
    let fields = info
        .fields
        .iter()
        .map(|f| format!("{} {}\n", f.ros_type, f.name));
    constants.chain(fields).collect()
}

/// The nested message type of a field type (`geometry_msgs/Point[]` -> `geometry_msgs/Point`),
/// `None` for primitive types.
fn nested_type(ros_type: &str) -> Option<&str> {
    let base = ros_type.split('[').next().unwrap_or(ros_type);
    base.contains('/').then_some(base)
}

fn collect_dependencies(
    info: &InterfaceInfo,
    interfaces: &BTreeMap<String, InterfaceInfo>,
    seen: &mut BTreeSet<String>,
    order: &mut Vec<String>,
) {
    for field in &info.fields {
        let Some(nested) = nested_type(&field.ros_type) else {
            continue;
        };
        if !seen.insert(nested.to_string()) {
            continue;
        }
        order.push(nested.to_string());
        if let Some(dependency) = interfaces.get(nested) {
            collect_dependencies(dependency, interfaces, seen, order);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_definition_lists_time_as_a_dependency() {
        let text = message_definition("std_msgs/msg/Header").unwrap();
        let expected = format!(
            "builtin_interfaces/Time stamp\nstring frame_id\n{SEPARATOR}\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"
        );
        assert_eq!(text, expected);
    }

    #[test]
    fn each_dependency_appears_once_depth_first() {
        let text = message_definition("fhrc_msgs/msg/ForcefulTask").unwrap();
        let names: Vec<&str> = text
            .lines()
            .filter_map(|line| line.strip_prefix("MSG: "))
            .collect();
        assert_eq!(
            names,
            [
                "std_msgs/Header",
                "builtin_interfaces/Time",
                "fhrc_msgs/ObjectDescription",
                "geometry_msgs/Point",
                "fhrc_msgs/ForcefulOperation",
                "geometry_msgs/Pose",
                "geometry_msgs/Quaternion",
                "fhrc_msgs/OperationModel",
            ]
        );
    }

    #[test]
    fn constants_come_before_fields() {
        let text = message_definition("fhrc_msgs/msg/OperatorCommand").unwrap();
        assert!(text.starts_with("uint8 NEXT=0\nuint8 REGRASP=1\nuint8 ABORT=2\n"));
        assert!(text.contains("\nuint8 command\n"));
    }

    #[test]
    fn unknown_types_have_no_definition() {
        assert!(message_definition("nobody_msgs/msg/Nothing").is_none());
        assert!(!is_known_message("not a type"));
        assert!(is_known_message("sensor_msgs/msg/JointState"));
    }
}
