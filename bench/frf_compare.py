#!/usr/bin/env python3
"""Sweep against analytic, as the issue's acceptance reads them (docs/frf.md): for each
response of two frf.csv files (the sweep's with <P>_coherence, the analytic one on the same
lines), the lines in [FMIN, FMAX] whose coherence is at least 0.99, and the largest difference
in magnitude (dB) and phase (degrees) there.
With MODES.csv (`mowersim modes`' modes.csv of the same system), also the peaks of the sweep:
the local maxima of the sum over the responses of |H|^2 (higher than the three lines either
side), each against the nearest mode, in units of the line spacing.
Usage: bench/frf_compare.py SWEEP.csv ANALYTIC.csv [FMIN FMAX [MODES.csv]]   (default 2 48 Hz)"""
import cmath
import csv
import math
import sys

sweep = list(csv.DictReader(open(sys.argv[1])))
analytic = {round(float(r["frequency_hz"]), 6): r for r in csv.DictReader(open(sys.argv[2]))}
fmin, fmax = (float(sys.argv[3]), float(sys.argv[4])) if len(sys.argv) > 4 else (2.0, 48.0)
probes = [k[: -len("_coherence")] for k in sweep[0] if k.endswith("_coherence")]
for p in probes:
    kept = total = 0
    worst_db = worst_deg = 0.0
    worst_f = None
    for r in sweep:
        f = float(r["frequency_hz"])
        a = analytic.get(round(f, 6))
        if f < fmin or f > fmax or a is None:
            continue
        total += 1
        if float(r[p + "_coherence"]) < 0.99:
            continue
        kept += 1
        hs = complex(float(r[p + "_re"]), float(r[p + "_im"]))
        ha = complex(float(a[p + "_re"]), float(a[p + "_im"]))
        d_db = abs(20 * math.log10(abs(hs) / abs(ha)))
        if d_db > worst_db:
            worst_db, worst_f = d_db, f
        worst_deg = max(worst_deg, abs(math.degrees(cmath.phase(hs / ha))))
    print("%s: %d of %d lines %g..%g Hz with coherence >= 0.99; worst %.2f dB (at %s Hz), %.2f deg"
          % (p, kept, total, fmin, fmax, worst_db, worst_f, worst_deg))

if len(sys.argv) > 5:
    modes = [float(r["frequency_hz"]) for r in csv.DictReader(open(sys.argv[5]))
             if float(r["frequency_hz"]) > 0]
    lines = [r for r in sweep if fmin <= float(r["frequency_hz"]) <= fmax]
    df = float(sweep[1]["frequency_hz"]) - float(sweep[0]["frequency_hz"])
    power = [sum(abs(complex(float(r[p + "_re"]), float(r[p + "_im"]))) ** 2 for p in probes)
             for r in lines]
    worst = 0.0
    for i in range(3, len(lines) - 3):
        if all(power[i] > power[j] for j in range(i - 3, i + 4) if j != i):
            f = float(lines[i]["frequency_hz"])
            m = min(modes, key=lambda x: abs(x - f))
            worst = max(worst, abs(f - m) / df)
            print("peak at %.3f Hz: nearest mode %.3f Hz, %.2f lines away" % (f, m, abs(f - m) / df))
    print("peaks against modes: the farthest %.2f lines (spacing %g Hz)" % (worst, df))
