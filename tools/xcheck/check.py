import json, sys, numpy as np, fcl
cases = json.load(open(sys.argv[1]))
def convex(pts):
    pts = np.array(pts); n = len(pts)//2  # bottom triangle then top triangle
    faces = [3,0,2,1, 3,3,4,5, 4,0,1,4,3, 4,1,2,5,4, 4,2,0,3,5]
    return fcl.Convex(pts, 5, np.array(faces))
worst = 0.0; n = 0; bad = []
for c in cases:
    s = c["shape"]
    if s["kind"] == "capsule":
        a, b = np.array(s["a"]), np.array(s["b"]); L = np.linalg.norm(b - a)
        z = (b - a) / L if L > 1e-12 else np.array([0, 0, 1.0])
        # rotation taking z to the axis
        v = np.cross([0, 0, 1.0], z); cth = z[2]
        if np.linalg.norm(v) < 1e-12:
            R = np.eye(3) if cth > 0 else np.diag([1, -1, -1.0])
        else:
            vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
            R = np.eye(3) + vx + vx @ vx * (1 / (1 + cth))
        geom = fcl.Capsule(s["r"], L); tf = fcl.Transform(R, (a + b) / 2)
    else:
        m = np.array(s["m"]).reshape(4, 4).T
        geom = fcl.Box(*[2 * h for h in s["half"]]); tf = fcl.Transform(m[:3, :3], m[:3, 3])
    o1 = fcl.CollisionObject(geom, tf)
    best = np.inf
    for p in c["prisms"]:
        # orient each triangle counter-clockwise seen from above
        p = np.array(p)
        cross = np.cross(p[1] - p[0], p[2] - p[0])[2]
        if cross < 0:
            p = p[[0, 2, 1, 3, 5, 4]]
        o2 = fcl.CollisionObject(convex(p), fcl.Transform())
        req = fcl.DistanceRequest(gjk_solver_type=fcl.GJKSolverType.GST_INDEP); res = fcl.DistanceResult()
        d = fcl.distance(o1, o2, req, res)
        best = min(best, max(d, 0.0))
    c["fcl"] = best
    err = abs(best - c["parry"]); n += 1
    if err > worst: worst = err
    if err > 1e-6: bad.append((c["case"], c["t"], c["mover"], c["other"], c["parry"], best))
print(f"{n} pairs within 80 mm compared; largest |parry - fcl| = {worst*1e3:.6f} mm; {len(bad)} over 1 um")
for b in bad[:10]: print(b)

json.dump(cases, open(sys.argv[1] + ".fcl.json", "w"))
