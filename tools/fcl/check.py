# An independent check of the bodies of examples/meshes.asm (docs/geometry.md,
# section 13) with FCL (python-fcl), not parry3d:
#   - the shaft, a body, rests on the cradle (distance 0, and sunk by 0.001 mm
#     it collides) and is clear of everything else in the final assembly;
#   - swept along +x from beyond the assembly to its pose (FCL collision
#     tests every 0.5 mm of the way, raised by 0.001 mm so that sliding on
#     the cradle is not a hit), it meets the collar (so the collar must come
#     after it, as `asmc plan` says: Shaft -> Collar) and not the bracket,
#     the housing or the plate; it slides along the cradle's top.
#
#   python3 -m venv /tmp/venv && /tmp/venv/bin/pip install python-fcl numpy
#   /tmp/venv/bin/python tools/fcl/check.py
import struct, sys, os
import numpy as np
import fcl

root = os.path.join(os.path.dirname(__file__), "..", "..", "examples")

def stl(path):
    data = open(path, "rb").read()
    n = struct.unpack("<I", data[80:84])[0]
    tris = []
    for i in range(n):
        off = 84 + 50 * i + 12
        tris.append(struct.unpack("<9f", data[off:off + 36]))
    v = np.array(tris, dtype=np.float64).reshape(-1, 3) * 1e-3
    return v, np.arange(len(v)).reshape(-1, 3)

def mesh(name, at):
    v, t = stl(os.path.join(root, "meshes", name + ".stl"))
    m = fcl.BVHModel()
    m.beginModel(len(v), len(t))
    m.addSubModel(v, t)
    m.endModel()
    return fcl.CollisionObject(m, fcl.Transform(np.array(at) * 1e-3))

def box(size, corner):
    size = np.array(size, dtype=float) * 1e-3
    centre = np.array(corner, dtype=float) * 1e-3 + size / 2
    return fcl.CollisionObject(fcl.Box(*size), fcl.Transform(centre))

parts = {
    "Plate": box((240, 120, 10), (200, -60, 0)),
    "Bracket": mesh("bracket", (375, -55, 10)),
    "Housing": mesh("housing", (405, 30, 10)),
    "Cradle": box((40, 20, 14), (250, -10, 10)),
    "Collar": box((10, 30, 20), (205, -15, 10)),
}
pose = np.array([240.0, 0.0, 24.0])

def distance(a, b):
    return fcl.distance(a, b, fcl.DistanceRequest(), fcl.DistanceResult())

def collides(a, b):
    return fcl.collide(a, b, fcl.CollisionRequest(), fcl.CollisionResult()) > 0

failed = False
def check(what, ok):
    global failed
    print(("ok    " if ok else "WRONG ") + what)
    failed |= not ok

shaft = mesh("shaft", pose)
for name, p in parts.items():
    d = distance(shaft, p)
    if name == "Cradle":
        # FCL counts touching as colliding (distance -1); raised by 0.001 mm it is clear.
        raised = mesh("shaft", pose + [0, 0, 0.001])
        gap = distance(raised, p)
        check(f"the shaft touches the cradle: raised by 0.001 mm, {gap * 1e3:.6f} mm apart", 0 < gap < 2e-6)
    else:
        check(f"the shaft is clear of {name}: {d * 1e3:.3f} mm", d > 1e-7)
sunk = mesh("shaft", pose - [0, 0, 0.001])
check("sunk by 0.001 mm, the shaft collides with the cradle", collides(sunk, parts["Cradle"]))

# The push: from 300 mm before its pose along -x to the pose, every 0.5 mm.
for name, p in parts.items():
    hits = [x for x in np.arange(-300.0, 0.0 + 1e-9, 0.5)
            if collides(mesh("shaft", pose + [x, 0, 0.001]), p)]
    if name == "Collar":
        check(f"pushed along +x, the shaft meets the collar ({-hits[0] if hits else 0:.1f} to "
              f"{-hits[-1] if hits else 0:.1f} mm before its pose)", bool(hits))
    else:
        check(f"pushed along +x, the shaft passes {name}", not hits)
sys.exit(1 if failed else 0)
