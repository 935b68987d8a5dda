#!/usr/bin/env python3
"""Plans the key postures of the pick-and-place routine from robots/icub.urdf.

Forward kinematics of the URDF chain root_link -> hand, and damped least squares on the arm's
seven joints so that the palm's touch pad sits on a side face of the cube with the palm facing
it. Prints one line per posture (degrees, arm order: shoulder pitch, roll, yaw, elbow, wrist
pronosupination, pitch, yaw) for pick_and_place.world.xml. Python 3 standard library only.

usage: plan_postures.py [--root-z 0.61] [--cube X Z] [--torso-pitch DEG] ...
"""
import argparse
import math
import os
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
URDF = os.path.join(HERE, "..", "..", "robots", "icub.urdf")
ARM = ["shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow", "wrist_prosup",
       "wrist_pitch", "wrist_yaw"]
TORSO = ["torso_pitch", "torso_roll", "torso_yaw"]
PAD = (0.0, -0.012, -0.035)  # left palm touch pad in l_hand (robots/icub.parts.xml)


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def apply(r, v):
    return [sum(r[i][k] * v[k] for k in range(3)) for i in range(3)]


def rot_axis(axis, q):
    x, y, z = axis
    n = math.sqrt(x * x + y * y + z * z)
    x, y, z = x / n, y / n, z / n
    c, s, t = math.cos(q), math.sin(q), 1 - math.cos(q)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def rpy_matrix(r, p, y):
    return matmul(rot_axis((0, 0, 1), y), matmul(rot_axis((0, 1, 0), p), rot_axis((1, 0, 0), r)))


def load_chain(tip):
    root = ET.parse(URDF).getroot()
    by_child = {}
    for j in root.findall("joint"):
        by_child[j.find("child").get("link")] = j
    chain = []
    link = tip
    while link in by_child:
        j = by_child[link]
        o = j.find("origin")
        xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
        rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
        a = j.find("axis")
        axis = [float(v) for v in (a.get("xyz") if a is not None else "1 0 0").split()]
        lim = j.find("limit")
        chain.append(dict(name=j.get("name"), type=j.get("type"), xyz=xyz, rpy=rpy, axis=axis,
                          lower=float(lim.get("lower")) if lim is not None else -math.pi,
                          upper=float(lim.get("upper")) if lim is not None else math.pi))
        link = j.find("parent").get("link")
    return list(reversed(chain))


def fk(chain, q, base):
    """World position of the pad and rotation of the tip link; q maps joint name -> rad."""
    r = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    p = list(base)
    for j in chain:
        p = [p[i] + apply(r, j["xyz"])[i] for i in range(3)]
        r = matmul(r, rpy_matrix(*j["rpy"]))
        if j["type"] in ("revolute", "continuous"):
            r = matmul(r, rot_axis(j["axis"], q.get(j["name"], 0.0)))
    return p, r


def solve(chain, side, q, pad_target, normal_target, iterations=400):
    """Damped least squares on the arm joints: pad at pad_target, palm normal along it."""
    sign = 1 if side == "l" else -1
    pad = (PAD[0], sign * PAD[1], PAD[2])
    names = [side + "_" + n for n in ARM]
    limits = {j["name"]: (j["lower"], j["upper"]) for j in chain}

    def residual(qq):
        p, r = fk(chain, qq, BASE)
        w = [p[i] + apply(r, pad)[i] for i in range(3)]
        normal = apply(r, (0, -sign, 0))  # the pad faces the hand's -y (left), +y (right)
        return [w[i] - pad_target[i] for i in range(3)] + \
               [NORMAL_WEIGHT * (normal[i] - normal_target[i]) for i in range(3)]

    for _ in range(iterations):
        e = residual(q)
        jac = []
        for n in names:
            dq = dict(q)
            dq[n] += 1e-6
            jac.append([(a - b) / 1e-6 for a, b in zip(residual(dq), e)])
        # (J^T J + lambda I) dq = -J^T e, J columns = jac rows
        m = len(names)
        a = [[sum(jac[i][k] * jac[j][k] for k in range(6)) + (1e-4 if i == j else 0)
              for j in range(m)] for i in range(m)]
        b = [-sum(jac[i][k] * e[k] for k in range(6)) for i in range(m)]
        step = gauss(a, b)
        for i, n in enumerate(names):
            lo, hi = limits[n]
            q[n] = min(max(q[n] + 0.5 * step[i], lo), hi)
    e = residual(q)
    return q, math.sqrt(sum(v * v for v in e[:3])), math.sqrt(sum(v * v for v in e[3:])) / NORMAL_WEIGHT


def gauss(a, b):
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        piv = max(range(c, n), key=lambda r: abs(m[r][c]))
        m[c], m[piv] = m[piv], m[c]
        for r in range(n):
            if r != c:
                f = m[r][c] / m[c][c]
                m[r] = [x - f * y for x, y in zip(m[r], m[c])]
    return [m[i][n] / m[i][i] for i in range(n)]


BASE = (0.0, 0.0, 0.61)
NORMAL_WEIGHT = 0.1  # m per unit of palm-normal error: position matters more

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root-z", type=float, default=0.61)
    ap.add_argument("--cube", type=float, nargs=2, default=(0.30, 0.56), metavar=("X", "Z"))
    ap.add_argument("--half", type=float, default=0.05, help="cube half width (m)")
    ap.add_argument("--torso-pitch", type=float, nargs="+", default=[20.0])
    ap.add_argument("--gap", type=float, nargs="+", default=[0.04, 0.0, -0.006],
                    help="pad clearance from the cube face per posture (m; < 0 = squeeze)")
    ap.add_argument("--lift", type=float, default=0.0, help="raise the pad target (m)")
    args = ap.parse_args()
    BASE = (0.0, 0.0, args.root_z)
    chain = load_chain("l_hand")
    q = {j["name"]: 0.0 for j in chain}
    q.update({"l_shoulder_pitch": math.radians(-50), "l_shoulder_roll": math.radians(10),
              "l_elbow": math.radians(40)})
    for pitch in args.torso_pitch:
        q["torso_pitch"] = math.radians(pitch)
        for gap in args.gap:
            target = (args.cube[0], args.half + gap, args.cube[1] + args.lift)
            q, ep, en = solve(chain, "l", q, target, (0, -1, 0))
            arm = " ".join("%.2f" % math.degrees(q["l_" + n]) for n in ARM)
            print("torso_pitch %5.1f gap %+.3f: arm %s   (pad error %.1f mm, normal %.3f)"
                  % (pitch, gap, arm, ep * 1000, en))
