//! Cross-check against an independent implementation: frame poses, arm Jacobians and gravity
//! torques of OUR `urdf/baxter.urdf` against Pinocchio on the upstream flattened URDF, for the 1000
//! random configurations of `fixtures/pinocchio_baxter.txt` (made by
//! `fixtures/generate_pinocchio_fixture.py`, which documents the layout).

use fhrc_core::robot::{Arm, RobotModel};
use nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitQuaternion};

const FIXTURE: &str = include_str!("fixtures/pinocchio_baxter.txt");
const TOLERANCE: f64 = 1e-9;

struct Fixture {
    joints: Vec<String>,
    frames: Vec<String>,
    samples: Vec<Vec<f64>>,
}

fn header<'a>(lines: &mut impl Iterator<Item = &'a str>, key: &str) -> Vec<String> {
    let line = lines.next().expect("header line");
    let mut words = line.split_whitespace();
    assert_eq!(words.next(), Some(key), "fixture header `{key}`");
    words.map(str::to_owned).collect()
}

fn fixture() -> Fixture {
    let mut lines = FIXTURE.lines().filter(|l| !l.starts_with('#'));
    let joints = header(&mut lines, "joints");
    let frames = header(&mut lines, "frames");
    let columns = header(&mut lines, "jacobian_columns");
    assert_eq!(columns, ["s0", "s1", "e0", "e1", "w0", "w1", "w2"]);
    let samples = lines
        .map(|line| {
            line.split_whitespace()
                .map(|v| v.parse().unwrap())
                .collect()
        })
        .collect();
    Fixture {
        joints,
        frames,
        samples,
    }
}

/// One sample's fields, in the fixture's order.
struct Sample<'a> {
    q: &'a [f64],
    poses: &'a [f64],
    jacobians: &'a [f64],
    gravity: &'a [f64],
}

fn split<'a>(fixture: &Fixture, sample: &'a [f64]) -> Sample<'a> {
    let n = fixture.joints.len();
    let (q, rest) = sample.split_at(n);
    let (poses, rest) = rest.split_at(7 * fixture.frames.len());
    let (jacobians, gravity) = rest.split_at(2 * 42);
    assert_eq!(gravity.len(), n);
    Sample {
        q,
        poses,
        jacobians,
        gravity,
    }
}

/// Our model configuration from Pinocchio's, matched by joint name.
fn our_configuration(model: &RobotModel, fixture: &Fixture, q: &[f64]) -> Vec<f64> {
    let mut ours = model.zero_configuration();
    for (name, &value) in fixture.joints.iter().zip(q) {
        let joint = model.joint(name).expect("same joints as upstream");
        ours[joint.configuration_index.unwrap()] = value;
    }
    ours
}

fn pose(values: &[f64]) -> Isometry3<f64> {
    let rotation = Quaternion::new(values[6], values[3], values[4], values[5]);
    Isometry3::from_parts(
        Translation3::new(values[0], values[1], values[2]),
        UnitQuaternion::from_quaternion(rotation),
    )
}

fn max_difference(a: &Isometry3<f64>, b: &Isometry3<f64>) -> f64 {
    (a.to_homogeneous() - b.to_homogeneous()).abs().max()
}

#[test]
fn fixture_has_at_least_1000_configurations_of_19_joints() {
    let fixture = fixture();
    assert!(fixture.samples.len() >= 1000);
    assert_eq!(fixture.joints.len(), 19);
    let model = RobotModel::baxter().unwrap();
    for sample in &fixture.samples {
        let q = our_configuration(&model, &fixture, split(&fixture, sample).q);
        model.check_limits(&q).unwrap();
    }
}

#[test]
fn frame_poses_agree_with_pinocchio() {
    let fixture = fixture();
    let model = RobotModel::baxter().unwrap();
    let frames: Vec<usize> = fixture
        .frames
        .iter()
        .map(|f| model.link_index(f).unwrap())
        .collect();
    let mut worst: f64 = 0.0;
    let mut poses = Vec::new();
    for sample in &fixture.samples {
        let sample = split(&fixture, sample);
        model
            .link_poses_into(&our_configuration(&model, &fixture, sample.q), &mut poses)
            .unwrap();
        for (k, &link) in frames.iter().enumerate() {
            let expected = pose(&sample.poses[7 * k..7 * k + 7]);
            worst = worst.max(max_difference(&poses[link], &expected));
        }
    }
    println!("worst pose difference {worst:e}");
    assert!(worst < TOLERANCE, "worst pose difference {worst}");
}

#[test]
fn arm_jacobians_agree_with_pinocchio() {
    let fixture = fixture();
    let model = RobotModel::baxter().unwrap();
    let chains = [Arm::Left, Arm::Right].map(|arm| arm.chain(&model).unwrap());
    let mut worst: f64 = 0.0;
    for sample in &fixture.samples {
        let sample = split(&fixture, sample);
        let q_model = our_configuration(&model, &fixture, sample.q);
        for (a, chain) in chains.iter().enumerate() {
            let q: [f64; 7] = chain
                .chain()
                .read_from_model_configuration(&q_model)
                .unwrap()
                .try_into()
                .unwrap();
            let (_, jacobian) = chain.jacobian(&q, &Point3::origin()).unwrap();
            let expected = &sample.jacobians[42 * a..42 * a + 42];
            for row in 0..6 {
                for col in 0..7 {
                    worst = worst.max((jacobian[(row, col)] - expected[7 * row + col]).abs());
                }
            }
        }
    }
    println!("worst Jacobian difference {worst:e}");
    assert!(worst < TOLERANCE, "worst Jacobian difference {worst}");
}

#[test]
fn gravity_torques_agree_with_pinocchio() {
    let fixture = fixture();
    let model = RobotModel::baxter().unwrap();
    let mut worst: f64 = 0.0;
    for sample in &fixture.samples {
        let sample = split(&fixture, sample);
        let torques = model
            .gravity_torques(&our_configuration(&model, &fixture, sample.q))
            .unwrap();
        for (name, &expected) in fixture.joints.iter().zip(sample.gravity) {
            let index = model.joint(name).unwrap().configuration_index.unwrap();
            worst = worst.max((torques[index] - expected).abs());
        }
    }
    println!("worst gravity difference {worst:e} N m");
    assert!(worst < TOLERANCE, "worst gravity difference {worst} N m");
}
