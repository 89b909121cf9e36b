"""IDL equivalents of the fhrc_msgs types a ROS 2 node on rmw_cyclonedds puts on the wire for
/fhrc/task and /fhrc/task_status, named as rosidl names them (<pkg>::msg::dds_::<Name>_).
Written independently of the Rust mirrors, from msgs/msg/*.msg."""
from dataclasses import dataclass, field

from cyclonedds.idl import IdlStruct
from cyclonedds.idl.types import float64, int32, sequence, uint8, uint16, uint32


@dataclass
class Time_(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: int32 = 0
    nanosec: uint32 = 0


@dataclass
class Header_(IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time_ = field(default_factory=Time_)
    frame_id: str = ""


@dataclass
class Point_(IdlStruct, typename="geometry_msgs::msg::dds_::Point_"):
    x: float64 = 0.0
    y: float64 = 0.0
    z: float64 = 0.0


@dataclass
class Quaternion_(IdlStruct, typename="geometry_msgs::msg::dds_::Quaternion_"):
    x: float64 = 0.0
    y: float64 = 0.0
    z: float64 = 0.0
    w: float64 = 1.0


@dataclass
class Pose_(IdlStruct, typename="geometry_msgs::msg::dds_::Pose_"):
    position: Point_ = field(default_factory=Point_)
    orientation: Quaternion_ = field(default_factory=Quaternion_)


@dataclass
class OperationModel_(IdlStruct, typename="fhrc_msgs::msg::dds_::OperationModel_"):
    fz: float64 = 0.0
    fx: float64 = 0.0
    fy: float64 = 0.0
    tz: float64 = 0.0
    n_primitives: uint32 = 0


@dataclass
class ForcefulOperation_(IdlStruct, typename="fhrc_msgs::msg::dds_::ForcefulOperation_"):
    type: uint8 = 0
    name: str = ""
    pose: Pose_ = field(default_factory=Pose_)
    use_default_model: bool = False
    model: OperationModel_ = field(default_factory=OperationModel_)


@dataclass
class ObjectDescription_(IdlStruct, typename="fhrc_msgs::msg::dds_::ObjectDescription_"):
    name: str = ""
    shape: uint8 = 0
    dimensions: sequence[float64] = field(default_factory=list)
    vertices: sequence[Point_] = field(default_factory=list)
    mass: float64 = 0.0
    centre_of_mass: Point_ = field(default_factory=Point_)
    friction: float64 = 0.0


@dataclass
class ForcefulTask_(IdlStruct, typename="fhrc_msgs::msg::dds_::ForcefulTask_"):
    header: Header_ = field(default_factory=Header_)
    id: str = ""
    description: str = ""
    object: ObjectDescription_ = field(default_factory=ObjectDescription_)
    operations: sequence[ForcefulOperation_] = field(default_factory=list)


@dataclass
class TaskStatus_(IdlStruct, typename="fhrc_msgs::msg::dds_::TaskStatus_"):
    header: Header_ = field(default_factory=Header_)
    task_id: str = ""
    state: uint8 = 0
    error_code: uint16 = 0
    field: str = ""
    message: str = ""
