//! A reproducible workload of contact configurations for the stability service (thesis 6.4): a
//! foam board resting on a table at several placements, its bottom touching the table where it
//! lies over it, pressed from above by none, one or two grippers at grid points and grasped at its
//! short edges. Configurations of one placement nest (fewer presses or grasps), so containment
//! (Definition 2) has work to do.
use fhrc_msgs::geometry_msgs::Vector3;
use fhrc_msgs::msg::{Configuration, ContactRegion};
use fhrc_ros::convert::{point_to_msg, pose_to_msg};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};

/// Board size (m), as in the task patterns.
pub const BOARD: [f64; 3] = [0.6, 0.4, 0.02];
/// Height of the table top in `base`, m (config/environments/flat_table.yaml).
pub const TABLE_TOP_Z: f64 = -0.2;
/// The table top's extent along x in `base`, m.
pub const TABLE_X: (f64, f64) = (0.5, 1.1);

fn placements() -> Vec<Isometry3<f64>> {
    let mut poses = Vec::new();
    for x in [0.75, 0.85, 0.95, 1.05] {
        for y in [-0.15, 0.0, 0.15] {
            for yaw in [0.0, std::f64::consts::FRAC_PI_2] {
                let rotation = UnitQuaternion::from_euler_angles(0.0, 0.0, yaw);
                poses.push(Isometry3::from_parts(
                    Translation3::new(x, y, TABLE_TOP_Z + BOARD[2] / 2.0),
                    rotation,
                ));
            }
        }
    }
    poses
}

fn grid(nx: usize, ny: usize, z: f64) -> Vec<Point3<f64>> {
    let coordinate =
        |i: usize, n: usize, size: f64| -size / 2.0 + size * (i as f64 + 0.5) / n as f64;
    (0..nx)
        .flat_map(|i| {
            (0..ny).map(move |j| {
                Point3::new(coordinate(i, nx, BOARD[0]), coordinate(j, ny, BOARD[1]), z)
            })
        })
        .collect()
}

fn table_region(pose: &Isometry3<f64>) -> ContactRegion {
    let over_table = |p: &Point3<f64>| (TABLE_X.0..=TABLE_X.1).contains(&(pose * p).x);
    ContactRegion {
        surface: "table_top".into(),
        points: grid(6, 4, -BOARD[2] / 2.0)
            .iter()
            .filter(|p| over_table(p))
            .map(point_to_msg)
            .collect(),
        normal: Vector3 {
            x: 0.0,
            y: 0.0,
            z: -1.0,
        },
        friction: 0.5,
    }
}

fn press_pose(point: &Point3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(point.coords),
        UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0),
    )
}

fn edge_grasp(sign: f64) -> Isometry3<f64> {
    let rotation = UnitQuaternion::from_euler_angles(0.0, -sign * std::f64::consts::FRAC_PI_2, 0.0);
    Isometry3::from_parts(
        Translation3::new(sign * (BOARD[0] / 2.0 - 0.02), 0.0, 0.0),
        rotation,
    )
}

/// Robot contacts of one placement: (left, right) as (mode, pose in the object frame).
fn robot_contacts() -> Vec<[(u8, Isometry3<f64>); 2]> {
    let presses: Vec<Point3<f64>> = grid(4, 2, BOARD[2] / 2.0);
    let free = (Configuration::ARM_FREE, Isometry3::identity());
    let press = |p: &Point3<f64>| (Configuration::ARM_PRESS, press_pose(p));
    let grasp = |sign| (Configuration::ARM_GRASP, edge_grasp(sign));
    let mut sets = vec![
        [free, free],
        [grasp(-1.0), free],
        [free, grasp(1.0)],
        [grasp(-1.0), grasp(1.0)],
    ];
    for (i, a) in presses.iter().enumerate() {
        sets.push([press(a), free]);
        sets.push([free, press(a)]);
        sets.push([grasp(-1.0), press(a)]);
        sets.extend(presses[i + 1..].iter().map(|b| [press(a), press(b)]));
    }
    sets
}

/// The first `count` configurations of the workload (at most 24 placements x 56 contact sets).
pub fn contact_configurations(count: usize) -> Vec<Configuration> {
    let sets = robot_contacts();
    let mut configurations = Vec::new();
    for (p, pose) in placements().iter().enumerate() {
        let region = table_region(pose);
        for (s, [(left_mode, left), (right_mode, right)]) in sets.iter().enumerate() {
            configurations.push(Configuration {
                id: format!("placement{p}-contacts{s}"),
                object_pose: pose_to_msg(pose),
                left_mode: *left_mode,
                right_mode: *right_mode,
                left_grasp: pose_to_msg(left),
                right_grasp: pose_to_msg(right),
                environment_contacts: vec![region.clone()],
                ..Default::default()
            });
        }
    }
    configurations.truncate(count);
    configurations
}
