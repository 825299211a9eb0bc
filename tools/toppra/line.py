# asmc's time-optimal line against the toppra package, on the same path: the
# cylindrical robot's straight line 40 mm from its axis, tests/topp.rs's first
# case (asmc 3.0911 s, the test's Bobrow reference 3.0805 s).
#
#   python3 -m venv /tmp/venv && /tmp/venv/bin/pip install toppra numpy
#   /tmp/venv/bin/python tools/toppra/line.py
#
# The path is the robot's closed-form inverse kinematics (docs/compiling.md
# section 2.2; no tool offset, yaw 0) at 4 001 points, as toppra's cubic spline.
import numpy as np, toppra as ta, toppra.constraint as constraint, toppra.algorithm as algo
ta.setup_logging("WARNING")
p0, p1 = np.array([0.04, -0.3, 0.1]), np.array([0.04, 0.3, 0.1])
L = np.linalg.norm(p1 - p0)
ss = np.linspace(0, L, 4001)
def ik(p):
    th = np.arctan2(p[1], p[0]); a2 = np.hypot(p[0], p[1]); d3 = 0.6 - p[2]; roll = 0.0 - th
    return [th, a2, d3, roll]
qs = np.array([ik(p0 + (p1 - p0) * s / L) for s in ss])
path = ta.SplineInterpolator(ss, qs)
d = np.pi / 180
vlim = np.array([90*d, 0.4, 0.3, 180*d]); alim = np.array([180*d, 0.8, 0.6, 360*d])
pc_vel = constraint.JointVelocityConstraint(np.vstack([-vlim, vlim]).T)
pc_acc = constraint.JointAccelerationConstraint(np.vstack([-alim, alim]).T)
for n in (1000, 4000):
    inst = algo.TOPPRA([pc_vel, pc_acc], path, gridpoints=np.linspace(0, L, n + 1), parametrizer="ParametrizeConstAccel")
    traj = inst.compute_trajectory(0, 0)
    print(f"toppra, {n} grid intervals: {traj.duration:.4f} s")
