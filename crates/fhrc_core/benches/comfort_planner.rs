//! The comfort planner's time per operation (thesis §7.4.2; issue target: at most 100 ms per
//! operation on the development machine, thesis 9.4 s) on table 7.1's 16 cuts on a circle and 9
//! drillings on a grid, single-threaded. The baseline in the same run is the same planner with
//! every candidate checked fully (collisions and the stability LP) before its comfort is compared.
//! Prints a table: ms per operation for both, their ratio, and the mean comfort reached.

use std::time::Instant;

use fhrc_core::comfort::{ComfortPlannerKind, ComfortSettings, plan_comfort};
use fhrc_core::experiments::comfort::{Bench, FAMILIES, Settings, family_operations, query};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

struct Timing {
    ms_per_operation: f64,
    mean_comfort: f64,
    answered: usize,
}

fn time_family(
    settings: &Settings,
    bench: &Bench,
    family: &str,
    search: &ComfortSettings,
) -> Timing {
    let (object, operations) = family_operations(settings, family).expect("family");
    let scene = bench.scene(&object).expect("scene");
    let grasps = bench
        .grasps_for(settings, &object, &operations)
        .expect("grasps");
    let (mut total, mut comfort, mut answered) = (0.0, 0.0, 0);
    for (i, (op, grasp)) in operations.iter().zip(&grasps).enumerate() {
        let Some(candidate) = grasp else { continue };
        let q = query(op, candidate, settings.weights, ComfortPlannerKind::Comfort)
            .expect("grasp candidate");
        let mut rng = ChaCha8Rng::seed_from_u64(i as u64);
        let start = Instant::now();
        let plan = plan_comfort(&scene, &q, search, &mut rng);
        total += start.elapsed().as_secs_f64();
        if let Ok(plan) = plan {
            comfort += plan.comfort;
            answered += 1;
        }
    }
    Timing {
        ms_per_operation: 1e3 * total / grasps.iter().flatten().count().max(1) as f64,
        mean_comfort: comfort / answered.max(1) as f64,
        answered,
    }
}

fn main() {
    let settings = Settings::default();
    let bench = Bench::new(&settings).expect("bench");
    let eager = ComfortSettings {
        cheap_terms_first: false,
        ..settings.search.clone()
    };
    println!("Comfort planner, ms per operation (target <= 100 ms; thesis 9.4 s), single thread");
    println!(
        "{:<9} {:>14} {:>14} {:>8} {:>13} {:>13} {:>9}",
        "family", "cheap first", "all checks", "ratio", "comfort", "comfort base", "answered"
    );
    for family in FAMILIES {
        let fast = time_family(&settings, &bench, family, &settings.search);
        let slow = time_family(&settings, &bench, family, &eager);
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
