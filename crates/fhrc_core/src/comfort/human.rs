//! The person (thesis §7.2.1, Fig. 7.2): a 7-DOF arm (spherical shoulder, elbow, spherical wrist)
//! on a body standing upright on the floor, sized from height and mass, holding the operation's
//! tool in a fixed grasp. The arm is a URDF loaded into the robot model, so forward kinematics,
//! Jacobians, gravity torques and inverse kinematics are the robot's (Eq. 7.4-7.6).

use std::fmt::Write as _;

use nalgebra::{Isometry3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use super::error::{ComfortError, require_finite};
use super::strength::{HumanStrength, ScaledStrength};
use crate::robot::{FixedChain, IkSettings, IkSolver, ReachBound, RobotModel};
use crate::task::OperationType;

/// Joints of the human arm model.
pub const HUMAN_ARM_DOF: usize = 7;

/// Root frame of the arm model: the body frame on the floor between the feet, x forward, y to the
/// person's left, z up.
pub const BODY_FRAME: &str = "body";

/// Frame of the tool grip at the middle of the hand (z towards the fingers, x towards the thumb).
pub const GRIP_FRAME: &str = "grip";

/// The arm joints' names in chain order (also the strength file's order).
pub const HUMAN_JOINTS: [&str; HUMAN_ARM_DOF] = [
    "shoulder_plane",
    "shoulder_elevation",
    "shoulder_rotation",
    "elbow",
    "forearm_rotation",
    "wrist_flexion",
    "wrist_deviation",
];

/// The working hand.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Hand {
    /// Right-handed (message code 0).
    Right,
    /// Left-handed (message code 1).
    Left,
}

impl Hand {
    /// +1 for the left side of the body (y > 0), -1 for the right.
    fn side_sign(self) -> f64 {
        match self {
            Self::Right => -1.0,
            Self::Left => 1.0,
        }
    }
}

/// One arm segment (fractions of height and body mass, Winter Table 4.1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Segment {
    /// Length / H.
    pub length: f64,
    /// Mass / M.
    pub mass: f64,
    /// Centre of mass from the proximal joint / length.
    pub com: f64,
    /// Radius of gyration about the centre of mass / length.
    pub gyration: f64,
}

/// Body proportions.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Segments {
    /// Shoulder joint height / H.
    pub shoulder_height: f64,
    /// Distance between the shoulder joints / H.
    pub shoulder_width: f64,
    /// Shoulder to elbow.
    pub upper_arm: Segment,
    /// Elbow to wrist.
    pub forearm: Segment,
    /// Wrist to the middle finger's knuckle.
    pub hand: Segment,
    /// The grip point from the wrist / hand length.
    pub grip: f64,
}

/// Ranges of motion, degrees, in joint order.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RangeOfMotion {
    /// Horizontal abduction (+) / adduction (-).
    pub shoulder_plane: [f64; 2],
    /// Flexion (+) / extension (-).
    pub shoulder_elevation: [f64; 2],
    /// External (+) / internal (-) rotation.
    pub shoulder_rotation: [f64; 2],
    /// Elbow flexion.
    pub elbow: [f64; 2],
    /// Supination (+) / pronation (-).
    pub forearm_rotation: [f64; 2],
    /// Wrist flexion (+) / extension (-).
    pub wrist_flexion: [f64; 2],
    /// Ulnar (+) / radial (-) deviation.
    pub wrist_deviation: [f64; 2],
}

impl RangeOfMotion {
    /// The ranges in joint order, radians.
    pub fn radians(&self) -> [[f64; 2]; HUMAN_ARM_DOF] {
        [
            self.shoulder_plane,
            self.shoulder_elevation,
            self.shoulder_rotation,
            self.elbow,
            self.forearm_rotation,
            self.wrist_flexion,
            self.wrist_deviation,
        ]
        .map(|[lo, hi]| [lo.to_radians(), hi.to_radians()])
    }
}

/// A tool held in a fixed grasp (its frame is the operation's tool frame).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tool {
    /// Name, e.g. `drill`.
    pub name: String,
    /// Mass, kg.
    pub mass: f64,
    /// Tool frame origin in the grip frame, m.
    pub tip: [f64; 3],
    /// Tool z axis in the grip frame.
    pub z_axis: [f64; 3],
    /// Tool x axis in the grip frame.
    pub x_axis: [f64; 3],
    /// Whether the tool may be turned about its z axis in the hand.
    pub symmetric: bool,
}

impl Tool {
    /// The tool frame in the grip frame.
    pub fn in_grip(&self) -> Result<Isometry3<f64>, ComfortError> {
        let z = Vector3::from(self.z_axis)
            .try_normalize(1e-9)
            .ok_or_else(|| ComfortError::invalid(&self.name, "z_axis is zero"))?;
        let x = Vector3::from(self.x_axis);
        let x = (x - z * z.dot(&x))
            .try_normalize(1e-9)
            .ok_or_else(|| ComfortError::invalid(&self.name, "x_axis is parallel to z_axis"))?;
        let rotation = Rotation3::from_basis_unchecked(&[x, z.cross(&x), z]);
        Ok(Isometry3::from_parts(
            Translation3::from(Vector3::from(self.tip)),
            UnitQuaternion::from_rotation_matrix(&rotation),
        ))
    }
}

/// Tools per operation type.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tools {
    /// Cutter.
    pub cutting: Tool,
    /// Drill.
    pub drilling: Tool,
    /// Punch.
    pub puncturing: Tool,
    /// Peg.
    pub inserting: Tool,
    /// Any other tool.
    pub custom: Tool,
}

impl Tools {
    /// The tool for operations of `kind`.
    pub fn for_kind(&self, kind: OperationType) -> &Tool {
        match kind {
            OperationType::Cutting => &self.cutting,
            OperationType::Drilling => &self.drilling,
            OperationType::Puncturing => &self.puncturing,
            OperationType::Inserting => &self.inserting,
            OperationType::Custom => &self.custom,
        }
    }
}

/// A straight run of body points, in the body frame as fractions of height.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointSegment {
    /// Name.
    pub name: String,
    /// First end / H.
    pub from: [f64; 3],
    /// Second end / H.
    pub to: [f64; 3],
    /// Points spread evenly from one end to the other.
    pub count: usize,
}

/// Where the peripersonal-space points lie on the person.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyPoints {
    /// Points on the working arm's upper arm, forearm and hand.
    pub working_arm: [usize; 3],
    /// Fixed points of the body (mirrored for a left-handed person).
    pub segments: Vec<PointSegment>,
}

impl BodyPoints {
    /// The number of points.
    pub fn count(&self) -> usize {
        self.working_arm.iter().sum::<usize>()
            + self.segments.iter().map(|s| s.count).sum::<usize>()
    }
}

/// Where the peripersonal-space points lie on the robot.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotPoints {
    /// Points along each arm.
    pub per_arm: usize,
    /// Points along the torso and head.
    pub torso: usize,
}

/// The human model's settings (`config/human_model.yaml`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HumanModelSettings {
    /// Body proportions.
    pub segments: Segments,
    /// Joint ranges.
    pub range_of_motion: RangeOfMotion,
    /// Hand speed along the force while applying it, m/s.
    pub hand_speed: f64,
    /// Tools per operation type.
    pub tools: Tools,
    /// Points on the person.
    pub body_points: BodyPoints,
    /// Points on the robot.
    pub robot_points: RobotPoints,
    /// Smallest distance from the person to the robot and the object, m.
    pub min_clearance: f64,
}

impl HumanModelSettings {
    /// Parses and validates `config/human_model.yaml`.
    pub fn from_yaml_str(text: &str) -> Result<Self, ComfortError> {
        let settings: Self = serde_norway::from_str(text)
            .map_err(|e| ComfortError::invalid("human_model", &e.to_string()))?;
        settings.validate()?;
        Ok(settings)
    }

    /// The repository's `config/human_model.yaml`.
    pub fn bundled() -> Result<Self, ComfortError> {
        Self::from_yaml_str(include_str!("../../../../config/human_model.yaml"))
    }

    /// Checks ranges, tools and point counts.
    pub fn validate(&self) -> Result<(), ComfortError> {
        for (name, range) in HUMAN_JOINTS.iter().zip(self.range_of_motion.radians()) {
            if !(range[0].is_finite() && range[1].is_finite() && range[0] < range[1]) {
                return Err(ComfortError::invalid(
                    &format!("range_of_motion.{name}"),
                    "needs finite [lower, upper] with lower < upper",
                ));
            }
        }
        for kind in OperationType::ALL {
            let tool = self.tools.for_kind(kind);
            tool.in_grip()?;
            require_finite("tools.mass", tool.mass)?;
        }
        require_finite("hand_speed", self.hand_speed)?;
        require_finite("min_clearance", self.min_clearance)?;
        if self.body_points.count() == 0 || self.robot_points.per_arm + self.robot_points.torso == 0
        {
            return Err(ComfortError::invalid(
                "body_points",
                "the person and the robot need at least one point each",
            ));
        }
        Ok(())
    }
}

/// The person of a comfort request: size, working hand and where they may stand.
#[derive(Debug, Clone, PartialEq)]
pub struct Person {
    /// Height, m.
    pub height: f64,
    /// Body mass, kg.
    pub mass: f64,
    /// The hand holding the tool.
    pub hand: Hand,
    /// Lower corner of the standing area in `base` (its z is the floor), m.
    pub area_min: Point3<f64>,
    /// Upper corner of the standing area in `base` (x, y only), m.
    pub area_max: Point3<f64>,
}

impl Person {
    /// An average operator (1.75 m, 75 kg, right-handed) standing 0.9-1.8 m in front of Baxter on
    /// the floor of the pedestal's feet (z = -0.92 in `base`).
    pub fn average() -> Self {
        Self {
            height: 1.75,
            mass: 75.0,
            hand: Hand::Right,
            area_min: Point3::new(0.9, -0.8, -0.92),
            area_max: Point3::new(1.8, 0.8, -0.92),
        }
    }

    /// Checks sizes (height 0.5-2.5 m, mass 20-300 kg) and the standing area.
    pub fn validate(&self) -> Result<(), ComfortError> {
        let height = require_finite("person.height", self.height)?;
        let mass = require_finite("person.mass", self.mass)?;
        if !(0.5..=2.5).contains(&height) {
            return Err(ComfortError::invalid(
                "person.height",
                &format!("{height} m is not a person's height (0.5 to 2.5 m)"),
            ));
        }
        if !(20.0..=300.0).contains(&mass) {
            return Err(ComfortError::invalid(
                "person.mass",
                &format!("{mass} kg is not a person's mass (20 to 300 kg)"),
            ));
        }
        let corners = [self.area_min, self.area_max];
        if corners
            .iter()
            .flat_map(|p| p.iter())
            .any(|v| !v.is_finite())
        {
            return Err(ComfortError::invalid(
                "person.standing_area",
                "corners must be finite",
            ));
        }
        if self.area_min.x > self.area_max.x || self.area_min.y > self.area_max.y {
            return Err(ComfortError::invalid(
                "person.standing_area",
                "standing_area_min must not exceed standing_area_max in x or y",
            ));
        }
        Ok(())
    }

    /// The floor height in `base`, m.
    pub fn floor(&self) -> f64 {
        self.area_min.z
    }
}

/// Where the person stands: position on the floor and facing direction (about `base` z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyPose {
    /// Position of the body frame on the floor, `base` x, m.
    pub x: f64,
    /// `base` y, m.
    pub y: f64,
    /// Facing direction, rad (0: facing `base` +x).
    pub yaw: f64,
}

impl BodyPose {
    /// The body frame in `base` with the floor at `floor`.
    pub fn isometry(&self, floor: f64) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(self.x, self.y, floor),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), self.yaw),
        )
    }
}

/// The arm of one person: its kinematic model, strength and inverse kinematics.
#[derive(Debug, Clone)]
pub struct HumanArm {
    person: Person,
    model: RobotModel,
    chain: FixedChain<HUMAN_ARM_DOF>,
    ik: IkSolver<HUMAN_ARM_DOF>,
    strength: ScaledStrength,
    settings: HumanModelSettings,
    /// Link indices of the shoulder, elbow, wrist and fingertip frames.
    joint_links: [usize; 4],
    /// Where the grip can be in the body frame (`None` if the chain has no bound).
    reach: Option<ReachBound>,
}

/// Inverse kinematics settings for the arm: the grip within 0.1 mm and 1 mrad, so that a tool
/// tip a quarter of a metre away lands within half a millimetre of its operation.
pub fn human_ik_settings() -> IkSettings {
    IkSettings {
        position_tolerance: 1e-4,
        orientation_tolerance: 1e-3,
        max_iterations: 40,
        max_attempts: 3,
        ..IkSettings::default()
    }
}

impl HumanArm {
    /// The arm of `person` with the given model settings and strength data.
    pub fn new(
        person: &Person,
        settings: &HumanModelSettings,
        strength: &HumanStrength,
    ) -> Result<Self, ComfortError> {
        person.validate()?;
        settings.validate()?;
        strength.validate()?;
        let urdf = human_arm_urdf(settings, person.height, person.mass, person.hand);
        let model = RobotModel::from_urdf_str(&urdf)?;
        let chain: FixedChain<HUMAN_ARM_DOF> = model.chain(BODY_FRAME, GRIP_FRAME)?.fixed()?;
        let ik = IkSolver::new(chain.clone(), human_ik_settings());
        let joint_links = ["shoulder", "elbow", "wrist", "fingertip"]
            .map(|name| model.link_index(name))
            .into_iter()
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            person: person.clone(),
            model,
            reach: chain.reach_bound(),
            chain,
            ik,
            strength: strength.scaled_for(person.mass, person.height),
            settings: settings.clone(),
            joint_links: [
                joint_links[0],
                joint_links[1],
                joint_links[2],
                joint_links[3],
            ],
        })
    }

    /// The person.
    pub fn person(&self) -> &Person {
        &self.person
    }

    /// The model settings.
    pub fn settings(&self) -> &HumanModelSettings {
        &self.settings
    }

    /// The arm's kinematic model (root [`BODY_FRAME`]).
    pub fn model(&self) -> &RobotModel {
        &self.model
    }

    /// The body -> grip chain.
    pub fn chain(&self) -> &FixedChain<HUMAN_ARM_DOF> {
        &self.chain
    }

    /// Whether the grip may reach `point` (body frame; [`ReachBound`]): `false` only where no
    /// joint angles put it there, so the inverse kinematics can be skipped.
    pub fn may_reach(&self, point: &Point3<f64>) -> bool {
        self.reach.is_none_or(|r| r.may_reach(point))
    }

    /// Inverse kinematics of the grip in the body frame.
    pub fn ik(&self) -> &IkSolver<HUMAN_ARM_DOF> {
        &self.ik
    }

    /// The person's scaled strength.
    pub fn strength(&self) -> &ScaledStrength {
        &self.strength
    }

    /// A relaxed working posture: elbow bent at 90 degrees, forearm forward, wrist neutral.
    pub fn working_posture(&self) -> [f64; HUMAN_ARM_DOF] {
        [0.2, 0.35, 0.0, 1.57, 0.0, 0.0, 0.0]
    }

    /// Shoulder, elbow, wrist and fingertip positions in the body frame at `q`.
    pub fn joint_positions(
        &self,
        q: &[f64; HUMAN_ARM_DOF],
    ) -> Result<[Point3<f64>; 4], ComfortError> {
        let poses = self.model.link_poses(q)?;
        Ok(self
            .joint_links
            .map(|link| Point3::from(poses[link].translation.vector)))
    }

    /// Length from the shoulder to the grip, m (the reach).
    pub fn reach(&self) -> f64 {
        let s = &self.settings.segments;
        (s.upper_arm.length + s.forearm.length + s.grip * s.hand.length) * self.person.height
    }

    /// The shoulder joint in the body frame.
    pub fn shoulder(&self) -> Point3<f64> {
        let s = &self.settings.segments;
        let h = self.person.height;
        Point3::new(
            0.0,
            self.person.hand.side_sign() * s.shoulder_width * h / 2.0,
            s.shoulder_height * h,
        )
    }
}

/// The URDF of the working arm of a person of `height` (m) and `mass` (kg): a fixed shoulder on
/// the body frame, then the seven joints of [`HUMAN_JOINTS`] with the segments' masses and centres
/// of mass, the grip frame and the fingertip. Axes are mirrored for the left arm so that joint
/// angles keep their anatomical signs.
pub fn human_arm_urdf(settings: &HumanModelSettings, height: f64, mass: f64, hand: Hand) -> String {
    let s = &settings.segments;
    let side = hand.side_sign();
    let m = -side; // +1 for the right arm: its axes point along -z, +x
    let rom = settings.range_of_motion.radians();
    let (upper, fore, palm) = (
        s.upper_arm.length * height,
        s.forearm.length * height,
        s.hand.length * height,
    );
    let axes = [
        [0.0, 0.0, -m],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -m],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -m],
        [m, 0.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    let offsets = [0.0, 0.0, 0.0, upper, 0.0, fore, 0.0];
    let children = [
        "shoulder_plane_link",
        "upper_arm_elevation",
        "upper_arm",
        "elbow_link",
        "forearm",
        "wrist_link",
        "hand",
    ];
    let inertials = [
        None,
        None,
        Some((s.upper_arm, upper)),
        None,
        Some((s.forearm, fore)),
        None,
        Some((s.hand, palm)),
    ];
    let mut urdf = String::new();
    let name = format!("human_arm_{}", if side > 0.0 { "left" } else { "right" });
    let _ = writeln!(urdf, "<?xml version=\"1.0\"?>\n<robot name=\"{name}\">");
    let _ = writeln!(urdf, "  <link name=\"body\"/>\n  <link name=\"shoulder\"/>");
    let shoulder = [
        0.0,
        side * s.shoulder_width * height / 2.0,
        s.shoulder_height * height,
    ];
    write_fixed(
        &mut urdf,
        "body_to_shoulder",
        "body",
        "shoulder",
        shoulder,
        [0.0; 3],
    );
    let mut parent = "shoulder";
    for i in 0..HUMAN_ARM_DOF {
        write_link(
            &mut urdf,
            children[i],
            inertials[i].map(|(seg, len)| (seg, len, mass)),
        );
        let joint = Revolute {
            name: HUMAN_JOINTS[i],
            parent,
            child: children[i],
            origin: [0.0, 0.0, -offsets[i]],
            axis: axes[i],
            limits: rom[i],
        };
        write_revolute(&mut urdf, &joint);
        parent = children[i];
    }
    let _ = writeln!(urdf, "  <link name=\"elbow\"/>\n  <link name=\"wrist\"/>");
    write_fixed(
        &mut urdf,
        "elbow_marker",
        "elbow_link",
        "elbow",
        [0.0; 3],
        [0.0; 3],
    );
    write_fixed(
        &mut urdf,
        "wrist_marker",
        "wrist_link",
        "wrist",
        [0.0; 3],
        [0.0; 3],
    );
    let _ = writeln!(
        urdf,
        "  <link name=\"grip\"/>\n  <link name=\"fingertip\"/>"
    );
    let grip = [0.0, 0.0, -s.grip * palm];
    write_fixed(
        &mut urdf,
        "hand_to_grip",
        "hand",
        "grip",
        grip,
        [std::f64::consts::PI, 0.0, 0.0],
    );
    write_fixed(
        &mut urdf,
        "hand_to_fingertip",
        "hand",
        "fingertip",
        [0.0, 0.0, -palm],
        [0.0; 3],
    );
    urdf.push_str("</robot>\n");
    urdf
}

struct Revolute<'a> {
    name: &'a str,
    parent: &'a str,
    child: &'a str,
    origin: [f64; 3],
    axis: [f64; 3],
    limits: [f64; 2],
}

fn write_revolute(urdf: &mut String, j: &Revolute<'_>) {
    let [x, y, z] = j.origin;
    let [ax, ay, az] = j.axis;
    let [lo, hi] = j.limits;
    let _ = writeln!(
        urdf,
        "  <joint name=\"{}\" type=\"revolute\">\n    <parent link=\"{}\"/>\n    <child link=\"{}\"/>\n    \
         <origin xyz=\"{x} {y} {z}\" rpy=\"0 0 0\"/>\n    <axis xyz=\"{ax} {ay} {az}\"/>\n    \
         <limit lower=\"{lo}\" upper=\"{hi}\" effort=\"150\" velocity=\"10\"/>\n  </joint>",
        j.name, j.parent, j.child
    );
}

fn write_fixed(
    urdf: &mut String,
    name: &str,
    parent: &str,
    child: &str,
    xyz: [f64; 3],
    rpy: [f64; 3],
) {
    let [x, y, z] = xyz;
    let [r, p, w] = rpy;
    let _ = writeln!(
        urdf,
        "  <joint name=\"{name}\" type=\"fixed\">\n    <parent link=\"{parent}\"/>\n    \
         <child link=\"{child}\"/>\n    <origin xyz=\"{x} {y} {z}\" rpy=\"{r} {p} {w}\"/>\n  </joint>"
    );
}

fn write_link(urdf: &mut String, name: &str, inertial: Option<(Segment, f64, f64)>) {
    let Some((segment, length, body_mass)) = inertial else {
        let _ = writeln!(urdf, "  <link name=\"{name}\"/>");
        return;
    };
    let mass = segment.mass * body_mass;
    let com = -segment.com * length;
    let transverse = mass * (segment.gyration * length).powi(2);
    let axial = 0.1 * transverse;
    let _ = writeln!(
        urdf,
        "  <link name=\"{name}\">\n    <inertial>\n      <origin xyz=\"0 0 {com}\" rpy=\"0 0 0\"/>\n      \
         <mass value=\"{mass}\"/>\n      <inertia ixx=\"{transverse}\" ixy=\"0\" ixz=\"0\" iyy=\"{transverse}\" \
         iyz=\"0\" izz=\"{axial}\"/>\n    </inertial>\n  </link>"
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn arm(hand: Hand) -> HumanArm {
        let person = Person {
            hand,
            ..Person::average()
        };
        HumanArm::new(
            &person,
            &HumanModelSettings::bundled().unwrap(),
            &HumanStrength::bundled().unwrap(),
        )
        .unwrap()
    }

    #[test]
    fn committed_urdf_is_the_generated_average_operator() {
        let settings = HumanModelSettings::bundled().unwrap();
        let generated = human_arm_urdf(&settings, 1.75, 75.0, Hand::Right);
        let committed = include_str!("../../../../urdf/human_arm.urdf");
        let body = committed.split_once("<robot").map(|(_, b)| b).unwrap();
        assert_eq!(body, generated.split_once("<robot").unwrap().1);
    }

    #[test]
    fn hanging_arm_points_down_and_grip_is_at_reach() {
        for hand in [Hand::Right, Hand::Left] {
            let arm = arm(hand);
            let grip = arm.chain().pose(&[0.0; 7]).unwrap();
            let shoulder = arm.shoulder();
            let down = shoulder - grip.translation.vector;
            assert!((down.z - arm.reach()).abs() < 1e-9, "{hand:?}");
            assert!(down.x.abs() < 1e-9 && down.y.abs() < 1e-9);
            // Grip z towards the fingers (down), x towards the thumb (forward).
            let r = grip.rotation;
            assert!((r * Vector3::z() + Vector3::z()).norm() < 1e-9);
            assert!((r * Vector3::x() - Vector3::x()).norm() < 1e-9);
        }
    }

    #[test]
    fn joint_signs_are_anatomical_for_both_arms() {
        for hand in [Hand::Right, Hand::Left] {
            let arm = arm(hand);
            let tip = |q: [f64; 7]| arm.chain().pose(&q).unwrap().translation.vector;
            let rest = tip([0.0; 7]);
            // Flexion raises the arm forward.
            assert!(tip([0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0]).x > rest.x + 0.1);
            // Elbow flexion brings the hand forward.
            assert!(tip([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]).x > rest.x + 0.1);
            // Horizontal abduction of the forward arm moves the hand outwards.
            let forward = tip([0.0, 1.57, 0.0, 0.0, 0.0, 0.0, 0.0]);
            let abducted = tip([0.6, 1.57, 0.0, 0.0, 0.0, 0.0, 0.0]);
            let outwards = hand.side_sign() * (abducted.y - forward.y);
            assert!(outwards > 0.1, "{hand:?}: {outwards}");
            // External rotation with the elbow bent turns the forearm outwards.
            let bent = tip([0.0, 0.0, 0.0, 1.57, 0.0, 0.0, 0.0]);
            let rotated = tip([0.0, 0.0, 0.5, 1.57, 0.0, 0.0, 0.0]);
            assert!(hand.side_sign() * (rotated.y - bent.y) > 0.05, "{hand:?}");
        }
    }

    #[test]
    fn gravity_of_the_horizontal_arm_needs_flexion_torque() {
        let arm = arm(Hand::Right);
        let q = [0.0, 1.57, 0.0, 0.0, 0.0, 0.0, 0.0];
        let g = arm.chain().gravity_torques(&q).unwrap();
        // About 3.5 kg at 0.3 m: roughly 10 N m of flexion torque holds it up.
        assert!(g[1] > 5.0 && g[1] < 20.0, "{}", g[1]);
    }

    #[test]
    fn bad_people_are_refused() {
        let settings = HumanModelSettings::bundled().unwrap();
        let strength = HumanStrength::bundled().unwrap();
        let nan = Person {
            height: f64::NAN,
            ..Person::average()
        };
        assert!(HumanArm::new(&nan, &settings, &strength).is_err());
        let tiny = Person {
            mass: 3.0,
            ..Person::average()
        };
        assert!(HumanArm::new(&tiny, &settings, &strength).is_err());
        let inverted = Person {
            area_min: Point3::new(2.0, 0.0, -0.9),
            area_max: Point3::new(1.0, 1.0, -0.9),
            ..Person::average()
        };
        assert!(inverted.validate().is_err());
    }
}
