//! Muscular comfort (thesis §7.2, Eq. 7.7-7.10): the joint torques the arm needs to apply the
//! operation force and hold itself and the tool up, normalised by the person's configuration- and
//! direction-dependent torque limits; comfort is the inverse norm of the activation levels.

use nalgebra::{Isometry3, Point3, Vector3, Vector6};
use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use super::cma::OnePlusOneCma;
use super::error::ComfortError;
use super::human::{HUMAN_ARM_DOF, HumanArm, Tool};
use crate::robot::STANDARD_GRAVITY;
use crate::task::OperationModel;

/// The operation as the hand feels it: the nominal wrench the tool applies ON the object, in the
/// tool frame about the tool tip (`[f; tau]`, thesis §4.1.2: `fz` along tool z, `tz` about it), and
/// the tool's mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToolLoad {
    /// The operation wrench in the tool frame, about its origin.
    pub wrench_tool: Vector6<f64>,
    /// Tool mass, kg; its centre of mass lies halfway between the grip and the tip.
    pub tool_mass: f64,
}

impl ToolLoad {
    /// The nominal load of an operation model (`fz` along the tool's z, `tz` about it; the
    /// deviations `fx`, `fy` are the spread of the force cone, not part of the nominal force)
    /// with `tool`'s mass. Errors on a non-finite force.
    pub fn of(model: &OperationModel, tool: &Tool) -> Result<Self, ComfortError> {
        let wrench_tool = Vector6::new(0.0, 0.0, model.fz, 0.0, 0.0, model.tz);
        if wrench_tool.iter().any(|v| !v.is_finite()) {
            return Err(ComfortError::invalid("operation.model", "non-finite force"));
        }
        Ok(Self {
            wrench_tool,
            tool_mass: tool.mass,
        })
    }
}

/// The muscular comfort of one posture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Muscular {
    /// Thesis Eq. 7.9: `1 / ||alpha||_2` (larger is more comfortable).
    pub comfort: f64,
    /// Activation levels `alpha` (Eq. 7.10), signed by direction.
    pub activation: [f64; HUMAN_ARM_DOF],
    /// The joint torques `tau` (Eq. 7.7 with the arm's own weight), N m.
    pub torques: [f64; HUMAN_ARM_DOF],
}

impl Muscular {
    /// Whether every joint can produce its torque (`|alpha_i| <= 1`).
    pub fn is_feasible(&self) -> bool {
        self.activation.iter().all(|a| a.abs() <= 1.0)
    }
}

/// The wrench the hand applies ON the tool, in `base` about the grip point, holding the tool in
/// equilibrium against the object's reaction and gravity (`grip` and `tool` in `base`).
pub fn hand_wrench(grip: &Isometry3<f64>, tool: &Isometry3<f64>, load: &ToolLoad) -> Vector6<f64> {
    let force = tool.rotation * load.wrench_tool.fixed_rows::<3>(0).into_owned();
    let torque = tool.rotation * load.wrench_tool.fixed_rows::<3>(3).into_owned();
    let tip = tool.translation.vector - grip.translation.vector;
    let weight = Vector3::new(0.0, 0.0, -STANDARD_GRAVITY * load.tool_mass);
    let hand_force = force - weight;
    let hand_torque = tip.cross(&force) + torque - (tip / 2.0).cross(&weight);
    Vector6::new(
        hand_force.x,
        hand_force.y,
        hand_force.z,
        hand_torque.x,
        hand_torque.y,
        hand_torque.z,
    )
}

/// Muscular comfort (Eq. 7.9) of the arm at `q` with the body at `body` (in `base`) applying
/// `hand` (the wrench ON the tool, `base`, about the grip point; [`hand_wrench`]).
///
/// `tau = J^T w + g(q)` (Eq. 7.7, with the arm's gravity torques for `rho`); the joints turn as a
/// Jacobian-transpose motion of the hand along the force at the model's hand speed (§7.2.2), which
/// sets the torque-velocity factor of `Pi(q, qdot)`; `alpha = Pi^-1 tau` (Eq. 7.10).
///
/// # Complexity
/// One Jacobian and one gravity pass of the 7-joint chain, no allocation.
pub fn muscular_comfort(
    arm: &HumanArm,
    body: &Isometry3<f64>,
    q: &[f64; HUMAN_ARM_DOF],
    hand: &Vector6<f64>,
) -> Result<Muscular, ComfortError> {
    let (_, jacobian) = arm.chain().jacobian(q, &Point3::origin())?;
    let gravity = arm.chain().gravity_torques(q)?;
    let to_body = body.rotation.inverse();
    let force = to_body * hand.fixed_rows::<3>(0).into_owned();
    let torque = to_body * hand.fixed_rows::<3>(3).into_owned();
    let wrench = Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z);
    let tau = jacobian.transpose() * wrench + gravity;
    let qdot = joint_speeds(arm, &jacobian, &force);
    let torques: [f64; HUMAN_ARM_DOF] = std::array::from_fn(|i| tau[i]);
    let activation = arm.strength().activation(q, &qdot, &torques);
    let norm = activation.iter().map(|a| a * a).sum::<f64>().sqrt();
    Ok(Muscular {
        comfort: 1.0 / norm.max(f64::MIN_POSITIVE),
        activation,
        torques,
    })
}

/// `qdot = J^T [d; 0]` scaled so that the hand moves along `d` (the force direction) at the hand
/// speed; zero for a zero force.
fn joint_speeds(
    arm: &HumanArm,
    jacobian: &nalgebra::SMatrix<f64, 6, HUMAN_ARM_DOF>,
    force: &Vector3<f64>,
) -> [f64; HUMAN_ARM_DOF] {
    let Some(direction) = force.try_normalize(1e-9) else {
        return [0.0; HUMAN_ARM_DOF];
    };
    let twist = Vector6::new(direction.x, direction.y, direction.z, 0.0, 0.0, 0.0);
    let qdot = jacobian.transpose() * twist;
    let hand_speed = (jacobian.fixed_rows::<3>(0) * qdot).norm();
    if hand_speed < 1e-12 {
        return [0.0; HUMAN_ARM_DOF];
    }
    let scale = arm.settings().hand_speed / hand_speed;
    std::array::from_fn(|i| qdot[i] * scale)
}

/// An arm posture with its muscular comfort under one load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RankedPosture {
    /// The arm's joint angles.
    pub q: [f64; HUMAN_ARM_DOF],
    /// Muscular comfort (Eq. 7.9).
    pub comfort: f64,
    /// Height of the tool tip above the floor, m.
    pub tool_height: f64,
}

/// The muscular comfort of the arm at `q` applying `load` with the tool held at `tool_in_grip`;
/// `None` when some activation exceeds 1. It depends on the joints only: gravity is along the
/// body's z wherever the person stands and however they turn, and the force turns with the tool.
pub fn posture_comfort(
    arm: &HumanArm,
    tool_in_grip: &Isometry3<f64>,
    load: &ToolLoad,
    q: &[f64; HUMAN_ARM_DOF],
) -> Result<Option<RankedPosture>, ComfortError> {
    let grip = arm.chain().pose(q)?;
    let tool = grip * tool_in_grip;
    let hand = hand_wrench(&grip, &tool, load);
    let muscular = muscular_comfort(arm, &Isometry3::identity(), q, &hand)?;
    Ok(muscular.is_feasible().then_some(RankedPosture {
        q: *q,
        comfort: muscular.comfort,
        tool_height: tool.translation.z,
    }))
}

/// `samples` postures drawn uniformly over the arm's range of motion, those that can apply
/// `load` ranked by muscular comfort ([`posture_comfort`]), best first.
pub fn ranked_postures(
    arm: &HumanArm,
    tool_in_grip: &Isometry3<f64>,
    load: &ToolLoad,
    samples: usize,
    rng: &mut impl Rng,
) -> Result<Vec<RankedPosture>, ComfortError> {
    let rom = arm.settings().range_of_motion.radians();
    let mut ranked = Vec::new();
    for _ in 0..samples {
        let q = std::array::from_fn(|i| rng.random_range(rom[i][0]..=rom[i][1]));
        ranked.extend(posture_comfort(arm, tool_in_grip, load, &q)?);
    }
    ranked.sort_by(|a, b| b.comfort.total_cmp(&a.comfort));
    Ok(ranked)
}

/// Joint step, rad, of the unit mutation of the ceiling's climb.
const CLIMB_SCALE: f64 = 0.05;

/// Settings of [`muscular_ceiling`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CeilingSettings {
    /// Postures drawn uniformly over the range of motion (default 20 000).
    pub samples: usize,
    /// The best of them climbed (default 32: the peaks are narrow, so more climbs find more).
    pub climbs: usize,
    /// Evolution-strategy steps per climb (default 400).
    pub steps: usize,
}

impl Default for CeilingSettings {
    fn default() -> Self {
        Self {
            samples: 20_000,
            climbs: 32,
            steps: 400,
        }
    }
}

/// The most muscular comfort (Eq. 7.9) the person's arm reaches for `load` anywhere in its range
/// of motion, with the robot, the object and where the person stands left out: the best of
/// [`CeilingSettings::samples`] uniform postures ([`ranked_postures`]), the `climbs` best then
/// climbed by the (1+1)-CMA-ES inside the range of motion.
///
/// Every planner of table 7.1 answers with one of these postures, so none gives the person more
/// muscular comfort with this arm and strength data: the ceiling of the table's muscular column.
/// It is found from below, so the true ceiling may be higher. Eq. 7.9 has no upper bound: with
/// the arm nearly straight along the force and little torque from its weight (a drill pushed
/// down with the arm hanging), every activation nears 0. What keeps the planners below the
/// ceiling is where the robot can hold the object stably and the person's clearance from it.
/// `None` when no posture drawn can apply the load.
pub fn muscular_ceiling(
    arm: &HumanArm,
    tool_in_grip: &Isometry3<f64>,
    load: &ToolLoad,
    settings: &CeilingSettings,
    rng: &mut impl Rng,
) -> Result<Option<RankedPosture>, ComfortError> {
    let ranked = ranked_postures(arm, tool_in_grip, load, settings.samples, rng)?;
    let mut best: Option<RankedPosture> = None;
    for start in ranked.into_iter().take(settings.climbs) {
        let top = climb_comfort(arm, tool_in_grip, load, start, settings.steps, rng)?;
        if best.is_none_or(|b| top.comfort > b.comfort) {
            best = Some(top);
        }
    }
    Ok(best)
}

/// (1+1)-CMA-ES ([`OnePlusOneCma`]) on the joints from `start`, kept inside the range of motion.
fn climb_comfort(
    arm: &HumanArm,
    tool_in_grip: &Isometry3<f64>,
    load: &ToolLoad,
    start: RankedPosture,
    steps: usize,
    rng: &mut impl Rng,
) -> Result<RankedPosture, ComfortError> {
    let rom = arm.settings().range_of_motion.radians();
    let mut cma = OnePlusOneCma::new(HUMAN_ARM_DOF, 1.0);
    let mut current = start;
    for _ in 0..steps {
        let (step, shaped) = cma.sample(rng);
        let q = std::array::from_fn(|i| {
            (current.q[i] + CLIMB_SCALE * step[i]).clamp(rom[i][0], rom[i][1])
        });
        let better = posture_comfort(arm, tool_in_grip, load, &q)?
            .filter(|next| next.comfort > current.comfort);
        cma.update(better.is_some(), &shaped);
        if let Some(next) = better {
            current = next;
        }
    }
    Ok(current)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::comfort::human::{HumanModelSettings, Person};
    use crate::comfort::strength::HumanStrength;

    fn arm() -> HumanArm {
        HumanArm::new(
            &Person::average(),
            &HumanModelSettings::bundled().unwrap(),
            &HumanStrength::bundled().unwrap(),
        )
        .unwrap()
    }

    fn push(force: f64) -> Vector6<f64> {
        // 'force' N pushing forward (body +x) at the grip, no torque.
        Vector6::new(force, 0.0, 0.0, 0.0, 0.0, 0.0)
    }

    #[test]
    fn comfort_falls_as_the_force_grows() {
        let arm = arm();
        let q = arm.working_posture();
        let mut last = f64::INFINITY;
        for force in [0.0, 10.0, 20.0, 40.0, 80.0] {
            let m = muscular_comfort(&arm, &Isometry3::identity(), &q, &push(force)).unwrap();
            assert!(m.comfort < last, "{force} N: {} !< {last}", m.comfort);
            last = m.comfort;
        }
    }

    #[test]
    fn a_huge_force_is_infeasible() {
        let arm = arm();
        let q = arm.working_posture();
        let m = muscular_comfort(&arm, &Isometry3::identity(), &q, &push(2000.0)).unwrap();
        assert!(!m.is_feasible());
        let light = muscular_comfort(&arm, &Isometry3::identity(), &q, &push(5.0)).unwrap();
        assert!(light.is_feasible());
    }

    /// For every joint and both directions: with the torque that joint must produce held fixed,
    /// the activation grows over the last tenth of the range towards the limit in the direction
    /// of that torque (the group shortens and weakens, the stretched antagonist resists), and at
    /// the limit it is higher than in the middle of the range.
    #[test]
    fn comfort_falls_as_a_joint_nears_its_limit() {
        let arm = arm();
        let rom = arm.settings().range_of_motion.radians();
        let strength = arm.strength();
        for joint in 0..HUMAN_ARM_DOF {
            let [lo, hi] = rom[joint];
            let middle = (lo + hi) / 2.0;
            for (sign, limit) in [(1.0, hi), (-1.0, lo)] {
                let alpha_at = |fraction: f64| {
                    let mut q = [0.0; HUMAN_ARM_DOF];
                    q[joint] = middle + (limit - middle) * fraction;
                    let mut tau = [0.0; HUMAN_ARM_DOF];
                    tau[joint] = sign * 3.0;
                    strength.activation(&q, &[0.0; HUMAN_ARM_DOF], &tau)[joint].abs()
                };
                let near: Vec<f64> = [0.9, 0.95, 1.0].map(alpha_at).to_vec();
                assert!(
                    near.windows(2).all(|w| w[1] > w[0]),
                    "joint {joint} towards {limit:.2}: {near:?}"
                );
                assert!(near[2] > alpha_at(0.0), "joint {joint} towards {limit:.2}");
            }
        }
    }

    fn drilling_load(force: f64) -> (Isometry3<f64>, ToolLoad) {
        let arm = arm();
        let tool = arm.settings().tools.drilling.clone();
        let load = ToolLoad {
            wrench_tool: Vector6::new(0.0, 0.0, force, 0.0, 0.0, 0.0),
            tool_mass: tool.mass,
        };
        (tool.in_grip().unwrap(), load)
    }

    fn ceiling_of(force: f64, seed: u64) -> RankedPosture {
        use rand::SeedableRng;
        let (in_grip, load) = drilling_load(force);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let settings = CeilingSettings {
            samples: 4000,
            ..CeilingSettings::default()
        };
        muscular_ceiling(&arm(), &in_grip, &load, &settings, &mut rng)
            .unwrap()
            .unwrap()
    }

    /// The climb only improves on the best uniform posture, and what it returns is what
    /// [`posture_comfort`] gives at its joints, within the range of motion.
    #[test]
    fn the_ceiling_climbs_above_the_best_draw() {
        use rand::SeedableRng;
        let (in_grip, load) = drilling_load(19.0);
        let arm = arm();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
        let best_draw = ranked_postures(&arm, &in_grip, &load, 4000, &mut rng).unwrap()[0];
        let ceiling = ceiling_of(19.0, 2);
        assert!(ceiling.comfort > best_draw.comfort);
        arm.chain().chain().check_limits(&ceiling.q).unwrap();
        let again = posture_comfort(&arm, &in_grip, &load, &ceiling.q)
            .unwrap()
            .unwrap();
        assert_eq!(again.comfort, ceiling.comfort);
    }

    #[test]
    fn the_ceiling_falls_as_the_force_grows() {
        let ceilings: Vec<f64> = [10.0, 40.0, 160.0]
            .map(|f| ceiling_of(f, 4).comfort)
            .to_vec();
        assert!(ceilings.windows(2).all(|w| w[1] < w[0]), "{ceilings:?}");
    }

    #[test]
    fn hand_wrench_balances_the_tool() {
        let grip = Isometry3::translation(0.0, 0.0, 1.0);
        let tool = Isometry3::translation(0.0, 0.0, 0.8); // tip 0.2 m below the grip, axes of base
        let load = ToolLoad {
            wrench_tool: Vector6::new(0.0, 0.0, 30.0, 0.0, 0.0, 1.0),
            tool_mass: 1.0,
        };
        let w = hand_wrench(&grip, &tool, &load);
        // The hand pushes 30 N along +z and carries the tool's 9.81 N.
        assert!((w[2] - (30.0 + STANDARD_GRAVITY)).abs() < 1e-12);
        assert!((w[5] - 1.0).abs() < 1e-12);
        assert!(w.fixed_rows::<2>(3).norm() < 1e-12);
    }
}
