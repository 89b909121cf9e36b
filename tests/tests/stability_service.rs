//! System tests of stability_service: `/fhrc/check_stability` called from another process.
use std::time::Duration;

use fhrc_core::robot::{Arm, RobotModel};
use fhrc_core::task::{
    ForcefulOperation, ForcefulTask, ObjectDescription, ObjectShape, OperationLibrary,
    OperationModel, OperationType, model_task,
};
use fhrc_msgs::geometry_msgs::Vector3 as Vector3Msg;
use fhrc_msgs::msg::{Configuration, ContactRegion, ModelledOperation};
use fhrc_msgs::srv::{CheckStabilityRequest as Request, CheckStabilityResponse as Response};
use fhrc_ros::convert::{modelled_operation_to_msg, object_to_msg, point_to_msg, pose_to_msg};
use fhrc_ros::names;
use fhrc_ros::service::CallOptions;
use fhrc_system_tests::require_isolation;
use fhrc_system_tests::service_process::ServiceProcess;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

const NEUTRAL: [f64; 7] = [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0];
const LEFT_JOINTS: [&str; 7] = [
    "left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2",
];

fn board() -> ObjectDescription {
    ObjectDescription {
        name: "board".into(),
        shape: ObjectShape::Box {
            size: Vector3::new(0.6, 0.4, 0.02),
        },
        mass: 0.5,
        centre_of_mass: Point3::origin(),
        friction: 0.5,
    }
}

/// A drilling operation at (x, y) on top of the board with model `fz` (tool +z into the board).
fn drilling(x: f64, y: f64, fz: f64) -> ModelledOperation {
    let pose = Isometry3::from_parts(
        Translation3::new(x, y, 0.01),
        UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0),
    );
    let mut op = ForcefulOperation::new(OperationType::Drilling, "hole", pose);
    op.model = Some(OperationModel::new(fz, 2.0, 2.0));
    let task = ForcefulTask {
        id: "t".into(),
        description: String::new(),
        object: board(),
        operations: vec![op],
    };
    modelled_operation_to_msg(
        &model_task(&task, &OperationLibrary::thesis())
            .unwrap()
            .operations[0],
    )
}

/// The left arm at its neutral pose grasping the block's -x edge: the board's pose follows from
/// the gripper's (gripper y across the thickness, +z into the board).
fn left_grasp_configuration() -> Configuration {
    let model = RobotModel::baxter().unwrap();
    let gripper = Arm::Left.chain(&model).unwrap().pose(&NEUTRAL).unwrap();
    let grasp_in_object = Isometry3::from_parts(
        Translation3::new(-0.03, 0.0, 0.0),
        UnitQuaternion::from_basis_unchecked(&[Vector3::y(), Vector3::z(), Vector3::x()]),
    );
    Configuration {
        id: "left-edge".into(),
        object_pose: pose_to_msg(&(gripper * grasp_in_object.inverse())),
        joint_names: LEFT_JOINTS.map(String::from).to_vec(),
        joint_positions: NEUTRAL.to_vec(),
        left_mode: Configuration::ARM_GRASP,
        left_grasp: pose_to_msg(&grasp_in_object),
        ..Default::default()
    }
}

/// The board flat on a table (its bottom corners), optionally pressed from above at (x, y).
fn on_table(press: Option<(f64, f64)>) -> Configuration {
    let corners = [(-0.3, -0.2), (0.3, -0.2), (0.3, 0.2), (-0.3, 0.2)];
    let mut config = Configuration {
        id: "table".into(),
        object_pose: pose_to_msg(&Isometry3::translation(0.8, 0.0, -0.19)),
        environment_contacts: vec![ContactRegion {
            surface: "table_top".into(),
            points: corners
                .iter()
                .map(|&(x, y)| point_to_msg(&Point3::new(x, y, -0.01)))
                .collect(),
            normal: Vector3Msg {
                x: 0.0,
                y: 0.0,
                z: -1.0,
            },
            friction: 0.5,
        }],
        ..Default::default()
    };
    if let Some((x, y)) = press {
        config.left_mode = Configuration::ARM_PRESS;
        let down = UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0);
        config.left_grasp =
            pose_to_msg(&Isometry3::from_parts(Translation3::new(x, y, 0.01), down));
    }
    config
}

fn request(configurations: Vec<Configuration>, operations: Vec<ModelledOperation>) -> Request {
    Request {
        object: object_to_msg(&board()),
        configurations,
        operations,
        ..Default::default()
    }
}

type Service = ServiceProcess<Request, Response>;

/// 224 contact configurations of the stool task against its 28 operations.
fn stool_batch() -> Request {
    use fhrc_core::task::TaskPattern;
    use fhrc_system_tests::contact_sets::contact_configurations;
    let task = TaskPattern::from_name("stool_fabrication")
        .unwrap()
        .generate(0)
        .unwrap();
    let modelled = model_task(&task, &OperationLibrary::thesis()).unwrap();
    Request {
        object: object_to_msg(&task.object),
        operations: modelled
            .operations
            .iter()
            .map(modelled_operation_to_msg)
            .collect(),
        configurations: contact_configurations(224),
        ..Default::default()
    }
}

fn start_service(args: &[&str]) -> Service {
    ServiceProcess::start(
        "stability_service",
        names::CHECK_STABILITY,
        args,
        Duration::from_secs(60),
    )
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn grasp_holds_a_gentle_drilling_but_not_a_violent_one() {
    require_isolation();
    let service = start_service(&[]);
    let reply = service
        .call(request(
            vec![left_grasp_configuration()],
            vec![drilling(0.0, 0.0, 2.0), drilling(0.25, 0.15, 400.0)],
        ))
        .await;
    assert_eq!(reply.error_code, Response::ERROR_NONE, "{}", reply.message);
    assert_eq!((reply.num_configurations, reply.num_operations), (1, 2));
    assert!(
        reply.stable[0],
        "2 N at the centre is held by one gripper: {reply:?}"
    );
    assert!(
        !reply.stable[1] && reply.failing_primitive[1] >= 0,
        "400 N at a corner is not: {reply:?}"
    );
    assert!(reply.margin[0] > 0.0);
    service.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn containment_on_and_off_give_the_same_matrix() {
    require_isolation();
    let service = start_service(&[]);
    let configurations: Vec<Configuration> = [
        None,
        Some((0.0, 0.0)),
        Some((0.25, 0.15)),
        Some((-0.2, 0.1)),
    ]
    .into_iter()
    .map(on_table)
    .collect();
    let operations: Vec<ModelledOperation> = (0..6)
        .map(|k| drilling(-0.25 + 0.1 * f64::from(k), 0.12, 19.0))
        .collect();
    let naive = service
        .call(request(configurations.clone(), operations.clone()))
        .await;
    let pruned = service
        .call(Request {
            use_containment: true,
            ..request(configurations, operations)
        })
        .await;
    assert_eq!(naive.error_code, Response::ERROR_NONE, "{}", naive.message);
    assert_eq!(naive.stable, pruned.stable);
    assert!(
        naive.stable.iter().any(|s| *s),
        "a board on a table holds a downward drilling"
    );
    assert!(pruned.problems_solved <= naive.problems_solved);
    service.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_requests_get_error_codes_and_the_service_keeps_serving() {
    require_isolation();
    let service = start_service(&["--set", "max_entries=10"]);
    let mut nan_pose = left_grasp_configuration();
    nan_pose.object_pose.position.x = f64::NAN;
    let reply = service
        .call(request(vec![nan_pose], vec![drilling(0.0, 0.0, 2.0)]))
        .await;
    assert_eq!(
        reply.error_code,
        Response::ERROR_BAD_REQUEST,
        "{}",
        reply.message
    );
    assert!(
        reply
            .message
            .contains("configurations[0].object_pose.position.x"),
        "{}",
        reply.message
    );

    let mut unknown_joint = left_grasp_configuration();
    unknown_joint.joint_names[3] = "left_elbow".into();
    let reply = service
        .call(request(vec![unknown_joint], vec![drilling(0.0, 0.0, 2.0)]))
        .await;
    assert_eq!(
        reply.error_code,
        Response::ERROR_UNKNOWN_FRAME,
        "{}",
        reply.message
    );

    let reply = service
        .call(request(
            vec![left_grasp_configuration(); 4],
            vec![drilling(0.0, 0.0, 2.0); 3],
        ))
        .await;
    assert_eq!(
        reply.error_code,
        Response::ERROR_TOO_LARGE,
        "{}",
        reply.message
    );

    let reply = service
        .call(request(
            vec![left_grasp_configuration()],
            vec![drilling(0.0, 0.0, 2.0)],
        ))
        .await;
    assert_eq!(reply.error_code, Response::ERROR_NONE, "{}", reply.message);
    service.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn batch_beyond_one_reply_goes_in_chunks_with_identical_containment_verdicts() {
    use fhrc_ros::stability_client::{DEFAULT_MAX_ENTRIES, check_stability_batched};
    require_isolation();
    let service = start_service(&[]);
    let batch = stool_batch();
    let whole = service.call(batch.clone()).await;
    assert_eq!(
        whole.error_code,
        Response::ERROR_TOO_LARGE,
        "224 x 28 entries exceed one reply: {}",
        whole.message
    );
    let options = CallOptions {
        attempt_timeout: Duration::from_secs(120),
        attempts: 1,
        ..CallOptions::default()
    };
    let mut replies = Vec::new();
    for use_containment in [false, true] {
        let request = Request {
            use_containment,
            ..batch.clone()
        };
        let (node, client) = service.client();
        let reply = check_stability_batched(node, client, &request, DEFAULT_MAX_ENTRIES, options)
            .await
            .unwrap();
        assert_eq!(reply.error_code, Response::ERROR_NONE, "{}", reply.message);
        assert_eq!(reply.stable.len(), 224 * 28);
        replies.push(reply);
    }
    assert_eq!(
        replies[0].stable, replies[1].stable,
        "containment must not change a verdict"
    );
    assert!(replies[1].activated > 0 && replies[1].problems_solved < replies[0].problems_solved);
    service.stop().await;
}

/// Regression test of the vendored rustdds fix (vendor/README.md): a reply of about 82 KB, which
/// DDS must fragment, reaches the client (rustdds 0.15.1 from crates.io lost every such reply).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_reply_larger_than_one_datagram_arrives() {
    require_isolation();
    let service = start_service(&["--set", "max_entries=8000"]);
    let batch = Request {
        use_containment: true,
        ..stool_batch()
    };
    let reply = service.call(batch).await;
    assert_eq!(reply.error_code, Response::ERROR_NONE, "{}", reply.message);
    assert_eq!(reply.stable.len(), 224 * 28);
    let bytes = fhrc_ros::service::cdr_size(&reply);
    assert!(
        bytes > 65_536,
        "the reply needs fragmentation: {bytes} bytes"
    );
    service.stop().await;
}
