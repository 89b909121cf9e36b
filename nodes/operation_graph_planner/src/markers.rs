//! The RViz view of a plan on `/fhrc/markers` (visualization_msgs/MarkerArray, frame `base`,
//! one DELETEALL first so that a new plan replaces the old one). Namespaces:
//!
//! | namespace | marker | what |
//! |---|---|---|
//! | `fhrc_plan/object` | CUBE | the object at each step's pose, translucent, in the step's colour |
//! | `fhrc_plan/labels` | TEXT_VIEW_FACING | "step k" above each step's object |
//! | `fhrc_plan/operations` | ARROW | each operation along its tool axis, head at the tool tip |
//! | `fhrc_plan/force_pyramids` | TRIANGLE_LIST | each operation's force pyramid (faces) |
//! | `fhrc_plan/force_edges` | LINE_LIST | the same pyramid's edges: the primitive forces |
//! | `fhrc_plan/grippers` | LINE_LIST | each gripper contact drawn as a gripper (palm, fingers, wrist) |
//! | `fhrc_plan/environment` | CUBE | the environment's boxes (table, L-shape, T-shape) |
//! | `fhrc_plan/environment_contacts` | SPHERE_LIST | each step's environment contact points |
//!
//! The force pyramid (thesis §4.1.2, Fig. 4.3) is the `nF`-edged pyramid circumscribed about the
//! operation's elliptic force cone (axis force `fz`, deviations `fx`, `fy`): its edges are the
//! primitive forces the stability checks resist. Each edge is drawn as the force vector ending at
//! the tool tip, where the tool applies it, so the pyramid's apex is the tip and its base lies on
//! the tool's side, `FORCE_SCALE` metres per newton from the tip (a 45 N cut: 9 cm).
use fhrc_core::graph::{ArmContact, Candidate};
use fhrc_core::robot::collision::Environment;
use fhrc_core::task::{ModelledOperation, primitive_wrenches};
use fhrc_msgs::geometry_msgs::{Point, Pose, Vector3};
use fhrc_msgs::msg::ManipulationPlan;
use fhrc_msgs::std_msgs::{ColorRGBA, Header};
use fhrc_msgs::visualization_msgs::{Marker, MarkerArray};
use fhrc_ros::convert::{
    BaxterArms, ConversionError, candidate_from_msg, point_to_msg, pose_to_msg,
};
use nalgebra::{Isometry3, Point3, Vector3 as V3};

/// Length of a force in the force pyramids, m per N.
pub const FORCE_SCALE: f64 = 0.002;
/// Length of an operation's arrow, m.
const ARROW_LENGTH: f64 = 0.08;
/// Width of the pyramid edges and gripper outlines, m.
const LINE_WIDTH: f64 = 0.003;
/// Diameter of an environment contact point, m.
const CONTACT_POINT_SIZE: f64 = 0.012;

/// One step of a plan as drawn: its configuration and the operations applied there.
#[derive(Debug, Clone)]
pub struct ViewStep {
    /// The step's configuration.
    pub configuration: Candidate,
    /// Indices into the task's operations.
    pub operations: Vec<usize>,
}

/// What [`plan_markers`] draws.
#[derive(Debug, Clone, Copy)]
pub struct PlanView<'a> {
    /// The steps, in order.
    pub steps: &'a [ViewStep],
    /// The task's operations.
    pub operations: &'a [ModelledOperation],
    /// The object's bounding box, m.
    pub object_size: [f64; 3],
    /// The environment (no boxes when the object is held in the air).
    pub environment: &'a Environment,
}

/// The steps of `plan` as drawn: each step's configuration (converted back from the reply, so
/// that comfort-optimised poses are shown as executed) and its operations.
pub fn view_steps(
    plan: &ManipulationPlan,
    arms: &BaxterArms,
) -> Result<Vec<ViewStep>, ConversionError> {
    plan.steps
        .iter()
        .enumerate()
        .map(|(k, step)| {
            let index = step.configuration_index as usize;
            let field = format!("plan.configurations[{index}]");
            let msg = plan.configurations.get(index).ok_or_else(|| {
                ConversionError::new(
                    fhrc_ros::convert::ConversionErrorKind::WrongSize,
                    &format!("plan.steps[{k}].configuration_index"),
                    format!("step {k} names configuration {index}, which the plan lacks"),
                )
            })?;
            Ok(ViewStep {
                configuration: candidate_from_msg(msg, &field, arms)?,
                operations: step.operation_indices.iter().map(|&o| o as usize).collect(),
            })
        })
        .collect()
}

/// The markers of `view` in `base` (see the module documentation), DELETEALL first.
pub fn plan_markers(view: &PlanView<'_>) -> MarkerArray {
    let mut markers = Markers::default();
    markers.push(Marker {
        ns: "fhrc_plan".into(),
        action: Marker::DELETEALL,
        ..base_marker()
    });
    environment_markers(view.environment, &mut markers);
    for (k, step) in view.steps.iter().enumerate() {
        step_markers(k, step, view, &mut markers);
    }
    MarkerArray {
        markers: markers.list,
    }
}

/// Markers with ids unique over the array.
#[derive(Default)]
struct Markers {
    list: Vec<Marker>,
}

impl Markers {
    fn push(&mut self, marker: Marker) {
        let id = self.list.len() as i32;
        self.list.push(Marker { id, ..marker });
    }
}

fn base_marker() -> Marker {
    Marker {
        header: Header {
            frame_id: fhrc_ros::tf::BASE_FRAME.to_owned(),
            ..Header::default()
        },
        pose: Pose::default(),
        scale: vector(1.0, 1.0, 1.0),
        ..Default::default()
    }
}

fn step_markers(k: usize, step: &ViewStep, view: &PlanView<'_>, markers: &mut Markers) {
    let candidate = &step.configuration;
    let pose = candidate.object_pose;
    let [sx, sy, sz] = view.object_size;
    markers.push(Marker {
        ns: "fhrc_plan/object".into(),
        r#type: Marker::CUBE,
        pose: pose_to_msg(&pose),
        scale: vector(sx, sy, sz),
        color: colour(k, 0.35),
        ..base_marker()
    });
    let above = pose.translation.vector + V3::z() * (sz / 2.0 + 0.05);
    markers.push(Marker {
        ns: "fhrc_plan/labels".into(),
        r#type: Marker::TEXT_VIEW_FACING,
        pose: pose_to_msg(&Isometry3::translation(above.x, above.y, above.z)),
        scale: vector(0.0, 0.0, 0.04),
        color: colour(k, 1.0),
        text: format!("step {k}"),
        ..base_marker()
    });
    for &o in &step.operations {
        if let Some(operation) = view.operations.get(o) {
            operation_markers(k, &(pose * operation.operation.pose), operation, markers);
        }
    }
    for (_, arm) in candidate.touching_arms() {
        if let ArmContact::Grasp(contact) | ArmContact::Press(contact) = arm.contact {
            markers.push(gripper_marker(k, &(pose * contact)));
        }
    }
    if let Some(points) = environment_contacts(candidate) {
        markers.push(Marker {
            ns: "fhrc_plan/environment_contacts".into(),
            r#type: Marker::SPHERE_LIST,
            scale: vector(CONTACT_POINT_SIZE, CONTACT_POINT_SIZE, CONTACT_POINT_SIZE),
            color: colour(k, 1.0),
            points,
            ..base_marker()
        });
    }
}

/// The arrow, the pyramid's faces and its edges of one operation with its tool frame in `base`.
fn operation_markers(
    k: usize,
    tool: &Isometry3<f64>,
    operation: &ModelledOperation,
    markers: &mut Markers,
) {
    let tip = Point3::from(tool.translation.vector);
    let tail = tip - tool.rotation * V3::z() * ARROW_LENGTH;
    markers.push(Marker {
        ns: "fhrc_plan/operations".into(),
        r#type: Marker::ARROW,
        points: vec![point_to_msg(&tail), point_to_msg(&tip)],
        scale: vector(0.008, 0.016, 0.02),
        color: colour(k, 1.0),
        ..base_marker()
    });
    let pyramid = ForcePyramid::of(tool, operation, FORCE_SCALE);
    markers.push(Marker {
        ns: "fhrc_plan/force_pyramids".into(),
        r#type: Marker::TRIANGLE_LIST,
        points: pyramid.triangles().iter().map(point_to_msg).collect(),
        color: colour(k, 0.3),
        ..base_marker()
    });
    markers.push(Marker {
        ns: "fhrc_plan/force_edges".into(),
        r#type: Marker::LINE_LIST,
        points: pyramid.edges().iter().map(point_to_msg).collect(),
        scale: vector(LINE_WIDTH / 2.0, 0.0, 0.0),
        color: colour(k, 0.9),
        ..base_marker()
    });
}

/// An operation's force pyramid placed in `base`.
#[derive(Debug, Clone, PartialEq)]
pub struct ForcePyramid {
    /// The apex: the tool tip, where the forces are applied.
    pub apex: Point3<f64>,
    /// One base vertex per primitive force `f_k` (tool frame `R`): `apex - scale * R f_k`, in the
    /// order of [`primitive_wrenches`] (counter-clockwise about the tool axis).
    pub base: Vec<Point3<f64>>,
}

impl ForcePyramid {
    /// The pyramid of `operation` with its tool frame at `tool` in `base`, `scale` m per N. Uses
    /// the operation's primitive forces, or its model's pyramid when it has fewer than three.
    pub fn of(tool: &Isometry3<f64>, operation: &ModelledOperation, scale: f64) -> Self {
        let primitives = if operation.primitives_tool.len() >= 3 {
            operation.primitives_tool.clone()
        } else {
            primitive_wrenches(&operation.model)
        };
        let apex = Point3::from(tool.translation.vector);
        let base = primitives
            .iter()
            .map(|w| apex - tool.rotation * V3::new(w[0], w[1], w[2]) * scale)
            .collect();
        Self { apex, base }
    }

    /// The faces as a TRIANGLE_LIST: one side face per edge pair, then the base as a fan.
    pub fn triangles(&self) -> Vec<Point3<f64>> {
        let n = self.base.len();
        let sides = (0..n).flat_map(|i| [self.apex, self.base[i], self.base[(i + 1) % n]]);
        let cap =
            (1..n.saturating_sub(1)).flat_map(|i| [self.base[0], self.base[i + 1], self.base[i]]);
        sides.chain(cap).collect()
    }

    /// The edges as a LINE_LIST: apex to each base vertex (the primitive forces), then the base
    /// polygon.
    pub fn edges(&self) -> Vec<Point3<f64>> {
        let n = self.base.len();
        let forces = self.base.iter().flat_map(|b| [self.apex, *b]);
        let rim = (0..n).flat_map(|i| [self.base[i], self.base[(i + 1) % n]]);
        forces.chain(rim).collect()
    }
}

/// A schematic parallel gripper in its `<side>_gripper` frame placed at `gripper` in `base`: the
/// fingers close along y and end at the frame origin, the palm is 0.11 m back along -z, the wrist
/// behind it.
fn gripper_marker(k: usize, gripper: &Isometry3<f64>) -> Marker {
    const HALF_OPENING: f64 = 0.03;
    const PALM: f64 = -0.11;
    const WRIST: f64 = -0.16;
    let segments = [
        ([0.0, -HALF_OPENING, 0.0], [0.0, -HALF_OPENING, PALM]),
        ([0.0, HALF_OPENING, 0.0], [0.0, HALF_OPENING, PALM]),
        ([0.0, -HALF_OPENING, PALM], [0.0, HALF_OPENING, PALM]),
        ([0.0, 0.0, PALM], [0.0, 0.0, WRIST]),
    ];
    let point = |[x, y, z]: [f64; 3]| Point { x, y, z };
    Marker {
        ns: "fhrc_plan/grippers".into(),
        r#type: Marker::LINE_LIST,
        pose: pose_to_msg(gripper),
        points: segments
            .iter()
            .flat_map(|(a, b)| [point(*a), point(*b)])
            .collect(),
        scale: vector(2.0 * LINE_WIDTH, 0.0, 0.0),
        color: colour(k, 1.0),
        ..base_marker()
    }
}

/// The environment's boxes, grey.
fn environment_markers(environment: &Environment, markers: &mut Markers) {
    for (index, b) in environment.boxes.iter().enumerate() {
        let Ok(pose) = b.isometry(&format!("boxes[{index}]")) else {
            continue;
        };
        markers.push(Marker {
            ns: "fhrc_plan/environment".into(),
            r#type: Marker::CUBE,
            pose: pose_to_msg(&pose),
            scale: vector(b.size.x, b.size.y, b.size.z),
            color: ColorRGBA {
                r: 0.6,
                g: 0.55,
                b: 0.5,
                a: 0.6,
            },
            text: b.name.clone(),
            ..base_marker()
        });
    }
}

/// The candidate's environment contact points in `base`, `None` when it has none.
fn environment_contacts(candidate: &Candidate) -> Option<Vec<Point>> {
    let points: Vec<Point> = candidate
        .environment
        .iter()
        .flat_map(|region| &region.points)
        .map(|p| point_to_msg(&(candidate.object_pose * p.position)))
        .collect();
    (!points.is_empty()).then_some(points)
}

const PALETTE: [(f32, f32, f32); 8] = [
    (0.90, 0.10, 0.10),
    (0.10, 0.45, 0.85),
    (0.15, 0.65, 0.20),
    (0.95, 0.55, 0.05),
    (0.55, 0.20, 0.70),
    (0.05, 0.65, 0.65),
    (0.80, 0.20, 0.55),
    (0.45, 0.45, 0.10),
];

fn colour(k: usize, alpha: f32) -> ColorRGBA {
    let (r, g, b) = PALETTE[k % PALETTE.len()];
    ColorRGBA { r, g, b, a: alpha }
}

fn vector(x: f64, y: f64, z: f64) -> Vector3 {
    Vector3 { x, y, z }
}

#[cfg(test)]
#[path = "markers_tests.rs"]
mod tests;
