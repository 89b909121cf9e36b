//! Cross-check (issue 4, item 6): our grasp-check verdicts (Eq. 4.2) equal those of an independent
//! formulation, the full Eq. 4.2 with explicit joint torques solved by scipy's HiGHS, on the cases of
//! `fixtures/stability_highs.json` (random cases and cases within a relative 1e-4 or 1e-6 of the
//! boundary). Regenerate with `fixtures/generate_stability_fixture.py`.

use fhrc_core::stability::{
    CheckOptions, GraspConfiguration, GripLimits, GripperState, PreparedGrasp, Side,
};
use fhrc_core::task::{ObjectDescription, ObjectShape};
use nalgebra::{
    Isometry3, Point3, Quaternion, SMatrix, Translation3, UnitQuaternion, Vector3, Vector6,
};
use serde::Deserialize;

#[derive(Deserialize)]
struct Fixture {
    grip_limits: Limits,
    cases: Vec<Case>,
}

#[derive(Deserialize)]
struct Limits {
    upper: [f64; 6],
    lower: [f64; 6],
}

#[derive(Deserialize)]
struct Pose {
    translation: [f64; 3],
    rotation: [f64; 4],
}

#[derive(Deserialize)]
struct Object {
    mass: f64,
    centre_of_mass: [f64; 3],
}

#[derive(Deserialize)]
struct Gripper {
    side: Side,
    pose: Pose,
    jacobian: [[f64; 7]; 6],
    effort_limit: [f64; 7],
    gravity_torque: [f64; 7],
}

#[derive(Deserialize)]
struct Case {
    object: Object,
    object_pose: Pose,
    grippers: Vec<Gripper>,
    options: CheckOptions,
    wrench: [f64; 6],
    kind: String,
    stable: bool,
    margin: f64,
}

fn isometry(pose: &Pose) -> Isometry3<f64> {
    let [x, y, z, w] = pose.rotation;
    let [tx, ty, tz] = pose.translation;
    Isometry3::from_parts(
        Translation3::new(tx, ty, tz),
        UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z)),
    )
}

fn gripper(g: &Gripper) -> GripperState {
    GripperState {
        side: g.side,
        pose: isometry(&g.pose),
        jacobian: SMatrix::from_fn(|r, c| g.jacobian[r][c]),
        effort_limit: g.effort_limit,
        gravity_torque: g.gravity_torque,
    }
}

fn object(o: &Object) -> ObjectDescription {
    let [x, y, z] = o.centre_of_mass;
    ObjectDescription {
        name: "fixture".into(),
        shape: ObjectShape::Box {
            size: Vector3::new(0.6, 0.4, 0.3),
        },
        mass: o.mass,
        centre_of_mass: Point3::new(x, y, z),
        friction: 0.5,
    }
}

fn load() -> Fixture {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/stability_highs.json"
    );
    let text = std::fs::read_to_string(path).expect("the committed fixture");
    serde_json::from_str(&text).expect("a well-formed fixture")
}

#[test]
fn verdicts_equal_highs_on_every_fixture_case() {
    let fixture = load();
    let limits = GripLimits {
        upper: Vector6::from(fixture.grip_limits.upper),
        lower: Vector6::from(fixture.grip_limits.lower),
    };
    let mut wrong = Vec::new();
    let mut worst_margin_gap: f64 = 0.0;
    for (i, case) in fixture.cases.iter().enumerate() {
        let config = GraspConfiguration {
            object_pose: isometry(&case.object_pose),
            grippers: case.grippers.iter().map(gripper).collect(),
        };
        let prepared =
            PreparedGrasp::new(&config, &object(&case.object), &limits, &case.options).unwrap();
        let verdict = prepared
            .check_wrenches(&[Vector6::from(case.wrench)])
            .unwrap();
        if verdict.is_stable() != case.stable {
            wrong.push((i, case.kind.clone(), case.margin));
        }
        let ours = prepared.margin(&Vector6::from(case.wrench)).unwrap().margin;
        worst_margin_gap = worst_margin_gap.max((ours - case.margin).abs());
    }
    let near = fixture
        .cases
        .iter()
        .filter(|c| c.margin.abs() < 1e-7)
        .count();
    let bimanual = fixture
        .cases
        .iter()
        .filter(|c| c.grippers.len() == 2)
        .count();
    println!(
        "{} of {} verdicts equal HiGHS ({bimanual} bimanual, {near} within 1e-7 of the boundary, \
         none skipped); largest margin difference {worst_margin_gap:.1e}",
        fixture.cases.len() - wrong.len(),
        fixture.cases.len()
    );
    assert!(fixture.cases.len() >= 500);
    assert!(
        wrong.is_empty(),
        "disagreements (index, kind, HiGHS margin): {wrong:?}"
    );
    assert!(worst_margin_gap < 1e-6, "{worst_margin_gap}");
}
