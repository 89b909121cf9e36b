//! Hand-built contact checks (Eq. 4.3): a board on a table, friction, presses and grasps as
//! wrench-box contacts, bad input.

mod support;

use fhrc_core::stability::{
    CheckOptions, ContactPoint, FrictionModel, GripLimits, PreparedContacts, Side, StabilityError,
    UnstableReason, Verdict,
};
use nalgebra::{Isometry3, Point3, Vector3, Vector6};
use support::stability_cases::{board, on_table};

const G: f64 = 9.81;

fn options(friction_model: FrictionModel) -> CheckOptions {
    CheckOptions {
        friction_model,
        ..CheckOptions::default()
    }
}

fn check(
    config: &fhrc_core::stability::ContactConfiguration,
    w: Vector6<f64>,
    model: FrictionModel,
) -> Verdict {
    PreparedContacts::new(
        config,
        &board(1.0, Point3::origin()),
        &GripLimits::thesis(),
        &options(model),
    )
    .unwrap()
    .check_wrenches(&[w])
    .unwrap()
}

fn push_x(f: f64) -> Vector6<f64> {
    Vector6::new(f, 0.0, 0.0, 0.0, 0.0, 0.0)
}

#[test]
fn board_on_a_table_carries_its_weight() {
    for model in [FrictionModel::Cone, FrictionModel::pyramid()] {
        assert_eq!(
            check(&on_table(0.5), Vector6::zeros(), model),
            Verdict::Stable { margin: 0.0 }
        );
    }
}

#[test]
fn frictionless_table_cannot_resist_a_sideways_push() {
    let v = check(&on_table(0.0), push_x(0.1), FrictionModel::Cone);
    assert_eq!(
        v,
        Verdict::Unstable {
            failing_primitive: Some(0),
            reason: UnstableReason::ContactInfeasible
        }
    );
}

#[test]
fn friction_holds_a_push_below_mu_times_the_weight() {
    // The push acts at the object origin, 0.01 m above the contacts: the normal forces shift but
    // their sum stays m g, so the friction limit is mu m g = 4.905 N.
    assert!(check(&on_table(0.5), push_x(4.8), FrictionModel::Cone).is_stable());
    assert!(!check(&on_table(0.5), push_x(5.0), FrictionModel::Cone).is_stable());
}

#[test]
fn pyramid_holds_a_push_along_its_edge_but_less_between_edges() {
    // The 8-sided inscribed pyramid has edges at 0, 45, ... degrees about the inward normal's
    // tangent basis; between edges its reach is mu cos(pi / 8) = 0.924 mu. A push of 0.95 mu m g
    // at 22.5 degrees from an edge fits the cone but not the pyramid.
    let config = on_table(0.5);
    let cone = FrictionModel::Cone;
    let pyramid = FrictionModel::pyramid();
    let mut found_gap = false;
    for k in 0..16 {
        let angle = k as f64 * std::f64::consts::PI / 8.0;
        let f = 0.95 * 0.5 * G;
        let w = Vector6::new(f * angle.cos(), f * angle.sin(), 0.0, 0.0, 0.0, 0.0);
        let (c, p) = (check(&config, w, cone), check(&config, w, pyramid));
        assert!(c.is_stable());
        found_gap |= !p.is_stable();
    }
    assert!(found_gap);
}

#[test]
fn a_press_from_above_adds_friction() {
    // Pressing down with up to mu' f on top adds normal force to the table: the frictionless-press
    // case cannot help horizontally, a frictional press can push sideways itself.
    let mut config = on_table(0.0);
    config.presses.push(ContactPoint {
        position: Point3::new(0.0, 0.0, 0.01),
        normal: Vector3::z(),
        friction: 1.0,
    });
    assert!(check(&config, push_x(3.0), FrictionModel::Cone).is_stable());
}

#[test]
fn presses_that_only_hold_against_a_push_from_below_fail_at_rest() {
    // Four frictional presses on the top corners and no table: drilling up from below (19 N along
    // object +z at the centre, 6 N deviations) is held against the presses, but at zero force (the
    // cone's apex, index nF = 4) nothing carries the weight.
    let config = fhrc_core::stability::ContactConfiguration {
        object_pose: Isometry3::translation(0.7, 0.0, 0.0),
        environment: vec![],
        presses: [(0.3, 0.2), (-0.3, 0.2), (0.3, -0.2), (-0.3, -0.2)]
            .iter()
            .map(|(x, y)| support::stability_cases::board_point(*x, *y, 1, 1.0))
            .collect(),
        grasps: vec![],
    };
    let object = board(0.4, Point3::origin());
    let pose = Isometry3::translation(0.0, 0.0, -0.01);
    let operation = support::stability_cases::drilling(&object, pose);
    let verdict = |options: CheckOptions| {
        PreparedContacts::new(&config, &object, &GripLimits::thesis(), &options)
            .unwrap()
            .check_operation(&operation)
            .unwrap()
    };
    let primitives_only = CheckOptions {
        at_rest: false,
        ..CheckOptions::default()
    };
    assert!(verdict(primitives_only).is_stable());
    assert_eq!(
        verdict(CheckOptions::default()),
        Verdict::Unstable {
            failing_primitive: Some(4),
            reason: UnstableReason::ContactInfeasible
        }
    );
}

#[test]
fn a_grasp_is_a_wrench_box_contact() {
    // A palm-up grasp at the centre of mass alone: Pz = m g must stay within f+_z = 100 N.
    let config = fhrc_core::stability::ContactConfiguration {
        object_pose: Isometry3::identity(),
        environment: vec![],
        presses: vec![],
        grasps: vec![(Side::Left, Isometry3::identity())],
    };
    let limits = GripLimits::thesis();
    let verdict = |mass: f64| {
        PreparedContacts::new(
            &config,
            &board(mass, Point3::origin()),
            &limits,
            &CheckOptions::default(),
        )
        .unwrap()
        .check_wrenches(&[Vector6::zeros()])
        .unwrap()
    };
    assert!(verdict(10.0).is_stable());
    assert!(!verdict(10.3).is_stable());
}

#[test]
fn no_contacts_hold_nothing_but_a_zero_wrench() {
    let mut config = on_table(0.5);
    config.environment.clear();
    assert!(!check(&config, Vector6::zeros(), FrictionModel::Cone).is_stable());
    let weightless = CheckOptions {
        include_gravity: false,
        ..CheckOptions::default()
    };
    let mut prepared = PreparedContacts::new(
        &config,
        &board(1.0, Point3::origin()),
        &GripLimits::thesis(),
        &weightless,
    )
    .unwrap();
    assert!(
        prepared
            .check_wrenches(&[Vector6::zeros()])
            .unwrap()
            .is_stable()
    );
}

#[test]
fn bad_contacts_are_errors() {
    let object = board(1.0, Point3::origin());
    let limits = GripLimits::thesis();
    let options = CheckOptions::default();
    let mut zero_normal = on_table(0.5);
    zero_normal.environment[0].points[1].normal = Vector3::zeros();
    let error = PreparedContacts::new(&zero_normal, &object, &limits, &options).unwrap_err();
    assert_eq!(error.field(), "environment[0].points[1].normal");
    let mut negative = on_table(0.5);
    negative.environment[0].points[2].friction = -0.1;
    let error = PreparedContacts::new(&negative, &object, &limits, &options).unwrap_err();
    assert!(matches!(error, StabilityError::OutOfRange { .. }));
    let mut nan = on_table(0.5);
    nan.object_pose.translation.vector.x = f64::NAN;
    let error = PreparedContacts::new(&nan, &object, &limits, &options).unwrap_err();
    assert_eq!(error.field(), "object_pose.translation[0]");
}
