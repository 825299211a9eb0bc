# The ROS program that `asmc compile -o FILE.json` writes (docs/compiling.md,
# section 8.2), read into real ROS 2 message types and serialized to CDR with
# rosbags: every field name and type must be the message's, or this fails.
#
#   python3 -m venv /tmp/venv && /tmp/venv/bin/pip install rosbags numpy
#   asmc compile examples/sample4.asm -o /tmp/sample4.json
#   /tmp/venv/bin/python tools/ros/check.py /tmp/sample4.json
#
# trajectory_msgs/JointTrajectory comes from rosbags' ROS 2 Humble store;
# control_msgs/GripperCommand, which it does not ship, is registered from its
# definition (control_msgs/msg/GripperCommand.msg: float64 position, float64
# max_effort).
import json, sys
import numpy as np
from rosbags.typesys import Stores, get_typestore, get_types_from_msg

ts = get_typestore(Stores.ROS2_HUMBLE)
ts.register(get_types_from_msg("float64 position\nfloat64 max_effort\n", "control_msgs/msg/GripperCommand"))
T = ts.types
doc = json.load(open(sys.argv[1]))
assert doc["format"] == "asmc/ros/1", doc["format"]
jt = doc["joint_trajectory"]
def time(d, cls):
    return cls(sec=d["sec"], nanosec=d["nanosec"])
header = T["std_msgs/msg/Header"](
    stamp=time(jt["header"]["stamp"], T["builtin_interfaces/msg/Time"]),
    frame_id=jt["header"]["frame_id"],
)
points = [
    T["trajectory_msgs/msg/JointTrajectoryPoint"](
        positions=np.array(p["positions"], dtype=np.float64),
        velocities=np.array(p["velocities"], dtype=np.float64),
        accelerations=np.array(p["accelerations"], dtype=np.float64),
        effort=np.array([], dtype=np.float64),
        time_from_start=time(p["time_from_start"], T["builtin_interfaces/msg/Duration"]),
    )
    for p in jt["points"]
]
msg = T["trajectory_msgs/msg/JointTrajectory"](header=header, joint_names=jt["joint_names"], points=points)
cdr = ts.serialize_cdr(msg, "trajectory_msgs/msg/JointTrajectory")
back = ts.deserialize_cdr(cdr, "trajectory_msgs/msg/JointTrajectory")
assert back.joint_names == jt["joint_names"] and len(back.points) == len(points)
assert back.points[-1].time_from_start.sec == jt["points"][-1]["time_from_start"]["sec"]
goals = []
for g in doc["gripper_commands"]:
    c = T["control_msgs/msg/GripperCommand"](**g["command"])
    goals.append(ts.deserialize_cdr(ts.serialize_cdr(c, "control_msgs/msg/GripperCommand"), "control_msgs/msg/GripperCommand"))
times = [g["time_from_start"]["sec"] + g["time_from_start"]["nanosec"] * 1e-9 for g in doc["gripper_commands"]]
assert times == sorted(times)
print(f"JointTrajectory: {len(points)} points, {len(jt['joint_names'])} joints, frame {header.frame_id!r}, {len(cdr)} bytes of CDR")
print(f"GripperCommand goals: {len(goals)}: " + ", ".join(f"{g['event']} {g['part']} {g['command']['position']*1000:.0f} mm at {t:.3f} s" for g, t in zip(doc['gripper_commands'], times)))
