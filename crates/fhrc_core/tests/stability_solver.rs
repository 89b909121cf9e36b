//! The reduced grasp check (closed form unimanual, dense active-set LP bimanual) against clarabel on
//! the plain Eq. 4.2 margin LP, on random realistic instances and on instances scaled to within a
//! relative 1e-6 of the stability boundary.

mod support;

use fhrc_core::stability::{
    CheckOptions, GraspConfiguration, GripLimits, MARGIN_TOLERANCE, PreparedGrasp,
    grasp_margin_clarabel,
};
use fhrc_core::task::ObjectDescription;
use nalgebra::{Point3, Vector6};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use support::stability_cases::{board, configuration, wrench};

struct Instance {
    config: GraspConfiguration,
    object: ObjectDescription,
    options: CheckOptions,
}

fn instance(rng: &mut ChaCha8Rng, bimanual: bool) -> Instance {
    let com = Point3::new(
        rng.random_range(-0.1..0.1),
        rng.random_range(-0.1..0.1),
        0.0,
    );
    Instance {
        config: configuration(rng, bimanual),
        object: board(rng.random_range(0.2..4.0), com),
        options: CheckOptions {
            arm_gravity: rng.random_bool(0.5),
            ..CheckOptions::default()
        },
    }
}

fn ours(i: &Instance, w: &Vector6<f64>) -> f64 {
    PreparedGrasp::new(&i.config, &i.object, &GripLimits::thesis(), &i.options)
        .unwrap()
        .margin(w)
        .unwrap()
        .margin
}

fn clarabel(i: &Instance, w: &Vector6<f64>) -> f64 {
    grasp_margin_clarabel(&i.config, &i.object, w, &GripLimits::thesis(), &i.options)
        .unwrap()
        .expect("the margin LP is always feasible and bounded")
}

/// Compares margins to 1e-6 (relative beyond 1) and verdicts wherever clarabel's margin is clear of the boundary.
fn assert_agree(i: &Instance, w: &Vector6<f64>) -> f64 {
    let (a, b) = (ours(i, w), clarabel(i, w));
    assert!(
        (a - b).abs() < 1e-6 * b.abs().max(1.0),
        "margins {a} vs clarabel {b}"
    );
    if b.abs() > 1e-7 {
        assert_eq!(a >= -MARGIN_TOLERANCE, b >= 0.0, "{a} vs {b}");
    }
    b
}

fn random_agreement(bimanual: bool, seed: u64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut stable, mut total) = (0, 0);
    for _ in 0..150 {
        let i = instance(&mut rng, bimanual);
        for _ in 0..3 {
            // Log-uniform scales so that both verdicts are well represented.
            let w = wrench(&mut rng) * 10f64.powf(rng.random_range(-3.0..0.0));
            stable += usize::from(assert_agree(&i, &w) >= 0.0);
            total += 1;
        }
    }
    // Both outcomes must be represented (the margins are compared either way; random unimanual
    // grasps are mostly unstable: a lever arm of 0.1 m makes 1 N a 0.1 N m grip moment).
    assert!(stable >= 10 && total - stable >= 10, "{stable} of {total}");
}

#[test]
fn unimanual_margins_match_clarabel_on_random_instances() {
    random_agreement(false, 11);
}

#[test]
fn bimanual_margins_match_clarabel_on_random_instances() {
    random_agreement(true, 12);
}

/// The scale of `w` at which the margin crosses zero, by bisection (the margin is concave in the
/// wrench), if it does within 1000 x.
fn boundary_scale(i: &Instance, w: &Vector6<f64>) -> Option<f64> {
    if ours(i, &Vector6::zeros()) <= 0.0 {
        return None;
    }
    let (mut lo, mut hi) = (0.0, 1.0);
    while ours(i, &(w * hi)) > 0.0 {
        hi *= 2.0;
        if hi > 1000.0 {
            return None;
        }
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if ours(i, &(w * mid)) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

#[test]
fn verdicts_match_clarabel_next_to_the_boundary() {
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    let mut checked = 0;
    for n in 0..300 {
        let i = instance(&mut rng, n % 2 == 1);
        let w = wrench(&mut rng);
        let Some(scale) = boundary_scale(&i, &w) else {
            continue;
        };
        for factor in [1.0 - 1e-6, 1.0 + 1e-6, 1.0 - 1e-4, 1.0 + 1e-4] {
            let b = assert_agree(&i, &(w * scale * factor));
            checked += usize::from(b.abs() > 1e-7);
        }
    }
    assert!(checked > 200, "{checked}");
}
