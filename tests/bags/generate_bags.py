#!/usr/bin/env python3
"""Write the committed rosbag2 test bags with an independent writer: `rosbags` (pure Python,
shares no code with the Rust fhrc_bag crate).

  task_publication/   one fhrc_msgs/msg/ForcefulTask on /fhrc/task (a valid one-hole drilling
                      task on the 0.6 x 0.4 x 0.02 m board, id "bag-drill-1"), as a person's
                      `ros2 topic pub` would be recorded
  operator_commands/  fhrc_msgs/msg/OperatorCommand on /fhrc/operator for task "bag-drill-1":
                      NEXT, REGRASP, NEXT, NEXT, 0.5 s apart (the thesis' Regrasp button presses)

The fhrc_msgs types are parsed by rosbags from the interface files in msgs/msg (not from the Rust
mirrors); the standard types come from rosbags' ROS 2 Jazzy store. Each bag is MCAP, metadata
version 9, reliable/volatile offered QoS, with fixed timestamps, so regenerating gives the same
messages.

Regenerate from the repository root (after changing one of those interfaces or this script):

    launch_scripts/setup_python
    .venv/bin/python tests/bags/generate_bags.py

then run the fhrc_bag and system tests and commit the script and both bags together.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

try:
    import numpy as np
    from rosbags.interfaces import (Qos, QosDurability, QosHistory, QosLiveliness,
                                    QosReliability, QosTime)
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore
except ImportError as err:  # pragma: no cover
    sys.exit(f'generate_bags.py needs rosbags 0.11.x ({err}); run launch_scripts/setup_python')

HERE = Path(__file__).resolve().parent
MSG_DIR = HERE.parent.parent / 'msgs' / 'msg'
T0 = 1_765_000_000_000_000_000  # ns since the epoch
TASK_ID = 'bag-drill-1'
INFINITE = QosTime(sec=9223372036, nsec=854775807)
RELIABLE_VOLATILE = Qos(
    history=QosHistory.KEEP_LAST, depth=10,
    reliability=QosReliability.RELIABLE, durability=QosDurability.VOLATILE,
    deadline=INFINITE, lifespan=INFINITE,
    liveliness=QosLiveliness.AUTOMATIC, liveliness_lease_duration=INFINITE,
    avoid_ros_namespace_conventions=False,
)


def typestore_with_fhrc_msgs():
    store = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for path in sorted(MSG_DIR.glob('*.msg')):
        types.update(get_types_from_msg(path.read_text(), f'fhrc_msgs/msg/{path.stem}'))
    store.register(types)
    return store


STORE = typestore_with_fhrc_msgs()
T = STORE.types


def stamp(ns: int):
    return T['builtin_interfaces/msg/Time'](sec=ns // 10**9, nanosec=ns % 10**9)


def header(ns: int):
    return T['std_msgs/msg/Header'](stamp=stamp(ns), frame_id='')


def drilling_task(ns: int):
    point = T['geometry_msgs/msg/Point']
    operation = T['fhrc_msgs/msg/ForcefulOperation'](
        type=1,  # TYPE_DRILLING
        name='hole',
        pose=T['geometry_msgs/msg/Pose'](
            position=point(x=0.1, y=0.05, z=0.01),
            orientation=T['geometry_msgs/msg/Quaternion'](x=1.0, y=0.0, z=0.0, w=0.0),
        ),
        use_default_model=True,
        model=T['fhrc_msgs/msg/OperationModel'](fz=0.0, fx=0.0, fy=0.0, tz=0.0, n_primitives=0),
    )
    board = T['fhrc_msgs/msg/ObjectDescription'](
        name='board', shape=0, dimensions=np.array([0.6, 0.4, 0.02], dtype=np.float64),
        vertices=[], mass=0.5, centre_of_mass=point(x=0.0, y=0.0, z=0.0), friction=0.5,
    )
    return T['fhrc_msgs/msg/ForcefulTask'](
        header=header(ns), id=TASK_ID, description='one hole, from a bag',
        object=board, operations=[operation],
    )


def write_bag(name: str, topic: str, msgtype: str, messages: list) -> None:
    path = HERE / name
    if path.exists():
        shutil.rmtree(path)
    with Writer(path, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        connection = writer.add_connection(topic, msgtype, typestore=STORE,
                                           offered_qos_profiles=[RELIABLE_VOLATILE])
        for ns, message in messages:
            writer.write(connection, ns, STORE.serialize_cdr(message, msgtype))
    print('wrote', path.relative_to(HERE.parent.parent), sorted(p.name for p in path.iterdir()))


def main() -> None:
    write_bag('task_publication', '/fhrc/task', 'fhrc_msgs/msg/ForcefulTask',
              [(T0, drilling_task(T0))])
    command = T['fhrc_msgs/msg/OperatorCommand']
    sequence = [0, 1, 0, 0]  # NEXT, REGRASP, NEXT, NEXT
    write_bag('operator_commands', '/fhrc/operator', 'fhrc_msgs/msg/OperatorCommand', [
        (T0 + k * 500_000_000,
         command(header=header(T0 + k * 500_000_000), task_id=TASK_ID, command=c))
        for k, c in enumerate(sequence)
    ])


if __name__ == '__main__':
    main()
