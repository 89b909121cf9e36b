"""Interop check with an independent DDS implementation (Eclipse Cyclone DDS, as a ROS 2 node on
rmw_cyclonedds would use it): publish ForcefulTasks on rt/fhrc/task and receive their TaskStatus
on rt/fhrc/task_status from the Rust task_intake.

usage: cyclone_task.py DOMAIN    (exit 0 when a valid task is ACCEPTED and a NaN one REJECTED)
"""
import math
import sys
import time

from cyclonedds.core import Policy, Qos
from cyclonedds.domain import DomainParticipant
from cyclonedds.pub import DataWriter
from cyclonedds.sub import DataReader
from cyclonedds.topic import Topic
from cyclonedds.util import duration

from fhrc_idl import (ForcefulOperation_, ForcefulTask_, ObjectDescription_, OperationModel_, Point_, Pose_,
                      Quaternion_, TaskStatus_)

STATE_ACCEPTED, STATE_REJECTED, ERROR_NON_FINITE = 1, 2, 1


def ros_default_qos():
    return Qos(Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)),
               Policy.Durability.Volatile, Policy.History.KeepLast(10),
               Policy.DataRepresentation(use_cdrv0_representation=True))


def drilling_task(task_id, fz=None):
    model = OperationModel_(fz=fz, fx=1.0, fy=1.0, n_primitives=4) if fz is not None else OperationModel_()
    operation = ForcefulOperation_(type=1, name="hole", use_default_model=fz is None, model=model,
                                   pose=Pose_(position=Point_(x=0.1, y=0.05, z=0.01),
                                              orientation=Quaternion_(x=1.0, y=0.0, z=0.0, w=0.0)))
    board = ObjectDescription_(name="board", shape=0, dimensions=[0.6, 0.4, 0.02], mass=0.5, friction=0.5)
    return ForcefulTask_(id=task_id, description="from cyclone", object=board, operations=[operation])


def wait_matched(writer, reader, seconds=20.0):
    deadline = time.time() + seconds
    while time.time() < deadline:
        if writer.get_matched_subscriptions() and reader.get_matched_publications():
            return True
        time.sleep(0.02)
    return False


def status_for(reader, task_id, seconds=10.0):
    deadline = time.time() + seconds
    while time.time() < deadline:
        for sample in reader.take_iter(timeout=duration(milliseconds=100)):
            if sample.task_id == task_id:
                return sample
    return None


def submit(writer, reader, task, attempts=3):
    """Publish and wait for the status; re-send when the first sample after the match is lost."""
    for _ in range(attempts):
        writer.write(task)
        status = status_for(reader, task.id, seconds=4.0)
        if status is not None:
            return status
    return None


def main():
    domain = int(sys.argv[1])
    participant = DomainParticipant(domain)
    writer = DataWriter(participant, Topic(participant, "rt/fhrc/task", ForcefulTask_), qos=ros_default_qos())
    reader = DataReader(participant, Topic(participant, "rt/fhrc/task_status", TaskStatus_), qos=ros_default_qos())
    if not wait_matched(writer, reader):
        print("FAIL: task_intake did not match", flush=True)
        return 1
    time.sleep(0.5)
    accepted = submit(writer, reader, drilling_task("cyclone-valid"))
    rejected = submit(writer, reader, drilling_task("cyclone-nan", fz=math.nan))
    print(f"valid: {accepted}", flush=True)
    print(f"nan: {rejected}", flush=True)
    ok = (accepted is not None and accepted.state == STATE_ACCEPTED and rejected is not None
          and rejected.state == STATE_REJECTED and rejected.error_code == ERROR_NON_FINITE
          and rejected.field == "operations[0].model.fz")
    print("PASS" if ok else "FAIL", flush=True)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
