import json, sys, numpy as np, itertools
cases = json.load(open(sys.argv[1]))
def pt_tri(p, a, b, c):
    # Ericson's closest point on triangle
    ab, ac, ap = b-a, c-a, p-a
    d1, d2 = ab@ap, ac@ap
    if d1 <= 0 and d2 <= 0: return np.linalg.norm(p-a)
    bp = p-b; d3, d4 = ab@bp, ac@bp
    if d3 >= 0 and d4 <= d3: return np.linalg.norm(p-b)
    vc = d1*d4 - d3*d2
    if vc <= 0 and d1 >= 0 and d3 <= 0: v = d1/(d1-d3); return np.linalg.norm(p-(a+v*ab))
    cp = p-c; d5, d6 = ab@cp, ac@cp
    if d6 >= 0 and d5 <= d6: return np.linalg.norm(p-c)
    vb = d5*d2 - d1*d6
    if vb <= 0 and d2 >= 0 and d6 <= 0: w = d2/(d2-d6); return np.linalg.norm(p-(a+w*ac))
    va = d3*d6 - d5*d4
    if va <= 0 and (d4-d3) >= 0 and (d5-d6) >= 0:
        w = (d4-d3)/((d4-d3)+(d5-d6)); return np.linalg.norm(p-(b+w*(c-b)))
    denom = 1/(va+vb+vc); v = vb*denom; w = vc*denom
    return np.linalg.norm(p-(a+ab*v+ac*w))
def seg_seg(p1, q1, p2, q2):
    d1, d2, r = q1-p1, q2-p2, p1-p2
    a, e, f = d1@d1, d2@d2, d2@r
    c = d1@r; b = d1@d2; den = a*e-b*b
    s = np.clip((b*f-c*e)/den, 0, 1) if den > 1e-18 else 0.0
    t = (b*s+f)/e if e > 1e-18 else 0.0
    if t < 0: t = 0; s = np.clip(-c/a, 0, 1)
    elif t > 1: t = 1; s = np.clip((b-c)/a, 0, 1)
    return np.linalg.norm((p1+d1*s)-(p2+d2*t))
def box_parts(s):
    m = np.array(s["m"]).reshape(4,4).T; h = np.array(s["half"])
    corners = np.array([[sx*h[0], sy*h[1], sz*h[2]] for sx in (-1,1) for sy in (-1,1) for sz in (-1,1)])
    V = (m[:3,:3] @ corners.T).T + m[:3,3]
    quads = [(0,1,3,2),(4,5,7,6),(0,1,5,4),(2,3,7,6),(0,2,6,4),(1,3,7,5)]
    tris = [(V[a],V[b],V[c]) for q in quads for (a,b,c) in [(q[0],q[1],q[2]),(q[0],q[2],q[3])]]
    edges = [(V[i],V[j]) for i in range(8) for j in range(i+1,8) if bin(i^j).count('1')==1]
    return V, tris, edges
def prism_parts(p):
    p = np.array(p)
    tris = [(p[0],p[1],p[2]),(p[3],p[4],p[5])]
    for i in range(3):
        j=(i+1)%3; tris += [(p[i],p[j],p[j+3]),(p[i],p[j+3],p[i+3])]
    edges = [(p[i],p[(i+1)%3]) for i in range(3)]+[(p[3+i],p[3+(i+1)%3]) for i in range(3)]+[(p[i],p[i+3]) for i in range(3)]
    return p, tris, edges
rows = []
for c in cases:
    if c["shape"]["kind"] != "box": continue
    rows.append(c)
import heapq
fcl_vals = {}
for c in rows:
    V, T, E = box_parts(c["shape"])
    best = np.inf
    for p in c["prisms"]:
        W, U, F = prism_parts(p)
        for v in V:
            for t in U: best = min(best, pt_tri(v, *t))
        for w in W:
            for t in T: best = min(best, pt_tri(w, *t))
        for e in E:
            for f in F: best = min(best, seg_seg(e[0], e[1], f[0], f[1]))
    c["exact"] = best
errs = [abs(c["exact"]-c["parry"]) for c in rows]
print(f"{len(rows)} box pairs: largest |parry - exact| = {max(errs)*1e3:.6f} mm")
if all("fcl" in c for c in rows):
    ferrs = [abs(c["exact"]-c["fcl"]) for c in rows]
    print(f"{len(rows)} box pairs: largest |fcl - exact| = {max(ferrs)*1e3:.6f} mm")
