//! System tests of what RViz sees: after a plan, operation_graph_planner's `/fhrc/markers` (the
//! force pyramids, the environment) and `/tf_static` (the step frames, latched for a late
//! viewer); baxter_bridge's `/robot_description` (the URDF file, latched) and, while it executes a
//! plan on sim_baxter, `/tf` (`base -> fhrc_object -> fhrc_grasp_<side>`).
use std::time::Duration;

use fhrc_core::task::{OperationLibrary, TaskPattern, model_task};
use fhrc_msgs::action::ExecutePlanGoal;
use fhrc_msgs::builtin_interfaces::Duration as RosDuration;
use fhrc_msgs::geometry_msgs::Pose;
use fhrc_msgs::msg::{Configuration, ManipulationPlan, PlanStep, Transition};
use fhrc_msgs::srv::{PlanTaskRequest as Request, PlanTaskResponse as Response};
use fhrc_msgs::std_msgs::{Header, StringMsg};
use fhrc_msgs::tf2_msgs::TFMessage;
use fhrc_msgs::trajectory_msgs::{JointTrajectory, JointTrajectoryPoint};
use fhrc_msgs::visualization_msgs::{Marker, MarkerArray};
use fhrc_ros::convert::{pose_from_msg, task_to_msg};
use fhrc_ros::service::{CallOptions, call, create_client};
use fhrc_ros::topics::{subscribe_with, wait_for_publisher};
use fhrc_ros::{execute_client, names, qos};
use fhrc_system_tests::ros::{TestNode, next_matching};
use fhrc_system_tests::{NodeProcess, fresh_domain, require_isolation, workspace_root};
use nalgebra::{Point3, Vector3};

/// One cell at a time: the planning keeps both cores busy, and the bridge's tracking checks need
/// a responsive machine.
static ONE_AT_A_TIME: tokio::sync::Mutex<()> = tokio::sync::Mutex::const_new(());

/// The force scale of the pyramids, m per N (documented in operation_graph_planner's markers).
const FORCE_SCALE: f64 = 0.002;

fn start(nodes: &[(&str, &[&str])], domain: u16) -> Vec<NodeProcess> {
    let nodes: Vec<NodeProcess> = nodes
        .iter()
        .map(|(name, args)| NodeProcess::spawn(name, args, domain, &[]))
        .collect();
    nodes.iter().for_each(NodeProcess::wait_ready);
    nodes
}

fn stop(nodes: Vec<NodeProcess>) {
    for node in nodes {
        assert!(
            node.stop(Duration::from_secs(10)).success(),
            "a node did not stop cleanly"
        );
    }
}

fn in_ns<'a>(markers: &'a MarkerArray, ns: &str) -> Vec<&'a Marker> {
    markers.markers.iter().filter(|m| m.ns == ns).collect()
}

fn point(p: &fhrc_msgs::geometry_msgs::Point) -> Point3<f64> {
    Point3::new(p.x, p.y, p.z)
}

/// Each operation's pyramid: apex at its tool tip in `base`, its base `fz * FORCE_SCALE` back along
/// the tool axis, `nF` side faces and `nF - 2` base triangles.
fn assert_pyramids(
    markers: &MarkerArray,
    plan: &ManipulationPlan,
    task: &fhrc_core::task::ModelledTask,
) {
    let pyramids = in_ns(markers, "fhrc_plan/force_pyramids");
    assert_eq!(pyramids.len(), task.operations.len());
    let mut pyramids = pyramids.into_iter();
    for step in &plan.steps {
        let configuration = &plan.configurations[step.configuration_index as usize];
        let object = pose_from_msg(&configuration.object_pose, "object_pose").unwrap();
        for &o in &step.operation_indices {
            let operation = &task.operations[o as usize];
            let marker = pyramids.next().unwrap();
            let n = operation.model.n_primitives;
            assert_eq!(marker.r#type, Marker::TRIANGLE_LIST);
            assert_eq!(marker.header.frame_id, "base");
            assert_eq!(marker.points.len(), 3 * (2 * n - 2));
            let tool = object * operation.operation.pose;
            let apex = point(&marker.points[0]);
            assert!(
                (apex - Point3::from(tool.translation.vector)).norm() < 1e-9,
                "operation {o}: the apex is not at the tool tip"
            );
            let axis = tool.rotation * Vector3::z();
            let depth = (apex - point(&marker.points[1])).dot(&axis);
            assert!(
                (depth - operation.model.fz * FORCE_SCALE).abs() < 1e-9,
                "operation {o}: depth {depth} for fz {}",
                operation.model.fz
            );
        }
    }
}

/// `/tf_static` has `base -> fhrc_step<k>_object` at each step's object pose and a grasp frame for
/// each gripper that touches the object.
fn assert_step_frames(frames: &TFMessage, plan: &ManipulationPlan) {
    for (k, step) in plan.steps.iter().enumerate() {
        let configuration = &plan.configurations[step.configuration_index as usize];
        let object = format!("fhrc_step{k}_object");
        let found = frames
            .transforms
            .iter()
            .find(|t| t.child_frame_id == object)
            .unwrap_or_else(|| panic!("no frame {object}"));
        assert_eq!(found.header.frame_id, "base");
        assert_eq!(
            found.transform.translation.x,
            configuration.object_pose.position.x
        );
        assert_eq!(
            found.transform.rotation,
            configuration.object_pose.orientation
        );
        for (side, mode) in [
            ("left", configuration.left_mode),
            ("right", configuration.right_mode),
        ] {
            let grasp = format!("fhrc_step{k}_grasp_{side}");
            let present = frames
                .transforms
                .iter()
                .any(|t| t.child_frame_id == grasp && t.header.frame_id == object);
            assert_eq!(present, mode != Configuration::ARM_FREE, "{grasp}");
        }
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn a_chapter_6_plan_is_drawn_with_force_pyramids_and_its_step_frames_are_latched() {
    require_isolation();
    let _turn = ONE_AT_A_TIME.lock().await;
    let domain = fresh_domain();
    let nodes = start(
        &[
            ("task_intake", &[]),
            ("stability_service", &[]),
            ("operation_graph_planner", &[]),
        ],
        domain,
    );
    let core_task = {
        let mut task = TaskPattern::from_name("circular_cut")
            .unwrap()
            .generate(0)
            .unwrap();
        task.id = "rviz-cut".into();
        task
    };
    let modelled = model_task(&core_task, &OperationLibrary::thesis()).unwrap();
    let mut test = TestNode::start(domain, "rviz_test");
    let markers = test.subscription::<MarkerArray>(names::MARKERS);
    tokio::time::timeout(
        Duration::from_secs(15),
        wait_for_publisher(test.node(), &markers),
    )
    .await
    .expect("the planner's /fhrc/markers did not match");
    tokio::time::sleep(Duration::from_millis(300)).await;
    let mapping = ros2_client::ServiceMapping::Enhanced;
    let client = create_client::<Request, Response>(test.node_mut(), mapping, names::PLAN).unwrap();
    let request = Request {
        use_inline_task: true,
        task: task_to_msg(&core_task, Default::default()),
        contact_mode: Request::CONTACTS_ENVIRONMENT,
        environment: "flat_table".into(),
        sample_count: 144,
        seed: 2,
        ..Default::default()
    };
    let options = CallOptions {
        discovery_timeout: Duration::from_secs(15),
        attempt_timeout: Duration::from_secs(120),
        attempts: 1,
        ..CallOptions::default()
    };
    let reply = call(test.node(), &client, request, options)
        .await
        .expect("no reply from /fhrc/plan");
    assert_eq!(reply.error_code, Response::ERROR_NONE, "{}", reply.message);
    let drawn = next_matching(&markers, Duration::from_secs(10), |m: &MarkerArray| {
        Some(m.clone())
    })
    .await;
    assert_eq!(drawn.markers[0].action, Marker::DELETEALL);
    assert_pyramids(&drawn, &reply.plan, &modelled);
    assert_eq!(
        in_ns(&drawn, "fhrc_plan/environment").len(),
        1,
        "the flat table"
    );
    assert_eq!(
        in_ns(&drawn, "fhrc_plan/environment_contacts").len(),
        reply.plan.steps.len()
    );
    assert_eq!(
        in_ns(&drawn, "fhrc_plan/object").len(),
        reply.plan.steps.len()
    );
    // A viewer that starts after the plan still gets its frames (transient-local).
    let frames =
        subscribe_with::<TFMessage>(test.node_mut(), names::TF_STATIC, qos::latest_latched())
            .unwrap();
    let frames = next_matching(&frames, Duration::from_secs(15), |f: &TFMessage| {
        Some(f.clone())
    })
    .await;
    assert_step_frames(&frames, &reply.plan);
    drop((markers, client));
    test.close().await;
    stop(nodes);
}

#[tokio::test(flavor = "multi_thread")]
async fn baxter_bridge_latches_the_urdf_on_robot_description() {
    require_isolation();
    let _turn = ONE_AT_A_TIME.lock().await;
    let domain = fresh_domain();
    let nodes = start(&[("baxter_bridge", &[])], domain);
    let urdf = std::fs::read_to_string(workspace_root().join("urdf/baxter.urdf")).unwrap();
    tokio::time::sleep(Duration::from_millis(500)).await;
    let mut test = TestNode::start(domain, "rviz_description_test");
    let description = subscribe_with::<StringMsg>(
        test.node_mut(),
        names::ROBOT_DESCRIPTION,
        qos::latest_latched(),
    )
    .unwrap();
    let received = next_matching(&description, Duration::from_secs(15), |s: &StringMsg| {
        Some(s.data.clone())
    })
    .await;
    assert_eq!(received.len(), urdf.len());
    assert!(
        received == urdf,
        "/robot_description differs from urdf/baxter.urdf"
    );
    drop(description);
    test.close().await;
    stop(nodes);
}

const JOINTS: [&str; 14] = [
    "left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2", "right_s0",
    "right_s1", "right_e0", "right_e1", "right_w0", "right_w1", "right_w2",
];
/// sim_baxter's initial pose (config/sim_baxter.yaml), both arms.
const NEUTRAL: [f64; 14] = [
    0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0, 0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0,
];

/// A one-step plan: from the neutral pose to `to` in `duration` s, the object at x = 0.7 m held
/// by the right gripper.
fn one_step_plan(to: [f64; 14], duration: f64) -> ManipulationPlan {
    let n = (duration / 0.1).ceil() as usize;
    let trajectory = JointTrajectory {
        joint_names: JOINTS.iter().map(|s| s.to_string()).collect(),
        points: (0..=n)
            .map(|i| {
                let s = i as f64 / n as f64;
                JointTrajectoryPoint {
                    positions: NEUTRAL
                        .iter()
                        .zip(&to)
                        .map(|(a, b)| a + s * s * (3.0 - 2.0 * s) * (b - a))
                        .collect(),
                    time_from_start: RosDuration::from_secs_f64(s * duration),
                    ..JointTrajectoryPoint::default()
                }
            })
            .collect(),
        ..JointTrajectory::default()
    };
    let mut object_pose = Pose::default();
    object_pose.position.x = 0.7;
    let mut grasp = Pose::default();
    grasp.position.y = -0.15;
    ManipulationPlan {
        header: Header::now("base"),
        task_id: "rviz_test".into(),
        configurations: vec![Configuration {
            joint_names: JOINTS.iter().map(|s| s.to_string()).collect(),
            joint_positions: to.to_vec(),
            object_pose,
            right_mode: Configuration::ARM_GRASP,
            right_grasp: grasp,
            ..Configuration::default()
        }],
        steps: vec![PlanStep {
            configuration_index: 0,
            operation_indices: vec![0],
            instruction: "Cut".into(),
            ..PlanStep::default()
        }],
        transitions: vec![Transition {
            from_start: true,
            trajectory,
            ..Transition::default()
        }],
        ..ManipulationPlan::default()
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn baxter_bridge_sends_the_executed_steps_object_and_grasp_frames_on_tf() {
    require_isolation();
    let _turn = ONE_AT_A_TIME.lock().await;
    let domain = fresh_domain();
    let nodes = start(
        &[
            ("sim_baxter", &[]),
            ("baxter_bridge", &["--set", "enable_robot=true"]),
        ],
        domain,
    );
    let mut test = TestNode::start(domain, "rviz_tf_test");
    let mapping = ros2_client::ServiceMapping::Enhanced;
    let client = execute_client::create(test.node_mut(), mapping).unwrap();
    let tf = subscribe_with::<TFMessage>(test.node_mut(), names::TF, qos::tf()).unwrap();
    let mut target = NEUTRAL;
    target[0] += 0.2;
    let goal = ExecutePlanGoal {
        plan: one_step_plan(target, 3.0),
        skip_operator_prompts: true,
        speed_scale: 1.0,
    };
    let execution = execute_client::execute(
        test.node(),
        &client,
        goal,
        Duration::from_secs(15),
        Duration::from_secs(60),
        |_| {},
    );
    let frames = next_matching(&tf, Duration::from_secs(30), |m: &TFMessage| {
        (m.transforms.len() == 2).then(|| m.clone())
    });
    let (result, frames) = tokio::join!(execution, frames);
    let result = result.expect("an execution result");
    assert_eq!(result.error_code, 0, "{}", result.message);
    let object = &frames.transforms[0];
    assert_eq!(
        (
            object.header.frame_id.as_str(),
            object.child_frame_id.as_str()
        ),
        ("base", "fhrc_object")
    );
    assert_eq!(object.transform.translation.x, 0.7);
    let grasp = &frames.transforms[1];
    assert_eq!(
        (
            grasp.header.frame_id.as_str(),
            grasp.child_frame_id.as_str()
        ),
        ("fhrc_object", "fhrc_grasp_right")
    );
    assert_eq!(grasp.transform.translation.y, -0.15);
    assert!(object.header.stamp.sec > 0, "tf frames are stamped now");
    drop((tf, client));
    test.close().await;
    stop(nodes);
}
