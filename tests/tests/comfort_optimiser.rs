//! System tests of comfort_optimiser: `/fhrc/optimise_comfort` called from another process, the
//! answer re-checked here with the library's own kinematics and grasp check.
use std::time::Duration;

use fhrc_core::experiments::comfort::{Bench, Settings, family_operations};
use fhrc_core::graph::Candidate;
use fhrc_core::robot::RobotModel;
use fhrc_core::stability::{CheckOptions, GraspConfiguration, GripLimits, Side, check_grasp};
use fhrc_core::task::{ModelledOperation, ObjectDescription};
use fhrc_msgs::geometry_msgs::Point;
use fhrc_msgs::msg::Person;
use fhrc_msgs::srv::{OptimiseComfortRequest as Request, OptimiseComfortResponse as Response};
use fhrc_ros::convert::{
    BaxterArms, candidate_from_msg, candidate_to_msg, modelled_operation_to_msg, object_to_msg,
    pose_from_msg,
};
use fhrc_ros::names;
use fhrc_system_tests::require_isolation;
use fhrc_system_tests::service_process::ServiceProcess;

/// The drilling grid's first operations with, for each, the first grasp stable at the task pose.
fn drilling_problem(count: usize) -> (ObjectDescription, Vec<(ModelledOperation, Candidate)>) {
    let settings = Settings {
        operations: count,
        ..Settings::default()
    };
    let bench = Bench::new(&settings).unwrap();
    let (object, operations) = family_operations(&settings, "drilling").unwrap();
    let grasps = bench.grasps_for(&settings, &object, &operations).unwrap();
    let pairs = operations
        .into_iter()
        .zip(grasps)
        .filter_map(|(op, g)| Some((op, g?)))
        .collect();
    (object, pairs)
}

fn request(
    object: &ObjectDescription,
    op: &ModelledOperation,
    candidate: &Candidate,
    planner: u8,
) -> Request {
    let arms = BaxterArms::new(&RobotModel::baxter().unwrap()).unwrap();
    Request {
        object: object_to_msg(object),
        operation: modelled_operation_to_msg(op),
        configuration: candidate_to_msg(candidate, &arms),
        planner,
        seed: 5,
        ..Default::default()
    }
}

type Service = ServiceProcess<Request, Response>;

fn start_service() -> Service {
    ServiceProcess::start(
        "comfort_optimiser",
        names::OPTIMISE_COMFORT,
        &[],
        Duration::from_secs(60),
    )
}

/// The reply's configuration holds the same grasps, its joints put the grippers on them at the
/// reply's object pose, and the library's grasp check finds it stable.
fn assert_holds(
    reply: &Response,
    object: &ObjectDescription,
    op: &ModelledOperation,
    sent: &Candidate,
) {
    let model = RobotModel::baxter().unwrap();
    let arms = BaxterArms::new(&model).unwrap();
    let got = candidate_from_msg(&reply.configuration, "configuration", &arms).unwrap();
    let pose = pose_from_msg(&reply.object_pose, "object_pose").unwrap();
    assert!((got.object_pose.translation.vector - pose.translation.vector).norm() < 1e-9);
    assert_eq!(got.left.contact, sent.left.contact);
    assert_eq!(got.right.contact, sent.right.contact);
    let mut grippers = Vec::new();
    for side in [Side::Left, Side::Right] {
        if let Some(q) = got.arm(side).joints {
            grippers.push(arms.gripper_state(side, &q).unwrap());
        }
    }
    let config = GraspConfiguration {
        object_pose: pose,
        grippers,
    };
    let verdict = check_grasp(
        &config,
        object,
        op,
        &GripLimits::thesis(),
        &CheckOptions::default(),
    )
    .unwrap();
    assert!(verdict.is_stable(), "{verdict:?}");
    assert!(reply.stable);
    assert_eq!(reply.human_joint_positions.len(), 7);
    assert_eq!(reply.human_joint_names[3], "elbow");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn comfort_planner_answers_from_another_process_and_beats_random() {
    require_isolation();
    let (object, problems) = drilling_problem(2);
    let service = start_service();
    for (op, candidate) in &problems {
        let best = service
            .call(request(&object, op, candidate, Request::PLANNER_COMFORT))
            .await;
        assert_eq!(best.error_code, Response::ERROR_NONE, "{}", best.message);
        assert_holds(&best, &object, op, candidate);
        assert!(best.planning_time > 0.0 && best.evaluations > 0);
        let random = service
            .call(request(&object, op, candidate, Request::PLANNER_RANDOM))
            .await;
        if random.error_code == Response::ERROR_NONE {
            assert_holds(&random, &object, op, candidate);
            assert!(
                best.comfort > random.comfort,
                "{} vs {}",
                best.message,
                random.message
            );
        }
    }
    service.stop().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_requests_get_clear_errors_and_the_service_keeps_serving() {
    require_isolation();
    let (object, problems) = drilling_problem(1);
    let (op, candidate) = &problems[0];
    let service = start_service();

    let mut nan = request(&object, op, candidate, Request::PLANNER_COMFORT);
    nan.muscular_weight = f64::NAN;
    nan.peripersonal_weight = 1.0;
    let reply = service.call(nan).await;
    assert_eq!(
        reply.error_code,
        Response::ERROR_BAD_REQUEST,
        "{}",
        reply.message
    );
    assert!(
        reply.message.contains("muscular_weight"),
        "{}",
        reply.message
    );

    let mut too_short = request(&object, op, candidate, Request::PLANNER_COMFORT);
    too_short.person = Person {
        height: 1.2,
        mass: 30.0,
        handedness: Person::HAND_RIGHT,
        standing_area_min: Point {
            x: 1.6,
            y: -0.5,
            z: -0.92,
        },
        standing_area_max: Point {
            x: 2.0,
            y: 0.5,
            z: -0.92,
        },
    };
    let reply = service.call(too_short).await;
    assert_eq!(
        reply.error_code,
        Response::ERROR_INFEASIBLE,
        "{}",
        reply.message
    );
    assert!(reply.message.contains("1.20 m"), "{}", reply.message);

    let mut bad_hand = request(&object, op, candidate, Request::PLANNER_COMFORT);
    bad_hand.person = Person {
        height: 1.7,
        mass: 70.0,
        handedness: 7,
        ..Person::default()
    };
    let reply = service.call(bad_hand).await;
    assert_eq!(
        reply.error_code,
        Response::ERROR_BAD_REQUEST,
        "{}",
        reply.message
    );

    let mut unknown_planner = request(&object, op, candidate, 9);
    unknown_planner.seed = 1;
    let reply = service.call(unknown_planner).await;
    assert_eq!(
        reply.error_code,
        Response::ERROR_BAD_REQUEST,
        "{}",
        reply.message
    );

    let reply = service
        .call(request(&object, op, candidate, Request::PLANNER_COMFORT))
        .await;
    assert_eq!(reply.error_code, Response::ERROR_NONE, "{}", reply.message);
    service.stop().await;
}
