//! `visualization_msgs` (ROS 2 Jazzy): RViz markers.
use crate::builtin_interfaces::Duration;
use crate::geometry_msgs::{Point, Pose, Vector3};
use crate::ros_interface;
use crate::sensor_msgs::CompressedImage;
use crate::std_msgs::{ColorRGBA, Header};

ros_interface! {
    /// A texture coordinate.
    #[derive(Default, Copy)]
    pub struct UVCoordinate("visualization_msgs", "msg", "UVCoordinate") {
        pub u: f32,
        pub v: f32,
    }
}

ros_interface! {
    /// A mesh file embedded in a marker.
    #[derive(Default)]
    pub struct MeshFile("visualization_msgs", "msg", "MeshFile") {
        pub filename: String,
        pub data: Vec<u8>,
    }
}

ros_interface! {
    /// A shape for RViz.
    #[derive(Default)]
    pub struct Marker("visualization_msgs", "msg", "Marker") {
        pub header: Header,
        pub ns: String,
        pub id: i32,
        pub r#type: i32,
        pub action: i32,
        pub pose: Pose,
        pub scale: Vector3,
        pub color: ColorRGBA,
        pub lifetime: Duration,
        pub frame_locked: bool,
        pub points: Vec<Point>,
        pub colors: Vec<ColorRGBA>,
        pub texture_resource: String,
        pub texture: CompressedImage,
        pub uv_coordinates: Vec<UVCoordinate>,
        pub text: String,
        pub mesh_resource: String,
        pub mesh_file: MeshFile,
        pub mesh_use_embedded_materials: bool,
    }
    consts {
        ARROW: i32 = 0,
        CUBE: i32 = 1,
        SPHERE: i32 = 2,
        CYLINDER: i32 = 3,
        LINE_STRIP: i32 = 4,
        LINE_LIST: i32 = 5,
        CUBE_LIST: i32 = 6,
        SPHERE_LIST: i32 = 7,
        POINTS: i32 = 8,
        TEXT_VIEW_FACING: i32 = 9,
        MESH_RESOURCE: i32 = 10,
        TRIANGLE_LIST: i32 = 11,
        ARROW_STRIP: i32 = 12,
        ADD: i32 = 0,
        MODIFY: i32 = 0,
        DELETE: i32 = 2,
        DELETEALL: i32 = 3,
    }
}

ros_interface! {
    /// A set of markers.
    #[derive(Default)]
    pub struct MarkerArray("visualization_msgs", "msg", "MarkerArray") {
        pub markers: Vec<Marker>,
    }
}
