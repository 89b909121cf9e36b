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

/// Invokes `$callback! { T1, T2, ... }` with every mirrored interface type, so that registries
/// and tests share this one list.
#[macro_export]
macro_rules! for_all_interfaces {
    ($callback:ident) => {
        $callback! {
            $crate::builtin_interfaces::Time,
            $crate::builtin_interfaces::Duration,
            $crate::std_msgs::Header,
            $crate::std_msgs::ColorRGBA,
            $crate::std_msgs::Bool,
            $crate::std_msgs::StringMsg,
            $crate::geometry_msgs::Point,
            $crate::geometry_msgs::Quaternion,
            $crate::geometry_msgs::Vector3,
            $crate::geometry_msgs::Pose,
            $crate::geometry_msgs::Wrench,
            $crate::geometry_msgs::Twist,
            $crate::geometry_msgs::Transform,
            $crate::geometry_msgs::TransformStamped,
            $crate::sensor_msgs::JointState,
            $crate::sensor_msgs::Image,
            $crate::sensor_msgs::CompressedImage,
            $crate::trajectory_msgs::JointTrajectoryPoint,
            $crate::trajectory_msgs::JointTrajectory,
            $crate::visualization_msgs::UVCoordinate,
            $crate::visualization_msgs::MeshFile,
            $crate::visualization_msgs::Marker,
            $crate::visualization_msgs::MarkerArray,
            $crate::tf2_msgs::TFMessage,
            $crate::baxter_core_msgs::JointCommand,
            $crate::baxter_core_msgs::EndEffectorCommand,
            $crate::baxter_core_msgs::EndEffectorState,
            $crate::baxter_core_msgs::EndpointState,
            $crate::baxter_core_msgs::AssemblyState,
            $crate::msg::OperationModel,
            $crate::msg::ForcefulOperation,
            $crate::msg::ObjectDescription,
            $crate::msg::ForcefulTask,
            $crate::msg::ModelledOperation,
            $crate::msg::ModelledTask,
            $crate::msg::TaskStatus,
            $crate::msg::ContactRegion,
            $crate::msg::Configuration,
            $crate::msg::GripperEvent,
            $crate::msg::PlanStep,
            $crate::msg::Transition,
            $crate::msg::ManipulationPlan,
            $crate::msg::PlanProgress,
            $crate::msg::Person,
            $crate::msg::OperatorCommand,
            $crate::msg::OperatorPrompt,
            $crate::msg::SimFault,
            $crate::srv::GetTaskRequest,
            $crate::srv::GetTaskResponse,
            $crate::srv::CheckStabilityRequest,
            $crate::srv::CheckStabilityResponse,
            $crate::srv::PlanTaskRequest,
            $crate::srv::PlanTaskResponse,
            $crate::srv::PlanRegraspRequest,
            $crate::srv::PlanRegraspResponse,
            $crate::srv::OptimiseComfortRequest,
            $crate::srv::OptimiseComfortResponse,
            $crate::action::ExecutePlanGoal,
            $crate::action::ExecutePlanResult,
            $crate::action::ExecutePlanFeedback,
        }
    };
}

for_all_interfaces!(registry);
