//! Chapter-6 candidate configurations `Qs` (thesis §6.4, "Generating a Set of Candidate
//! Configurations Qs"): the structures' upward surfaces of an environment evenly discretised into
//! placement positions of a box board lying flat; at each placement the environment contact region
//! (the bottom-face grid points over the surface, and for a vertical face the side-face points pushed
//! against it), and robot contacts discretised on the board (presses on a top-face grid, edge grasps
//! where the board overhangs) combined into contact profiles; a profile becomes a candidate when both
//! arms reach their contacts (inverse kinematics from random seeds) without collision.
//!
//! Per placement the profiles are nested (thesis §6.3, Definition 2): the board alone, each single
//! robot contact, and each pair of one left and one right contact, so that the containment graph has
//! the structure Algorithm 4 prunes with.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use super::candidate::{ArmContact, ArmState, Candidate};
use crate::experiments::{BoardEdge, EdgeGraspSettings, ExperimentError, grasp_frame_for};
use crate::robot::collision::{
    AllowedCollisions, CollisionChecker, Environment, HeldObject, SurfacePatch,
};
use crate::robot::{
    ARM_DOF, BASE_FRAME, BimanualIk, IkSettings, IkSolver, RobotError, RobotModel, SerialChain,
};
use crate::stability::{ContactPoint, ContactRegion, Side};
use crate::task::ObjectDescription;
use crate::task::ObjectShape;
use crate::task::patterns::Board;

/// Baxter's allowed self-collision pairs (compiled in, like the URDF).
const BAXTER_ALLOWED: &str =
    include_str!("../../../../config/robot/baxter_allowed_collisions.yaml");

/// Numerical slack of the geometric tests, m.
const EPS: f64 = 1e-9;

/// Which robot contact profiles are generated at each placement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContactKinds {
    /// Presses on the top-face grid (default true).
    pub presses: bool,
    /// Edge grasps where the board overhangs its support (default true).
    pub grasps: bool,
    /// Profiles with both arms touching (one contact each; default true).
    pub two_arms: bool,
}

impl Default for ContactKinds {
    fn default() -> Self {
        Self {
            presses: true,
            grasps: true,
            two_arms: true,
        }
    }
}

/// Settings of [`contact_candidates`]. Serde type with defaults; unknown keys are errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContactCandidateSettings {
    /// Number of candidates returned (default 1172, the thesis' largest set).
    pub count: usize,
    /// Spacing of the placement positions on each upward surface, m (default 0.08).
    pub placement_step: f64,
    /// The board's turns about the surface normal at each position, rad (default 0 and pi/2).
    pub yaws: Vec<f64>,
    /// Spacing of the environment contact points on the board's faces, m (default 0.05).
    pub region_step: f64,
    /// Press points along the board's x and y on its top face (default 4 x 3).
    pub press_grid: [usize; 2],
    /// Distance of the outermost press points from the board's edges, m (default 0.06).
    pub press_margin: f64,
    /// Gripper turns about its z tried in order for a press, rad (default 0 and pi/2).
    pub press_yaws: Vec<f64>,
    /// Grasp positions per edge, evenly spaced within the corner margins (default 3).
    pub grasps_per_edge: usize,
    /// Depth and corner margin of the edge grasps.
    pub grasp: EdgeGraspSettings,
    /// How far past its support the board must reach at a grasp, m (default 0.07): the gripper's
    /// fingers close under the board there.
    pub min_overhang: f64,
    /// Which contact profiles are generated.
    pub kinds: ContactKinds,
    /// Also place the board pushed against vertical surfaces (e.g. `l_vertical`; default true).
    pub against_vertical: bool,
    /// Most candidates taken from one placement (default 48), so that a set spans many placements.
    pub max_per_placement: usize,
    /// Smallest distance between the two gripper origins of a two-arm profile, m (default 0.15).
    pub min_gripper_separation: f64,
    /// Joint angles of a free arm in the collision checks (default all zero, as in
    /// `experiments::CollisionFilter`).
    pub free_joints: [f64; ARM_DOF],
    /// IK solutions tried per robot contact and arm until one is collision-free (default 6): each
    /// from a random seed, the solver's restarts included.
    pub ik_seeds: usize,
    /// Inverse kinematics settings (default: at most 6 restarts).
    pub ik: IkSettings,
}

impl Default for ContactCandidateSettings {
    fn default() -> Self {
        Self {
            count: 1172,
            placement_step: 0.08,
            yaws: vec![0.0, FRAC_PI_2],
            region_step: 0.05,
            press_grid: [4, 3],
            press_margin: 0.06,
            press_yaws: vec![0.0, FRAC_PI_2],
            grasps_per_edge: 3,
            grasp: EdgeGraspSettings::default(),
            min_overhang: 0.07,
            kinds: ContactKinds::default(),
            against_vertical: true,
            max_per_placement: 48,
            min_gripper_separation: 0.15,
            free_joints: [0.0; ARM_DOF],
            ik_seeds: 6,
            ik: IkSettings {
                max_attempts: 6,
                ..IkSettings::default()
            },
        }
    }
}

fn bad(field: &str, reason: impl Into<String>) -> ExperimentError {
    ExperimentError::BadSetting {
        field: field.to_owned(),
        reason: reason.into(),
    }
}

fn require_positive(field: &str, value: f64) -> Result<(), ExperimentError> {
    if value.is_finite() && value > 0.0 && value < 1e3 {
        Ok(())
    } else {
        Err(bad(field, format!("{value} is not in (0, 1000)")))
    }
}

impl ContactCandidateSettings {
    /// Checks steps, margins and caps (positive and finite), the angle lists (finite, non-empty),
    /// the press grid (at least 1 x 1) and the IK caps (at least 1).
    pub fn validate(&self) -> Result<(), ExperimentError> {
        require_positive("placement_step", self.placement_step)?;
        require_positive("region_step", self.region_step)?;
        require_positive("min_overhang", self.min_overhang)?;
        require_positive("min_gripper_separation", self.min_gripper_separation)?;
        if !(self.press_margin.is_finite() && self.press_margin >= 0.0) {
            return Err(bad("press_margin", "must be finite and >= 0"));
        }
        for (field, angles) in [("yaws", &self.yaws), ("press_yaws", &self.press_yaws)] {
            if angles.is_empty() || angles.iter().any(|a| !a.is_finite()) {
                return Err(bad(field, "must be a non-empty list of finite angles"));
            }
        }
        if self.press_grid.contains(&0) || self.grasps_per_edge == 0 {
            return Err(bad(
                "press_grid",
                "press_grid and grasps_per_edge must be >= 1",
            ));
        }
        if self.max_per_placement == 0
            || self.ik_seeds == 0
            || self.ik.max_attempts == 0
            || self.ik.max_iterations == 0
        {
            return Err(bad(
                "ik",
                "max_per_placement, ik_seeds and the IK caps must be >= 1",
            ));
        }
        if self.free_joints.iter().any(|q| !q.is_finite()) {
            return Err(bad("free_joints", "must be finite"));
        }
        Ok(())
    }
}

/// The board of a box-shaped object (thickness along z).
fn board_of(object: &ObjectDescription) -> Result<Board, ExperimentError> {
    let ObjectShape::Box { size } = object.shape else {
        return Err(bad("object.shape", "contact candidates need a box board"));
    };
    let board = Board {
        length: size.x,
        width: size.y,
        thickness: size.z,
        mass: object.mass,
        friction: object.friction,
    };
    board.check()?;
    Ok(board)
}

/// A placement of the board: its pose and environment contact regions.
#[derive(Debug, Clone)]
struct Placement {
    label: String,
    pose: Isometry3<f64>,
    /// The upward surface it rests on.
    support: SurfacePatch,
    regions: Vec<ContactRegion>,
}

/// `n` evenly spaced values `step` apart, centred on 0, within `[-half, half]`.
fn centred_grid(half: f64, step: f64) -> Vec<f64> {
    let n = ((2.0 * half + EPS) / step).floor() as usize + 1;
    (0..n)
        .map(|k| (k as f64 - (n - 1) as f64 / 2.0) * step)
        .collect()
}

/// `n` evenly spaced values from `-half` to `half` (just 0 when `n == 1`).
fn spread(half: f64, n: usize) -> Vec<f64> {
    if n == 1 {
        return vec![0.0];
    }
    (0..n)
        .map(|k| -half + 2.0 * half * k as f64 / (n - 1) as f64)
        .collect()
}

/// Whether `p` (in `base`) lies on `patch`'s rectangle (within `EPS` of its plane).
fn on_patch(patch: &SurfacePatch, p: &Point3<f64>) -> bool {
    let local = patch.pose.inverse_transform_point(p);
    local.z.abs() <= 1e-6
        && local.x.abs() <= patch.half_extents.x + EPS
        && local.y.abs() <= patch.half_extents.y + EPS
}

/// Whether `p` (in `base`) lies over (or under) `patch`'s rectangle.
fn over_patch(patch: &SurfacePatch, p: &Point3<f64>) -> bool {
    let local = patch.pose.inverse_transform_point(p);
    local.x.abs() <= patch.half_extents.x + EPS && local.y.abs() <= patch.half_extents.y + EPS
}

/// Whether the surface's outward normal is `base` +z.
fn is_upward(patch: &SurfacePatch) -> bool {
    (patch.pose.rotation * Vector3::z()).z > 1.0 - 1e-9
}

/// Whether the surface's outward normal is horizontal.
fn is_vertical(patch: &SurfacePatch) -> bool {
    (patch.pose.rotation * Vector3::z()).z.abs() < 1e-9
}

/// The points of `face_points` (object frame) that touch `patch` with the board at `pose`, as a
/// region; `None` unless they span an area (at least two distinct values along two axes).
fn region_on(
    patch: &SurfacePatch,
    pose: &Isometry3<f64>,
    face_points: &[Point3<f64>],
    normal: Vector3<f64>,
    friction: f64,
) -> Option<ContactRegion> {
    let points: Vec<ContactPoint> = face_points
        .iter()
        .filter(|p| on_patch(patch, &(pose * *p)))
        .map(|p| ContactPoint {
            position: *p,
            normal,
            friction,
        })
        .collect();
    spans_area(&points).then(|| ContactRegion {
        surface: patch.name.clone(),
        points,
    })
}

/// Whether the points are not all on one line.
fn spans_area(points: &[ContactPoint]) -> bool {
    let Some(first) = points.first() else {
        return false;
    };
    let far = points
        .iter()
        .map(|p| p.position - first.position)
        .max_by(|a, b| a.norm().total_cmp(&b.norm()));
    let Some(d) = far.filter(|d| d.norm() > EPS) else {
        return false;
    };
    points
        .iter()
        .any(|p| (p.position - first.position).cross(&d).norm() > 1e-6 * d.norm())
}

/// The bottom-face grid points of the board (object frame), `step` apart.
fn bottom_points(board: &Board, step: f64) -> Vec<Point3<f64>> {
    let z = -board.thickness / 2.0;
    let xs = centred_grid(board.length / 2.0, step);
    let ys = centred_grid(board.width / 2.0, step);
    xs.iter()
        .flat_map(|x| ys.iter().map(move |y| Point3::new(*x, *y, z)))
        .collect()
}

/// The side-face points of `edge` (object frame): `step` apart along it, at both faces' heights.
fn side_points(board: &Board, edge: BoardEdge, step: f64) -> Vec<Point3<f64>> {
    let centre = edge.outward_normal().component_mul(&Vector3::new(
        board.length / 2.0,
        board.width / 2.0,
        0.0,
    ));
    let along = centred_grid(edge.length(board) / 2.0, step);
    let half_t = board.thickness / 2.0;
    along
        .iter()
        .flat_map(|a| {
            [-half_t, half_t]
                .map(|z| Point3::from(centre + edge.direction() * *a + Vector3::z() * z))
        })
        .collect()
}

fn yaw_degrees(pose: &Isometry3<f64>) -> i64 {
    (pose.rotation.euler_angles().2.to_degrees().round() as i64).rem_euclid(360)
}

fn placement_label(surfaces: &str, pose: &Isometry3<f64>) -> String {
    let t = pose.translation.vector;
    format!(
        "{surfaces}-x{:+.3}-y{:+.3}-yaw{}",
        t.x,
        t.y,
        yaw_degrees(pose)
    )
}

/// The board lying flat on `support` at each grid position and yaw, with its bottom region.
fn flat_placements(
    support: &SurfacePatch,
    board: &Board,
    settings: &ContactCandidateSettings,
) -> Vec<Placement> {
    let bottom = bottom_points(board, settings.region_step);
    let mut placements = Vec::new();
    for u in centred_grid(support.half_extents.x, settings.placement_step) {
        for v in centred_grid(support.half_extents.y, settings.placement_step) {
            for yaw in &settings.yaws {
                let local = Isometry3::from_parts(
                    Translation3::new(u, v, board.thickness / 2.0),
                    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), *yaw),
                );
                let pose = support.pose * local;
                let region = region_on(support, &pose, &bottom, -Vector3::z(), board.friction);
                placements.extend(region.map(|r| Placement {
                    label: placement_label(&support.name, &pose),
                    pose,
                    support: support.clone(),
                    regions: vec![r],
                }));
            }
        }
    }
    placements
}

/// `flat` pushed along the vertical surface's normal until a board side face touches it, with a
/// second region on that face; `None` when no side faces it or the regions do not span an area.
fn pushed_against(
    flat: &Placement,
    vertical: &SurfacePatch,
    board: &Board,
    settings: &ContactCandidateSettings,
) -> Option<Placement> {
    let n_v = vertical.pose.rotation * Vector3::z();
    let edge = BoardEdge::ALL
        .into_iter()
        .find(|e| (flat.pose.rotation * e.outward_normal()).dot(&n_v) < -1.0 + 1e-9)?;
    let half = match edge {
        BoardEdge::PlusX | BoardEdge::MinusX => board.length / 2.0,
        BoardEdge::PlusY | BoardEdge::MinusY => board.width / 2.0,
    };
    let centre = flat.pose.translation.vector;
    let distance = (centre - vertical.pose.translation.vector).dot(&n_v);
    let mut pose = flat.pose;
    pose.translation.vector = centre + n_v * (half - distance);
    let bottom = bottom_points(board, settings.region_step);
    let friction = board.friction;
    let below = region_on(&flat.support, &pose, &bottom, -Vector3::z(), friction)?;
    let sides = side_points(board, edge, settings.region_step);
    let side = region_on(vertical, &pose, &sides, edge.outward_normal(), friction)?;
    Some(Placement {
        label: placement_label(&format!("{}+{}", flat.support.name, vertical.name), &pose),
        pose,
        support: flat.support.clone(),
        regions: vec![below, side],
    })
}

/// Every placement of the board in `environment`: flat on each upward surface, and (when enabled)
/// pushed against each vertical surface, duplicates removed.
fn placements(
    environment: &Environment,
    board: &Board,
    settings: &ContactCandidateSettings,
) -> Result<Vec<Placement>, ExperimentError> {
    let surfaces = environment.surfaces()?;
    let flat: Vec<Placement> = surfaces
        .iter()
        .filter(|s| is_upward(s))
        .flat_map(|s| flat_placements(s, board, settings))
        .collect();
    let mut all = flat.clone();
    let verticals = surfaces.iter().filter(|s| is_vertical(s));
    for vertical in verticals.filter(|_| settings.against_vertical) {
        for pushed in flat
            .iter()
            .filter_map(|f| pushed_against(f, vertical, board, settings))
        {
            if all.iter().all(|p| p.label != pushed.label) {
                all.push(pushed);
            }
        }
    }
    Ok(all)
}

/// A robot contact on the board (object frame) before an arm is assigned: its variants (gripper
/// turns for a press, flips for a grasp), tried in order.
#[derive(Debug, Clone)]
struct RobotContact {
    label: String,
    origin: Vector3<f64>,
    variants: Vec<ArmContact>,
}

/// The gripper frame of a press at `(x, y)` on the top face: +z down into the board, turned by
/// `yaw` about it.
fn press_pose(board: &Board, x: f64, y: f64, yaw: f64) -> Isometry3<f64> {
    let rotation = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), PI);
    Isometry3::from_parts(Translation3::new(x, y, board.thickness / 2.0), rotation)
}

fn presses(board: &Board, settings: &ContactCandidateSettings) -> Vec<RobotContact> {
    let [nx, ny] = settings.press_grid;
    let xs = spread((board.length / 2.0 - settings.press_margin).max(0.0), nx);
    let ys = spread((board.width / 2.0 - settings.press_margin).max(0.0), ny);
    let mut contacts = Vec::new();
    for (i, x) in xs.iter().enumerate() {
        for (j, y) in ys.iter().enumerate() {
            let variants = settings.press_yaws.iter();
            contacts.push(RobotContact {
                label: format!("press{i}{j}"),
                origin: Vector3::new(*x, *y, board.thickness / 2.0),
                variants: variants
                    .map(|yaw| ArmContact::Press(press_pose(board, *x, *y, *yaw)))
                    .collect(),
            });
        }
    }
    contacts
}

fn edge_name(edge: BoardEdge) -> &'static str {
    match edge {
        BoardEdge::PlusX => "px",
        BoardEdge::MinusX => "mx",
        BoardEdge::PlusY => "py",
        BoardEdge::MinusY => "my",
    }
}

/// Whether the board at `placement` overhangs its support at a grasp of `edge` at `along`: the
/// strip from the edge `min_overhang` inwards, over the gripper's width, is off the support.
fn overhangs(
    placement: &Placement,
    board: &Board,
    edge: BoardEdge,
    along: f64,
    settings: &ContactCandidateSettings,
) -> bool {
    let n = edge.outward_normal();
    let half = match edge {
        BoardEdge::PlusX | BoardEdge::MinusX => board.length / 2.0,
        BoardEdge::PlusY | BoardEdge::MinusY => board.width / 2.0,
    };
    let w = settings.grasp.corner_margin;
    let depths = [half, half - settings.min_overhang];
    let sides = [along - w, along + w];
    depths.iter().all(|d| {
        sides.iter().all(|a| {
            let p = Point3::from(n * *d + edge.direction() * *a);
            !over_patch(&placement.support, &(placement.pose * p))
        })
    })
}

fn grasps(
    placement: &Placement,
    board: &Board,
    settings: &ContactCandidateSettings,
) -> Result<Vec<RobotContact>, ExperimentError> {
    let mut contacts = Vec::new();
    for edge in BoardEdge::ALL {
        let half = (edge.length(board) / 2.0 - settings.grasp.corner_margin).max(0.0);
        for (k, along) in spread(half, settings.grasps_per_edge)
            .into_iter()
            .enumerate()
        {
            if !overhangs(placement, board, edge, along, settings) {
                continue;
            }
            let pose = |flip| grasp_frame_for(board, edge, along, settings.grasp.depth, flip);
            let variants = vec![
                ArmContact::Grasp(pose(false)?),
                ArmContact::Grasp(pose(true)?),
            ];
            contacts.push(RobotContact {
                label: format!("grasp{}{k}", edge_name(edge)),
                origin: pose(false)?.translation.vector,
                variants,
            });
        }
    }
    Ok(contacts)
}

/// Baxter's inverse kinematics, chains and collision checkers in one environment.
struct Robot {
    ik: BimanualIk<ARM_DOF>,
    dof: usize,
    /// `base` -> `<side>_gripper`, left then right.
    chains: [SerialChain; 2],
    /// Checkers holding the board touched by no gripper, the left, the right, both.
    checkers: [CollisionChecker; 4],
    free_joints: [f64; ARM_DOF],
}

impl Robot {
    fn new(
        environment: &Environment,
        object: &ObjectDescription,
        settings: &ContactCandidateSettings,
    ) -> Result<Self, ExperimentError> {
        let model = RobotModel::baxter()?;
        let allowed = AllowedCollisions::from_yaml_str(BAXTER_ALLOWED)?;
        let checker = CollisionChecker::new(&model, &allowed, environment)?;
        let held = |links: &[&str]| {
            let board = HeldObject::new("board", object.shape.clone(), links.iter().copied());
            checker.clone().with_object(&board)
        };
        let (l, r) = ("left_gripper_base", "right_gripper_base");
        let chain = |side: Side| model.chain(BASE_FRAME, side.gripper_frame());
        Ok(Self {
            ik: BimanualIk::baxter(&model, settings.ik)?,
            dof: model.dof(),
            chains: [chain(Side::Left)?, chain(Side::Right)?],
            checkers: [held(&[])?, held(&[l])?, held(&[r])?, held(&[l, r])?],
            free_joints: settings.free_joints,
        })
    }

    fn solver(&self, side: Side) -> &IkSolver<ARM_DOF> {
        match side {
            Side::Left => self.ik.left(),
            Side::Right => self.ik.right(),
        }
    }

    /// The first variant of `contact` the arm on `side` reaches from one of `ik_seeds` random seeds
    /// with `is_free(arm)` (the single-arm profile collision-free), with its joints.
    fn reach(
        &self,
        side: Side,
        object_pose: &Isometry3<f64>,
        contact: &RobotContact,
        ik_seeds: usize,
        is_free: impl Fn(ArmState) -> Result<bool, ExperimentError>,
        rng: &mut impl Rng,
    ) -> Result<Option<ArmState>, ExperimentError> {
        let solver = self.solver(side);
        for variant in &contact.variants {
            let (ArmContact::Press(pose) | ArmContact::Grasp(pose)) = variant else {
                continue;
            };
            for _ in 0..ik_seeds {
                let seed = solver.random_configuration(rng);
                let joints = match solver.solve(&(object_pose * pose), Some(&seed), rng) {
                    Ok(solution) => solution.q,
                    Err(RobotError::Unreachable { .. }) => break,
                    Err(error) => return Err(error.into()),
                };
                let arm = ArmState {
                    contact: *variant,
                    joints: Some(joints),
                };
                if is_free(arm)? {
                    return Ok(Some(arm));
                }
            }
        }
        Ok(None)
    }

    /// Whether `candidate` is free of collisions (free arms at `free_joints`; the touching grippers
    /// may touch the board, the board may touch the environment within the contact tolerance).
    fn is_collision_free(&self, candidate: &Candidate) -> Result<bool, ExperimentError> {
        let mut q = vec![0.0; self.dof];
        let mut touching = 0;
        for (k, side) in [Side::Left, Side::Right].into_iter().enumerate() {
            let arm = candidate.arm(side);
            let joints = arm.joints.unwrap_or(self.free_joints);
            self.chains[k].write_into_model_configuration(&joints, &mut q)?;
            touching |= usize::from(arm.contact.touches()) << k;
        }
        let checker = &self.checkers[touching];
        Ok(checker.is_collision_free(&q, Some(&candidate.object_pose))?)
    }
}

/// The robot contacts at `placement` enabled by `settings.kinds`.
fn robot_contacts(
    placement: &Placement,
    board: &Board,
    settings: &ContactCandidateSettings,
) -> Result<Vec<RobotContact>, ExperimentError> {
    let mut contacts = Vec::new();
    if settings.kinds.presses {
        contacts.extend(presses(board, settings));
    }
    if settings.kinds.grasps {
        contacts.extend(grasps(placement, board, settings)?);
    }
    Ok(contacts)
}

/// The contact profiles at one placement as `(left, right)` contact indices, nested: the board
/// alone, every single contact (left then right), then the two-arm pairs in random order.
fn profiles(
    reached: &[Vec<Option<ArmState>>; 2],
    contacts: &[RobotContact],
    settings: &ContactCandidateSettings,
    rng: &mut impl Rng,
) -> Vec<(Option<usize>, Option<usize>)> {
    let reachable = |k: usize| (0..contacts.len()).filter(move |c| reached[k][*c].is_some());
    let mut list = vec![(None, None)];
    list.extend(reachable(0).map(|c| (Some(c), None)));
    list.extend(reachable(1).map(|c| (None, Some(c))));
    if settings.kinds.two_arms {
        let mut pairs: Vec<_> = reachable(0)
            .flat_map(|l| reachable(1).map(move |r| (l, r)))
            .filter(|(l, r)| {
                (contacts[*l].origin - contacts[*r].origin).norm()
                    >= settings.min_gripper_separation
            })
            .map(|(l, r)| (Some(l), Some(r)))
            .collect();
        shuffle(&mut pairs, rng);
        list.extend(pairs);
    }
    list
}

/// Fisher-Yates shuffle with `rng`.
fn shuffle<T>(items: &mut [T], rng: &mut impl Rng) {
    for i in (1..items.len()).rev() {
        items.swap(i, rng.random_range(0..=i));
    }
}

fn candidate_id(
    placement: &Placement,
    contacts: &[RobotContact],
    profile: (Option<usize>, Option<usize>),
) -> String {
    let name = |c: Option<usize>| c.map_or("free", |c| contacts[c].label.as_str());
    format!(
        "{}-L{}-R{}",
        placement.label,
        name(profile.0),
        name(profile.1)
    )
}

/// The candidates of one placement, at most `cap`, in the nested order of [`profiles`]; empty when
/// the board itself collides there (with the environment or a free arm) or no arm reaches it.
fn placement_candidates(
    robot: &Robot,
    board: &Board,
    placement: &Placement,
    settings: &ContactCandidateSettings,
    cap: usize,
    rng: &mut impl Rng,
) -> Result<Vec<Candidate>, ExperimentError> {
    let make = |left: ArmState, right: ArmState, id: String| Candidate {
        id,
        object_pose: placement.pose,
        left,
        right,
        environment: placement.regions.clone(),
    };
    let alone = make(ArmState::FREE, ArmState::FREE, String::new());
    if !robot.is_collision_free(&alone)? {
        return Ok(Vec::new());
    }
    let contacts = robot_contacts(placement, board, settings)?;
    let mut reached: [Vec<Option<ArmState>>; 2] = [Vec::new(), Vec::new()];
    for (k, side) in [Side::Left, Side::Right].into_iter().enumerate() {
        let alone = |arm: ArmState| match side {
            Side::Left => robot.is_collision_free(&make(arm, ArmState::FREE, String::new())),
            Side::Right => robot.is_collision_free(&make(ArmState::FREE, arm, String::new())),
        };
        for contact in &contacts {
            let seeds = settings.ik_seeds;
            reached[k].push(robot.reach(side, &placement.pose, contact, seeds, alone, rng)?);
        }
    }
    if reached.iter().flatten().all(Option::is_none) {
        return Ok(Vec::new());
    }
    let state =
        |k: usize, c: Option<usize>| c.and_then(|c| reached[k][c]).unwrap_or(ArmState::FREE);
    let mut found = Vec::new();
    for profile in profiles(&reached, &contacts, settings, rng) {
        if found.len() >= cap {
            break;
        }
        let id = candidate_id(placement, &contacts, profile);
        let candidate = make(state(0, profile.0), state(1, profile.1), id);
        if robot.is_collision_free(&candidate)? {
            found.push(candidate);
        }
    }
    Ok(found)
}

/// The chapter-6 candidate set `Qs` of thesis §6.4 for a box board `object` in `environment`:
/// placements (see the module documentation) visited in random order, each contributing at most
/// `max_per_placement` kinematically valid, collision-free candidates in nested order (the board
/// alone, single contacts, two-arm pairs), until `count` candidates are found. Reproducible from the
/// RNG's state (placement order, IK seeds, pair order).
///
/// Errors: [`ExperimentError::BadSetting`] for bad settings, a non-box object, or fewer than `count`
/// candidates in the whole pool (field `count`); robot, collision and task errors passed on.
///
/// # Complexity
/// Per placement visited: one IK solve per robot contact, arm and variant tried, and one collision
/// query per profile; about `count / max_per_placement` placements are visited.
pub fn contact_candidates(
    environment: &Environment,
    object: &ObjectDescription,
    settings: &ContactCandidateSettings,
    rng: &mut impl Rng,
) -> Result<Vec<Candidate>, ExperimentError> {
    settings.validate()?;
    let board = board_of(object)?;
    let robot = Robot::new(environment, object, settings)?;
    let mut all = placements(environment, &board, settings)?;
    shuffle(&mut all, rng);
    let mut found = Vec::with_capacity(settings.count);
    for placement in &all {
        let cap = settings.max_per_placement.min(settings.count - found.len());
        if cap == 0 {
            break;
        }
        found.extend(placement_candidates(
            &robot, &board, placement, settings, cap, rng,
        )?);
    }
    if found.len() < settings.count {
        let reason = format!(
            "only {} candidates in {} placements of {}",
            found.len(),
            all.len(),
            environment.name
        );
        return Err(bad("count", reason));
    }
    Ok(found)
}

#[cfg(test)]
mod tests {
    use std::collections::HashSet;
    use std::time::Instant;

    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;

    const FLAT: &str = include_str!("../../../../config/environments/flat_table.yaml");
    const L_SHAPE: &str = include_str!("../../../../config/environments/l_shape.yaml");
    const T_SHAPE: &str = include_str!("../../../../config/environments/t_shape.yaml");

    fn generate(text: &str, count: usize, seed: u64) -> Vec<Candidate> {
        let environment = Environment::from_yaml_str(text).unwrap();
        let settings = ContactCandidateSettings {
            count,
            ..ContactCandidateSettings::default()
        };
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        contact_candidates(
            &environment,
            &Board::default().object(),
            &settings,
            &mut rng,
        )
        .unwrap()
    }

    #[test]
    fn same_seed_gives_the_same_set() {
        assert_eq!(generate(FLAT, 144, 5), generate(FLAT, 144, 5));
        assert_ne!(generate(FLAT, 144, 5), generate(FLAT, 144, 6));
    }

    #[test]
    fn flat_table_gives_the_thesis_set_sizes_with_unique_ids() {
        for count in [144, 560, 1172] {
            let start = Instant::now();
            let set = generate(FLAT, count, 1);
            eprintln!("flat_table {count}: {:?}", start.elapsed());
            assert_eq!(set.len(), count);
            let ids: HashSet<&str> = set.iter().map(|c| c.id.as_str()).collect();
            assert_eq!(ids.len(), count);
        }
    }

    #[test]
    fn l_and_t_shapes_give_the_largest_set() {
        for text in [L_SHAPE, T_SHAPE] {
            assert_eq!(generate(text, 1172, 2).len(), 1172);
        }
    }

    #[test]
    fn l_shape_has_placements_pushed_against_the_upright() {
        let set = generate(L_SHAPE, 1172, 3);
        let mut pushed = set.iter().filter(|c| c.environment.len() == 2);
        assert!(pushed.clone().count() > 0);
        assert!(pushed.all(|c| c.environment[1].surface == "l_vertical"));
    }

    #[test]
    fn every_arm_reaches_its_contact() {
        let robot_model = RobotModel::baxter().unwrap();
        let chains = [Side::Left, Side::Right].map(|s| {
            robot_model
                .chain(BASE_FRAME, s.gripper_frame())
                .unwrap()
                .fixed::<ARM_DOF>()
                .unwrap()
        });
        for candidate in generate(FLAT, 560, 4) {
            for (k, side) in [Side::Left, Side::Right].into_iter().enumerate() {
                let arm = candidate.arm(side);
                let (ArmContact::Press(pose) | ArmContact::Grasp(pose)) = arm.contact else {
                    assert!(arm.joints.is_none());
                    continue;
                };
                let reached = chains[k].pose(&arm.joints.unwrap()).unwrap();
                let target = candidate.object_pose * pose;
                let error = (reached.translation.vector - target.translation.vector).norm();
                assert!(error < 1e-4, "{}: {error}", candidate.id);
                assert!(reached.rotation.angle_to(&target.rotation) < 1e-3);
            }
        }
    }

    #[test]
    fn every_candidate_is_collision_free_on_a_re_check() {
        let environment = Environment::from_yaml_str(T_SHAPE).unwrap();
        let settings = ContactCandidateSettings {
            count: 560,
            ..ContactCandidateSettings::default()
        };
        let object = Board::default().object();
        let robot = Robot::new(&environment, &object, &settings).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        for candidate in contact_candidates(&environment, &object, &settings, &mut rng).unwrap() {
            assert!(
                robot.is_collision_free(&candidate).unwrap(),
                "{}",
                candidate.id
            );
        }
    }

    #[test]
    fn placements_nest_their_contact_profiles() {
        let set = generate(FLAT, 560, 7);
        let alone = set
            .iter()
            .filter(|c| c.touching_arms().count() == 0)
            .count();
        let two = set
            .iter()
            .filter(|c| c.touching_arms().count() == 2)
            .count();
        assert!(alone >= 560 / 48, "{alone} placements");
        assert!(two > set.len() / 3, "{two} two-arm candidates");
    }

    #[test]
    fn too_large_a_count_is_an_error_naming_it() {
        let environment = Environment::from_yaml_str(FLAT).unwrap();
        let settings = ContactCandidateSettings {
            count: 1_000_000,
            ..ContactCandidateSettings::default()
        };
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let error = contact_candidates(
            &environment,
            &Board::default().object(),
            &settings,
            &mut rng,
        )
        .unwrap_err();
        assert!(matches!(error, ExperimentError::BadSetting { field, .. } if field == "count"));
    }

    #[test]
    fn bad_settings_are_rejected() {
        let settings = ContactCandidateSettings {
            region_step: 0.0,
            ..ContactCandidateSettings::default()
        };
        assert!(settings.validate().is_err());
        let yaml = "count: 10\nplacement_stpe: 0.1\n";
        assert!(serde_norway::from_str::<ContactCandidateSettings>(yaml).is_err());
    }
}
