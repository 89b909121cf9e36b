//! The comfort planner's time per operation (thesis §7.4.2; issue target: at most 100 ms per
//! operation on the development machine, thesis 9.4 s) on table 7.1's 16 cuts on a circle and 9
//! drillings on a grid, on every core (each search finds its starts in parallel rounds and climbs
//! them in parallel), each operation planned over its grasp options as `fhrc experiment comfort`
//! plans it. The baseline in the same run is the same planner with
//! every candidate checked fully (collisions and the stability LP) before its comfort is compared.
//! Prints a table: ms per operation for both (the median of 5 interleaved passes, and their
//! range), the ratio of the medians, and the mean comfort reached.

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
    println!(
        "Comfort planner, ms per operation (target <= 100 ms; thesis 9.4 s), on every core; \
         median of {PASSES} interleaved passes, range in brackets"
    );
    println!(
        "{:<9} {:>22} {:>22} {:>8} {:>13} {:>13} {:>9}",
        "family", "cheap first", "all checks", "ratio", "comfort", "comfort base", "answered"
    );
    for family in FAMILIES {
        let mut fast = Vec::new();
        let mut slow = Vec::new();
        for _ in 0..PASSES {
            fast.push(time_family(&settings, &bench, family));
            slow.push(time_family(&eager, &bench, family));
        }
        let (fast_ms, slow_ms) = (Spread::of(&fast), Spread::of(&slow));
        println!(
            "{:<9} {:>22} {:>22} {:>8.2} {:>13.2} {:>13.2} {:>9}",
            family,
            fast_ms.to_string(),
            slow_ms.to_string(),
            slow_ms.median / fast_ms.median,
            fast[0].mean_comfort,
            slow[0].mean_comfort,
            fast[0].answered,
        );
    }
}

/// Passes per variant and family: this machine's timings of one build vary by up to a quarter
/// from run to run, so one pass says little.
const PASSES: usize = 5;

/// Median and range of the ms per operation of several passes.
struct Spread {
    median: f64,
    min: f64,
    max: f64,
}

impl Spread {
    fn of(passes: &[Timing]) -> Self {
        let mut ms: Vec<f64> = passes.iter().map(|t| t.ms_per_operation).collect();
        ms.sort_by(f64::total_cmp);
        Self {
            median: ms[ms.len() / 2],
            min: ms[0],
            max: ms[ms.len() - 1],
        }
    }
}

impl std::fmt::Display for Spread {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:.1} ({:.1}-{:.1})", self.median, self.min, self.max)
    }
}
