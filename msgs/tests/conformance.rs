//! Conformance of the Rust mirrors (`fhrc_msgs::all_interfaces()`) with the ROS definitions.
//!
//! * fhrc_msgs' own interfaces: the `.msg`/`.srv`/`.action` files of this package, read by the
//!   small parser of the ROS 2 interface language below.
//! * The standard ROS 2 Jazzy and baxter_core_msgs types: `fixtures/external_interfaces.txt`,
//!   generated from the independent `rosbags` type system by `fixtures/generate_fixtures.py`.
//!
//! Field names, order and types must be identical; constants must have the same names, types
//! and values (numbers compared numerically).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use fhrc_msgs::{FieldInfo, InterfaceInfo, all_interfaces};

// ---------------------------------------------------------------------------------------------
// The ROS 2 interface language
// ---------------------------------------------------------------------------------------------

/// One field: its ROS type (normalised, see [`normalise_type`]), name and default value.
#[derive(Debug, Clone, PartialEq)]
struct Field {
    ros_type: String,
    name: String,
    default: Option<String>,
}

/// One constant: its ROS type, name and value as written (strings unquoted).
#[derive(Debug, Clone, PartialEq)]
struct Constant {
    ros_type: String,
    name: String,
    value: String,
}

/// A message or one part of a service or action.
#[derive(Debug, Clone, Default, PartialEq)]
struct Definition {
    fields: Vec<Field>,
    constants: Vec<Constant>,
}

/// Definitions by full name, `package/kind/Name` (`fhrc_msgs/srv/GetTask_Request`).
type Definitions = BTreeMap<String, Definition>;

const PRIMITIVES: &[&str] = &[
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32",
    "uint32", "int64", "uint64", "string", "wstring",
];
const INTEGERS: &[&str] = &[
    "byte", "char", "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64",
];

/// Whether `base` (a type without its array suffix) is a primitive, incl. `string<=N`.
fn is_primitive(base: &str) -> bool {
    let unbounded = match base.split_once("<=") {
        Some((name, bound)) if bound.parse::<u64>().is_ok() => name,
        Some(_) => return false,
        None => base,
    };
    PRIMITIVES.contains(&unbounded)
}

/// Normalises a type as written in a file of `package`: ROS 1 aliases to ROS 2 (`time`,
/// `duration` -> `builtin_interfaces/Time`, `/Duration`; `Header` -> `std_msgs/Header`; `byte`
/// and `char` -> `uint8`, the unsigned octet ROS 2 puts on the wire for both), nested types
/// without a package to `package/Name`, `pkg/msg/Name` to `pkg/Name`. The array suffix (`[]`,
/// `[N]`, `[<=N]`) is kept and checked.
fn normalise_type(package: &str, ros_type: &str) -> Result<String, String> {
    let (base, array) = ros_type.split_at(ros_type.find('[').unwrap_or(ros_type.len()));
    if !array.is_empty() {
        let inner = array
            .strip_prefix('[')
            .and_then(|a| a.strip_suffix(']'))
            .ok_or_else(|| format!("bad array suffix `{array}` in `{ros_type}`"))?;
        let size = inner.strip_prefix("<=").unwrap_or(inner);
        if !(inner.is_empty() || size.parse::<u64>().is_ok_and(|n| n > 0)) {
            return Err(format!("bad array size `{inner}` in `{ros_type}`"));
        }
    }
    let base = match base {
        "time" => "builtin_interfaces/Time".to_string(),
        "duration" => "builtin_interfaces/Duration".to_string(),
        "Header" => "std_msgs/Header".to_string(),
        "byte" | "char" => "uint8".to_string(),
        primitive if is_primitive(primitive) => primitive.to_string(),
        nested => {
            let parts: Vec<&str> = nested.split('/').collect();
            let (pkg, name) = match parts.as_slice() {
                [name] => (package, *name),
                [pkg, name] | [pkg, "msg", name] => (*pkg, *name),
                _ => return Err(format!("bad type `{ros_type}`")),
            };
            let valid_name = name.chars().next().is_some_and(|c| c.is_ascii_uppercase())
                && name.chars().all(|c| c.is_ascii_alphanumeric());
            let valid_pkg = pkg.chars().next().is_some_and(|c| c.is_ascii_lowercase())
                && pkg
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
            if !valid_name || !valid_pkg {
                return Err(format!("bad type `{ros_type}`"));
            }
            format!("{pkg}/{name}")
        }
    };
    Ok(format!("{base}{array}"))
}

/// Whether a normalised type is a string (or a bounded one), for quoted values.
fn is_string_type(ros_type: &str) -> bool {
    let base = ros_type.split("<=").next().unwrap_or(ros_type);
    base == "string" || base == "wstring"
}

/// A constant's or default's value: a quoted string (`"a # b"`, `'x'`, with `\` escapes) is
/// unquoted and may contain `#`; any other value ends at the first `#` (a comment) and is trimmed.
fn parse_value(ros_type: &str, text: &str) -> Result<String, String> {
    let text = text.trim();
    let quote = text.chars().next().filter(|c| *c == '"' || *c == '\'');
    let (Some(quote), true) = (quote, is_string_type(ros_type)) else {
        return Ok(text
            .split('#')
            .next()
            .unwrap_or_default()
            .trim()
            .to_string());
    };
    let mut value = String::new();
    let mut chars = text[1..].char_indices();
    while let Some((i, c)) = chars.next() {
        match c {
            '\\' => value.push(
                chars
                    .next()
                    .map(|(_, c)| c)
                    .ok_or("unterminated string value")?,
            ),
            c if c == quote => {
                let rest = text[1 + i + 1..].trim_start();
                if !(rest.is_empty() || rest.starts_with('#')) {
                    return Err(format!("text after the string value: `{rest}`"));
                }
                return Ok(value);
            }
            c => value.push(c),
        }
    }
    Err(format!("unterminated string value `{text}`"))
}

enum Line {
    Field(Field),
    Constant(Constant),
}

/// One line: blank or comment (`None`), `TYPE NAME=VALUE` (spaces allowed around `=`) or
/// `TYPE name [default]`, each with an optional trailing `# comment`.
fn parse_line(package: &str, line: &str) -> Result<Option<Line>, String> {
    let line = line.trim();
    if line.is_empty() || line.starts_with('#') {
        return Ok(None);
    }
    let (raw_type, rest) = line
        .split_once([' ', '\t'])
        .ok_or("a type without a name")?;
    let ros_type = normalise_type(package, raw_type)?;
    let rest = rest.trim_start();
    let name_len = rest
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(rest.len());
    let (name, after) = rest.split_at(name_len);
    if !name.chars().next().is_some_and(|c| c.is_ascii_alphabetic()) {
        return Err(format!("bad name in `{line}`"));
    }
    if let Some(value) = after.trim_start().strip_prefix('=') {
        let base = raw_type.split("<=").next().unwrap_or(raw_type);
        if raw_type.contains('[') || !PRIMITIVES.contains(&base) {
            return Err(format!(
                "constant `{name}` of non-primitive type `{raw_type}`"
            ));
        }
        if !name
            .chars()
            .all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_')
        {
            return Err(format!("constant name `{name}` is not UPPER_CASE"));
        }
        let value = parse_value(&ros_type, value)?;
        if value.is_empty() {
            return Err(format!("constant `{name}` without a value"));
        }
        return Ok(Some(Line::Constant(Constant {
            ros_type,
            name: name.to_string(),
            value,
        })));
    }
    if !(after.is_empty() || after.starts_with([' ', '\t', '#'])) {
        return Err(format!("bad field name in `{line}`"));
    }
    let after = after.trim_start();
    let default = if after.is_empty() || after.starts_with('#') {
        None
    } else {
        Some(parse_value(&ros_type, after)?)
    };
    Ok(Some(Line::Field(Field {
        ros_type,
        name: name.to_string(),
        default,
    })))
}

/// One section (a message, or one part of a service or action); `first_line` numbers errors.
fn parse_section(package: &str, text: &str, first_line: usize) -> Result<Definition, String> {
    let mut definition = Definition::default();
    let mut names = BTreeSet::new();
    for (i, line) in text.lines().enumerate() {
        let parsed =
            parse_line(package, line).map_err(|e| format!("line {}: {e}", first_line + i))?;
        let name = match parsed {
            None => continue,
            Some(Line::Field(field)) => {
                let name = field.name.clone();
                definition.fields.push(field);
                name
            }
            Some(Line::Constant(constant)) => {
                let name = constant.name.clone();
                definition.constants.push(constant);
                name
            }
        };
        if !names.insert(name.clone()) {
            return Err(format!(
                "line {}: `{name}` is defined twice",
                first_line + i
            ));
        }
    }
    Ok(definition)
}

/// The part names of each interface kind.
fn part_names(kind: &str) -> &'static [&'static str] {
    match kind {
        "msg" => &[""],
        "srv" => &["_Request", "_Response"],
        "action" => &["_Goal", "_Result", "_Feedback"],
        _ => &[],
    }
}

/// A whole interface file of `kind` (`msg`, `srv`, `action`) named `name`: its definitions by
/// full name (`srv` -> `<name>_Request`, `<name>_Response`; `action` -> `_Goal`, `_Result`,
/// `_Feedback`). Sections are separated by lines `---`.
fn parse_interface(
    package: &str,
    kind: &str,
    name: &str,
    text: &str,
) -> Result<Definitions, String> {
    let parts = part_names(kind);
    if parts.is_empty() {
        return Err(format!("unknown interface kind `{kind}`"));
    }
    let mut sections = vec![(1, String::new())];
    for (i, line) in text.lines().enumerate() {
        if line.trim() == "---" {
            sections.push((i + 2, String::new()));
        } else if let Some((_, section)) = sections.last_mut() {
            section.push_str(line);
            section.push('\n');
        }
    }
    if sections.len() != parts.len() {
        return Err(format!(
            "a .{kind} file has {} section(s), this one has {}",
            parts.len(),
            sections.len()
        ));
    }
    let mut definitions = Definitions::new();
    for (part, (first_line, section)) in parts.iter().zip(sections) {
        let definition = parse_section(package, &section, first_line)?;
        definitions.insert(format!("{package}/{kind}/{name}{part}"), definition);
    }
    Ok(definitions)
}

// ---------------------------------------------------------------------------------------------
// The references
// ---------------------------------------------------------------------------------------------

const PACKAGE: &str = "fhrc_msgs";

fn package_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every `.msg`/`.srv`/`.action` file under msgs/ (outside `target`), sorted.
fn interface_files() -> Vec<PathBuf> {
    fn walk(dir: &Path, files: &mut Vec<PathBuf>) {
        let mut entries: Vec<_> = std::fs::read_dir(dir)
            .unwrap_or_else(|e| panic!("reading {}: {e}", dir.display()))
            .map(|entry| entry.unwrap().path())
            .collect();
        entries.sort();
        for path in entries {
            if path.is_dir() {
                if path
                    .file_name()
                    .is_some_and(|n| n != "target" && n != ".git")
                {
                    walk(&path, files);
                }
            } else if path
                .extension()
                .is_some_and(|e| e == "msg" || e == "srv" || e == "action")
            {
                files.push(path);
            }
        }
    }
    let mut files = Vec::new();
    walk(&package_dir(), &mut files);
    files
}

fn relative(path: &Path) -> String {
    path.strip_prefix(package_dir())
        .unwrap_or(path)
        .display()
        .to_string()
}

/// Every fhrc_msgs definition from the interface files, with the file each comes from.
fn fhrc_definitions() -> (Definitions, BTreeMap<String, String>) {
    let mut definitions = Definitions::new();
    let mut sources = BTreeMap::new();
    let mut errors = Vec::new();
    for path in interface_files() {
        let kind = path.extension().unwrap().to_str().unwrap().to_string();
        let name = path.file_stem().unwrap().to_str().unwrap().to_string();
        let parent = path
            .parent()
            .and_then(|p| p.file_name())
            .and_then(|n| n.to_str());
        if parent != Some(kind.as_str()) {
            errors.push(format!(
                "{}: a .{kind} file must be in {kind}/",
                relative(&path)
            ));
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        match parse_interface(PACKAGE, &kind, &name, &text) {
            Ok(parsed) => {
                for key in parsed.keys() {
                    sources.insert(key.clone(), relative(&path));
                }
                definitions.extend(parsed);
            }
            Err(e) => errors.push(format!("{}: {e}", relative(&path))),
        }
    }
    assert!(
        errors.is_empty(),
        "interface files that do not parse:\n{}",
        errors.join("\n")
    );
    assert!(
        !definitions.is_empty(),
        "no interface file found under {}",
        package_dir().display()
    );
    (definitions, sources)
}

const FIXTURE: &str = "tests/fixtures/external_interfaces.txt";

fn malformed(line_number: usize, line: &str) -> ! {
    panic!("{FIXTURE}:{line_number}: malformed line `{line}`")
}

/// The definitions in the generated fixture (`interface`, `field`, `constant` lines).
fn fixture_definitions() -> Definitions {
    let path = package_dir().join(FIXTURE);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{FIXTURE}: {e}; regenerate it with generate_fixtures.py"));
    let mut definitions = Definitions::new();
    let mut current: Option<String> = None;
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let bad = || malformed(i + 1, line);
        let (keyword, rest) = line.split_once(' ').unwrap_or_else(bad);
        if keyword == "interface" {
            assert!(
                definitions
                    .insert(rest.to_string(), Definition::default())
                    .is_none(),
                "{FIXTURE}:{}: {rest} listed twice",
                i + 1
            );
            current = Some(rest.to_string());
            continue;
        }
        let definition = current
            .as_ref()
            .and_then(|name| definitions.get_mut(name))
            .unwrap_or_else(|| panic!("{FIXTURE}:{}: `{line}` before any interface", i + 1));
        let (ros_type, rest) = rest.split_once(' ').unwrap_or_else(bad);
        match keyword {
            "field" => definition.fields.push(Field {
                ros_type: ros_type.to_string(),
                name: rest.to_string(),
                default: None,
            }),
            "constant" => {
                let (name, value) = rest.split_once('=').unwrap_or_else(bad);
                definition.constants.push(Constant {
                    ros_type: ros_type.to_string(),
                    name: name.to_string(),
                    value: value.to_string(),
                });
            }
            _ => malformed(i + 1, line),
        }
    }
    definitions
}

fn mirrors() -> BTreeMap<String, InterfaceInfo> {
    all_interfaces()
        .into_iter()
        .map(|info| (info.full_name(), info))
        .collect()
}

fn fhrc_mirrors() -> BTreeMap<String, InterfaceInfo> {
    mirrors()
        .into_iter()
        .filter(|(_, info)| info.package == PACKAGE)
        .collect()
}

fn external_mirrors() -> BTreeMap<String, InterfaceInfo> {
    mirrors()
        .into_iter()
        .filter(|(_, info)| info.package != PACKAGE)
        .collect()
}

// ---------------------------------------------------------------------------------------------
// Comparison
// ---------------------------------------------------------------------------------------------

/// Every difference between the fields of `reference` (from `source`) and of the mirror.
fn field_differences(
    name: &str,
    source: &str,
    reference: &[Field],
    mirror: &[FieldInfo],
) -> Vec<String> {
    let mut differences = Vec::new();
    for i in 0..reference.len().max(mirror.len()) {
        match (reference.get(i), mirror.get(i)) {
            (Some(r), Some(m)) if r.name != m.name => differences.push(format!(
                "{name}: field #{i} is `{} {}` in {source} but `{} {}` in the Rust mirror",
                r.ros_type, r.name, m.ros_type, m.name
            )),
            (Some(r), Some(m)) if r.ros_type != m.ros_type => differences.push(format!(
                "{name}: field #{i} `{}` has type `{}` in {source} but `{}` in the Rust mirror",
                r.name, r.ros_type, m.ros_type
            )),
            (Some(r), None) => differences.push(format!(
                "{name}: field #{i} `{} {}` of {source} is missing from the Rust mirror",
                r.ros_type, r.name
            )),
            (None, Some(m)) => differences.push(format!(
                "{name}: the Rust mirror has field #{i} `{} {}`, which {source} does not",
                m.ros_type, m.name
            )),
            _ => {}
        }
    }
    differences
}

/// Parses an integer literal (decimal, or `0x`/`0o`/`0b` prefixed, optionally signed).
fn parse_integer(text: &str) -> Option<i128> {
    let (negative, digits) = match text.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, text.strip_prefix('+').unwrap_or(text)),
    };
    let lower = digits.to_ascii_lowercase();
    let magnitude = if let Some(hex) = lower.strip_prefix("0x") {
        i128::from_str_radix(hex, 16).ok()?
    } else if let Some(oct) = lower.strip_prefix("0o") {
        i128::from_str_radix(oct, 8).ok()?
    } else if let Some(bin) = lower.strip_prefix("0b") {
        i128::from_str_radix(bin, 2).ok()?
    } else {
        lower.parse().ok()?
    };
    Some(if negative { -magnitude } else { magnitude })
}

fn parse_bool(text: &str) -> Option<bool> {
    match text.to_ascii_lowercase().as_str() {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}

/// Whether two constant values of `ros_type` are equal: numbers numerically (float32 after
/// rounding to f32), bools by truth value, strings exactly.
fn values_equal(ros_type: &str, a: &str, b: &str) -> bool {
    if INTEGERS.contains(&ros_type) {
        return parse_integer(a).is_some() && parse_integer(a) == parse_integer(b);
    }
    match ros_type {
        "float32" => a
            .parse::<f32>()
            .ok()
            .zip(b.parse::<f32>().ok())
            .is_some_and(|(a, b)| a == b),
        "float64" => a
            .parse::<f64>()
            .ok()
            .zip(b.parse::<f64>().ok())
            .is_some_and(|(a, b)| a == b),
        "bool" => parse_bool(a).is_some() && parse_bool(a) == parse_bool(b),
        _ => a == b,
    }
}

/// Every difference between the constants of `reference` (from `source`) and of the mirror.
fn constant_differences(
    name: &str,
    source: &str,
    reference: &[Constant],
    mirror: &InterfaceInfo,
) -> Vec<String> {
    let mut differences = Vec::new();
    let mirrored: BTreeMap<&str, _> = mirror.constants.iter().map(|c| (c.name, c)).collect();
    if mirrored.len() != mirror.constants.len() {
        differences.push(format!("{name}: the Rust mirror defines a constant twice"));
    }
    for r in reference {
        match mirrored.get(r.name.as_str()) {
            None => differences.push(format!(
                "{name}: constant `{} {}={}` of {source} is missing from the Rust mirror",
                r.ros_type, r.name, r.value
            )),
            Some(m) if m.ros_type != r.ros_type => differences.push(format!(
                "{name}: constant `{}` has type `{}` in {source} but `{}` in the Rust mirror",
                r.name, r.ros_type, m.ros_type
            )),
            Some(m) if !values_equal(&r.ros_type, &r.value, &m.value) => differences.push(format!(
                "{name}: constant `{}` is {} in {source} but {} in the Rust mirror",
                r.name, r.value, m.value
            )),
            Some(_) => {}
        }
    }
    for m in &mirror.constants {
        if !reference.iter().any(|r| r.name == m.name) {
            differences.push(format!(
                "{name}: the Rust mirror has constant `{} {}={}`, which {source} does not",
                m.ros_type, m.name, m.value
            ));
        }
    }
    differences
}

fn assert_no_differences(what: &str, differences: &[String]) {
    assert!(
        differences.is_empty(),
        "{what} ({} difference(s)):\n{}",
        differences.len(),
        differences.join("\n")
    );
}

// ---------------------------------------------------------------------------------------------
// The parser itself
// ---------------------------------------------------------------------------------------------

fn parse_msg(text: &str) -> Definition {
    let mut parsed = parse_interface("test_msgs", "msg", "Test", text).unwrap();
    parsed.remove("test_msgs/msg/Test").unwrap()
}

fn field(ros_type: &str, name: &str, default: Option<&str>) -> Field {
    Field {
        ros_type: ros_type.into(),
        name: name.into(),
        default: default.map(Into::into),
    }
}

fn constant(ros_type: &str, name: &str, value: &str) -> Constant {
    Constant {
        ros_type: ros_type.into(),
        name: name.into(),
        value: value.into(),
    }
}

#[test]
fn parser_skips_comments_and_blank_lines() {
    let parsed =
        parse_msg("# a comment\n\n   \t\n  # indented comment\nfloat64 x # trailing\n#float64 y\n");
    assert_eq!(
        parsed,
        Definition {
            fields: vec![field("float64", "x", None)],
            constants: vec![]
        }
    );
}

#[test]
fn parser_reads_constants_with_or_without_spaces_around_the_equals_sign() {
    let parsed =
        parse_msg("int32 A=1\nint32 B = -2 # two\nint32 C =0x10\nfloat32 D= 100.0\nbool E=true\n");
    assert_eq!(
        parsed.constants,
        vec![
            constant("int32", "A", "1"),
            constant("int32", "B", "-2"),
            constant("int32", "C", "0x10"),
            constant("float32", "D", "100.0"),
            constant("bool", "E", "true"),
        ]
    );
    assert!(parsed.fields.is_empty());
    assert!(values_equal("int32", "16", "0x10"));
    assert!(values_equal("float32", "100", "100.0"));
    assert!(!values_equal("int32", "1", "2"));
}

#[test]
fn parser_reads_string_constants_plain_and_quoted() {
    let parsed = parse_msg(
        "string CMD_GO = go\nstring PLAIN=two words # comment\nstring Q1=\"a # b\"\nstring Q2='it\\'s' # c\n",
    );
    assert_eq!(
        parsed.constants,
        vec![
            constant("string", "CMD_GO", "go"),
            constant("string", "PLAIN", "two words"),
            constant("string", "Q1", "a # b"),
            constant("string", "Q2", "it's"),
        ]
    );
}

#[test]
fn parser_reads_field_defaults() {
    let parsed = parse_msg("uint8 a 5\nstring b \"x y\"\nfloat64[] c [1.0, 2.5] # list\nbool d\n");
    assert_eq!(
        parsed.fields,
        vec![
            field("uint8", "a", Some("5")),
            field("string", "b", Some("x y")),
            field("float64[]", "c", Some("[1.0, 2.5]")),
            field("bool", "d", None),
        ]
    );
}

#[test]
fn parser_normalises_ros1_aliases_and_nested_types() {
    let parsed = parse_msg(
        "time t\nduration d\nHeader h\nbyte b\nchar c\nOther o\ngeometry_msgs/Pose p\ngeometry_msgs/msg/Point[] q\n",
    );
    let types: Vec<&str> = parsed.fields.iter().map(|f| f.ros_type.as_str()).collect();
    assert_eq!(
        types,
        [
            "builtin_interfaces/Time",
            "builtin_interfaces/Duration",
            "std_msgs/Header",
            "uint8",
            "uint8",
            "test_msgs/Other",
            "geometry_msgs/Pose",
            "geometry_msgs/Point[]",
        ]
    );
}

#[test]
fn parser_reads_fixed_bounded_and_unbounded_arrays_and_bounded_strings() {
    let parsed = parse_msg("int32[3] a\nint32[<=4] b\nstring<=8 c\nstring<=8[] d\nOther[2] e\n");
    let types: Vec<&str> = parsed.fields.iter().map(|f| f.ros_type.as_str()).collect();
    assert_eq!(
        types,
        [
            "int32[3]",
            "int32[<=4]",
            "string<=8",
            "string<=8[]",
            "test_msgs/Other[2]"
        ]
    );
}

#[test]
fn parser_splits_services_and_actions_into_parts() {
    let srv = parse_interface(
        "p_msgs",
        "srv",
        "Do",
        "string a\n---\nuint8 OK=0\nbool ok\n",
    )
    .unwrap();
    assert_eq!(
        srv.keys().collect::<Vec<_>>(),
        ["p_msgs/srv/Do_Request", "p_msgs/srv/Do_Response"]
    );
    assert_eq!(
        srv["p_msgs/srv/Do_Response"].constants,
        vec![constant("uint8", "OK", "0")]
    );
    let action =
        parse_interface("p_msgs", "action", "Go", "Plan p\n---\n---\nfloat32 f\n").unwrap();
    assert_eq!(
        action.keys().collect::<Vec<_>>(),
        [
            "p_msgs/action/Go_Feedback",
            "p_msgs/action/Go_Goal",
            "p_msgs/action/Go_Result"
        ]
    );
    assert_eq!(
        action["p_msgs/action/Go_Goal"].fields,
        vec![field("p_msgs/Plan", "p", None)]
    );
    assert!(action["p_msgs/action/Go_Result"].fields.is_empty());
}

#[test]
fn parser_rejects_malformed_lines() {
    for bad in [
        "float64\n",
        "float64 x\nfloat64 x\n",
        "int32[] A=1\n",
        "geometry_msgs/Pose P=1\n",
        "int32 lower=1\n",
        "int32 A=\n",
        "float64[x] a\n",
        "bad/type/path/X a\n",
        "string S=\"open\n",
    ] {
        assert!(
            parse_interface("p_msgs", "msg", "M", bad).is_err(),
            "accepted `{bad}`"
        );
    }
    assert!(
        parse_interface("p_msgs", "srv", "S", "bool a\n").is_err(),
        "a service without ---"
    );
}

// ---------------------------------------------------------------------------------------------
// fhrc_msgs: mirrors against the interface files
// ---------------------------------------------------------------------------------------------

#[test]
fn every_interface_file_has_a_rust_mirror() {
    let (definitions, sources) = fhrc_definitions();
    let mirrors = fhrc_mirrors();
    let missing: Vec<String> = definitions
        .keys()
        .filter(|name| !mirrors.contains_key(*name))
        .map(|name| {
            format!(
                "{name} (from {}) has no Rust mirror in all_interfaces()",
                sources[name]
            )
        })
        .collect();
    assert_no_differences("interface files without a mirror", &missing);
}

#[test]
fn every_fhrc_mirror_has_an_interface_file() {
    let (definitions, _) = fhrc_definitions();
    let orphans: Vec<String> = fhrc_mirrors()
        .keys()
        .filter(|name| !definitions.contains_key(*name))
        .map(|name| format!("the Rust mirror {name} has no .msg/.srv/.action definition"))
        .collect();
    assert_no_differences("mirrors without an interface file", &orphans);
}

#[test]
fn fhrc_mirror_fields_match_the_interface_files() {
    let (definitions, sources) = fhrc_definitions();
    let mirrors = fhrc_mirrors();
    let differences: Vec<String> = definitions
        .iter()
        .filter_map(|(name, definition)| Some((name, definition, mirrors.get(name)?)))
        .flat_map(|(name, definition, mirror)| {
            field_differences(name, &sources[name], &definition.fields, &mirror.fields)
        })
        .collect();
    assert_no_differences("fields differ from the interface files", &differences);
}

#[test]
fn fhrc_mirror_constants_match_the_interface_files() {
    let (definitions, sources) = fhrc_definitions();
    let mirrors = fhrc_mirrors();
    let differences: Vec<String> = definitions
        .iter()
        .filter_map(|(name, definition)| Some((name, definition, mirrors.get(name)?)))
        .flat_map(|(name, definition, mirror)| {
            constant_differences(name, &sources[name], &definition.constants, mirror)
        })
        .collect();
    assert_no_differences("constants differ from the interface files", &differences);
}

#[test]
fn fhrc_interface_files_have_no_field_defaults_the_mirrors_would_ignore() {
    // The Rust mirrors have no per-field defaults; a default in a file would be silently lost.
    let (definitions, sources) = fhrc_definitions();
    let defaults: Vec<String> = definitions
        .iter()
        .flat_map(|(name, d)| d.fields.iter().map(move |f| (name, f)))
        .filter_map(|(name, f)| {
            let default = f.default.as_ref()?;
            Some(format!(
                "{name}.{} has default `{default}` ({})",
                f.name, sources[name]
            ))
        })
        .collect();
    assert_no_differences("field defaults", &defaults);
}

#[test]
fn cmake_generates_every_interface_file() {
    let cmake = std::fs::read_to_string(package_dir().join("CMakeLists.txt")).unwrap();
    let listed: BTreeSet<&str> = cmake
        .split('"')
        .skip(1)
        .step_by(2)
        .filter(|s| s.ends_with(".msg") || s.ends_with(".srv") || s.ends_with(".action"))
        .collect();
    let files: BTreeSet<String> = interface_files().iter().map(|p| relative(p)).collect();
    let mut differences = Vec::new();
    for file in &files {
        if !listed.contains(file.as_str()) {
            differences.push(format!(
                "{file} is not in rosidl_generate_interfaces of CMakeLists.txt"
            ));
        }
    }
    for entry in &listed {
        if !files.contains(*entry) {
            differences.push(format!(
                "CMakeLists.txt generates {entry}, which does not exist"
            ));
        }
    }
    assert_no_differences(
        "CMakeLists.txt and the interface files differ",
        &differences,
    );
}

#[test]
fn package_xml_and_cmake_depend_on_every_package_the_interface_files_use() {
    let (definitions, sources) = fhrc_definitions();
    let package_xml = std::fs::read_to_string(package_dir().join("package.xml")).unwrap();
    let cmake = std::fs::read_to_string(package_dir().join("CMakeLists.txt")).unwrap();
    let mut differences = Vec::new();
    let mut used = BTreeMap::new();
    for (name, definition) in &definitions {
        for f in &definition.fields {
            if let Some((package, _)) = f.ros_type.split_once('/')
                && package != PACKAGE
            {
                used.entry(package.to_string())
                    .or_insert_with(|| format!("{name}.{} ({})", f.name, sources[name]));
            }
        }
    }
    if definitions.keys().any(|name| name.contains("/action/")) {
        used.insert("action_msgs".into(), "the actions".into());
    }
    for (package, user) in &used {
        if !package_xml.contains(&format!("<depend>{package}</depend>")) {
            differences.push(format!(
                "package.xml lacks <depend>{package}</depend>, used by {user}"
            ));
        }
        if !cmake.contains(&format!("find_package({package} REQUIRED)")) {
            differences.push(format!(
                "CMakeLists.txt lacks find_package({package} REQUIRED), used by {user}"
            ));
        }
        let dependencies = cmake.split("DEPENDENCIES").nth(1).unwrap_or_default();
        let dependencies = dependencies.split(')').next().unwrap_or_default();
        if !dependencies.split_whitespace().any(|d| d == package) {
            differences.push(format!(
                "rosidl_generate_interfaces DEPENDENCIES lacks {package}, used by {user}"
            ));
        }
    }
    assert_no_differences("missing package dependencies", &differences);
}

// ---------------------------------------------------------------------------------------------
// Standard and baxter_core_msgs types: mirrors against the generated fixture
// ---------------------------------------------------------------------------------------------

#[test]
fn every_external_mirror_is_in_the_fixture() {
    let fixture = fixture_definitions();
    let missing: Vec<String> = external_mirrors()
        .keys()
        .filter(|name| !fixture.contains_key(*name))
        .map(|name| {
            format!(
                "{name} is mirrored but not in {FIXTURE}: add it to EXTERNAL_ROOTS in \
                 generate_fixtures.py and regenerate"
            )
        })
        .collect();
    assert_no_differences("external mirrors missing from the fixture", &missing);
}

#[test]
fn fixture_lists_only_external_types() {
    let own: Vec<String> = fixture_definitions()
        .into_keys()
        .filter(|n| n.starts_with("fhrc_msgs/"))
        .collect();
    assert!(
        own.is_empty(),
        "{FIXTURE} lists fhrc_msgs types, whose reference are the interface files: {own:?}"
    );
}

#[test]
fn external_mirror_fields_match_the_fixture() {
    let fixture = fixture_definitions();
    let differences: Vec<String> = external_mirrors()
        .iter()
        .filter_map(|(name, mirror)| Some((name, mirror, fixture.get(name)?)))
        .flat_map(|(name, mirror, reference)| {
            field_differences(name, FIXTURE, &reference.fields, &mirror.fields)
        })
        .collect();
    assert_no_differences("fields differ from the rosbags definitions", &differences);
}

#[test]
fn external_mirror_constants_match_the_fixture() {
    let fixture = fixture_definitions();
    let differences: Vec<String> = external_mirrors()
        .iter()
        .filter_map(|(name, mirror)| Some((name, mirror, fixture.get(name)?)))
        .flat_map(|(name, mirror, reference)| {
            constant_differences(name, FIXTURE, &reference.constants, mirror)
        })
        .collect();
    assert_no_differences(
        "constants differ from the rosbags definitions",
        &differences,
    );
}

// ---------------------------------------------------------------------------------------------
// The registry itself
// ---------------------------------------------------------------------------------------------

#[test]
fn all_interfaces_lists_each_mirror_once() {
    let mut seen = BTreeSet::new();
    let twice: Vec<String> = all_interfaces()
        .iter()
        .map(InterfaceInfo::full_name)
        .filter(|name| !seen.insert(name.clone()))
        .collect();
    assert!(
        twice.is_empty(),
        "listed more than once in all_interfaces(): {twice:?}"
    );
}

#[test]
fn every_type_nested_in_a_mirror_is_a_registered_message() {
    let messages: BTreeSet<String> = all_interfaces()
        .iter()
        .filter(|info| info.kind == "msg")
        .map(|info| format!("{}/{}", info.package, info.name))
        .collect();
    let mut differences = Vec::new();
    for info in all_interfaces() {
        assert!(
            part_names(info.kind)
                .iter()
                .any(|part| info.name.ends_with(part)),
            "{}: kind `{}` with that name",
            info.full_name(),
            info.kind
        );
        for f in &info.fields {
            let base = f.ros_type.split('[').next().unwrap_or_default();
            if base.contains('/') && !messages.contains(base) {
                differences.push(format!(
                    "{}.{} has type {}, which is not a message in all_interfaces()",
                    info.full_name(),
                    f.name,
                    f.ros_type
                ));
            }
        }
    }
    assert_no_differences("nested types without a registered mirror", &differences);
}
