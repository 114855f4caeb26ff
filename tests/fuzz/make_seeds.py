#!/usr/bin/env python3
"""Writes the seed corpora of the libFuzzer targets in tests/fuzz/corpus/.

The binary targets (ik_solve, ik_behavior, ik_motion, ik_swing_twist) read
their input with FuzzReader (fuzz_input.h); these seeds spell out meaningful
cases in that encoding, in the order each fuzzer reads. The text targets get
small hand-written inputs. Deterministic: rerun after changing a reader and
commit what it writes (seed-* files only; crash-* regression inputs are kept).

  python3 tests/fuzz/make_seeds.py
"""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")


def B(v):
    """One byte."""
    return bytes([v & 0xFF])


def D(x):
    """A double, bit for bit (the tag byte 0 selects the raw encoding)."""
    return b"\x00" + struct.pack("<d", x)


def U32(v):
    return struct.pack("<I", v)


def write(target, name, data):
    folder = os.path.join(CORPUS, target)
    os.makedirs(folder, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(folder, "seed-" + name), "wb") as f:
        f.write(data)


def clear_seeds(target):
    folder = os.path.join(CORPUS, target)
    if not os.path.isdir(folder):
        return
    for f in os.listdir(folder):
        if f.startswith("seed-"):
            os.remove(os.path.join(folder, f))


# --------------------------------------------------------------- ik_solve

RIGHT_ARM, LEFT_ARM, RIGHT_LEG, LEFT_LEG = 0, 1, 2, 3


def limb(kind, lengths=None, offset=None, limits=None):
    out = B(kind)
    out += B(1) + D(lengths[0]) + D(lengths[1]) if lengths else B(0)
    out += B(1) + b"".join(D(x) for x in offset) if offset else B(0)
    if limits:  # all ten numbers: base rx ry, twist min max, flex min max, mid min max, end rx ry
        mask = 0xFF  # bit i % 8 set for every i
        out += B(1) + B(mask) + b"".join(D(x) for x in limits)
    else:
        out += B(0)
    return out


def goal_fk(config, effector=False, orientation=True):
    flags = 0 if orientation else 1
    return B(1) + b"".join(D(x) for x in config) + B(1 if effector else 0) + B(flags)


def goal_at(mode, values, quat=None, has_orientation=True, for_effector=False):
    out = B(mode) + b"".join(D(x) for x in values)
    if quat is None:
        out += B(0)  # identity
    elif quat == "any":
        out += B(2) + D(1.0) + D(0.5) + D(0.0) + D(0.0)  # not unit
    else:
        out += B(1) + b"".join(D(x) for x in quat)
    flags = (0 if has_orientation else 1) | (2 if for_effector else 0)
    return out + B(flags)


def solve_tail(swivel, check_limits=True, closest=False, search=None, band=(2.0, 0.1), predicate=True,
               probes=(0.25, 0.5, 0.75, 0.9), config=(0.1, 0.2, 0.3, 1.0, 0.1, 0.1, 0.1)):
    out = D(swivel) + B((0 if check_limits else 1) | (2 if closest else 0))
    if search is None:
        out += B(0)
    else:
        mask, fields = search
        out += B(mask) + b"".join(D(x) if isinstance(x, float) else x for x in fields)
    out += D(band[0]) + D(band[1]) + B(1 if predicate else 0)
    out += b"".join(D(p) for p in probes)
    out += b"".join(D(x) for x in config)
    return out


def solve_seeds():
    t = "ik_solve"
    clear_seeds(t)
    # A reachable right-arm pose with orientation, searched with a predicate.
    write(t, "arm-fk-orientation",
          limb(RIGHT_ARM) + goal_fk([0.3, 0.5, 0.2, 1.2, 0.3, 0.1, -0.2]) + solve_tail(0.6))
    # Position only, the paper's default search.
    write(t, "arm-position-only",
          limb(RIGHT_ARM) + goal_at(0, [0.55, -0.35, 0.5], has_orientation=False) + solve_tail(0.5))
    # A leg goal for the effector (sole), from forward kinematics.
    write(t, "leg-effector-fk",
          limb(RIGHT_LEG, offset=[0.05, 0.0, 0.08]) +
          goal_fk([0.2, 0.1, 0.0, 0.8, 0.0, 0.1, 0.0], effector=True) + solve_tail(1.5))
    write(t, "left-leg-position",
          limb(LEFT_LEG) + goal_at(0, [0.1, 0.05, 0.9], has_orientation=False) + solve_tail(1.6))
    # Fully extended, a few ulps out, with the closest pose.
    write(t, "arm-full-extension",
          limb(RIGHT_ARM) + goal_at(3, [0.3, -0.4, 0.8, 1e-12], quat=[0.9, 0.1, 0.3, 0.2]) +
          solve_tail(0.4, closest=True))
    # Folded (|upper - lower|), and near.
    write(t, "arm-fold",
          limb(RIGHT_ARM) + goal_at(4, [0.2, 0.3, 0.9, -1e-12], has_orientation=False) +
          solve_tail(0.2, closest=True))
    # On the swivel singularity (the base y axis) and at the base.
    write(t, "arm-on-y-axis",
          limb(RIGHT_ARM) + goal_at(2, [0.0, -0.8, 0.0], has_orientation=False) + solve_tail(0.5))
    write(t, "arm-near-y-axis",
          limb(RIGHT_ARM) + goal_at(2, [1e-9, 0.7, -1e-9], has_orientation=False) + solve_tail(0.5))
    write(t, "arm-at-base", limb(RIGHT_ARM) + goal_at(5, [0.0, 0.0, 0.0]) + solve_tail(0.5))
    # Far out of reach; near the reach bound from inside.
    write(t, "arm-unreachable-far",
          limb(RIGHT_ARM) + goal_at(0, [0.0, 0.0, 2.0], has_orientation=False) +
          solve_tail(0.5, closest=True))
    # Unusual lengths and narrow limits: the search runs out of candidates.
    write(t, "custom-limb-narrow-limits",
          limb(LEFT_ARM, lengths=[0.001, 0.5],
               limits=[0.3, 0.2, -0.1, 0.1, 0.0, 0.5, -0.2, 0.2, 0.1, 0.1]) +
          goal_fk([0.1, 0.1, 0.0, 0.3, 0.0, 0.0, 0.0]) +
          solve_tail(0.1, search=(0x3F, [0.1, -0.5, 0.5, 0.01, 0.001, U32(42)])))  # max_tests 40
    # A non-unit quaternion: invalid input.
    write(t, "non-unit-quaternion", limb(RIGHT_ARM) + goal_at(0, [0.5, 0.0, 0.5], quat="any") +
          solve_tail(0.5))
    # Limits off, a swivel far outside the range.
    write(t, "no-limits-big-swivel",
          limb(RIGHT_ARM) + goal_fk([1.0, -0.5, 0.7, 2.0, 1.0, 0.5, 0.5]) +
          solve_tail(40.0, check_limits=False))


# ------------------------------------------------------------ ik_behavior

def posture(values, mask=0x0F):
    """values: per joint (translation 3, ball 3, euler2 2, hinge 1) when set."""
    sizes = [3, 3, 2, 1]
    out = B(mask)
    k = 0
    for j in range(4):
        if mask >> j & 1:
            out += b"".join(D(x) for x in values[k:k + sizes[j]])
            k += sizes[j]
    return out


def add(sx, sy, values, mask=0x0F, swivel=None):
    out = B(0) + D(sx) + D(sy) + posture(values, mask)
    out += B(1 if swivel else 0)
    sw = swivel or (0.5, -0.2, 2.0)
    return out + b"".join(D(x) for x in sw)


def remove(index):
    return B(2) + B(0) + B(index)


def move(index, sx, sy):
    return B(3) + B(0) + B(index) + D(sx) + D(sy)


def set_swivel(index, sw):
    return B(5) + B(0) + B(index) + B(0) + b"".join(D(x) for x in sw)


def evaluate(sx, sy, edge=None):
    out = B(6) + B(0) + D(sx) + D(sy)
    if edge:
        a, b, f = edge
        out += B(1) + B(a) + B(b) + D(f)
    else:
        out += B(0)
    return out


def behavior_head(rx=1.7, ry=1.9, margin=0.35):
    neutral = [0.0] * 9
    return D(rx) + D(ry) + b"".join(D(x) for x in neutral) + B(0) + D(margin) + B(0)


def helpers():
    # weight kind quadratic, defaults; d; u; right weight; blend weights; a posture.
    return (B(0) + B(0) + B(0) + B(0) + D(0.4) + B(0) + D(0.7) + D(0.2) + D(0.5) + D(0.3) +
            posture([0.1] * 9))


def behavior_seeds():
    t = "ik_behavior"
    clear_seeds(t)
    lean = [0.0, -0.02, -0.03, 0.0, 0.1, 0.05, 0.3, 0.0, 0.2]
    side = [0.0, 0.0, 0.0, 0.05, 0.0, 0.0, 0.1, 0.0, -0.1]
    # The paper's kind of behavior: keys around the swing plane, edits, queries.
    paper = (behavior_head() + add(0, 0, [0.0] * 9) + add(0, 1.57, lean) +
             add(1.3, 0, side) + add(-1.3, 0, side, mask=0x06) + add(0.9, 1.0, lean, swivel=(0.8, 0.0, 1.5)) +
             evaluate(0.2, 0.4) + evaluate(0.0, 1.57) + evaluate(0.65, 0.5, edge=(4, 5, 0.5)) +
             evaluate(5.0, -5.0) + move(6, 1.2, 0.1) + evaluate(1.0, 0.2) + remove(5) +
             evaluate(0.1, 0.8) + set_swivel(4, (0.2, -0.1, 0.4)) + evaluate(-0.1, -0.1) +
             D(0.3) + D(0.3) + helpers())
    write(t, "paper-keys-edits", paper)
    # Collinear keys along y, then a query on the edges between them.
    line = behavior_head(1.0, 1.0, 0.2)
    for i in range(5):
        line += add(0.0, -0.8 + 0.4 * i, [0.1 * i] * 9)
    line += evaluate(0.0, 0.1) + evaluate(0.0, -0.2, edge=(4, 5, 0.25)) + remove(6) + evaluate(0.0, 0.0)
    write(t, "collinear-keys", line + D(0.0) + D(0.0) + helpers())
    # A grid: many co-circular quadruples (Delaunay ties), then removals.
    grid = behavior_head(1.2, 1.2, 0.3)
    for i in range(3):
        for j in range(3):
            grid += add(-0.6 + 0.6 * i, -0.6 + 0.6 * j, [0.05 * (i + j)] * 9)
    grid += evaluate(0.3, 0.3) + remove(8) + remove(6) + evaluate(0.0, 0.0) + move(9, 0.0, 0.0)
    grid += evaluate(0.31, -0.29)
    write(t, "grid-cocircular", grid + D(0.5) + D(-0.5) + helpers())
    # Bad inputs: NaN swing and posture, a key outside the frame, frame-key edits.
    bad = (behavior_head() + add(float("nan"), 0.0, [0.0] * 9) + add(0.1, 0.1, [float("inf")] + [0.0] * 8) +
           add(9.0, 0.0, [0.0] * 9) + B(2) + B(0) + B(0) + move(1, 0.1, 0.1) +
           evaluate(float("nan"), 0.0) + D(float("inf")) + D(0.0) + helpers())
    write(t, "bad-inputs", bad)


# -------------------------------------------------------------- ik_motion

def position(p):
    return b"".join(D(x) for x in p)


def orientation(q=None):
    if q is None:
        return B(0)
    return B(2) + b"".join(D(x) for x in q)


def law(fields=None):
    if fields is None:
        return B(0)
    return B(0x0F) + b"".join(D(x) for x in fields)


def start(t0, p0, p1, duration=None, fitts=None, q0=None, q1=None, samples=(0.25, 0.5, 0.9)):
    out = B(0) + D(t0) + position(p0) + position(p1) + orientation(q0) + orientation(q1)
    out += B(1 if fitts else 0) + law(fitts if fitts else None) + D(duration if duration else 0.5)
    return out + b"".join(D(s) for s in samples)


def retarget(frac, p1, duration=None, fitts=None, q1=None, samples=(0.1, 0.6, 1.1)):
    out = B(2) + D(frac) + position(p1) + orientation(q1)
    out += B(1 if fitts else 0) + law(fitts if fitts else None) + D(duration if duration else 0.5)
    return out + b"".join(D(s) for s in samples)


def evaluate_motion(t, fitts=(0.25, 0.15, 0.02, 0.15), d=0.4):
    return B(4) + D(t) + law(fitts) + D(d)


def motion_seeds():
    t = "ik_motion"
    clear_seeds(t)
    q = [math.cos(0.4), 0.0, math.sin(0.4), 0.0]
    write(t, "reach-and-retarget",
          start(0.0, [0.2, 1.0, 0.3], [-0.3, 1.3, 0.5], duration=1.0, q1=q) +
          retarget(0.4, [0.1, 0.9, 0.6], duration=0.8) + evaluate_motion(0.5) +
          retarget(0.95, [0.0, 1.0, 0.4], fitts=(0.25, 0.15, 0.02, 0.15)) + evaluate_motion(3.0))
    write(t, "fitts-start",
          start(2.0, [0.0, 0.0, 0.0], [0.5, 0.0, 0.0], fitts=(0.1, 0.2, 0.01, 0.2)) +
          evaluate_motion(1.0, fitts=(0.0, 0.0, 1e-3, 1e-3), d=1e3))
    # Many retargets in quick succession (continuity is checked at each).
    rapid = start(0.0, [0.0, 1.0, 0.0], [0.4, 1.0, 0.2], duration=0.5)
    for i in range(6):
        rapid += retarget(0.1 + 0.1 * i, [0.3 * math.cos(i), 1.0, 0.3 * math.sin(i)], duration=0.4,
                          q1=[math.cos(0.2 * i), math.sin(0.2 * i), 0.0, 0.0])
    write(t, "rapid-retargets", rapid)
    # Bad: NaN time, a negative duration, a non-unit start orientation. A
    # refused Start reads no sample times.
    write(t, "bad-inputs",
          start(float("nan"), [0, 0, 0], [1, 0, 0], duration=1.0, samples=()) +
          start(0.0, [0, 0, 0], [1, 0, 0], duration=-1.0, samples=()) +
          B(0) + D(0.0) + position([0, 0, 0]) + position([1, 0, 0]) + B(1) + D(2.0) + D(0.0) +
          D(0.0) + D(0.0) + B(0) + B(0) + B(0) + D(1.0) + evaluate_motion(float("inf")))


# --------------------------------------------------------- ik_swing_twist

def swing_twist_seed(r, mode, extra, kind=0, mask=0, limit_fields=(), config=(0.3,) * 7,
                     target=(0.3, -0.2, 0.9), points=None, near_collinear=None):
    out = b"".join(D(x) for x in r) + B(mode) + extra
    out += B(kind) + B(mask & 0xFF) + B(mask >> 8) + b"".join(D(x) for x in limit_fields)
    out += b"".join(D(x) for x in config) + b"".join(D(x) for x in target)
    pts = points or [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.6, 0.6)]
    out += b"".join(D(x) + D(y) for x, y in pts)
    if near_collinear:
        f1, f2 = near_collinear
        out += B(1) + D(f1) + (B(1) + D(f2) if f2 is not None else B(0))
    else:
        out += B(0)
    return out


def swing_twist_seeds():
    t = "ik_swing_twist"
    clear_seeds(t)
    write(t, "expmap", swing_twist_seed((0.3, -0.4, 1.2), 0, b""))
    # A swing within 1e-7 of pi, the singularity.
    write(t, "near-pi", swing_twist_seed((0.7, 0.0, 0.0), 1, D(1e-7) + D(0.5)))
    write(t, "exactly-pi", swing_twist_seed((0.0, 0.0, 0.0), 1, D(0.0) + D(-2.0)))
    # A quaternion given by its components, a limit set with a tiny ellipse.
    write(t, "components-tiny-ellipse",
          swing_twist_seed((0.0, 0.0, 0.0), 2, D(0.0) + D(1.0) + D(0.0) + D(1e-9), kind=1,
                           mask=0x003, limit_fields=(1e-300, 0.5), config=(-3.0, 5e-4, 0, 0, 0, 0, 0)))
    write(t, "predicates-collinear",
          swing_twist_seed((1.0, 1.0, 1.0), 0, b"", target=(0.0, 0.0, -1.0),
                           points=[(0.1, 0.2), (0.7, -0.3), (0.0, 0.0), (0.2, 0.1)],
                           near_collinear=(0.3, 1.7)))


# ----------------------------------------------------------------- ik_csv

CSV_HEADER = "x,y,z,qw,qx,qy,qz,swivel\n"


def csv_seeds():
    t = "ik_csv"
    clear_seeds(t)
    example = open(os.path.join(HERE, "..", "..", "resources", "goals", "example.csv")).read()
    write(t, "example-defaults", "\n" + example)
    write(t, "left-arm-closest", "--limb left-arm --closest\n" + example)
    write(t, "right-leg-no-limits",
          "--limb=right-leg --no-limits\n" + CSV_HEADER + "0.1,0.05,0.8,,,,,\n0,0,0.86,1,0,0,0,1.5\n")
    write(t, "search-options",
          "--max-tests 3 --no-intervals --initial 10deg --min -5deg --max 20deg --step 0.01 --growth 1deg\n" +
          CSV_HEADER + "0.3,-0.3,0.3,,,,,\n0.3,-0.3,0.3,0.7071,0,0.7071,0,\n")
    write(t, "lengths", "--upper 1e-3 --lower 2.5\n" + CSV_HEADER + "0,0,2.501,,,,,0\n0,1,0,,,,,\n")
    write(t, "crlf-bom-blank",
          b"\n\r\n\xef\xbb\xbf x , y,z,qw,qx,qy,qz,swivel\r\n\r\n 0.3 ,\t0.1,0.2,,,,,\r\n   \r\n")
    write(t, "malformed-rows",
          "\n" + CSV_HEADER + "0.3,0.1\nnan,0,0,,,,,\n1e999,0,0,,,,,\n+-1,0,0,,,,,\n0,0,0,1,0,0,,\n"
          "0.2,0.2,0.2,2,0,0,0,\n0.2,0.2,0.2,,,,,1,extra\n,,,,,,,\n")
    write(t, "bad-header", "\nx,y,z\n0,0,0\n")
    write(t, "bad-option", "--limb octopus\n" + CSV_HEADER)


# ------------------------------------------------------------ XML targets

BUILTIN_SCENE = """<?xml version="1.0"?>
<scene version="1" name="fuzz-seed">
  <character name="hero" asset="builtin:default">
    <behavior arm="right" file="${resources}/behaviors/normal.xml"/>
  </character>
  <obstacles>
    <box name="table" position="0 0.7 0.6" half-extents="0.5 0.05 0.3"/>
    <sphere name="ball" position="-0.4 1.2 0.4" radius="0.08"/>
    <capsule name="pole" position="0.5 1.0 0.3" radius="0.04" half-length="0.5"/>
  </obstacles>
  <tasks>
    <reach character="hero" hand="right" position="-0.2 1.0 0.5" start="0.1" duration="0.5"/>
    <reach character="hero" hand="left" position="0.3 1.1 0.4" start="0.3" duration="0.4" hold="0.2"/>
    <reach character="hero" hand="right" position="-0.4 1.25 0.4" start="0.8"/>
    <reach character="hero" hand="right" position="-3 1 0" start="1.2" duration="0.3"/>
  </tasks>
</scene>
"""

INLINE_BEHAVIOR_SCENE = """<scene version="1" name="inline" angles="degrees">
  <character name="a" asset="builtin:default">
    <behavior arm="right" name="tiny" angles="degrees">
      <layout>
        <joint name="spine_01" type="ball"/>
        <joint name="clavicle_r" type="ball"/>
      </layout>
      <key swing="0 0"><joint name="spine_01" values="0 0 0"/></key>
      <key swing="0 90"><joint name="spine_01" values="0 10 5"/><joint name="clavicle_r" values="0 8 0"/></key>
      <key swing="60 30" ><joint name="spine_01" values="5 5 0"/></key>
    </behavior>
  </character>
  <tasks>
    <reach character="a" hand="right" position="-0.1 1.2 0.6" start="0" duration="0.4"/>
    <reach character="a" hand="right" position="-0.5 0.6 0.2" start="0.5" duration="0.4"/>
  </tasks>
</scene>
"""

TINY_BEHAVIOR = """<behavior name="tiny" arm="left" angles="radians">
  <weight kind="smoothstep"/>
  <search initial="0.5" min="-0.2" max="2.0" step="0.05" max-tests="40"/>
  <layout>
    <joint name="pelvis.translation" type="root_translation"/>
    <joint name="spine_02" type="ball"/>
  </layout>
  <key swing="0 0"><joint name="spine_02" values="0 0 0"/></key>
  <key swing="0 1.5"><joint name="pelvis.translation" values="0 -0.05 0"/><joint name="spine_02" values="0 0.1 0.2"/>
    <swivel initial="0.8" min="0.1" max="1.2"/>
  </key>
  <key swing="-1.0 0.2"><joint name="spine_02" values="-0.1 0 0"/></key>
</behavior>
"""


BODIES_SCENE = """<scene version="1" name="bodies">
  <character name="a" asset="builtin:default"/>
  <obstacles><box name="table" position="0 0.36 0.6" half-extents="0.4 0.36 0.25"/></obstacles>
  <physics rate="120" max-substeps="4"/>
  <bodies>
    <body name="floor" motion="static" ground="true" position="0 -0.05 0"><box half-extents="3 0.05 3"/></body>
    <body name="cup" mass="0.3" position="0.1 0.9 0.6" euler="0 30 0"><capsule radius="0.04" half-length="0.03"/></body>
    <body name="ball" mass="0.2" position="-0.2 0.8 0.6" velocity="0.5 0 0" angular-velocity="0 0 -360"><sphere radius="0.04"/></body>
    <body name="wedge" position="0.2 1.0 0.5"><hull points="0 0 0 0.1 0 0 0 0 0.1 0.1 0 0.1 0 0.05 0 0 0.05 0.1"/></body>
    <body name="bar" motion="kinematic">
      <box half-extents="0.02 0.02 0.2"/>
      <path end="loop"><key time="0" position="-0.4 1.1 0.35"/><key time="0.5" position="0.4 1.1 0.35"/><key time="1" position="-0.4 1.1 0.35"/></path>
    </body>
  </bodies>
  <tasks><reach hand="right" position="-0.2 1.1 0.4" duration="0.2"/></tasks>
</scene>
"""


# Grasp, place and release tasks and a target on a body, all due within the
# fuzzer's few steps.
PICK_AND_PLACE_SCENE = """<scene version="1" name="pick-and-place">
  <character name="a" asset="builtin:default"/>
  <bodies>
    <body name="floor" motion="static" ground="true" position="0 -0.05 0"><box half-extents="3 0.05 3"/></body>
    <body name="stand" motion="static" position="-0.28 0.90 0.44"><box half-extents="0.07 0.05 0.07"/></body>
    <body name="box" mass="0.4" friction="0.7" position="-0.28 0.99 0.44"><box half-extents="0.04 0.04 0.04"/></body>
    <body name="tray" mass="1" position="0 0.98 0.48"><box half-extents="0.16 0.03 0.08"/></body>
  </bodies>
  <tasks>
    <grasp hand="right" body="box" position="0 0.075 0" euler="0 0 90"/>
    <release hand="left" start="0.02"/>
    <reach hand="left" body="tray" position="0.18 0.03 0" start="0.05" hold="0.1"/>
    <grasp hand="left" body="box" position="0 0.075 0" start="0.1"/>
    <place hand="right" position="-0.55 1.295 0.35" start="0.15" duration="0.1" hold="0"/>
    <release hand="right" start="0.2"/>
  </tasks>
  <output fps="60"/>
</scene>
"""


def xml_seeds():
    root = os.path.join(HERE, "..", "..")
    t = "scene_xml"
    clear_seeds(t)
    for name in ("default.xml", "figure10.xml", "figure11.xml", "example.xml"):
        write(t, "resources-" + name, open(os.path.join(root, "resources", "scenes", name)).read())
    write(t, "builtin-obstacles-tasks.xml", BUILTIN_SCENE)
    write(t, "inline-behavior.xml", INLINE_BEHAVIOR_SCENE)
    write(t, "builtin-bodies.xml", BODIES_SCENE)
    write(t, "builtin-pick-and-place.xml", PICK_AND_PLACE_SCENE)
    malformed = os.path.join(root, "tests", "scene", "malformed")
    for name in ("syntax_error.xml", "quaternion_not_unit.xml", "task_out_of_order.xml",
                 "behavior_key_outside_frame.xml", "limits_swing_out_of_range.xml",
                 "initial_limb_config_count.xml", "variable_redefined.xml",
                 "physics_body_two_shapes.xml", "physics_body_path_time_back.xml",
                 "physics_body_hull_flat.xml", "physics_body_mass_nan.xml",
                 "task_grasp_body_static.xml", "task_reach_body_duration.xml"):
        path = os.path.join(malformed, name)
        if os.path.exists(path):
            write(t, "malformed-" + name, open(path).read())
    t = "behavior_xml"
    clear_seeds(t)
    for name in sorted(os.listdir(os.path.join(root, "resources", "behaviors"))):
        write(t, "resources-" + name, open(os.path.join(root, "resources", "behaviors", name)).read())
    write(t, "tiny-left-radians.xml", TINY_BEHAVIOR)

    # The loader's bad-input classes: line ends, encodings, variable bombs.
    t = "scene_xml"
    crlf = BUILTIN_SCENE.replace("\n", "\r\n")
    write(t, "crlf.xml", crlf)
    write(t, "cr-only.xml", BUILTIN_SCENE.replace("\n", "\r"))
    write(t, "utf16le-bom.xml", b"\xff\xfe" + BUILTIN_SCENE.encode("utf-16-le"))
    write(t, "utf16be.xml", BUILTIN_SCENE.encode("utf-16-be"))
    bomb = '<scene version="1">\n  <variable name="v0" value="xy"/>\n'
    for i in range(1, 16):
        bomb += '  <variable name="v%d" value="${v%d}${v%d}$$"/>\n' % (i, i - 1, i - 1)
    write(t, "variable-bomb.xml", bomb + "</scene>\n")


# ------------------------------------------------------------- engine_api

def vec(*xs):
    return b"".join(D(x) for x in xs)


def add_character(mask, settings=b"", weight=b"", collision=b""):
    """AddCharacter (op 0): ReadSetup's fields in its order."""
    out = B(0) + B(mask)
    if mask & 1:
        out += vec(0.5, 0, -0.5) + B(0)  # placement, identity rotation
    if mask & 16:
        out += settings
    if mask & 32:
        out += weight
    if mask & 64:
        out += collision
    return out


def set_target(pick, hand, pos, animate=1, duration=None, orientation=None):
    out = B(2) + B(pick) + B(hand) + B(1) + vec(*pos)
    out += B(1 if orientation else 0)
    out += (B(2) + vec(*orientation)) if orientation else B(0)
    out += B(animate)
    out += (B(1) + D(duration)) if duration is not None else B(0)
    return out


def tick(dt, collide=1, grain=0):
    return B(6) + D(dt) + B(collide) + B(grain)


def engine_seeds():
    t = "engine_api"
    clear_seeds(t)
    reach = add_character(2 | 4 | 8 | 64, collision=B(1) + B(1))
    reach += set_target(0, 0, (0.3, 0.2, 0.4), duration=0.5)
    reach += b"".join(tick(1 / 30) for _ in range(8))
    reach += set_target(0, 1, (-0.3, 0.1, 0.35), orientation=(1, 0, 0, 0))
    reach += b"".join(tick(1 / 30) for _ in range(8))
    write(t, "one-character-two-hands", reach)
    bad = add_character(2 | 4)
    bad += set_target(0, 0, (math.nan, 0, 0))
    bad += set_target(7, 0, (0.1, 0.1, 0.1)) + B(1)  # a handle that never was
    bad += tick(math.nan) + tick(-1) + tick(1e300) + tick(0)
    bad += B(1) + B(0)  # RemoveCharacter(the character)
    bad += set_target(0, 0, (0.1, 0.1, 0.1)) + B(4) + B(0) + B(0) + tick(1 / 60)
    write(t, "bad-targets-stale-handles-odd-dt", bad)
    two = add_character(2 | 4 | 8 | 64, collision=B(0) + B(2))
    two += add_character(16 | 1, settings=B(2) + B(0))  # correction_steps -2: refused
    two += add_character(1 | 2 | 4 | 32, weight=B(0) + D(0.7) + D(0.8) + D(0.5))
    two += B(5) + vec(0.3, 1.0, 0.4) + D(0.1) + B(1)  # a ball where the hand goes
    two += set_target(0, 0, (0.3, 0.0, 0.4)) + set_target(1, 0, (0.6, 0.1, -0.1))
    two += b"".join(tick(1 / 30, grain=1) for _ in range(10))
    write(t, "two-characters-an-obstacle", two)


# -------------------------------------------------------- collision_world

def pose(t=(0, 0, 0), kind=0, q=None):
    out = vec(*t) + B(kind)
    if kind in (1, 2):
        out += vec(*q)
    return out


def collision_seeds():
    t = "collision_world"
    clear_seeds(t)
    s = B(0) + B(0) + B(2) + pose((0, 0.7, 0.5)) + vec(0.5, 0.05, 0.3)  # box "table"
    s += B(0) + B(1) + B(1) + pose((0.3, 1.2, 0.4)) + D(0.1)  # sphere "a"
    s += B(1) + B(2) + B(0) + pose((0, 1, 0), 1, (0.9, 0.1, 0, 0)) + D(0.05) + D(0.4)  # capsule
    # A mesh: 4 vertices, 2 triangles.
    s += B(2) + pose((0, 0, 0)) + B(4)
    for v in ((0, 0, 0), (1, 0, 0), (0, 0, 1), (1, 0, 1)):
        s += B(1) + vec(*v)
    s += B(6) + b"".join(B(1) + B(i) for i in (0, 1, 2, 1, 3, 2)) + B(0) + B(2)
    # A body: a chain of 3 bones, 3 capsules and a hull.
    s += B(4) + B(3) + B(1) * 3 + B(1) + B(1) * 3 + B(1) + B(4)
    for bone in range(3):
        s += B(3) + B(1) + B(bone) + B(1) + vec(0, 0, 0) + vec(0, 0.25, 0) + D(0.05)
    s += B(5) + B(1) + B(2) + B(0) + B(4) + b"".join(B(1) + vec(*p) for p in
                                                    ((0, 0, 0), (0.1, 0, 0), (0, 0.1, 0), (0, 0, 0.1)))
    s += B(2) + B(1) + D(0.0) + B(1) + B(3) + B(4)  # filter: hops 1, an ignored pair
    # Bones moved, queries of the body and of placed parts, pair switches.
    s += B(6) + B(2) + B(0) + B(1) + pose((0, 0.5, 0.5)) * 3
    s += B(7) + B(2) + B(0) + B(1) + B(1) + B(1) + D(0.01) + B(1) + B(1) + B(1) + pose((0.2, 0.7, 0.5)) + B(8)
    s += B(7) + B(2) + B(0) + B(1) + B(1) + B(1) + D(0.0) + B(0) + B(8) + B(1)
    s += B(9) + B(2) + B(0) + B(1) + B(3) + B(1)
    s += B(3) + B(2) + B(0) + B(5) + B(2) + B(0)  # remove an obstacle, then the body
    write(t, "obstacles-body-queries", s)
    bad = B(0) + B(0) + B(0) + vec(math.nan, 0, 0) + B(0) + vec(1, 1, 1)
    bad += B(0) + B(0) + B(0) + pose((0, 0, 0), 3) + B(0) + B(0) + vec(1, 1, 1)  # scaled: not rigid
    bad += B(1) + B(1) + B(0) + pose() + D(-1)
    bad += B(2) + pose() + B(3) + (B(1) + vec(0, 0, 0)) * 3 + B(3) + B(0) + B(7) + B(0) + B(5) + B(0) + B(3) + B(0) + B(0)
    bad += B(4) + B(3) + B(0) + B(9) + B(1) + B(1) + B(1) + B(1) + B(1) + B(1) + B(0)  # a cycle
    bad += B(3) + B(0) + B(5) + B(1) + B(7) + B(1) + B(0)  # unknown ids
    write(t, "bad-inputs-unknown-ids", bad)


# ----------------------------------------------------------- asset_import

FORMATS = ["x", "bvh", "fbx", "glb", "gltf", "dae", "obj", "stl", "ply"]

SMALL_BVH = """HIERARCHY
ROOT Hips
{
\tOFFSET 0 0 0
\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
\tJOINT Spine
\t{
\t\tOFFSET 0 10 0
\t\tCHANNELS 3 Zrotation Xrotation Yrotation
\t\tJOINT Head
\t\t{
\t\t\tOFFSET 0 8 0
\t\t\tCHANNELS 3 Zrotation Xrotation Yrotation
\t\t\tEnd Site
\t\t\t{
\t\t\t\tOFFSET 0 4 0
\t\t\t}
\t\t}
\t}
\tJOINT LeftUpLeg
\t{
\t\tOFFSET 3 0 0
\t\tCHANNELS 3 Zrotation Xrotation Yrotation
\t\tEnd Site
\t\t{
\t\t\tOFFSET 0 -15 0
\t\t}
\t}
}
MOTION
Frames: 3
Frame Time: 0.0333333
0 30 0 0 0 0 0 0 0 0 0 0 0 0 0
1 30 0 10 0 5 5 0 0 0 10 0 -20 0 0
2 30 0 20 0 10 10 0 0 0 20 0 -40 0 0
"""

SMALL_OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\nf 1/1/1 4//1 2\n"
SMALL_STL = """solid t
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 0 1 0
 endloop
endfacet
endsolid t
"""
SMALL_PLY = """ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
element face 2
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
0 1 0
0 0 1
3 0 1 2
3 0 2 3
"""
SMALL_DAE = """<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri"><mesh>
      <source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array>
        <technique_common><accessor source="#pa" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="s">
      <node id="root" name="root"><translate>0 1 0</translate>
        <node id="arm" name="arm"><rotate>0 0 1 30</rotate><instance_geometry url="#tri"/></node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"""


def skinned_gltf():
    """A two-joint skinned triangle with a rotation animation, as glTF JSON
    and as GLB (the same JSON, the buffer in the binary chunk)."""
    import base64
    import json
    positions = struct.pack("<9f", 0, 0, 0, 0.1, 0, 0, 0, 0.5, 0)
    joints = struct.pack("<12B", 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0)
    weights = struct.pack("<12f", 1, 0, 0, 0, 0.5, 0.5, 0, 0, 1, 0, 0, 0)
    indices = struct.pack("<3H", 0, 1, 2) + b"\0\0"
    inverse_bind = struct.pack("<16f", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1) + \
        struct.pack("<16f", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -0.25, 0, 1)
    times = struct.pack("<2f", 0, 1)
    rotations = struct.pack("<8f", 0, 0, 0, 1, 0, 0, 0.3826834, 0.9238795)
    parts = [positions, joints, weights, indices, inverse_bind, times, rotations]
    offsets, blob = [], b""
    for p in parts:
        offsets.append(len(blob))
        blob += p
    views = [{"buffer": 0, "byteOffset": o, "byteLength": len(p)} for o, p in zip(offsets, parts)]
    views[3]["byteLength"] = 6
    gltf = {
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0, "skin": 0}, {"name": "hip", "children": [2]},
                  {"name": "knee", "translation": [0, 0.25, 0]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}, "indices": 3}]}],
        "skins": [{"joints": [1, 2], "inverseBindMatrices": 4}],
        "animations": [{"samplers": [{"input": 5, "output": 6, "interpolation": "LINEAR"}],
                        "channels": [{"sampler": 0, "target": {"node": 2, "path": "rotation"}}]}],
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": views,
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [0.1, 0.5, 0]},
            {"bufferView": 1, "componentType": 5121, "count": 3, "type": "VEC4"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"},
            {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"},
            {"bufferView": 4, "componentType": 5126, "count": 2, "type": "MAT4"},
            {"bufferView": 5, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
            {"bufferView": 6, "componentType": 5126, "count": 2, "type": "VEC4"}],
    }
    embedded = dict(gltf)
    embedded["buffers"] = [{"byteLength": len(blob),
                            "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}]
    text = json.dumps(embedded, separators=(",", ":")).encode()
    js = json.dumps(gltf, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    blob += b"\0" * (-len(blob) % 4)
    glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(js) + 8 + len(blob))
    glb += struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(blob), b"BIN\0") + blob
    return text, glb


def asset(name, fmt, how, data):
    write("asset_import", name, B(FORMATS.index(fmt)) + B(how) + (data.encode() if isinstance(data, str) else data))


def asset_seeds():
    clear_seeds("asset_import")
    text, glb = skinned_gltf()
    asset("skinned.gltf", "gltf", 0, text)
    asset("skinned.glb", "glb", 16, glb)
    asset("skinned-z-up.glb", "glb", 8, glb)
    asset("small.bvh", "bvh", 2 | 16 | 32, SMALL_BVH)
    asset("small-mesh.bvh", "bvh", 1, SMALL_BVH)
    asset("small.obj", "obj", 1, SMALL_OBJ)
    asset("small.stl", "stl", 1, SMALL_STL)
    asset("small.ply", "ply", 1 | 8, SMALL_PLY)
    asset("small.dae", "dae", 1, SMALL_DAE)
    asset("small-character.dae", "dae", 0, SMALL_DAE)
    asset("obj-as-character.obj", "obj", 0, SMALL_OBJ)


# -------------------------------------------------------------- exporters

def joint(name, parent_byte=1, t=(0, 0.2, 0), rotation=None):
    out = B(name) + B(parent_byte) + vec(*t)
    out += (B(2) + vec(*rotation)) if rotation else B(0)
    return out


def motion_frames(joints, frames, change):
    out = B(1) + B(frames)  # frame time 1/30
    for f in range(frames):
        out += B(1)  # no extra joint
        for j in range(joints):
            out += change(f, j)
    return out


def exporter_seeds():
    t = "exporters"
    clear_seeds(t)
    names = (0, 1, 7, 8, 10)  # root, hip, spine, arm, hand
    skeleton = B(len(names) - 1) + b"".join(joint(n, t=(0, 0.1 * i, 0)) for i, n in enumerate(names))
    def turn(f, j):
        return B(1) + B(2) + vec(math.cos(0.1 * f * j), math.sin(0.1 * f * j), 0.1, 0)
    def move(f, j):
        return B(3) + B(2) + vec(1, 0.05 * f, 0, 0) + vec(0.01 * f, 0.1 * j, 0) if j == 0 else B(0)
    write(t, "bvh-turns", B(0) + skeleton + motion_frames(len(names), 4, turn))
    write(t, "bvh-root-moves", B(0) + skeleton + motion_frames(len(names), 3, move))
    write(t, "gltf-turns", B(1) + skeleton + motion_frames(len(names), 4, turn))
    odd = B(5) + joint(2) + joint(3) + joint(4) + joint(5) + joint(6) + joint(11)  # spaces, braces, end sites
    write(t, "bvh-odd-names", B(0) + odd + motion_frames(6, 2, turn))
    write(t, "gltf-odd-names", B(1) + odd + motion_frames(6, 2, turn))
    nan = B(1) + B(1) + B(1) + B(2) + vec(math.nan, 0, 0, 0) + B(0)
    write(t, "bvh-nan", B(0) + B(1) + joint(0) + joint(1) + nan)
    write(t, "gltf-huge", B(1) + B(1) + joint(0) + joint(1) + B(1) + B(1) + B(1) + B(2) + vec(0, 0, 0) + B(0))
    write(t, "no-frames", B(0) + skeleton + B(1) + B(0))
    report = B(2) + B(3) + B(1) + B(2) + B(0) + B(2)
    for i in range(2):
        report += D(0.1 * i) + B(i) + B(0) + B(2) + D(0.5) + D(1e-5)
        for h in range(2):
            report += B(1) + vec(0.1, 1.2, 0.3) + D(0.01) + D(0.5) + B(3)
    write(t, "csv-names-with-commas", report)
    write(t, "frames-pattern", B(3) + B(9) + B(0) + B(3) + B(4) + B(2) + B(3) + B(15) + B(16) + B(17) + B(18) +
          B(20) + B(7))


# ------------------------------------------------------------ physics_api

def A(x):
    """physics_api reads every number with Any(): the raw double encoding."""
    return D(x)


def pvec(x, y, z):
    return A(x) + A(y) + A(z)


def ppose(p=(0.0, 0.0, 0.0), q=(1.0, 0.0, 0.0, 0.0), how=2):
    return pvec(*p) + b"".join(A(c) for c in q) + B(how)


def body(motion=2, kind=0, half=(0.1, 0.1, 0.1), radius=0.1, half_length=0.1, points=(),
         mass=1.0, material=(0.5, 0.0, 0.0, 0.0, 0.0), at=(0.0, 1.0, 0.0), q=(1.0, 0.0, 0.0, 0.0),
         velocity=(0.0, 0.0, 0.0), spin=(0.0, 0.0, 0.0), keys=(), loop=False):
    """An AddBody op (0) and its description, in the fuzzer's reading order."""
    out = B(0) + B(motion) + B(kind) + pvec(*half) + A(radius) + A(half_length) + B(len(points))
    for p in points:
        out += pvec(*p)
    if kind == 4:  # mesh: for each triple, its middle index
        for i in range(0, len(points) - 2, 3):
            out += B(i + 1 + 1)  # Int(-1, n): byte % (n + 2) - 1
    out += A(mass) + b"".join(A(m) for m in material) + ppose(at, q) + pvec(*velocity) + pvec(*spin)
    out += B(len(keys))
    previous = 0.0
    for time, at_key in keys:
        out += A(time - previous) + ppose(at_key)
        previous = time
    return out + B(1 if loop else 0)


def step(dt=1.0 / 60.0, times=1):
    return (B(7) + A(dt)) * times


def physics_header(rate=240, substeps=4, sleeping=1, contacts=4):
    # Int(30, 480) spans 451 values: a u32 (rate - 30 = index).
    return U32(rate - 30) + B(substeps - 1) + B(sleeping) + B(contacts)


def physics_seeds():
    t = "physics_api"
    clear_seeds(t)
    write(t, "drop-a-box", physics_header() + body() + step(times=40))
    wedge = ((0, 0, 0), (0.2, 0, 0), (0, 0, 0.2), (0.2, 0, 0.2), (0, 0.1, 0), (0, 0.1, 0.2))
    shapes = (body(kind=0) + body(kind=1, at=(0.5, 1.0, 0.0)) + body(kind=2, at=(-0.5, 1.0, 0.0))
              + body(kind=3, points=wedge, at=(0.0, 1.0, 0.5))
              + body(motion=0, kind=4, points=((0, 0, 0), (1, 0, 0), (0, 0, 1)), at=(0, 0.2, 0)))
    write(t, "every-shape", physics_header() + shapes + step(times=30))
    path = ((0.0, (-1.0, 0.3, 0.0)), (1.0, (1.0, 0.3, 0.0)), (2.0, (-1.0, 0.3, 0.0)))
    write(t, "kinematic-path-pushes",
          physics_header() + body(motion=1, kind=0, half=(0.05, 0.2, 0.2), keys=path, loop=True)
          + body(at=(0.0, 0.1, 0.0)) + step(times=60))
    moves = (body() + step(times=10) + B(6) + B(0) + B(1) + pvec(0, 0, 0) + pvec(0, 0, 0)
             + B(4) + B(0) + ppose((0.3, 0.5, 0.0)) + step(times=5)
             + B(6) + B(0) + B(2) + pvec(1, 0, 0) + pvec(0, 0, 0) + step(times=20)
             + B(3) + B(0) + ppose((0.0, 2.0, 0.0)) + B(5) + B(0) + pvec(0, 3, 0) + pvec(0, 0, 5)
             + step(times=10))
    write(t, "grasp-carry-release", physics_header() + moves)
    nan, inf = float("nan"), float("inf")
    bad = (body(mass=nan) + body(mass=-1.0) + body(half=(0.1, 0.0, 0.1)) + body(kind=1, radius=-0.1)
           + body(velocity=(inf, 0.0, 0.0)) + body(q=(2.0, 0.0, 0.0, 0.0)) + body(at=(1e300, 0.0, 0.0))
           + body(kind=3, points=((0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)))
           + body(motion=2, kind=4, points=((0, 0, 0), (1, 0, 0), (0, 0, 1)))
           + step(nan) + step(-1.0) + step(inf) + step(1e300))
    write(t, "bad-inputs", physics_header() + bad)
    stale = (body() + B(2) + B(0) + B(2) + B(0) + B(3) + B(7) + U32(3) + U32(9) + ppose()
             + body() + step(times=3) + B(10) + B(0) + step(times=3))
    write(t, "stale-and-removed", physics_header() + stale)
    character = (body(at=(0.0, 0.6, 0.3)) + step(times=10)
                 + B(9) + ppose((0.0, 0.0, 0.2)) + B(0) + A(1.0 / 60.0)
                 + B(9) + ppose((0.0, 0.0, 0.4)) + B(0) + A(1.0 / 60.0)
                 + B(11) + B(0) + B(1) + ppose((0.0, 0.3, 0.0))
                 + B(9) + ppose((5.0, 0.0, 5.0)) + B(1) + A(1.0 / 60.0)
                 + B(11) + B(0) + B(0) + step(times=5))
    write(t, "character-pushes-holds", physics_header(contacts=1) + character)
    write(t, "hitch-and-tiny-steps",
          physics_header(rate=30, substeps=2) + body() + step(0.5) + step(1e-9, 10) + step(0.0)
          + step(1.0 / 30.0 - 1e-12, 3))


if __name__ == "__main__":
    solve_seeds()
    behavior_seeds()
    motion_seeds()
    swing_twist_seeds()
    csv_seeds()
    xml_seeds()
    physics_seeds()
    engine_seeds()
    collision_seeds()
    asset_seeds()
    exporter_seeds()
