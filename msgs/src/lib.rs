//! Rust mirrors of the `fhrc_msgs` ROS 2 interfaces (`msgs/msg`, `msgs/srv`, `msgs/action`) and of
//! every standard and `baxter_core_msgs` type fhrc puts on the wire.
//!
//! Each type is a plain serde struct whose field order is the wire (CDR) order of its ROS
//! definition, and each can describe itself ([`RosInterface`]): the conformance test compares
//! that description, computed from the Rust field types, with the interface files, so any drift
//! between the Rust and the ROS definitions fails `cargo test`.

pub mod interface;

pub mod action;
pub mod baxter_core_msgs;
pub mod builtin_interfaces;
pub mod geometry_msgs;
pub mod msg;
pub mod sensor_msgs;
pub mod srv;
pub mod std_msgs;
pub mod tf2_msgs;
pub mod trajectory_msgs;
pub mod visualization_msgs;

pub use interface::{ConstantInfo, FieldInfo, InterfaceInfo, RosInterface, RosType};

use ros2_client::{ActionTypeName, MessageTypeName, ServiceTypeName};

/// The ROS 2 type name of a message, e.g. `fhrc_msgs/msg/ForcefulTask`
/// (DDS type `fhrc_msgs::msg::dds_::ForcefulTask_`).
pub fn message_type_name<T: RosInterface>() -> MessageTypeName {
    MessageTypeName::new(T::PACKAGE, T::NAME)
}

/// The ROS 2 type name of a service, from its request type (`GetTask_Request` -> `GetTask`).
pub fn service_type_name<Req: RosInterface>() -> ServiceTypeName {
    ServiceTypeName::new(Req::PACKAGE, interface_base_name(Req::NAME))
}

/// The ROS 2 type name of an action, from its goal type (`ExecutePlan_Goal` -> `ExecutePlan`).
pub fn action_type_name<Goal: RosInterface>() -> ActionTypeName {
    ActionTypeName::new(Goal::PACKAGE, interface_base_name(Goal::NAME))
}

fn interface_base_name(part_name: &'static str) -> &'static str {
    part_name
        .rsplit_once('_')
        .map_or(part_name, |(base, _)| base)
}

macro_rules! registry {
    ($($ty:ty),* $(,)?) => {
        /// The reflection data of every mirrored interface.
        pub fn all_interfaces() -> Vec<InterfaceInfo> {
            vec![$(InterfaceInfo::of::<$ty>()),*]
        }
    };
}

registry! {
    builtin_interfaces::Time, builtin_interfaces::Duration,
    std_msgs::Header, std_msgs::ColorRGBA, std_msgs::Bool,
    geometry_msgs::Point, geometry_msgs::Quaternion, geometry_msgs::Vector3, geometry_msgs::Pose,
    geometry_msgs::Wrench, geometry_msgs::Twist, geometry_msgs::Transform,
    geometry_msgs::TransformStamped,
    sensor_msgs::JointState, sensor_msgs::Image, sensor_msgs::CompressedImage,
    trajectory_msgs::JointTrajectoryPoint, trajectory_msgs::JointTrajectory,
    visualization_msgs::UVCoordinate, visualization_msgs::MeshFile, visualization_msgs::Marker,
    visualization_msgs::MarkerArray,
    tf2_msgs::TFMessage,
    baxter_core_msgs::JointCommand, baxter_core_msgs::EndEffectorCommand,
    baxter_core_msgs::EndEffectorState, baxter_core_msgs::EndpointState,
    baxter_core_msgs::AssemblyState,
    msg::OperationModel, msg::ForcefulOperation, msg::ObjectDescription, msg::ForcefulTask,
    msg::ModelledOperation, msg::ModelledTask, msg::TaskStatus, msg::ContactRegion,
    msg::Configuration, msg::GripperEvent, msg::PlanStep, msg::Transition,
    msg::ManipulationPlan, msg::PlanProgress, msg::Person, msg::OperatorCommand,
    msg::OperatorPrompt,
    srv::GetTaskRequest, srv::GetTaskResponse,
    srv::CheckStabilityRequest, srv::CheckStabilityResponse,
    srv::PlanTaskRequest, srv::PlanTaskResponse,
    srv::PlanRegraspRequest, srv::PlanRegraspResponse,
    srv::OptimiseComfortRequest, srv::OptimiseComfortResponse,
    action::ExecutePlanGoal, action::ExecutePlanResult, action::ExecutePlanFeedback,
}
