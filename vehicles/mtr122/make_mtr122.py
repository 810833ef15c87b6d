#!/usr/bin/env python3
"""Writes the MTR 122 system files (mtr122.ssd, mtr122.ssv) from the assumptions below.

The generated files are committed; this script is how they were made, so that a changed
assumption changes every place that depends on it (node numbers, joint positions, masses).
Run it from anywhere: python3 vehicles/mtr122/make_mtr122.py. It does not touch the calibrated
values (mtr122_calibrated.ssv, written by `mowersim calibrate`, docs/vehicle.md).

Vehicle axes: x forward, y left, z up; origin on the ground below the rear end of the
longerons, on the centre line (docs/plate.md uses the same frame).
"""
import argparse
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))

# --- Longerons (decision 15 settled: 40 x 60 x 3 mm, the plate's layout) -------------------
ELEMENTS = 48          # the paper's count; --elements N writes the variant mtr122_eN.* (convergence)
PLATE_MODES = 30       # fixed-interface modes of the plate; --plate-modes 60: mtr122_p60.* (convergence)
LENGTH = 1.58          # m: 48 elements of 32.9 mm (paper: "about 33 mm")
RAIL_Y = 0.30          # m: axes at y = +-0.30 (docs/plate.md)
RAIL_Z = 0.32          # m: axis height; the plate's mid-surface is at 0.352 (32 mm above)
WIDTH, HEIGHT, WALL = 0.04, 0.06, 0.003
RHO, E, NU = 7850.0, 2.1e11, 0.29
G = E / (2 * (1 + NU))  # steel's shear modulus: the first guess of the rails' (calibrated) G
DX = LENGTH / ELEMENTS
AREA = WIDTH * HEIGHT - (WIDTH - 2 * WALL) * (HEIGHT - 2 * WALL)
RAIL_MASS = RHO * AREA * LENGTH
STRUCT_BETA = 1e-4     # s: stiffness-proportional damping of steel frames (zeta = beta w / 2)


BRACKET = LENGTH / 48  # m: length of a body's bracket on a rail (one element of the 48)


STATIONS_ON_48 = False  # --stations-on-48: joints and probes at the 48-element model's nodes


def node(x):
    """Nearest longeron node to x (m); with STATIONS_ON_48 the node at the position the
    48-element model's nearest node has (mesh convergence with the joints where they were)."""
    if STATIONS_ON_48:
        return max(0, min(ELEMENTS, round(x / (LENGTH / 48)) * (ELEMENTS // 48)))
    return max(0, min(ELEMENTS, round(x / DX)))


def node_x(i):
    return i * DX


# --- Wheels and tires ------------------------------------------------------------------------
REAR_X, FRONT_X = 0.20, 0.20 + 1.25          # wheelbase 1250 mm (paper, Table 1)
REAR_R, FRONT_R = 0.254, 0.203               # 20x10.00-10 and 16x6.50-8: half the diameter
REAR_TRACK, FRONT_TRACK = 0.86, 0.75          # rear outer width 0.86 + 0.254 = 1.11 m < 1.255 m
TIRE_K_GUESS = 125000.0                       # N/m: 0.5 MN/m in all for heave near 8 Hz

# --- Rigid bodies: name -> mass, cog, box (dx, dy, dz), attachment nodes, reason -------------
BODIES = [
    ("front_axle", 8.0, (FRONT_X, 0.0, FRONT_R), (0.08, 0.75, 0.08), None,
     "axle beam, spindles and steering knuckles: a steel beam across the front track, "
     "pivoting about x at its centre (a lawn tractor's swing axle)"),
    ("rear_axle", 17.0, (REAR_X, 0.0, REAR_R), (0.25, 0.60, 0.25), 0.18,
     "Tuff Torq K46 hydrostatic transaxle 15 kg (paper) + 2 kg brackets; bolted under the "
     "rails at two stations each side"),
    ("cutting_deck", 42.0, (0.72, 0.0, 0.15), (0.55, 1.22, 0.15), 0.70,
     "cutting deck 42 kg (paper), 1220 mm blades: hung below the rails between the axles from "
     "four hangers"),
    ("rear_plate", 4.5, (0.02, 0.0, 0.30), (0.05, 0.60, 0.30), 0.0,
     "rear L-beam, rear plate and hitch: a folded plate across the rails' rear ends"),
    ("seat_structure", 14.0, (0.40, 0.0, 0.72), (0.45, 0.50, 0.55), 0.38,
     "seat, seat frame and folded seat plate (paper sec. 2.1) above the rear axle"),
    ("steering_structure", 6.0, (0.85, 0.0, 0.80), (0.30, 0.40, 0.60), 0.70,
     "steering column, wheel and linkage in front of the seat"),
    ("engine", 29.5, (1.16, 0.0, 0.353 + 0.327 / 2), (0.479, 0.411, 0.327), None,
     "Briggs & Stratton INTEK 5-210 AVS, 29.5 kg dry, 479 x 411 x 327 mm box (paper), "
     "inertia of the homogeneous box, standing on the plate's top face (z = 0.353 m)"),
    ("steering_frame", 21.5, (1.35, 0.0, 0.62), (0.45, 0.60, 0.50), 1.54,
     "front U-beam, dashboard frame, fuel tank (with fuel), battery, hood and panels; it "
     "carries the front axle's pivot. 21.5 kg: 18 kg and the 3.5 kg the 3 mm plate does not "
     "have (the least known of the masses)"),
]
PIVOT = (FRONT_X, 0.0, 0.28)  # front axle pivot, between the axle (0.203) and the rails

# Bodies welded across the rails' ends (paper sec. 2.1: the rails "are connected by a U-shape
# beam at the front end ... and by an L-shape beam at the rear end. All the connections are
# obtained through welded joint"): a fixed joint at one node of each rail, no connecting rod.
# One station per rail cannot make the body a rigid link along the rail (the paper's "fixed
# constraints ... too much stiffness"); it makes the body a cross-member that ties the two
# rails' rotations about their axes, the way a ladder frame's end cross-members do.
WELDED = ("rear_plate", "steering_frame")


def box_inertia(m, d):
    a, b, c = d
    return (m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12)


# --- Plate interface (docs/plate.md): weld and bolt nodes, z = 0.352 ------------------------
WELD_X = [0.84, 0.94, 1.02, 1.12, 1.20, 1.30, 1.38, 1.48]
BOLTS = {"bolt_RR": (0.96, -0.16), "bolt_RL": (0.96, 0.16), "bolt_FR": (1.36, -0.16),
         "bolt_FL": (1.36, 0.16)}
PLATE_T = 0.003       # m: 3 mm sheet, the rails' wall (docs/vehicle.md: why not 4 mm)
PLATE_Z = 0.35 + PLATE_T / 2  # mid-surface: on the rails' top face (axis 0.32 + 0.03)
PLATE_MASS = 14.017 * PLATE_T / 0.004  # kg: the 4 mm resource's 14.017 kg (docs/plate.md) x t

# --- Probes: vertical, on the rails (docs/vehicle.md: why these points) ----------------------
PROBES = [("P1", "longeron_left", 1.52), ("P2", "longeron_right", 1.52),
          ("P3", "longeron_left", 0.79), ("P4", "longeron_right", 0.79),
          ("P5", "longeron_left", 0.066), ("P6", "longeron_right", 0.066)]


def real(name, value, unit):
    return (f'    <ssv:Parameter name="{name}"><ssv:Real value="{value:.10g}" unit="{unit}"/>'
            f'</ssv:Parameter>')


def comment(text):
    return f"    <!-- {text} -->"


def main():
    global ELEMENTS, DX, PLATE_MODES, STATIONS_ON_48
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--elements", type=int, default=48, help="elements per longeron")
    parser.add_argument("--plate-modes", type=int, default=30, choices=(30, 60),
                        help="fixed-interface modes of the plate (the FMUs built for the vehicle)")
    parser.add_argument("--stations-on-48", action="store_true",
                        help="joints and probes at the nodes the 48-element model uses "
                             "(elements a multiple of 48; writes mtr122_eN_s48.*)")
    args = parser.parse_args()
    ELEMENTS = args.elements
    STATIONS_ON_48 = args.stations_on_48
    if STATIONS_ON_48 and ELEMENTS % 48:
        parser.error("--stations-on-48 needs a multiple of 48 elements")
    PLATE_MODES = args.plate_modes
    DX = LENGTH / ELEMENTS
    stem = "mtr122" if ELEMENTS == 48 else f"mtr122_e{ELEMENTS}"
    if PLATE_MODES != 30:
        stem += f"_p{PLATE_MODES}"
    if STATIONS_ON_48 and ELEMENTS != 48:
        stem += "_s48"
    # The lumped mass with its sparse Jacobian (docs/beam.md: 4.7e-5 on the modes below 50 Hz,
    # a third of the modal time and half the memory of the consistent mass; docs/decisions.md).
    beam_fmu = "TimoshenkoBeamLumped" + ("" if ELEMENTS == 48 else str(ELEMENTS))
    # The plate FMUs of this vehicle: components/plate/CMakeLists.txt, MOWERSIM_PLATE_VARIANTS.
    plate_fmu = "CraigBamptonPlate3mm" + ("" if PLATE_MODES == 30 else str(PLATE_MODES))
    ssv, joints = [], []
    # Longerons.
    for side, y in (("left", RAIL_Y), ("right", -RAIL_Y)):
        c = f"longeron_{side}"
        ssv.append(comment(
            f"{c}: steel rectangular tube {WIDTH*1e3:.0f} x {HEIGHT*1e3:.0f} x {WALL*1e3:.0f} mm "
            f"(decision 15), {LENGTH} m from the rear end, axis at y = {y:+.2f} m, z = {RAIL_Z} m; "
            f"{ELEMENTS} elements of {DX*1e3:.1f} mm; mass {RAIL_MASS:.3f} kg. Rayleigh beta "
            f"{STRUCT_BETA} s: about 1 % damping at 30 Hz, what welded steel frames show. "
            f"youngs_modulus and shear_modulus: steel's here (first guesses), effective values "
            f"calibrated in mtr122_calibrated.ssv: E for the frame's bending, G apart from it for "
            f"the closed tube's St Venant torsion (docs/vehicle.md)"))
        for n, v, u in (("length", LENGTH, "m"), ("width", WIDTH, "m"), ("height", HEIGHT, "m"),
                        ("wall_thickness", WALL, "m"), ("youngs_modulus", E, "Pa"),
                        ("poissons_ratio", NU, "1"), ("density", RHO, "kg/m3"),
                        ("start_x", 0.0, "m"), ("start_y", y, "m"), ("start_z", RAIL_Z, "m"),
                        ("rayleigh_beta", STRUCT_BETA, "s"), ("shear_modulus", G, "Pa")):
            ssv.append(real(f"{c}.{n}", v, u))
    ssv.append(comment(f"plate: the CraigBamptonPlate geometry (docs/plate.md) in {PLATE_T*1e3:.0f} mm "
                       f"sheet ({PLATE_MASS:.3f} kg, {PLATE_MODES} fixed-interface modes; FMU "
                       f"{plate_fmu}), same damping as the rails. 3 mm, the rails' wall, not the "
                       f"default resource's 4 mm: the plate's bending sets the second torsion mode "
                       f"(47.6 Hz at 4 mm, FE 37 Hz), a choice informed by the fit (docs/vehicle.md)"))
    ssv.append(real("plate.rayleigh_beta", STRUCT_BETA, "s"))

    # Rigid bodies.
    for name, m, cog, box, stations, why in BODIES:
        ixx, iyy, izz = box_inertia(m, box)
        ssv.append(comment(f"{name}: {why}. {m} kg at ({cog[0]:.3f}, {cog[1]:.3f}, {cog[2]:.4f}) m; "
                           f"inertia of a homogeneous {box[0]:.3f} x {box[1]:.3f} x {box[2]:.3f} m box"))
        for n, v in (("mass", m),):
            ssv.append(real(f"{name}.{n}", v, "kg"))
        for n, v in zip(("cog_x", "cog_y", "cog_z"), cog):
            ssv.append(real(f"{name}.{n}", v, "m"))
        for n, v in zip(("ixx", "iyy", "izz"), (ixx, iyy, izz)):
            ssv.append(real(f"{name}.{n}", v, "kg.m2"))
        ports = []
        if stations is not None:
            # A bracket on each rail: a spherical joint at the station's node and a vertical
            # connecting rod (60 mm, massless) one element further on, which sets the body's
            # pitch. Spherical joints at two stations far apart would make the rigid body a
            # rigid link along the rail and stiffen its bending (the paper's "fixed joints made
            # the longerons too stiff"); two spherical joints one element apart would tie the
            # rail's axial stretch over that element to the body (a near-redundant constraint).
            i = node(stations)
            j = node(node_x(i) + BRACKET)
            welded = name in WELDED
            for side, y in (("left", RAIL_Y), ("right", -RAIL_Y)):
                ports.append((f"longeron_{side}.n{i}", (node_x(i), y, RAIL_Z),
                              "fixed" if welded else "spherical"))
            for side, y in (("left", RAIL_Y), ("right", -RAIL_Y)):
                if not welded:
                    ports.append((f"longeron_{side}.n{j}", (node_x(j), y, RAIL_Z - 0.06), "rod"))
        if name == "engine":
            for region, (bx, by) in BOLTS.items():
                ports.append((f"plate.{region}", (bx, by, PLATE_Z), "fixed"))
        for k, (target, pos, kind) in enumerate(ports, start=1):
            for n, v in zip(("x", "y", "z"), pos):
                ssv.append(real(f"{name}.p{k}_{n}", v, "m"))
            joints.append((f"{name}_{target.replace('.', '_')}", kind, f"{name}.p{k}", target, None))
        extra = len(ports) + 1
        if name == "rear_axle":
            for side, y, tire in (("left", REAR_TRACK / 2, "tire_rl"), ("right", -REAR_TRACK / 2, "tire_rr")):
                for n, v in zip(("x", "y", "z"), (REAR_X, y, REAR_R)):
                    ssv.append(real(f"{name}.p{extra}_{n}", v, "m"))
                joints.append((f"hub_{tire[5:]}", "revolute", f"{name}.p{extra}", f"{tire}.hub", "0 1 0"))
                extra += 1
        if name == "front_axle":
            for n, v in zip(("x", "y", "z"), PIVOT):
                ssv.append(real(f"{name}.p1_{n}", v, "m"))
            for side, y, tire in (("left", FRONT_TRACK / 2, "tire_fl"), ("right", -FRONT_TRACK / 2, "tire_fr")):
                extra += 1
                for n, v in zip(("x", "y", "z"), (FRONT_X, y, FRONT_R)):
                    ssv.append(real(f"{name}.p{extra}_{n}", v, "m"))
                joints.append((f"hub_{tire[5:]}", "revolute", f"{name}.p{extra}", f"{tire}.hub", "0 1 0"))
        if name == "steering_frame":
            for n, v in zip(("x", "y", "z"), PIVOT):
                ssv.append(real(f"{name}.p{extra}_{n}", v, "m"))
            joints.append(("front_axle_pivot", "revolute", "front_axle.p1", f"{name}.p{extra}", "1 0 0"))

    # Tires.
    for tire, x, y, r, m, spin, tilt in (
            ("tire_fl", FRONT_X, FRONT_TRACK / 2, FRONT_R, 6.0, 0.09, 0.05),
            ("tire_fr", FRONT_X, -FRONT_TRACK / 2, FRONT_R, 6.0, 0.09, 0.05),
            ("tire_rl", REAR_X, REAR_TRACK / 2, REAR_R, 10.5, 0.40, 0.22),
            ("tire_rr", REAR_X, -REAR_TRACK / 2, REAR_R, 10.5, 0.40, 0.22)):
        size = "16x6.50-8" if tire[5] == "f" else "20x10.00-10"
        ssv.append(comment(
            f"{tire}: {size}, {m} kg (paper); spin inertia ~0.6 m r^2, tilt about half of it; "
            f"hub at ({x:.3f}, {y:+.3f}, {r}) m (half the tire diameter). Radial stiffness: "
            f"first guess here, calibrated value in mtr122_calibrated.ssv; damping 10 % of "
            f"critical (paper)"))
        for n, v, u in (("wheel_mass", m, "kg"), ("spin_inertia", spin, "kg.m2"),
                        ("tilt_inertia", tilt, "kg.m2"), ("radial_stiffness", TIRE_K_GUESS, "N/m"),
                        ("damping_ratio", 0.1, "1"), ("hub_x", x, "m"), ("hub_y", y, "m"),
                        ("hub_z", r, "m")):
            ssv.append(real(f"{tire}.{n}", v, u))

    # Plate welds: fixed joints from each weld node to the nearest rail node (rigid offset:
    # 32 mm vertical, at most half an element along x).
    for side, y, tag in (("left", RAIL_Y, "L"), ("right", -RAIL_Y, "R")):
        for k, x in enumerate(WELD_X, start=1):
            joints.append((f"weld_{tag}{k}", "fixed", f"plate.weld_{tag}{k}",
                           f"longeron_{side}.n{node(x)}", None))

    total = sum(b[1] for b in BODIES) + 2 * RAIL_MASS + PLATE_MASS + 2 * 6.0 + 2 * 10.5
    header = f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- MTR 122 Proto 1 (paper sec. 2.3): every assumed value with its reason. Generated by
     make_mtr122.py; calibrated tire stiffnesses and rail moduli override these in mtr122_calibrated.ssv.
     Total mass {total:.3f} kg (paper: 200 kg): rigid bodies {sum(b[1] for b in BODIES)} kg,
     rails 2 x {RAIL_MASS:.3f} kg, plate {PLATE_MASS:.3f} kg, tires 2 x 6.0 + 2 x 10.5 kg. -->
<ssv:ParameterSet
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="mtr122">
  <ssv:Parameters>
"""
    with open(os.path.join(HERE, stem + ".ssv"), "w") as f:
        f.write(header + "\n".join(ssv) + "\n  </ssv:Parameters>\n</ssv:ParameterSet>\n")

    comps = [("longeron_left", beam_fmu), ("longeron_right", beam_fmu),
             ("plate", plate_fmu)]
    comps += [(b[0], "RigidBody") for b in BODIES]
    comps += [(t, "Tire") for t in ("tire_fl", "tire_fr", "tire_rl", "tire_rr")]
    elems = "\n".join(
        f'      <ssd:Component name="{n}" type="application/x-fmu-sharedlibrary"\n'
        f'                     source="../../build/fmus/{fmu}.fmu"/>' for n, fmu in comps)
    jl = []
    for name, kind, a, b, axis in joints:
        ax = f' axis="{axis}"' if axis else ""
        jl.append(f'          <mech:Joint name="{name}" type="{kind}" a="{a}" b="{b}"{ax}/>')
    pl = [f'          <mech:Probe name="{p}" at="{c}.n{node(x)}" direction="0 0 1"/>'
          for p, c, x in PROBES]
    ssd = f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- MTR 122 Proto 1 lawn tractor (paper sec. 2.3; docs/vehicle.md): two TimoshenkoBeam
     longerons ({ELEMENTS} elements), the 3 mm CraigBamptonPlate ({PLATE_MODES} fixed-interface modes)
     welded to them (fixed joints, 16 weld regions), eight rigid bodies (spherical joints and
     connecting rods to the rails; the rear L-beam and the front U-beam welded across the rails'
     ends, fixed joints; the engine bolted to the plate's four bolt regions), four tires on
     revolute hub joints, the front axle pivoting about x. Generated by make_mtr122.py; values
     and reasons in {stem}.ssv, calibrated tire stiffnesses and rail moduli in
     mtr122_calibrated.ssv (made by `mowersim calibrate`, docs/vehicle.md). -->
<ssd:SystemStructureDescription
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:mech="urn:mowersim:mechanics:1"
    version="1.0" name="mtr122" generationTool="mowersim make_mtr122.py">
  <ssd:System name="mtr122">
    <ssd:ParameterBindings>
      <ssd:ParameterBinding source="{stem}.ssv"/>
      <ssd:ParameterBinding source="mtr122_calibrated.ssv"/>
    </ssd:ParameterBindings>
    <ssd:Elements>
{elems}
    </ssd:Elements>
    <ssd:Annotations>
      <ssc:Annotation type="org.mowersim.mechanics">
        <mech:Mechanics gravity="true">
{chr(10).join(jl)}
          <!-- Probes (laser vibrometer, vertical): front, middle and rear of each rail; P2 is
               the shaker point (docs/vehicle.md). -->
{chr(10).join(pl)}
        </mech:Mechanics>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"""
    with open(os.path.join(HERE, stem + ".ssd"), "w") as f:
        f.write(ssd)
    print(f"{stem}.ssd: {len(comps)} components, {len(joints)} joints; total mass {total:.3f} kg")


if __name__ == "__main__":
    main()
