#!/usr/bin/env python3
"""Writes stdlib/skeleton.json, the thesis signer (docs/anatomy.md sections 1-4).

The JSON file is the source of truth that zebc loads; this script is how its
first version was produced, so that the left/right mirroring and the hand
geometry are computed, not typed. Edit the JSON by hand or rerun this script
(`python3 tools/skeleton/make_skeleton.py > stdlib/skeleton.json`).

All geometry is written in the world frame at rest (+Y up, +Z forward, +X the
signer's left, 1 unit = 7 cm). The right side is the mirror image (x -> -x) of
the left: positions and directing axes are mirrored, the flexion axis z is
mirrored and negated so the frame stays right-handed, and so the twist (x) and
abduction (y) DOFs change sign: the same DOF value is the same anatomical
movement on both sides.
"""
import json
import re
import math
import sys

# ---------------------------------------------------------------- vectors
def add(*vs): return tuple(sum(c) for c in zip(*vs))
def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def mul(s, v): return tuple(s * x for x in v)
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return (a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0])
def norm(v): return math.sqrt(dot(v, v))
def unit(v): return mul(1.0 / norm(v), v)
def ortho(v, against): return unit(sub(v, mul(dot(v, against), against)))
def mirror(v): return (-v[0], v[1], v[2])
def rnd(v): return [round(x, 6) + 0.0 for x in v]
D = math.radians

# ------------------------------------------------------------- proportions
ROOT_HEIGHT = 15.5          # [choice] pelvis joint 108.5 cm above the floor
# Torso and head sites below are written for a pelvis at 14.5 and shifted by W().
def W(x, y, z): return (x, y + ROOT_HEIGHT - 14.5, z)
# [choice] The arm's segments from the anthropometric fractions of the body
# height (Drillis and Contini 1966, as tabulated by Winter, "Biomechanics and
# Motor Control of Human Movement": upper arm 0.186 H, forearm 0.146 H) at
# this signer's crown height (174.6 cm), not the thesis' 5.0 and 3.5 units:
# its long upper arm put targets near the chest out of reach of a low elbow
# (docs/skeleton.md, section 5).
UPPER_ARM = 4.64            # 32.5 cm, shoulder joint to elbow joint
FOREARM = 3.64              # 25.5 cm, elbow joint to wrist joint
SPINE = [("belly", 2.040), ("waist", 2.040), ("thorax", 1.740), ("neck", 1.740), ("head", 1.900)]
# (name, metacarpal wrist-to-knuckle, proximal, intermediate, distal, knuckle radial offset, radius)
FINGERS = [("index", 1.390, 0.570, 0.297, 0.294, 0.6, 0.115),
           ("middle", 1.257, 0.655, 0.361, 0.312, 0.2, 0.120),
           ("ring", 1.060, 0.598, 0.332, 0.313, -0.2, 0.110),
           ("little", 1.050, 0.440, 0.240, 0.280, -0.6, 0.100)]
LETTER = {"thumb": "T", "index": "I", "middle": "M", "ring": "R", "little": "L"}
THUMB_RADIUS = 0.13

blocks = []
def group(name, parent, level, entry=None, exit=None, connections=(), conscious=True, side=None, summary=""):
    b = {"name": name, "parent": parent, "level": level, "conscious": conscious}
    if side: b["side"] = side
    if summary: b["summary"] = summary
    if entry: b["entry"] = entry
    if exit: b["exit"] = exit
    if connections: b["connections"] = list(connections)
    blocks.append(b)
    return b

joint_pos = {}   # world rest position of each terminal's joint
frames = {}      # world rest frame (x, y, z) of each terminal

def dof(name, axis, sign, lo, hi, summary):
    return {"name": name, "axis": axis, "sign": sign, "min": lo, "max": hi, "summary": summary}

def terminal(name, parent, level, antecedent_joint, pos, x, z, length, dofs, connections=(),
             conscious=False, side=None, summary=""):
    b = group(name, parent, level, connections=connections, conscious=conscious, side=side, summary=summary)
    x = unit(x); z = ortho(z, x); y = cross(z, x)
    joint_pos[name] = pos
    frames[name] = (x, y, z)
    offset = pos if antecedent_joint is None else sub(pos, joint_pos[antecedent_joint])
    b["bone"] = {"offset": rnd(offset), "frame": {"x": rnd(x), "z": rnd(z)}, "length": length,
                 "dofs": dofs}
    return b

def local(bone, lx, ly, lz):
    x, y, z = frames[bone]
    return add(joint_pos[bone], mul(lx, x), mul(ly, y), mul(lz, z))

# ------------------------------------------------------------------ spine
UP, DOWN, FWD, LEFT = (0, 1, 0), (0, -1, 0), (0, 0, 1), (1, 0, 0)
group("skeleton", None, 0, entry="spine", summary="the whole signer")
group("spine", "skeleton", 1, entry="trunk", exit="trunk", connections=["arm_l", "arm_r"],
      summary="spine with the head")
group("trunk", "spine", 2, entry="belly", exit="thorax", connections=["neck"],
      summary="the conscious trunk movement, distributed over three segments")

def spine_dofs(name, bend):
    return [dof("flexion", "z", 1, -10, 30, "positive bends forward"),
            dof("bend", "y", -1, -bend, bend, "lateral bend; positive leans to the signer's left"),
            dof("rotation", "x", 1, -20, 20, "positive turns the front to the signer's left")]

y = ROOT_HEIGHT
prev = None
for i, (name, length) in enumerate(SPINE):
    pos = (0.0, y, 0.0)
    if name in ("belly", "waist", "thorax"):
        conn = {"belly": ["waist"], "waist": ["thorax"], "thorax": []}[name]
        terminal(name, "trunk", 3, prev, pos, UP, LEFT, length,
                 spine_dofs(name, 20 if name == "waist" else 15), connections=conn,
                 summary={"belly": "lower spine segment (root, at the pelvis)",
                          "waist": "middle spine segment", "thorax": "upper spine segment"}[name])
    elif name == "neck":
        terminal(name, "spine", 2, prev, pos, UP, LEFT, length,
                 [dof("flexion", "z", 1, -25, 30, "positive bends the neck forward"),
                  dof("bend", "y", -1, -20, 20, "positive tilts to the signer's left"),
                  dof("rotation", "x", 1, -35, 35, "positive turns to the signer's left")],
                 connections=["head"], conscious=True, summary="neck")
    else:
        terminal(name, "spine", 2, prev, pos, UP, LEFT, length,
                 [dof("flexion", "z", 1, -25, 30, "positive nods forward"),
                  dof("bend", "y", -1, -20, 20, "positive tilts to the signer's left"),
                  dof("rotation", "x", 1, -35, 35, "positive turns the face to the signer's left")],
                 conscious=True, summary="head (joint at the skull base)")
    prev = name
    y += length

# ------------------------------------------------- one side, built on the left
def build_left_side():
    s = "l"
    group("arm_" + s, "skeleton", 1, entry="shoulder_complex_" + s, exit="elbow_" + s,
          connections=["hand_" + s], side=s, summary="arm")
    group("shoulder_complex_" + s, "arm_" + s, 2, entry="clavicle_" + s, exit="shoulder_" + s,
          connections=["elbow_" + s], side=s, summary="shoulder complex (Badler distribution)")
    th = joint_pos["thorax"]
    clav_x = (math.cos(D(10)), 0.0, -math.sin(D(10)))
    terminal("clavicle_" + s, "shoulder_complex_" + s, 3, "thorax", add(th, (0.3, 1.5, 0.35)),
             clav_x, DOWN, 2.24,
             [dof("antepulsion", "z", 1, -20, 40, "positive moves the shoulder forward"),
              dof("elevation", "y", 1, -10, 40, "positive raises the shoulder")],
             connections=["shoulder_" + s], side=s, summary="clavicle (sterno-clavicular joint)")
    sh = add(joint_pos["clavicle_" + s], mul(2.24, clav_x))
    terminal("shoulder_" + s, "shoulder_complex_" + s, 3, "clavicle_" + s, sh, DOWN, (-1, 0, 0), UPPER_ARM,
             [dof("antepulsion", "z", 1, -60, 180, "positive raises the arm forward"),
              dof("elevation", "y", 1, -20, 180, "positive raises the arm sideways (abduction)"),
              dof("rotation", "x", -1, -90, 90, "axial rotation; positive is external rotation")],
             side=s, summary="gleno-humeral joint, upper arm")
    terminal("elbow_" + s, "arm_" + s, 2, "shoulder_" + s, add(sh, (0, -UPPER_ARM, 0)), DOWN, (-1, 0, 0), FOREARM,
             [dof("flexion", "z", 1, -6, 160, "positive brings the wrist towards the shoulder"),
              dof("pronosupination", "x", -1, -90, 90,
                  "forearm twist from palm-to-thigh; positive is supination (palm forward)")],
             conscious=True, side=s, summary="elbow, forearm")
    wr = add(joint_pos["elbow_" + s], (0, -FOREARM, 0))
    group("hand_" + s, "skeleton", 1, entry="wrist_" + s, side=s, summary="hand")
    # Hand basis on the left: X_h towards the fingers, P palmar normal, R radial (thumb side).
    Xh, P, R = DOWN, (-1, 0, 0), (0, 0, 1)
    def H(x, p, r): return add(mul(x, Xh), mul(p, P), mul(r, R))
    Zh = mul(-1, R)
    terminal("wrist_" + s, "hand_" + s, 2, "elbow_" + s, wr, Xh, Zh, 1.257,
             [dof("flexion", "z", 1, -70, 80, "positive flexes the palm towards the forearm's front"),
              dof("deviation", "y", -1, -20, 40, "positive is ulnar deviation, negative radial")],
             connections=["thumb_" + s] + [f[0] + "_" + s for f in FINGERS],
             conscious=True, side=s, summary="wrist, palm (the four metacarpals as one rigid bone)")
    for (name, meta, l1, l2, l3, r, _rad) in FINGERS:
        fs = name + "_" + s
        group(fs, "hand_" + s, 2, entry=fs.replace(name, name + "_1"), side=s, summary=name + " finger")
        knuckle = add(wr, H(math.sqrt(meta * meta - r * r), 0, r))
        abd_sign = 1 if name in ("index", "middle") else -1
        prev_b = "wrist_" + s
        pos = knuckle
        for n, length in ((1, l1), (2, l2), (3, l3)):
            bn = f"{name}_{n}_{s}"
            dofs = [dof("flexion", "z", 1, 0, {1: 90, 2: 110, 3: 90}[n],
                        {1: "MCP flexion", 2: "PIP flexion", 3: "DIP flexion"}[n])]
            if n == 1:
                dofs.append(dof("abduction", "y", abd_sign, -20, 20,
                                "positive spreads the finger away from the middle finger"
                                if name != "middle" else "positive moves towards the thumb side"))
            terminal(bn, fs, 3, prev_b, pos, Xh, Zh, length, dofs,
                     connections=[f"{name}_{n+1}_{s}"] if n < 3 else [], side=s,
                     summary={1: "proximal phalanx (MCP joint)", 2: "intermediate phalanx (PIP joint)",
                              3: "distal phalanx (DIP joint)"}[n])
            prev_b = bn
            pos = add(pos, mul(length, Xh))
    # Thumb: the CMC complex (scaphoid + fixed trapezium), then metacarpal, proximal, distal.
    group("thumb_" + s, "hand_" + s, 2, entry="cmc_" + s, side=s, summary="thumb")
    group("cmc_" + s, "thumb_" + s, 3, entry="scaphoid_" + s, exit="trapezium_" + s,
          connections=["thumb_1_" + s], side=s, conscious=True,
          summary="carpo-metacarpal complex: opposition about a virtual axis")
    # The thesis' annexe 2 gives each block's translation from its parent:
    # scaphoid 0.32 from the wrist, trapezium 0.10, metacarpal 0.20, proximal
    # 0.63, distal 0.45 (docs/skeleton.md, "The thumb"): the MCP 1.19 from the wrist.
    sc = add(wr, mul(0.32, unit(H(0.15, 0.15, 0.30))))
    xs = H(math.cos(D(9)), 0, math.sin(D(9)))       # the virtual opposition axis, 9 deg radial
    ys = H(math.sin(D(9)), 0, -math.cos(D(9)))      # flexion side: ulnar
    zs = cross(xs, ys)
    terminal("scaphoid_" + s, "cmc_" + s, 4, "wrist_" + s, sc, xs, zs, 0.10,
             [dof("flexion", "z", 1, -10, 10, "positive swings the thumb across the palm"),
              dof("opposition", "x", 1, 0, 42, "positive turns the thumb towards the palm (opposition)")],
             connections=["trapezium_" + s], side=s, summary="scaphoid (virtual, not anatomical)")
    dt = unit(H(1, 0.3, 0.55))                      # thumb direction at rest: down, forward, palmar
    pad = ortho(H(0, 0.5, -1), dt)                   # the pad faces the palm and the index
    zt = cross(dt, pad)
    tp = add(sc, mul(0.10, xs))
    terminal("trapezium_" + s, "cmc_" + s, 4, "scaphoid_" + s, tp, dt, zt, 0.20, [],
             side=s, summary="trapezium (fixed, 0.20: the translation at an angle that makes the cone)")
    pos = add(tp, mul(0.20, dt))
    prev_b = "trapezium_" + s
    for n, length, lo, hi, what in ((1, 0.63, -20, 50, "metacarpal flexion (range 70)"),
                                    (2, 0.45, 0, 60, "MCP flexion"),
                                    (3, 0.40, -10, 80, "IP flexion")):
        bn = f"thumb_{n}_{s}"
        terminal(bn, "thumb_" + s, 3, prev_b, pos, dt, zt, length,
                 [dof("flexion", "z", 1, lo, hi, what)],
                 connections=[f"thumb_{n+1}_{s}"] if n < 3 else [], side=s,
                 summary={1: "metacarpal (0.63; its CMC joint 0.20 past the trapezium)", 2: "proximal phalanx (MCP joint)",
                          3: "distal phalanx (IP joint)"}[n])
        prev_b = bn
        pos = add(pos, mul(length, dt))

build_left_side()

def mirror_name(n):
    return n[:-2] + "_r" if isinstance(n, str) and n.endswith("_l") else n

def mirror_block(b):
    m = json.loads(json.dumps(b))
    for k in ("name", "entry", "exit"):
        if k in m: m[k] = mirror_name(m[k])
    if m.get("parent"): m["parent"] = mirror_name(m["parent"])
    if "connections" in m: m["connections"] = [mirror_name(c) for c in m["connections"]]
    if "side" in m: m["side"] = "r"
    if "bone" in m:
        bone = m["bone"]
        bone["offset"] = rnd(mirror(bone["offset"]))
        bone["frame"]["x"] = rnd(mirror(bone["frame"]["x"]))
        bone["frame"]["z"] = rnd(mul(-1, mirror(bone["frame"]["z"])))
        for d in bone["dofs"]:
            if d["axis"] in ("x", "y"): d["sign"] = -d["sign"]
    return m

left = [b for b in blocks if b.get("side") == "l"]
for b in left:
    blocks.append(mirror_block(b))
    n = b["name"]
    if n in joint_pos:
        mn = mirror_name(n)
        joint_pos[mn] = mirror(joint_pos[n])
        x, yy, z = frames[n]
        frames[mn] = (mirror(x), mirror(yy), mul(-1, mirror(z)))

# ------------------------------------------------------------------ sites
sites = {}
def add_site(name, summary, none=None, sided=None, phalanx=None):
    """none: (bone, world position); sided: fn(side) -> (bone, world position) computed on the
    left and mirrored; phalanx: fn(side, n) -> (bone, world position)."""
    forms = []
    def entry(bone, pos):
        return {"bone": bone, "offset": rnd(sub(pos, joint_pos[bone]))}
    if none:
        forms.append({"args": "none", **entry(*none)})
    if sided:
        bone, pos = sided("l")
        forms.append({"args": "hand", "sides": {"l": entry(bone, pos),
                                                "r": entry(mirror_name(bone), mirror(pos))}})
    if phalanx:
        per = {"l": [], "r": []}
        for n in (1, 2, 3):
            bone, pos = phalanx("l", n)
            per["l"].append(entry(bone, pos))
            per["r"].append(entry(mirror_name(bone), mirror(pos)))
        forms.append({"args": "hand_phalanx", "phalanx": {"min": 1, "max": 3}, "sides": per})
    sites[name] = {"summary": summary, "forms": forms}

def sym(bone_l, pos): return lambda s: (bone_l, pos)

# Torso (world rest positions; the spine joints are at x = z = 0).
add_site("AB", "abdomen", none=("belly", W(0, 15.8, 1.5)), sided=sym("belly", W(1.1, 15.8, 1.3)))
add_site("ABST", "centre of the abdomen/sternum area (anchor of signing space)",
         none=("waist", W(0, 17.4, 1.55)), sided=sym("waist", W(1.2, 17.4, 1.35)))
add_site("ST", "upper chest", none=("thorax", W(0, 19.4, 1.45)), sided=sym("thorax", W(1.3, 19.4, 1.25)))
add_site("NK", "neck (front; sided: side of the neck)", none=("neck", W(0, 20.9, 0.65)),
         sided=sym("neck", W(0.55, 20.9, 0.2)))
add_site("ARMpit", "armpit", sided=sym("thorax", W(2.05, 19.2, 0.0)))
# Head.
add_site("HEAD", "head (centre; sided: side of the head)", none=("head", W(0, 23.1, 0.35)),
         sided=sym("head", W(0.95, 23.1, 0.25)))
add_site("CH", "crown (sided: temple)", none=("head", W(0, 23.95, 0.15)), sided=sym("head", W(0.82, 23.35, 0.95)))
add_site("BEB", "back of the skull", none=("head", W(0, 23.1, -1.15)))
add_site("FH", "forehead", none=("head", W(0, 23.5, 1.35)), sided=sym("head", W(0.5, 23.5, 1.25)))
add_site("NO", "nose (sided: nostril)", none=("head", W(0, 22.75, 1.65)), sided=sym("head", W(0.2, 22.75, 1.5)))
add_site("MO", "mouth [choice]", none=("head", W(0, 22.3, 1.35)))
add_site("CHIN", "chin [choice]", none=("head", W(0, 21.8, 1.2)))
add_site("CB", "cheekbone", sided=sym("head", W(0.7, 22.85, 1.1)))
add_site("EB", "eyebrow", sided=sym("head", W(0.45, 23.25, 1.35)))
add_site("EBi", "eyebrow, inner end", sided=sym("head", W(0.2, 23.25, 1.4)))
add_site("EBe", "eyebrow, outer end", sided=sym("head", W(0.72, 23.22, 1.2)))
add_site("EYE", "eye", sided=sym("head", W(0.45, 23.1, 1.3)))
add_site("CK", "cheek", sided=sym("head", W(0.75, 22.6, 1.05)))
add_site("EAR", "ear", sided=sym("head", W(1.05, 22.95, -0.1)))
# Arm (local offsets: clavicle x lateral, y forward, z down; upper arm and forearm x down,
# y forward, z medial on the left).
add_site("SH", "shoulder (top)", sided=lambda s: ("clavicle_l", local("clavicle_l", 2.34, 0, -0.55)))
add_site("ARM", "upper arm, outer face", sided=lambda s: ("shoulder_l", local("shoulder_l", UPPER_ARM / 2, 0, -0.55)))
add_site("ARMsh", "upper arm near the shoulder", sided=lambda s: ("shoulder_l", local("shoulder_l", 0.6, 0, -0.6)))
add_site("EL", "elbow (point, behind)", sided=lambda s: ("elbow_l", local("elbow_l", 0, -0.4, 0)))
add_site("ELi", "elbow, inner (crease)", sided=lambda s: ("elbow_l", local("elbow_l", 0, 0.35, 0)))
add_site("F_ARM", "forearm, back", sided=lambda s: ("elbow_l", local("elbow_l", FOREARM / 2, 0, -0.3)))
add_site("F_ARMi", "forearm, inner (palmar side)", sided=lambda s: ("elbow_l", local("elbow_l", FOREARM / 2, 0, 0.3)))
add_site("WR", "wrist (little-finger edge)", sided=lambda s: ("elbow_l", local("elbow_l", FOREARM, -0.3, 0)))
add_site("WRi", "wrist, inner (palmar side)", sided=lambda s: ("elbow_l", local("elbow_l", FOREARM, 0, 0.22)))
add_site("WRt", "wrist, top (back of the wrist)", sided=lambda s: ("elbow_l", local("elbow_l", FOREARM, 0, -0.22)))
# Hand (palm bone local: x towards the knuckles, y palmar, z towards the little finger on the left).
add_site("PA", "palm centre", sided=lambda s: ("wrist_l", local("wrist_l", 0.75, 0.2, 0)))
add_site("H_BACK", "back of the hand", sided=lambda s: ("wrist_l", local("wrist_l", 0.75, -0.2, 0)))
add_site("H_EDGE", "little-finger edge of the hand", sided=lambda s: ("wrist_l", local("wrist_l", 0.7, 0, 0.72)))
add_site("viande", "thenar pad (the fleshy base of the thumb)",
         sided=lambda s: ("wrist_l", local("wrist_l", 0.5, 0.25, -0.45)))
# Fingers. Phalanx n: fingers 1 proximal, 2 intermediate, 3 distal; thumb 1 metacarpal,
# 2 proximal, 3 distal. Phalanx-local: x along the bone, y palmar (pad side), z the flexion axis.
digit_len = {"thumb": (0.63, 0.45, 0.40)}
digit_rad = {"thumb": THUMB_RADIUS}
for (name, meta, l1, l2, l3, r, rad) in FINGERS:
    digit_len[name] = (l1, l2, l3)
    digit_rad[name] = rad
for name in ("thumb", "index", "middle", "ring", "little"):
    X = LETTER[name]
    L = digit_len[name]
    rho = digit_rad[name]
    def bone(n, name=name): return f"{name}_{n}_l"
    def at(n, lx, ly, lz, name=name): return (bone(n), local(bone(n), lx, ly, lz))
    add_site(f"{X}_TIP", f"{name} tip", sided=lambda s, at=at, L=L: at(3, L[2], 0, 0))
    add_site(f"{X}_PAD", f"{name} pad", sided=lambda s, at=at, L=L, rho=rho: at(3, L[2] - 0.12, rho, 0))
    add_site(f"{X}_NA", f"{name} nail", sided=lambda s, at=at, L=L, rho=rho: at(3, L[2] - 0.12, -rho, 0))
    add_site(f"{X}_BACK", f"{name}, back of phalanx n",
             phalanx=lambda s, n, at=at, L=L, rho=rho: at(n, L[n - 1] / 2, -rho, 0))
    add_site(f"{X}_INT", f"{name}, palmar face of phalanx n",
             phalanx=lambda s, n, at=at, L=L, rho=rho: at(n, L[n - 1] / 2, rho, 0))
    add_site(f"{X}_KN", f"{name}, knuckle (dorsal) at the base of phalanx n",
             phalanx=lambda s, n, at=at, rho=rho: at(n, 0, -rho, 0))
    add_site(f"{X}_KNi", f"{name}, inner (palmar) side of the joint at the base of phalanx n",
             phalanx=lambda s, n, at=at, rho=rho: at(n, 0, rho, 0))
    add_site(f"{X}_KNl", f"{name}, lateral side of the joint at the base of phalanx n (local +z)",
             phalanx=lambda s, n, at=at, rho=rho: at(n, 0, 0, rho))
    add_site(f"{X}_t", f"{name}, side of phalanx n facing the thumb (local -z)",
             phalanx=lambda s, n, at=at, L=L, rho=rho: at(n, L[n - 1] / 2, 0, -rho))

# --------------------------------------------------------- language bones
def bvec(bone, dirv=(1, 0, 0), nrm=(0, 1, 0)):
    return {"bone": bone, "dir": list(dirv), "nrm": list(nrm)}
bones = {
    "head": {"summary": "head: DIR up the skull, NRM out of the face", "forms": [{"args": "none", **bvec("head")}]},
    "neck": {"summary": "neck: DIR upwards, NRM forwards", "forms": [{"args": "none", **bvec("neck")}]},
    "thorax": {"summary": "thorax: DIR upwards, NRM out of the chest", "forms": [{"args": "none", **bvec("thorax")}]},
}
def sided_bone(lang, bone_l, summary, nrm_l=(0, 1, 0), nrm_r=(0, 1, 0)):
    bones[lang] = {"summary": summary, "forms": [{"args": "hand", "sides": {
        "l": bvec(bone_l, nrm=nrm_l), "r": bvec(mirror_name(bone_l), nrm=nrm_r)}}]}
sided_bone("clavicle", "clavicle_l", "clavicle: DIR from the sternum to the shoulder, NRM forwards")
sided_bone("arm", "shoulder_l", "upper arm: DIR shoulder to elbow, NRM its front (flexion side)")
sided_bone("forearm", "elbow_l", "forearm: DIR elbow to wrist, NRM out of its palmar face",
           nrm_l=(0, 0, 1), nrm_r=(0, 0, -1))
sided_bone("palm", "wrist_l", "palm: DIR wrist to knuckles, NRM out of the palmar face")
for name in ("thumb", "index", "middle", "ring", "little"):
    bones[name] = {"summary": f"{name} phalanx n: DIR towards the tip, NRM out of the pad side"
                   + (" (thumb: 1 metacarpal, 2 proximal, 3 distal)" if name == "thumb" else
                      " (1 proximal, 2 intermediate, 3 distal)"),
                   "forms": [{"args": "hand_phalanx", "phalanx": {"min": 1, "max": 3}, "sides": {
                       s: [bvec(f"{name}_{n}_{s}") for n in (1, 2, 3)] for s in ("l", "r")}}]}

# --------------------------------------------------------- dependencies
dynamic = []
distributions = []
for s in ("l", "r"):
    for (name, *_rest) in FINGERS:
        dynamic.append({"dof": f"{name}_1_{s}.abduction", "driver": f"{name}_1_{s}.flexion",
                        "driver_range": [0, 90], "min": [-20, 0], "max": [20, 0],
                        "summary": "|abduction| <= 20 (1 - flexion/90): no spreading in a fist"})
        distributions.append({"name": f"{name}_{s}.dip", "kind": "ratio",
                              "source": f"{name}_2_{s}.flexion", "target": f"{name}_3_{s}.flexion",
                              "ratio": 2.0 / 3.0, "summary": "DIP = 2/3 PIP (Losson 2000)"})
    distributions.append({"name": f"shoulder_complex_{s}", "kind": "badler_shoulder",
                          "clavicle_elevation": f"clavicle_{s}.elevation",
                          "clavicle_antepulsion": f"clavicle_{s}.antepulsion",
                          "shoulder_elevation": f"shoulder_{s}.elevation",
                          "shoulder_antepulsion": f"shoulder_{s}.antepulsion",
                          "summary": "Badler et al. 1999: clavicle and gleno-humeral share of the arm's "
                                     "total antepulsion theta and elevation phi"})
for what, w in (("flexion", (0.40, 0.35, 0.25)), ("rotation", (0.20, 0.30, 0.50)), ("bend", (0.30, 0.40, 0.30))):
    distributions.append({"name": f"trunk.{what}", "kind": "weights",
                          "targets": [{"dof": f"{seg}.{what}", "weight": wt}
                                      for seg, wt in zip(("belly", "waist", "thorax"), w)],
                          "summary": "[choice] spine distribution, lower to upper segment"})

thumbs = [{"side": s, "block": f"cmc_{s}", "scaphoid": f"scaphoid_{s}", "trapezium": f"trapezium_{s}",
           "metacarpal": f"thumb_1_{s}", "opposition": f"scaphoid_{s}.opposition",
           "flexion": f"scaphoid_{s}.flexion", "axis_angle_deg": 9.0} for s in ("l", "r")]

doc = {
    "format": "zebc-skeleton",
    "version": 1,
    "name": "lsf-signer-thesis",
    "summary": "The thesis' virtual signer: functional blocks, DOFs, joint dependencies, the "
               "opposable thumb and the Zebedee body sites (docs/skeleton.md)",
    "unit": {"name": "thesis unit (the thesis' forearm is 3.5)", "centimetres": 7.0},
    "conventions": {
        "world": "+Y up, +Z forward, +X the signer's left; rest pose: standing, arms hanging, "
                 "palms facing the thighs, fingers down, thumbs forward",
        "geometry": "bone offsets, frames and site offsets are in world axes at the rest pose",
        "bone_frame": "x directing axis (joint to child), z flexion axis, y = z cross x (the side "
                      "flexion moves towards); q_local = q_rest * qZ * qY * qX",
        "angles": "degrees; a DOF turns by sign * angle about its local axis",
    },
    "blocks": blocks,
    "dynamic_ranges": dynamic,
    "distributions": distributions,
    "thumb_cmc": thumbs,
    "vocabulary": {"sides": ["l", "r"], "sites": sites, "bones": bones},
}
text = json.dumps(doc, indent=1)
# Short arrays of numbers or names on one line, so the file reads as a table.
text = re.sub(r"\[\s*([^\[\]{}]*?)\s*\]", lambda m: "[" + re.sub(r"\s*\n\s*", " ", m.group(1)) + "]", text)
def flat_object(m):
    body = re.sub(r"\s*\n\s*", " ", m.group(1))
    return "{" + body + "}" if len(body) < 160 else m.group(0)
text = re.sub(r"\{\s*([^{}]*?)\s*\}", flat_object, text)
sys.stdout.write(text + "\n")
