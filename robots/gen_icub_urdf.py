#!/usr/bin/env python3
"""Generates robots/icub.urdf and robots/icub.parts.xml from the iCub body tables.

Masses and shapes come from the thesis's body tables (Tables 6, 8, 10 and 12); joint lists and
limits from Tables 7, 9, 11 and 13; segment lengths and joint positions from the iCub's published
kinematics (DH parameters).  Run it from anywhere; it writes both files beside itself.

Frames: every link frame is parallel to root_link at the zero configuration, so a joint origin is
a pure translation and its axis states the direction of positive motion.  root_link sits at the
hip (the torso pitch axis) with x forward, y to the robot's left and z up (the ROS convention; the
iCub's own root frame is this one turned 180 degrees about z).  The right side mirrors the left
through the x-z plane: positions y -> -y, rotation axes (ax, ay, az) -> (-ax, ay, -az), so that a
positive angle means the same movement on both sides.

Standard library only.
"""

import math
import os
from dataclasses import dataclass, field

DEG = math.pi / 180.0
INERTIA_FLOOR = 2e-4  # kg m^2, see Link.inertia


# ---------------------------------------------------------------- solids


@dataclass
class Solid:
    """One rigid piece of a link: a box or a cylinder with its mass, placed in the link frame."""

    shape: str  # "box" or "cylinder"
    mass: float
    dims: tuple  # box: (x, y, z); cylinder: (radius, length)
    xyz: tuple = (0.0, 0.0, 0.0)
    axis: str = "z"  # a cylinder's long axis in the link frame
    collides: bool = True
    # A collision cylinder may be shorter than the visual one, so that neighbours that are not
    # joined by a joint do not touch at rest (ODE would push them apart forever).
    collision_length: float = None

    def rpy(self):
        if self.shape != "cylinder" or self.axis == "z":
            return (0.0, 0.0, 0.0)
        return (math.pi / 2, 0.0, 0.0) if self.axis == "y" else (0.0, math.pi / 2, 0.0)

    def principal_inertia(self):
        """Inertia about the solid's own centre along the link axes (ixx, iyy, izz)."""
        m = self.mass
        if self.shape == "box":
            x, y, z = self.dims
            return (m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12)
        r, length = self.dims
        along = m * r * r / 2
        across = m * (3 * r * r + length * length) / 12
        return tuple(along if a == self.axis else across for a in "xyz")


def box(mass, x, y, z, xyz=(0, 0, 0), collides=True):
    return Solid("box", mass, (x, y, z), xyz, collides=collides)


def cyl(mass, radius, length, xyz=(0, 0, 0), axis="z", collides=True, collision_length=None):
    return Solid("cylinder", mass, (radius, length), xyz, axis, collides, collision_length)


@dataclass
class Link:
    name: str
    solids: list
    color: str

    def mass(self):
        return sum(s.mass for s in self.solids)

    def centre_of_mass(self):
        m = self.mass()
        return tuple(sum(s.mass * s.xyz[i] for s in self.solids) / m for i in range(3))

    def inertia(self):
        """ixx ixy ixz iyy iyz izz about the centre of mass (parallel-axis theorem)."""
        c = self.centre_of_mass()
        tensor = [[0.0] * 3 for _ in range(3)]
        for s in self.solids:
            own = s.principal_inertia()
            d = [s.xyz[i] - c[i] for i in range(3)]
            d2 = sum(v * v for v in d)
            for i in range(3):
                for j in range(3):
                    shift = s.mass * ((d2 if i == j else 0.0) - d[i] * d[j])
                    tensor[i][j] += (own[i] if i == j else 0.0) + shift
        # ODE's iterative solver converges badly when a link's inertia is tiny next to its
        # neighbours' (the 0.2 kg phalanges are 6.5 mm thin): no principal moment below the floor.
        for i in range(3):
            tensor[i][i] = max(tensor[i][i], INERTIA_FLOOR)
        return (tensor[0][0], tensor[0][1], tensor[0][2], tensor[1][1], tensor[1][2], tensor[2][2])


@dataclass
class Joint:
    name: str
    parent: str
    child: str
    xyz: tuple
    axis: tuple
    lower: float  # rad
    upper: float  # rad
    effort: float  # N m
    velocity: float  # rad/s
    damping: float = 0.05


@dataclass
class Robot:
    links: list = field(default_factory=list)
    joints: list = field(default_factory=list)

    def add(self, link, joint=None):
        self.links.append(link)
        if joint is not None:
            self.joints.append(joint)


COLORS = {
    "white": (0.92, 0.92, 0.90, 1.0),
    "grey": (0.45, 0.45, 0.48, 1.0),
    "dark": (0.18, 0.18, 0.20, 1.0),
    "skin": (0.96, 0.80, 0.69, 1.0),
    "eye": (0.05, 0.05, 0.05, 1.0),
}


# ---------------------------------------------------------------- the body


def mirror(v, side):
    """Mirror a position or axis for the right side (see the module docstring)."""
    return v if side == "l" else (v[0], -v[1], v[2])


def mirror_axis(a, side):
    return a if side == "l" else (-a[0], a[1], -a[2])


def build_torso_and_head(robot):
    # Pelvis: torso 2 of the table (the widest, heaviest box), below the torso pitch axis.
    robot.add(Link("root_link", [box(3.623, 0.127, 0.176, 0.063, (0, 0, -0.0315 - 0.01))], "grey"))
    robot.add(
        Link("torso_1", [box(0.20297, 0.054, 0.13, 0.004, (0, 0, 0.016), collides=False)], "dark"),
        Joint("torso_pitch", "root_link", "torso_1", (0, 0, 0), (0, 1, 0), -10 * DEG, 70 * DEG, 48.0, 2.0, 0.5),
    )
    robot.add(
        Link("torso_2", [cyl(0.91179, 0.031, 0.097, (0, 0, 0.0), collides=False)], "grey"),
        Joint("torso_roll", "torso_1", "torso_2", (0, 0, 0.032), (-1, 0, 0), -30 * DEG, 30 * DEG, 48.0, 2.0, 0.5),
    )
    # Chest: torso 4 (the yaw drum) and torso 5 and 6 (the two chest halves).
    chest = [
        cyl(0.45165, 0.04, 0.0274, (0, 0, 0.0137), collides=False),
        box(1.8388, 0.109, 0.076, 0.118, (-0.01, 0.038, 0.0274 + 0.059 + 0.003)),
        box(1.8388, 0.109, 0.076, 0.118, (-0.01, -0.038, 0.0274 + 0.059 + 0.003)),
    ]
    robot.add(
        Link("chest", chest, "white"),
        Joint("torso_yaw", "torso_2", "chest", (0, 0, 0.018), (0, 0, 1), -50 * DEG, 50 * DEG, 24.0, 2.0, 0.5),
    )
    # chest frame is 0.05 m above the hip; the neck pitch axis 0.1933 m above it (iCub DH).
    robot.add(
        Link("neck_1", [cyl(0.28252, 0.015, 0.077, (0, 0, 0), axis="y", collides=False)], "dark"),
        Joint("neck_pitch", "chest", "neck_1", (0, 0, 0.1933), (0, -1, 0), -40 * DEG, 30 * DEG, 10.0, 3.0, 0.05),
    )
    robot.add(
        Link("neck_2", [cyl(0.1, 0.015, 0.077, (0, 0, 0), axis="x", collides=False)], "dark"),
        Joint("neck_roll", "neck_1", "neck_2", (0, 0, 0.033), (-1, 0, 0), -70 * DEG, 60 * DEG, 10.0, 3.0, 0.05),
    )
    head = [
        cyl(0.13913, 0.015, 0.06, (0, 0, 0.03), collides=False),
        box(0.1562, 0.052, 0.104, 0.002, (0.01, 0, 0.171)),  # top plate
        box(0.1562, 0.052, 0.002, 0.093, (0.01, 0.052, 0.125)),  # left side
        box(0.1562, 0.032, 0.002, 0.093, (0.0, -0.052, 0.125)),  # right side
        box(0.01, 0.032, 0.104, 0.002, (0.0, 0, 0.045)),  # chin plate
        box(0.0278, 0.025, 0.011, 0.026, (-0.02, 0, 0.11)),  # back block
        box(0.0278, 0.012, 0.02, 0.022, (0.045, 0, 0.125)),  # forehead block
    ]
    # Neck roll and neck yaw axes cross 0.033 m above neck pitch (iCub DH); the head frame is
    # that point.
    robot.add(
        Link("head", head, "white"),
        Joint("neck_yaw", "neck_2", "head", (0, 0, 0.0), (0, 0, 1), -55 * DEG, 55 * DEG, 10.0, 3.0, 0.05),
    )
    eyes_z = 0.0825
    eye_mechanism = [
        cyl(0.0059678, 0.002, 0.068, (0, 0, 0), axis="y", collides=False),
        cyl(0.11, 0.006, 0.030, (-0.01, 0, 0), axis="x", collides=False),
        cyl(0.0387, 0.006, 0.05, (-0.01, 0.034, -0.01), axis="z", collides=False),
        cyl(0.0234, 0.006, 0.030, (-0.01, 0, -0.02), axis="x", collides=False),
        cyl(0.0387, 0.006, 0.05, (-0.01, -0.034, -0.01), axis="z", collides=False),
    ]
    robot.add(
        Link("eyes_tilt_link", eye_mechanism, "dark"),
        Joint("eyes_tilt", "head", "eyes_tilt_link", (0.054 - 0.01, 0, eyes_z), (0, -1, 0),
              -35 * DEG, 15 * DEG, 2.0, 6.0, 0.002),
    )
    # Eye yaw hinges: version v and vergence g give left = v - g/2, right = v + g/2
    # (positive = gaze to the robot's left); their ranges are the sums of both motors' ranges.
    lo_v, hi_v, hi_g = -50 * DEG, 52 * DEG, 90 * DEG
    for side, sign, lower, upper in (("l", 1, lo_v - hi_g / 2, hi_v), ("r", -1, lo_v, hi_v + hi_g / 2)):
        robot.add(
            Link(f"{side}_eye", [cyl(0.0234, 0.006, 0.011, (0.0, 0, 0), axis="x", collides=False)], "eye"),
            Joint(f"{side}_eye_yaw", "eyes_tilt_link", f"{side}_eye", (0.01, sign * 0.034, 0), (0, 0, 1),
                  lower, upper, 2.0, 6.0, 0.002),
        )


SHOULDER = (0.0, 0.11, 0.05 + 0.1433)  # shoulder joint centre in root_link (left side)
# The elbow and wrist connectors are not in the tables; they weigh as much as a phalanx, since a
# much lighter body between heavy neighbours makes ODE's iterative solver sag.
CONNECTOR_MASS = 0.2
UPPER_ARM = 0.15228  # shoulder to elbow (iCub DH)
FOREARM = 0.1373  # elbow to wrist (iCub DH)


def build_arm(robot, side):
    s = side
    p = lambda v: mirror(v, s)  # noqa: E731
    a = lambda v: mirror_axis(v, s)  # noqa: E731
    robot.add(
        Link(f"{s}_shoulder_1", [cyl(0.48278, 0.031, 0.011, (0, 0, 0), axis="y", collides=False)], "grey"),
        Joint(f"{s}_shoulder_pitch", "chest", f"{s}_shoulder_1", (SHOULDER[0], p(SHOULDER)[1], SHOULDER[2] - 0.05),
              a((0, 1, 0)), -95 * DEG, 10 * DEG, 40.0, 3.0, 0.3),
    )
    robot.add(
        Link(f"{s}_shoulder_2", [cyl(0.20779, 0.03, 0.059, (0, 0, -0.0), axis="x", collides=False)], "grey"),
        Joint(f"{s}_shoulder_roll", f"{s}_shoulder_1", f"{s}_shoulder_2", (0, 0, 0), a((1, 0, 0)),
              0 * DEG, 160.8 * DEG, 40.0, 3.0, 0.3),
    )
    robot.add(
        Link(f"{s}_upper_arm",
             [cyl(1.1584, 0.026, 0.156, (0, 0, -UPPER_ARM / 2), collision_length=0.156 - 0.07)], "white"),
        Joint(f"{s}_shoulder_yaw", f"{s}_shoulder_2", f"{s}_upper_arm", (0, 0, 0), a((0, 0, -1)),
              -37 * DEG, 80 * DEG, 20.0, 3.0, 0.2),
    )
    # Two connector links (CONNECTOR_MASS each, not in the tables) carry the elbow's and the wrist's
    # second hinge: one body cannot hang on two hinges in a chain.
    robot.add(
        Link(f"{s}_elbow_1", [cyl(CONNECTOR_MASS, 0.02, 0.02, (0, 0, 0), axis="y", collides=False)], "grey"),
        Joint(f"{s}_elbow", f"{s}_upper_arm", f"{s}_elbow_1", (0, 0, -UPPER_ARM), (0, -1, 0),
              15.5 * DEG, 106 * DEG, 20.0, 3.0, 0.2),
    )
    robot.add(
        Link(f"{s}_forearm",
             [cyl(0.48774, 0.02, 0.14, (0, 0, -FOREARM / 2), collision_length=0.14 - 0.06)], "white"),
        Joint(f"{s}_wrist_prosup", f"{s}_elbow_1", f"{s}_forearm", (0, 0, 0), a((0, 0, -1)),
              -90 * DEG, 90 * DEG, 6.0, 4.0, 0.05),
    )
    robot.add(
        Link(f"{s}_wrist_1", [cyl(CONNECTOR_MASS, 0.01, 0.02, (0, 0, 0), axis="x", collides=False)], "grey"),
        Joint(f"{s}_wrist_pitch", f"{s}_forearm", f"{s}_wrist_1", (0, 0, -FOREARM), a((1, 0, 0)),
              -90 * DEG, 0 * DEG, 6.0, 4.0, 0.05),
    )
    build_hand(robot, s)


PALM = (0.065, 0.024, 0.069)  # length along the fingers, thickness, width (thesis palm box)
FINGERS = {  # name: (x of the finger on the palm, phalanx lengths 1..3)
    "index": (0.0225, (0.026, 0.022, 0.02)),
    "middle": (0.0075, (0.028, 0.024, 0.02)),
    "ring": (-0.0075, (0.026, 0.022, 0.02)),
    "little": (-0.0225, (0.022, 0.019, 0.02)),
}
ADDUCTION_GAIN = {"index": 1 / 3, "ring": -1 / 3, "little": -2 / 3}  # middle does not spread
PHALANX_RADIUS = 0.0065
# The tables give 0.2 kg for every finger cylinder: 75 t/m^3 for a 6.5 mm x 2 cm cylinder, 3.8 kg
# of fingers per hand and a 35 kg robot where the thesis says 20.3 kg. With it ODE's QuickStep
# cannot hold the arms (they sag by degrees). A tenth of it gives a 0.57 kg hand, near the real one.
PHALANX_MASS = 0.02
FINGER_EFFORT = 3.0
THUMB_ROOT_ACROSS = 0.015  # m from the palm's middle towards the index side
THUMB_ROOT_FROM_WRIST = 0.0075  # m from the wrist end of the palm
FINGER_SPEED = 6.0


def build_hand(robot, s):
    a = lambda v: mirror_axis(v, s)  # noqa: E731
    p = lambda v: mirror(v, s)  # noqa: E731
    length, thickness, width = PALM
    palm_bottom = -0.0025 - length
    base_len = 0.012
    solids = [box(0.19099, width, thickness, length, (0, 0, palm_bottom + length / 2))]
    # The middle finger's base does not spread: it is part of the palm.
    solids.append(cyl(PHALANX_MASS, PHALANX_RADIUS, base_len, (FINGERS["middle"][0], 0, palm_bottom - base_len / 2),
                      collides=False))
    robot.add(
        Link(f"{s}_hand", solids, "skin"),
        Joint(f"{s}_wrist_yaw", f"{s}_wrist_1", f"{s}_hand", (0, 0, 0), (0, -1, 0),
              -20 * DEG, 40 * DEG, 6.0, 4.0, 0.05),
    )
    flex_axis = a((-1, 0, 0))  # positive curls the fingers towards the palm
    for finger, (x, lengths) in FINGERS.items():
        parent = f"{s}_hand"
        if finger != "middle":
            gain = ADDUCTION_GAIN[finger]
            lo, hi = sorted((0.0, gain * 60 * DEG))
            robot.add(
                Link(f"{s}_{finger}_0",
                     [cyl(PHALANX_MASS, PHALANX_RADIUS, base_len, (0, 0, -base_len / 2), collides=False)], "skin"),
                Joint(f"{s}_{finger}_add", parent, f"{s}_{finger}_0", (x, 0, palm_bottom), (0, -1, 0),
                      lo, hi, FINGER_EFFORT, FINGER_SPEED, 0.01),
            )
            parent = f"{s}_{finger}_0"
            at = (0, 0, -base_len)
        else:
            at = (x, 0, palm_bottom - base_len)
        for k, seg in enumerate(lengths, start=1):
            upper = 90 * DEG
            robot.add(
                Link(f"{s}_{finger}_{k}",
                     [cyl(PHALANX_MASS, PHALANX_RADIUS, seg, (0, 0, -seg / 2),
                          collision_length=seg - 2 * PHALANX_RADIUS * 0.5)], "skin"),
                Joint(f"{s}_{finger}_{k}", parent, f"{s}_{finger}_{k}", at, flex_axis, 0.0, upper,
                      FINGER_EFFORT, FINGER_SPEED, 0.01),
            )
            parent = f"{s}_{finger}_{k}"
            at = (0, 0, -seg)
    # Thumb: at the base of the palm (the wrist end, on the index side), lying across the palm
    # when open; opposition turns it about the palm's long axis out of the palm face, and flexion
    # then curls it towards the fingertips, so that thumb and fingers squeeze an object under
    # the palm between them (an object placed there is held, not only pushed towards the wrist).
    thumb_root = p((THUMB_ROOT_ACROSS, -thickness / 4, palm_bottom + length - THUMB_ROOT_FROM_WRIST))
    thumb = ((0.026, 10 * DEG, 90 * DEG, a((0, 0, -1)), "oppose"),
             (0.022, 0.0, 90 * DEG, (0, 1, 0), "2"),
             (0.016, 0.0, 90 * DEG, (0, 1, 0), "3"))
    parent, at = f"{s}_hand", thumb_root
    for k, (seg, lo, hi, axis, joint_suffix) in enumerate(thumb, start=1):
        robot.add(
            Link(f"{s}_thumb_{k}",
                 [cyl(PHALANX_MASS, PHALANX_RADIUS, seg, (seg / 2, 0, 0), axis="x",
                      collision_length=seg - PHALANX_RADIUS * 0.5 * (1 if k > 1 else 2))], "skin"),
            Joint(f"{s}_thumb_{joint_suffix}", parent, f"{s}_thumb_{k}", at, axis, lo, hi,
                  FINGER_EFFORT, FINGER_SPEED, 0.01),
        )
        parent, at = f"{s}_thumb_{k}", (seg, 0, 0)


HIP = (0.0, 0.0681, -0.1199)  # hip joint centre in root_link (left side; iCub leg DH)
THIGH = 0.2236
SHANK = 0.213
ANKLE_TO_SOLE = 0.041


def build_leg(robot, s):
    a = lambda v: mirror_axis(v, s)  # noqa: E731
    p = lambda v: mirror(v, s)  # noqa: E731
    robot.add(
        Link(f"{s}_hip_1", [cyl(1.5304, 0.031, 0.075, (0, 0, 0), axis="y", collides=False)], "grey"),
        Joint(f"{s}_hip_pitch", "root_link", f"{s}_hip_1", p(HIP), (0, -1, 0), -30 * DEG, 90 * DEG, 60.0, 2.0, 0.5),
    )
    robot.add(
        Link(f"{s}_hip_2", [cyl(0.32708, 0.038, 0.013, (0, 0, 0), axis="x", collides=False)], "grey"),
        Joint(f"{s}_hip_roll", f"{s}_hip_1", f"{s}_hip_2", (0, 0, 0), a((1, 0, 0)), 0 * DEG, 90 * DEG, 60.0, 2.0, 0.5),
    )
    robot.add(
        Link(f"{s}_upper_leg", [cyl(1.5304, 0.034, 0.224, (0, 0, -THIGH / 2), collision_length=0.224 - 0.09)],
             "white"),
        Joint(f"{s}_hip_yaw", f"{s}_hip_2", f"{s}_upper_leg", (0, 0, 0), a((0, 0, -1)),
              -80 * DEG, 78 * DEG, 40.0, 2.0, 0.3),
    )
    shank = [
        cyl(0.79206, 0.0315, 0.077, (0, 0, 0), axis="y", collides=False),  # the knee drum
        cyl(0.95262, 0.0315, 0.213, (0, 0, -SHANK / 2), collision_length=0.213 - 0.09),
    ]
    robot.add(
        Link(f"{s}_lower_leg", shank, "white"),
        Joint(f"{s}_knee", f"{s}_upper_leg", f"{s}_lower_leg", (0, 0, -THIGH), (0, -1, 0),
              -125 * DEG, 15 * DEG, 40.0, 2.0, 0.3),
    )
    robot.add(
        Link(f"{s}_ankle_1", [cyl(0.59285, 0.027, 0.095, (0, 0, 0), axis="y", collides=False)], "grey"),
        Joint(f"{s}_ankle_pitch", f"{s}_lower_leg", f"{s}_ankle_1", (0, 0, -SHANK), (0, -1, 0),
              -20 * DEG, 44 * DEG, 30.0, 2.0, 0.2),
    )
    foot = [
        cyl(0.14801, 0.0245, 0.063, (0, 0, 0), axis="x", collides=False),
        box(0.08185, 0.13, 0.054, 0.004, (0.03, 0, -ANKLE_TO_SOLE + 0.002)),
    ]
    robot.add(
        Link(f"{s}_foot", foot, "white"),
        Joint(f"{s}_ankle_roll", f"{s}_ankle_1", f"{s}_foot", (0, 0, 0), a((1, 0, 0)),
              -22 * DEG, 22 * DEG, 20.0, 2.0, 0.2),
    )


def build_robot():
    robot = Robot()
    build_torso_and_head(robot)
    for side in ("l", "r"):
        build_arm(robot, side)
    for side in ("l", "r"):
        build_leg(robot, side)
    return robot


# ---------------------------------------------------------------- writing


def fmt(values):
    return " ".join(f"{v:.6g}" if abs(v) > 1e-12 else "0" for v in values)


def urdf_text(robot):
    out = ['<?xml version="1.0"?>',
           "<!-- Generated by robots/gen_icub_urdf.py from the iCub body tables; edit the script. -->",
           '<robot name="icub">']
    for name, rgba in COLORS.items():
        out.append(f'  <material name="{name}"><color rgba="{fmt(rgba)}"/></material>')
    for link in robot.links:
        out.append(f'  <link name="{link.name}">')
        ixx, ixy, ixz, iyy, iyz, izz = link.inertia()
        out.append("    <inertial>")
        out.append(f'      <origin xyz="{fmt(link.centre_of_mass())}" rpy="0 0 0"/>')
        out.append(f'      <mass value="{link.mass():.6g}"/>')
        out.append(f'      <inertia ixx="{ixx:.6g}" ixy="{ixy:.6g}" ixz="{ixz:.6g}" '
                   f'iyy="{iyy:.6g}" iyz="{iyz:.6g}" izz="{izz:.6g}"/>')
        out.append("    </inertial>")
        for solid in link.solids:
            out += geometry_text("visual", solid, solid.dims, link.color)
        for solid in link.solids:
            if not solid.collides:
                continue
            dims = solid.dims
            if solid.collision_length is not None:
                dims = (dims[0], solid.collision_length)
            out += geometry_text("collision", solid, dims, None)
        out.append("  </link>")
    for j in robot.joints:
        out.append(f'  <joint name="{j.name}" type="revolute">')
        out.append(f'    <parent link="{j.parent}"/>')
        out.append(f'    <child link="{j.child}"/>')
        out.append(f'    <origin xyz="{fmt(j.xyz)}" rpy="0 0 0"/>')
        out.append(f'    <axis xyz="{fmt(j.axis)}"/>')
        out.append(f'    <limit lower="{j.lower:.6f}" upper="{j.upper:.6f}" effort="{j.effort:g}" '
                   f'velocity="{j.velocity:g}"/>')
        out.append(f'    <dynamics damping="{j.damping:g}" friction="0"/>')
        out.append("  </joint>")
    out.append("</robot>")
    return "\n".join(out) + "\n"


def geometry_text(kind, solid, dims, color):
    if solid.shape == "box":
        geom = f'<box size="{fmt(dims)}"/>'
    else:
        geom = f'<cylinder radius="{dims[0]:.6g}" length="{dims[1]:.6g}"/>'
    lines = [f"    <{kind}>", f'      <origin xyz="{fmt(solid.xyz)}" rpy="{fmt(solid.rpy())}"/>',
             f"      <geometry>{geom}</geometry>"]
    if color is not None:
        lines.append(f'      <material name="{color}"/>')
    lines.append(f"    </{kind}>")
    return lines


# ---------------------------------------------------------------- the part map


def single(name, joint):
    return f'    <motor name="{name}" joint="{joint}"/>'


def coupled(name, lower_deg, upper_deg, drives):
    inner = "".join(f'<drive joint="{j}" gain="{g:.6g}"/>' for j, g in drives)
    return (f'    <motor name="{name}" lower="{lower_deg * DEG:.6f}" upper="{upper_deg * DEG:.6f}">'
            f"{inner}</motor>")


def arm_motors(s):
    m = [single(f"{s}_{n}", f"{s}_{n}") for n in
         ("shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow", "wrist_prosup", "wrist_pitch", "wrist_yaw")]
    m.append(coupled(f"{s}_hand_finger", 0, 60,
                     [(f"{s}_{f}_add", g) for f, g in ADDUCTION_GAIN.items()]))
    m.append(single(f"{s}_thumb_oppose", f"{s}_thumb_oppose"))
    m.append(single(f"{s}_thumb_proximal", f"{s}_thumb_2"))
    m.append(coupled(f"{s}_thumb_distal", 0, 180, [(f"{s}_thumb_3", 0.5)]))
    for finger in ("index", "middle"):
        m.append(single(f"{s}_{finger}_proximal", f"{s}_{finger}_1"))
        m.append(coupled(f"{s}_{finger}_distal", 0, 180, [(f"{s}_{finger}_2", 0.5), (f"{s}_{finger}_3", 0.5)]))
    m.append(coupled(f"{s}_pinky", 0, 270,
                     [(f"{s}_{f}_{k}", 1 / 3) for f in ("ring", "little") for k in (1, 2, 3)]))
    return m


def parts_text():
    side_name = {"l": "left", "r": "right"}
    out = ['<?xml version="1.0"?>',
           "<!-- Generated by robots/gen_icub_urdf.py; limits in radians; joint = gain * motor. -->",
           '<parts robot="icub">', '  <part name="head">']
    out += [single(n, n) for n in ("neck_pitch", "neck_roll", "neck_yaw")]
    out.append(single("eyes_tilt", "eyes_tilt"))
    out.append(coupled("eyes_version", -50, 52, [("l_eye_yaw", 1), ("r_eye_yaw", 1)]))
    out.append(coupled("eyes_vergence", 0, 90, [("l_eye_yaw", -0.5), ("r_eye_yaw", 0.5)]))
    out += ["  </part>", '  <part name="torso">']
    out += [single(n, n) for n in ("torso_yaw", "torso_roll", "torso_pitch")]
    out.append("  </part>")
    for s in ("l", "r"):
        out.append(f'  <part name="{side_name[s]}_arm">')
        out += arm_motors(s)
        out.append("  </part>")
    for s in ("l", "r"):
        out.append(f'  <part name="{side_name[s]}_leg">')
        out += [single(f"{s}_{n}", f"{s}_{n}") for n in
                ("hip_pitch", "hip_roll", "hip_yaw", "knee", "ankle_pitch", "ankle_roll")]
        out.append("  </part>")
    palm_centre = -0.0025 - PALM[0] / 2
    for s in ("l", "r"):
        side = side_name[s]
        facing = -1 if s == "l" else 1  # the palm faces the body
        out.append(f'  <sensor name="{side}_palm" type="touch" link="{s}_hand" '
                   f'xyz="0 {facing * PALM[1] / 2:.4g} {palm_centre:.4g}" rpy="0 0 0"/>')
        for finger, (_, lengths) in FINGERS.items():
            out.append(f'  <sensor name="{side}_{finger}" type="touch" link="{s}_{finger}_3" '
                       f'xyz="0 0 {-lengths[2]:.4g}" rpy="0 0 0"/>')
        out.append(f'  <sensor name="{side}_thumb" type="touch" link="{s}_thumb_3" xyz="0.016 0 0" rpy="0 0 0"/>')
    # Camera frames: z forward (link x), x right (link -y), y down (link -z).
    for s in ("l", "r"):
        out.append(f'  <sensor name="{side_name[s]}_eye" type="camera" link="{s}_eye" '
                   f'xyz="0.0055 0 0" rpy="-1.570796 0 -1.570796"/>')
    out.append('  <sensor name="imu" type="imu" link="head" xyz="0.0 0 0.16" rpy="0 0 0"/>')
    out.append("</parts>")
    return "\n".join(out) + "\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    robot = build_robot()
    with open(os.path.join(here, "icub.urdf"), "w", encoding="utf-8") as f:
        f.write(urdf_text(robot))
    with open(os.path.join(here, "icub.parts.xml"), "w", encoding="utf-8") as f:
        f.write(parts_text())
    total = sum(link.mass() for link in robot.links)
    print(f"icub.urdf: {len(robot.links)} links, {len(robot.joints)} joints, {total:.3f} kg")


if __name__ == "__main__":
    main()
