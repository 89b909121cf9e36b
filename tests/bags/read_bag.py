#!/usr/bin/env python3
"""Read a rosbag2 bag with an independent reader (`rosbags`) and print it as one JSON object:

  {"ros_distro", "message_count", "duration",
   "connections": [{"topic", "msgtype", "msgcount", "reliability", "durability"}],
   "messages": [{"topic", "msgtype", "timestamp", "value"}]}

The messages are deserialized with the types rosbags parses from the bag's own embedded
`ros2msg` schemas (AnyReader builds its typestore from them), so this checks the schemas a
writer embeds as well as its CDR. Used by the fhrc_bag tests (crates/fhrc_bag/tests) on bags
written by the Rust writer:

    .venv/bin/python tests/bags/read_bag.py <bag directory>
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
from rosbags.highlevel import AnyReader
from rosbags.rosbag2 import Reader


def plain(value):
    """A deserialized message as JSON-compatible data."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if hasattr(value, '__dataclass_fields__'):
        return {name: plain(getattr(value, name))
                for name in value.__dataclass_fields__ if name != '__msgtype__'}
    if isinstance(value, (np.generic,)):
        return value.item()
    return value


def main(path: Path) -> None:
    with Reader(path) as low:
        connections = [{
            'topic': c.topic,
            'msgtype': c.msgtype,
            'msgcount': c.msgcount,
            'reliability': [q.reliability.name for q in c.ext.offered_qos_profiles],
            'durability': [q.durability.name for q in c.ext.offered_qos_profiles],
        } for c in low.connections]
        summary = {'ros_distro': low.ros_distro, 'message_count': low.message_count,
                   'duration': low.duration, 'connections': connections}
    with AnyReader([path]) as reader:
        summary['messages'] = [{
            'topic': connection.topic,
            'msgtype': connection.msgtype,
            'timestamp': timestamp,
            'value': plain(reader.deserialize(raw, connection.msgtype)),
        } for connection, timestamp, raw in reader.messages()]
    print(json.dumps(summary))


if __name__ == '__main__':
    main(Path(sys.argv[1]))
