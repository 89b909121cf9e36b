//! The comfort planner's time per operation (thesis §7.4.2; issue target: at most 100 ms per
//! operation on the development machine, thesis 9.4 s) on table 7.1's 16 cuts on a circle and 9
//! drillings on a grid, on every core (each search finds its starts in parallel rounds and climbs
//! them in parallel), each operation planned over its grasp options as `fhrc experiment comfort`
//! plans it. The baseline in the same run is the same planner with
//! every candidate checked fully (collisions and the stability LP) before its comfort is compared.
//! Prints a table: ms per operation for both, their ratio, and the mean comfort reached.

use std::time::Instant;

use fhrc_core::comfort::{ComfortPlannerKind, ComfortSettings};
use fhrc_core::experiments::comfort::{
    Bench, FAMILIES, Settings, family_operations, plan_operation,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

struct Timing {
    ms_per_operation: f64,
    mean_comfort: f64,
    answered: usize,
}

fn time_family(settings: &Settings, bench: &Bench, family: &str) -> Timing {
    let (object, operations) = family_operations(settings, family).expect("family");
    let scene = bench.scene(&object).expect("scene");
    let options = bench
        .grasp_options_for(settings, &object, &operations)
        .expect("grasps");
    let (mut total, mut comfort, mut answered) = (0.0, 0.0, 0);
    for (i, (op, options)) in operations.iter().zip(&options).enumerate() {
        let mut rng = ChaCha8Rng::seed_from_u64(i as u64);
        let start = Instant::now();
        let plan = plan_operation(
            &scene,
            op,
            options,
            settings,
            ComfortPlannerKind::Comfort,
            &mut rng,
        )
        .expect("request");
        total += start.elapsed().as_secs_f64();
        if let Some(plan) = plan {
            comfort += plan.comfort;
            answered += 1;
        }
    }
    Timing {
        ms_per_operation: 1e3 * total / operations.len().max(1) as f64,
        mean_comfort: comfort / answered.max(1) as f64,
        answered,
    }
}

fn main() {
    let settings = Settings::default();
    let bench = Bench::new(&settings).expect("bench");
    let eager = Settings {
        search: ComfortSettings {
            cheap_terms_first: false,
            ..settings.search.clone()
        },
        ..settings.clone()
    };
    println!("Comfort planner, ms per operation (target <= 100 ms; thesis 9.4 s), on every core");
    println!(
        "{:<9} {:>14} {:>14} {:>8} {:>13} {:>13} {:>9}",
        "family", "cheap first", "all checks", "ratio", "comfort", "comfort base", "answered"
    );
    for family in FAMILIES {
        let fast = time_family(&settings, &bench, family);
        let slow = time_family(&eager, &bench, family);
        println!(
            "{:<9} {:>14.1} {:>14.1} {:>8.2} {:>13.2} {:>13.2} {:>9}",
            family,
            fast.ms_per_operation,
            slow.ms_per_operation,
            slow.ms_per_operation / fast.ms_per_operation,
            fast.mean_comfort,
            slow.mean_comfort,
            fast.answered,
        );
    }
}
