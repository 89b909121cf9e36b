//! `fhrc check-stability <cases.json>`: offline stability verdicts on the library, one JSON line
//! per case, so that a user can compare fhrc's verdicts with their own tools.
//!
//! The case format (documented in the README, "Checking stability offline"):
//! ```json
//! { "cases": [ {
//!     "name": "left edge grasp",
//!     "object": { "name": "block", "shape": { "type": "box", "size": [0.1, 0.1, 0.02] },
//!                 "mass": 0.05, "centre_of_mass": [0, 0, 0], "friction": 0.5 },
//!     "object_pose": { "position": [0.6, 0.8, 0.1], "orientation": [0, 0, 0, 1] },
//!     "arms": { "left": [0, -0.55, 0, 0.75, 0, 1.26, 0] },
//!     "contacts": { "environment": [ { "surface": "table", "points": [[-0.05, -0.05, -0.01]],
//!                                      "normal": [0, 0, -1], "friction": 0.5 } ],
//!                   "presses": [ { "position": [0, 0, 0.01], "normal": [0, 0, 1], "friction": 0.5 } ],
//!                   "grasps": [ { "side": "left", "pose": { "position": [...], "orientation": [...] } } ] },
//!     "operation": { "pose": { "position": [0, 0, 0.01], "orientation": [1, 0, 0, 0] },
//!                    "type": "drilling" | "model": { "fz": 19, "fx": 6, "fy": 6 } | "wrench": [0, 0, 19, 0, 0, 0] },
//!     "options": { "force_model": "conic", "include_gravity": true, "at_rest": true,
//!                  "arm_gravity": false, "friction_model": "cone" } } ] }
//! ```
//! `arms` makes a grasp configuration (Eq. 4.2; each listed arm grasps at those joint angles),
//! `contacts` a contact configuration (Eq. 4.3); give exactly one. Poses are the object frame in
//! `base` and, for operations, presses and grasps, frames in the object frame; quaternions x, y, z, w.
use std::path::Path;
use std::process::ExitCode;

use fhrc_core::robot::{ARM_DOF, RobotModel};
use fhrc_core::stability::{
    CheckOptions, ContactConfiguration, ContactPoint, ContactRegion, GraspConfiguration,
    GripLimits, Side, Verdict, check_contacts, check_grasp,
};
use fhrc_core::task::{
    ForcefulOperation, ForcefulTask, ModelledOperation, ObjectDescription, OperationLibrary,
    OperationModel, OperationType, model_task, wrenches_to_object_frame,
};
use fhrc_ros::convert::BaxterArms;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector6};
use serde::{Deserialize, Serialize};

/// A pose as JSON: position (m) and quaternion (x, y, z, w).
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseJson {
    position: [f64; 3],
    orientation: [f64; 4],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CaseFile {
    cases: Vec<Case>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Case {
    name: String,
    object: ObjectDescription,
    object_pose: PoseJson,
    #[serde(default)]
    arms: Option<Arms>,
    #[serde(default)]
    contacts: Option<Contacts>,
    operation: Operation,
    #[serde(default)]
    options: CheckOptions,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Arms {
    left: Option<[f64; ARM_DOF]>,
    right: Option<[f64; ARM_DOF]>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct Contacts {
    environment: Vec<ContactRegion>,
    presses: Vec<ContactPoint>,
    grasps: Vec<GraspJson>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct GraspJson {
    side: Side,
    pose: PoseJson,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Operation {
    pose: PoseJson,
    #[serde(rename = "type")]
    kind: Option<OperationType>,
    model: Option<OperationModel>,
    wrench: Option<[f64; 6]>,
}

/// One verdict line.
#[derive(Debug, Serialize)]
struct VerdictLine {
    name: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    stable: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    margin: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    failing_primitive: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    reason: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
}

/// Runs the cases of `path`; exit 0 when every case got a verdict, 1 when some had an error.
pub fn run(path: &Path, urdf: Option<&Path>) -> Result<ExitCode, String> {
    let lines = verdicts(path, urdf)?;
    for line in &lines {
        println!(
            "{}",
            serde_json::to_string(line).map_err(|e| e.to_string())?
        );
    }
    Ok(if lines.iter().all(|l| l.error.is_none()) {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// The verdict of every case of `path`.
fn verdicts(path: &Path, urdf: Option<&Path>) -> Result<Vec<VerdictLine>, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let file: CaseFile =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let model = match urdf {
        Some(path) => RobotModel::from_urdf_file(path),
        None => RobotModel::baxter(),
    }
    .map_err(|e| e.to_string())?;
    let arms = BaxterArms::new(&model).map_err(|e| e.to_string())?;
    Ok(file
        .cases
        .iter()
        .map(|case| verdict_line(case, &arms))
        .collect())
}

fn verdict_line(case: &Case, arms: &BaxterArms) -> VerdictLine {
    let empty = VerdictLine {
        name: case.name.clone(),
        stable: None,
        margin: None,
        failing_primitive: None,
        reason: None,
        error: None,
    };
    match check_case(case, arms) {
        Ok(Verdict::Stable { margin }) => VerdictLine {
            stable: Some(true),
            margin: Some(margin),
            ..empty
        },
        Ok(Verdict::Unstable {
            failing_primitive,
            reason,
        }) => VerdictLine {
            stable: Some(false),
            failing_primitive,
            reason: Some(format!("{reason:?}")),
            ..empty
        },
        Err(error) => VerdictLine {
            error: Some(error),
            ..empty
        },
    }
}

fn check_case(case: &Case, arms: &BaxterArms) -> Result<Verdict, String> {
    let object_pose = pose(&case.object_pose, "object_pose")?;
    let operation = modelled_operation(&case.operation, &case.object)?;
    let limits = GripLimits::thesis();
    let verdict = match (&case.arms, &case.contacts) {
        (Some(arms_json), None) => {
            let config = grasp_configuration(arms_json, arms, object_pose)?;
            check_grasp(&config, &case.object, &operation, &limits, &case.options)
        }
        (None, Some(contacts)) => {
            let config = contact_configuration(contacts, object_pose)?;
            check_contacts(&config, &case.object, &operation, &limits, &case.options)
        }
        _ => {
            return Err(
                "give exactly one of \"arms\" (a grasp configuration) or \"contacts\"".into(),
            );
        }
    };
    verdict.map_err(|e| e.to_string())
}

fn pose(json: &PoseJson, field: &str) -> Result<Isometry3<f64>, String> {
    let [x, y, z] = json.position;
    let [qx, qy, qz, qw] = json.orientation;
    let q = Quaternion::new(qw, qx, qy, qz);
    if !(json
        .position
        .iter()
        .chain(&json.orientation)
        .all(|v| v.is_finite())
        && (q.norm() - 1.0).abs() < 1e-3)
    {
        return Err(format!(
            "{field}: needs a finite position and a unit quaternion"
        ));
    }
    Ok(Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_quaternion(q),
    ))
}

fn modelled_operation(
    json: &Operation,
    object: &ObjectDescription,
) -> Result<ModelledOperation, String> {
    let tool_pose = pose(&json.pose, "operation.pose")?;
    if let Some(w) = json.wrench {
        let wrench = Vector6::from_row_slice(&w);
        let model = OperationModel::new(w[2].abs().max(1e-9), 0.0, 0.0);
        let mut operation = ForcefulOperation::new(OperationType::Custom, "wrench", tool_pose);
        operation.model = Some(model);
        let primitives_object = wrenches_to_object_frame(&tool_pose, &[wrench]);
        return Ok(ModelledOperation {
            index: 0,
            operation,
            model,
            primitives_tool: vec![wrench],
            primitives_object,
        });
    }
    let kind = json.kind.unwrap_or(OperationType::Custom);
    let mut operation = ForcefulOperation::new(kind, "operation", tool_pose);
    operation.model = json.model;
    let task = ForcefulTask {
        id: "case".into(),
        description: String::new(),
        object: object.clone(),
        operations: vec![operation],
    };
    let mut modelled = model_task(&task, &OperationLibrary::thesis()).map_err(|e| e.to_string())?;
    Ok(modelled.operations.remove(0))
}

fn grasp_configuration(
    json: &Arms,
    arms: &BaxterArms,
    object_pose: Isometry3<f64>,
) -> Result<GraspConfiguration, String> {
    let mut grippers = Vec::new();
    for (side, q) in [(Side::Left, json.left), (Side::Right, json.right)] {
        if let Some(q) = q {
            grippers.push(
                arms.gripper_state(side, &q)
                    .map_err(|e| format!("arms.{side}: {e}"))?,
            );
        }
    }
    Ok(GraspConfiguration {
        object_pose,
        grippers,
    })
}

fn contact_configuration(
    json: &Contacts,
    object_pose: Isometry3<f64>,
) -> Result<ContactConfiguration, String> {
    let grasps = json
        .grasps
        .iter()
        .enumerate()
        .map(|(i, g)| {
            Ok((
                g.side,
                pose(&g.pose, &format!("contacts.grasps[{i}].pose"))?,
            ))
        })
        .collect::<Result<Vec<_>, String>>()?;
    Ok(ContactConfiguration {
        object_pose,
        environment: json.environment.clone(),
        presses: json.presses.clone(),
        grasps,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn example_cases_give_the_expected_verdicts() {
        let path = Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../config/examples/stability_cases.json"
        ));
        let lines = verdicts(path, None).unwrap();
        let outcomes: Vec<Option<bool>> = lines.iter().map(|l| l.stable).collect();
        assert_eq!(
            outcomes,
            [Some(true), Some(false), Some(true), Some(false), None],
            "{lines:?}"
        );
        assert!(
            lines[4]
                .error
                .as_deref()
                .is_some_and(|e| e.contains("exactly one"))
        );
        assert_eq!(lines[1].failing_primitive, Some(0));
    }

    #[test]
    fn unknown_key_in_a_case_is_an_error_that_names_it() {
        let dir = std::env::temp_dir().join(format!("fhrc-cases-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("bad.json");
        std::fs::write(&path, r#"{"cases": [{"name": "x", "objekt": {}}]}"#).unwrap();
        let error = verdicts(&path, None).unwrap_err();
        assert!(error.contains("objekt"), "{error}");
    }
}
