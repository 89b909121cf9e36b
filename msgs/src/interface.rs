//! Reflection of ROS interface definitions: every mirrored type can tell its ROS name, its fields
//! and its constants, computed from the Rust types themselves, so the conformance test can compare
//! them with the `.msg`/`.srv`/`.action` files.

/// A type that has a ROS interface type name (`float64`, `string`, `geometry_msgs/Pose`, `uint8[]`).
pub trait RosType {
    /// The ROS type as written in a `.msg` file, with the package for nested types.
    fn ros_type() -> String;
}

/// One field of a ROS interface: its name and ROS type.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldInfo {
    /// The field name as in the `.msg` file.
    pub name: &'static str,
    /// The ROS type, e.g. `float64[]` or `std_msgs/Header`.
    pub ros_type: String,
}

/// One constant of a ROS interface.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstantInfo {
    /// The constant's name.
    pub name: &'static str,
    /// Its ROS type.
    pub ros_type: String,
    /// Its value, formatted as text.
    pub value: String,
}

/// A ROS message, or one part (request, response, goal, result, feedback) of a service or action.
pub trait RosInterface: RosType {
    /// The ROS package, e.g. `fhrc_msgs`.
    const PACKAGE: &'static str;
    /// `msg`, `srv` or `action`.
    const KIND: &'static str;
    /// The interface name, e.g. `ForcefulTask` or `GetTask_Request`.
    const NAME: &'static str;
    /// The fields in wire order.
    fn fields() -> Vec<FieldInfo>;
    /// The constants.
    fn constants() -> Vec<ConstantInfo>;
}

/// The reflection data of one interface, for registries and tests.
#[derive(Debug, Clone)]
pub struct InterfaceInfo {
    /// The ROS package.
    pub package: &'static str,
    /// `msg`, `srv` or `action`.
    pub kind: &'static str,
    /// The interface name.
    pub name: &'static str,
    /// Fields in wire order.
    pub fields: Vec<FieldInfo>,
    /// Constants.
    pub constants: Vec<ConstantInfo>,
}

impl InterfaceInfo {
    /// The reflection data of `T`.
    pub fn of<T: RosInterface>() -> Self {
        Self {
            package: T::PACKAGE,
            kind: T::KIND,
            name: T::NAME,
            fields: T::fields(),
            constants: T::constants(),
        }
    }

    /// `package/kind/name`, e.g. `fhrc_msgs/srv/GetTask_Request`.
    pub fn full_name(&self) -> String {
        format!("{}/{}/{}", self.package, self.kind, self.name)
    }
}

macro_rules! primitive_ros_type {
    ($($rust:ty => $ros:literal),* $(,)?) => {
        $(impl RosType for $rust {
            fn ros_type() -> String {
                $ros.to_string()
            }
        })*
    };
}

primitive_ros_type! {
    bool => "bool", u8 => "uint8", i8 => "int8", u16 => "uint16", i16 => "int16",
    u32 => "uint32", i32 => "int32", u64 => "uint64", i64 => "int64",
    f32 => "float32", f64 => "float64", String => "string", &'static str => "string",
}

impl<T: RosType> RosType for Vec<T> {
    fn ros_type() -> String {
        format!("{}[]", T::ros_type())
    }
}

impl<T: RosType, const N: usize> RosType for [T; N] {
    fn ros_type() -> String {
        format!("{}[{N}]", T::ros_type())
    }
}

/// Strips the raw-identifier prefix from a field name (`r#type` is the ROS field `type`).
pub fn ros_field_name(rust_name: &'static str) -> &'static str {
    rust_name.strip_prefix("r#").unwrap_or(rust_name)
}

/// Declares a ROS interface type: the struct (serde, wire order = field order), its
/// `ros2_client::Message` impl, its [`RosInterface`] reflection and its constants.
#[macro_export]
macro_rules! ros_interface {
    (
        $(#[$meta:meta])*
        pub struct $name:ident ($pkg:literal, $kind:literal, $ros:literal) {
            $( $(#[$fmeta:meta])* pub $field:ident : $ty:ty ),* $(,)?
        }
        $( consts { $( $(#[$cmeta:meta])* $cname:ident : $cty:ty = $cval:expr ),* $(,)? } )?
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
        #[serde(default)]
        pub struct $name {
            $( $(#[$fmeta])* pub $field : $ty ),*
        }

        impl ros2_client::Message for $name {}

        impl $crate::RosType for $name {
            fn ros_type() -> String {
                format!("{}/{}", $pkg, $ros)
            }
        }

        impl $crate::RosInterface for $name {
            const PACKAGE: &'static str = $pkg;
            const KIND: &'static str = $kind;
            const NAME: &'static str = $ros;
            fn fields() -> Vec<$crate::FieldInfo> {
                vec![$($crate::FieldInfo {
                    name: $crate::interface::ros_field_name(stringify!($field)),
                    ros_type: <$ty as $crate::RosType>::ros_type(),
                }),*]
            }
            fn constants() -> Vec<$crate::ConstantInfo> {
                vec![$($($crate::ConstantInfo {
                    name: stringify!($cname),
                    ros_type: <$cty as $crate::RosType>::ros_type(),
                    value: format!("{}", $name::$cname),
                }),*)?]
            }
        }

        $(impl $name {
            $( $(#[$cmeta])* pub const $cname: $cty = $cval; )*
        })?
    };
}
