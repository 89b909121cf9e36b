//! Muscular comfort (thesis §7.2, Eq. 7.7-7.10): the joint torques the arm needs to apply the
//! operation force and hold itself and the tool up, normalised by the person's configuration- and
//! direction-dependent torque limits; comfort is the inverse norm of the activation levels.

use nalgebra::{Isometry3, Point3, Vector3, Vector6};

use super::error::ComfortError;
use super::human::{HUMAN_ARM_DOF, HumanArm};
use crate::robot::STANDARD_GRAVITY;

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
