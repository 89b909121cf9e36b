//! The validity check of `fhrc_core::experiments::motion_peer` (Baxter's left arm, a table, an
//! upright board: the exact collision checker of the regrasp planner's MotionPlan, thesis
//! §5.2.4) as C functions, so that a peer planner (OMPL's RRTConnect from Python) searches with
//! the same checker as ours.

use std::sync::OnceLock;

use fhrc_core::experiments::motion_peer::PeerScene;
use fhrc_core::robot::ARM_DOF;

static SCENE: OnceLock<Option<PeerScene>> = OnceLock::new();

fn scene() -> Option<&'static PeerScene> {
    SCENE.get_or_init(|| PeerScene::new().ok()).as_ref()
}

/// Builds the scene: 0 when it loaded, 1 when not.
#[unsafe(no_mangle)]
pub extern "C" fn fhrc_peer_init() -> i32 {
    i32::from(scene().is_none())
}

/// The joints of the planned arm (7).
#[unsafe(no_mangle)]
pub extern "C" fn fhrc_peer_dof() -> i32 {
    ARM_DOF as i32
}

/// Whether the left arm at `q` (7 joints, rad) is within its limits and collision-free; false for
/// a null pointer or an unloaded scene.
///
/// # Safety
/// `q` is null or points at 7 readable `f64`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fhrc_peer_is_valid(q: *const f64) -> bool {
    let Some(scene) = scene() else {
        return false;
    };
    if q.is_null() {
        return false;
    }
    // SAFETY: the caller passes 7 readable doubles (see above); [f64; 7] has f64's alignment.
    let q = unsafe { &*q.cast::<[f64; ARM_DOF]>() };
    scene.is_valid(q)
}

/// Does nothing and returns true: the cost of a call through the FFI alone, to subtract it.
///
/// # Safety
/// None needed: `q` is not read.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fhrc_peer_noop(_q: *const f64) -> bool {
    true
}

/// Plans one query with ours (`fhrc_core::experiments::motion_peer::plan_one`, RRT-Connect with the
/// same checker) so that the peer script can interleave the two planners in one process.
/// `settings` = [step_size, resolution, time_budget, max_iterations]; `out` receives
/// [time (s), validity checks, waypoints]. Returns whether a path was found (false on bad input).
///
/// # Safety
/// `start` and `goal` point at 7 readable `f64`, `settings` at 4, `out` at 3 writable ones.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fhrc_peer_plan_ours(
    start: *const f64,
    goal: *const f64,
    settings: *const f64,
    seed: u64,
    out: *mut f64,
) -> bool {
    use fhrc_core::experiments::motion_peer::{Query, plan_one};
    use fhrc_core::regrasp::RrtSettings;
    use rand::SeedableRng;
    let Some(scene) = scene() else {
        return false;
    };
    if start.is_null() || goal.is_null() || settings.is_null() || out.is_null() {
        return false;
    }
    // SAFETY: the caller passes arrays of the lengths above (see # Safety).
    let (start, goal, s, out) = unsafe {
        (
            *start.cast::<[f64; ARM_DOF]>(),
            *goal.cast::<[f64; ARM_DOF]>(),
            *settings.cast::<[f64; 4]>(),
            &mut *out.cast::<[f64; 3]>(),
        )
    };
    let rrt = RrtSettings {
        step_size: s[0],
        resolution: s[1],
        time_budget: s[2],
        max_iterations: s[3] as usize,
    };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let solved = plan_one(scene, &Query { start, goal }, &rrt, &mut rng);
    *out = [solved.time, solved.checks as f64, solved.waypoints as f64];
    solved.success
}
