#!/usr/bin/env python3
"""The longer, optional blind suite of the diagnosis (docs/diagnosis.md, "Blind cases").

Draws N effects at random (seeded) from the library, at random places and sizes (the ranges of
tests/diagnosis draw_any), synthesizes "measured" FRFs with 1 or 2 % noise through the FMUs,
diagnoses them, and counts the cases where the kind and the location are named (or, for the
control, "no significant discrepancy"), the size within 25 % and the gain at least 0.7.
Usage: bench/diagnose_blind.py [N=30] [SEED=1] [BUILD=build]
"""
import json
import random
import subprocess
import sys
import tempfile

n = int(sys.argv[1]) if len(sys.argv) > 1 else 30
r = random.Random(int(sys.argv[2]) if len(sys.argv) > 2 else 1)
build = sys.argv[3] if len(sys.argv) > 3 else "build"
ssd = "vehicles/mtr122/mtr122.ssd"
tires = ["tire_fl", "tire_fr", "tire_rl", "tire_rr"]


def draw():
    kind = r.choice(["added_mass", "joint_rotational_stiffness", "tire_stiffness", "tire_damping",
                     "structural_damping", "shaker_armature", "sensor_gain", "none"])
    if kind == "added_mass":
        loc = r.choice(["longeron_left.n%d" % r.randint(2, 46), "longeron_right.n%d" % r.randint(2, 46), "engine",
                        "rear_plate", "cutting_deck", "plate.weld_L%d" % r.randint(1, 8),
                        "plate.weld_R%d" % r.randint(1, 8)])
        return kind, loc, r.uniform(3, 10), False, ""
    if kind == "joint_rotational_stiffness":
        return kind, "front_axle_pivot", r.uniform(2000, 20000), False, ""
    if kind == "tire_stiffness":
        f = r.uniform(0.6, 0.8) if r.random() < 0.5 else r.uniform(1.3, 1.7)
        return kind, r.choice(tires), f, True, ""
    if kind == "tire_damping":
        return kind, r.choice(tires), r.uniform(2, 4), True, ""
    if kind == "structural_damping":
        return kind, r.choice(["longeron_left", "longeron_right", "plate"]), r.uniform(2.5, 5), True, ""
    if kind == "shaker_armature":
        return kind, "P2", r.uniform(0.8, 3), False, ":15000"
    if kind == "sensor_gain":
        g = r.uniform(0.75, 0.9) if r.random() < 0.5 else r.uniform(1.12, 1.3)
        return kind, r.choice(["P1", "P3", "P4", "P5", "P6"]), g, False, ""
    return "none", "", 0.0, False, ""


passed = 0
with tempfile.TemporaryDirectory() as tmp:
    for k in range(n):
        kind, loc, value, relative, extra = draw()
        effect = "none" if kind == "none" else "%s:%s:%s%.6g%s" % (kind, loc, "*" if relative else "", value, extra)
        noise, seed = r.choice([0.01, 0.02]), r.randint(100, 10000)
        d = "%s/%d" % (tmp, k)
        s = subprocess.run([build + "/bin/mowersim", "synthesize", ssd, "--effect", effect, "--noise", str(noise),
                            "--floor", str(noise / 5), "--seed", str(seed), "--fmin", "2", "--resolution", "0.1",
                            "--out", d + "/m"], capture_output=True, text=True)
        if s.returncode == 0:
            s = subprocess.run([build + "/bin/mowersim", "diagnose", ssd, "--measured", d + "/m/measured_level1.uff",
                                "--out", d + "/d"], capture_output=True, text=True)
        if s.returncode != 0:
            print("FAIL %-60s %s" % (effect, s.stderr.strip().splitlines()[-1:]), flush=True)
            continue
        j = json.load(open(d + "/d/diagnosis.json"))
        c = j["cause"]
        if kind == "none":
            ok = not j["significant"]
        elif c is None or c["kind"] != kind or c["location"] != loc:
            ok = False
        else:
            base = list(c["baseline"].values())[0]
            truth = value * base if relative else value
            fitted = list(c["parameters"].values())[0]
            ok = abs((fitted - base) - (truth - base)) <= 0.25 * abs(truth - base) and j["gain"] >= 0.7
        passed += ok
        got = "none" if c is None else "%s at %s %s" % (c["kind"], c["location"], list(c["parameters"].values()))
        print("%s %-60s noise %.2f -> %s, gain %.2f" % ("ok  " if ok else "MISS", effect, noise, got, j["gain"]),
              flush=True)
print("%d of %d cases diagnosed right" % (passed, n))
