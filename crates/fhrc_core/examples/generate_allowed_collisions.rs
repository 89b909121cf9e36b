//! Generates `config/robot/baxter_allowed_collisions.yaml`, the self-collision pairs the
//! collision checker does not test, by sampling (MoveIt setup-assistant style; see
//! `fhrc_core::robot::collision::sample_collision_statistics`).
//!
//! ```text
//! cargo run --release -p fhrc_core --example generate_allowed_collisions [-- --samples N --seed S --check]
//! ```
//! Paths are relative to the workspace root. `--check` compares with the committed file instead
//! of writing it, and exits 1 when they differ.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use fhrc_core::robot::RobotModel;
use std::collections::BTreeMap;

use fhrc_core::robot::collision::{
    AllowedReason, CollisionStatistics, NamedConfiguration, SamplingSettings,
    sample_collision_statistics,
};

const URDF: &str = "urdf/baxter.urdf";
const OUTPUT: &str = "config/robot/baxter_allowed_collisions.yaml";

/// Poses the real Baxter takes without self-contact, per arm (s0, s1, e0, e1, w0, w1, w2) for the
/// left arm; the right arm mirrors it (s0, e0, w0, w2 change sign). With the URDF's all-zero
/// configuration (MoveIt's default state), fingers closed, head straight.
const DEFAULT_POSES: [(&str, [f64; 7]); 2] = [
    // baxter_interface Limb.move_to_neutral().
    ("neutral", [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]),
    // baxter_tools tuck_arms.py --untuck.
    ("untucked", [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.50]),
];

fn default_configurations() -> Vec<NamedConfiguration> {
    let zero = NamedConfiguration {
        name: "zero".into(),
        joints: BTreeMap::new(),
    };
    let poses = DEFAULT_POSES.iter().map(|(name, left)| NamedConfiguration {
        name: (*name).into(),
        joints: both_arms(left),
    });
    std::iter::once(zero).chain(poses).collect()
}

fn both_arms(left: &[f64; 7]) -> BTreeMap<String, f64> {
    let names = ["s0", "s1", "e0", "e1", "w0", "w1", "w2"];
    let mirror = [-1.0, 1.0, -1.0, 1.0, -1.0, 1.0, -1.0];
    let mut joints = BTreeMap::new();
    for (i, name) in names.iter().enumerate() {
        joints.insert(format!("left_{name}"), left[i]);
        joints.insert(format!("right_{name}"), mirror[i] * left[i] + 0.0);
    }
    joints
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn main() -> ExitCode {
    match run() {
        Ok(code) => code,
        Err(message) => {
            eprintln!("generate_allowed_collisions: {message}");
            ExitCode::from(2)
        }
    }
}

fn run() -> Result<ExitCode, String> {
    let (settings, check) = parse_arguments(std::env::args().skip(1))?;
    let root = workspace_root();
    let model = RobotModel::from_urdf_file(root.join(URDF)).map_err(|e| e.to_string())?;
    let start = std::time::Instant::now();
    let defaults = default_configurations();
    let statistics =
        sample_collision_statistics(&model, &settings, &defaults).map_err(|e| e.to_string())?;
    eprintln!(
        "sampled {} configurations in {:.1?}",
        settings.samples,
        start.elapsed()
    );
    print_summary(&statistics);
    let text = statistics
        .allowed(model.name())
        .to_yaml_string(&header(&settings));
    let path = root.join(OUTPUT);
    if check {
        let committed = std::fs::read_to_string(&path).map_err(|e| format!("{OUTPUT}: {e}"))?;
        let same = committed == text;
        eprintln!(
            "{OUTPUT} {}",
            if same { "is up to date" } else { "DIFFERS" }
        );
        return Ok(if same {
            ExitCode::SUCCESS
        } else {
            ExitCode::FAILURE
        });
    }
    std::fs::write(&path, text).map_err(|e| format!("{OUTPUT}: {e}"))?;
    eprintln!("wrote {OUTPUT}");
    Ok(ExitCode::SUCCESS)
}

fn parse_arguments(
    mut args: impl Iterator<Item = String>,
) -> Result<(SamplingSettings, bool), String> {
    let mut settings = SamplingSettings::default();
    let mut check = false;
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or(format!("{arg} needs a value"));
        match arg.as_str() {
            "--samples" => settings.samples = value()?.parse().map_err(|e| format!("{e}"))?,
            "--seed" => settings.seed = value()?.parse().map_err(|e| format!("{e}"))?,
            "--check" => check = true,
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok((settings, check))
}

fn print_summary(statistics: &CollisionStatistics) {
    let allowed = statistics.allowed("");
    let reasons = [
        AllowedReason::Adjacent,
        AllowedReason::Default,
        AllowedReason::Always,
        AllowedReason::Never,
    ];
    for reason in reasons {
        eprintln!("{reason:?}: {} pairs", allowed.with_reason(reason).count());
    }
    let checked = statistics
        .counts
        .iter()
        .filter(|c| allowed.reason(&c.a, &c.b).is_none());
    eprintln!("checked: {} pairs", checked.count());
}

fn header(settings: &SamplingSettings) -> String {
    format!(
        "# Self-collision pairs of urdf/baxter.urdf that the collision checker does not test.\n\
         # GENERATED, do not edit: cargo run --release -p fhrc_core --example generate_allowed_collisions\n\
         # (add -- --check to compare). Loaded by fhrc_core::robot::collision::AllowedCollisions.\n\
         #\n\
         # adjacent: joined by a joint, looking through links without collision geometry.\n\
         # default:  in collision in some samples and in one of default_configurations, poses the\n\
         #           real robot takes without self-contact (the primitives over-approximate there).\n\
         # always:   in collision in more than {:.0} % of {} random configurations (uniform within the\n\
         #           joint position limits, ChaCha8 seed {}).\n\
         # never:    in collision in none of them. A sampling estimate, not a proof: a pair colliding in\n\
         #           less than about 1 in {} configurations can be missed. Regenerate after any change\n\
         #           to the URDF's collision geometry or limits.\n",
        settings.always_fraction * 100.0,
        settings.samples,
        settings.seed,
        settings.samples
    )
}
