//! fhrc_core: the algorithms of forceful human-robot collaboration planning.
//!
//! No ROS, no threads, no I/O beyond parsing configuration text handed in by the caller;
//! every random procedure takes an explicit RNG or seed. Modules follow the thesis:
//! [`task`] (chapter 3 and section 4.1: forceful operations, the conic model, task patterns),
//! [`robot`] (section 3.2: the URDF robot model, kinematics, inverse kinematics, gravity, collision),
//! [`comfort`] (chapter 7: the person's muscular and peripersonal-space comfort, the comfort planners),
//! [`regrasp`] (sections 5.2.2-5.2.4, Algorithm 1's MotionPlan: RRT-Connect, closed-chain motion, timing).

pub mod comfort;
pub mod experiments;
pub mod graph;
pub mod regrasp;
pub mod robot;
pub mod stability;
pub mod task;

/// Test helpers shared by the unit tests.
#[cfg(test)]
pub(crate) mod test_support {
    /// `f` run on a pool of `threads` rayon threads: the parallel searches (candidates,
    /// SampleIntersection, the comfort planner) must give the same answer on any number.
    pub(crate) fn on_threads<R: Send>(threads: usize, f: impl FnOnce() -> R + Send) -> R {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a rayon pool")
            .install(f)
    }
}
