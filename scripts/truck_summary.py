#!/usr/bin/python3
"""One-screen summary of the truck demo (scripts/demo): the real modes, the complex modes at the
fixed speed, the driver seat-mount acceleration in the run-out band, the variant's reuse of the
cached components, and the wall time of each stage.

usage: truck_summary.py OUT_DIR --seat GRID [--band LO HI]

OUT_DIR is out/truck_4x2 with modes/, complex/, runout/, runout_speed/, road/, variant_soft_cab_mounts/,
logs/ and stage_times.csv as the demo writes them. The run-out decks use a 1 mm amplitude, so the
accelerations are per mm of run-out. Band values of the fixed-speed FRF: the peak amplitude over
the band and the RMS over frequency, sqrt(1/(f2 - f1) integral |a(f)|^2 df) (trapezoidal rule).
Exit status 1 when a file the demo should have written is missing.
"""
import argparse
import csv
import math
import os
import re
import sys


def rows_of(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def seat_acceleration(rows, seat, component, x_column):
    """(x, |a|) of the seat grid: -w^2 u from the displacement rows (frequency column in Hz)."""
    out = []
    for r in rows:
        if int(r["point"]) != seat or int(r["component"]) != component:
            continue
        if r.get("quantity", "DISPLACEMENT") != "DISPLACEMENT":  # speed CSV: one block per request
            continue
        f = float(r.get("frequency_hz") or r.get("frequency"))
        w = 2.0 * math.pi * f
        out.append((float(r[x_column]), w * w * math.hypot(float(r["real"]), float(r["imag"]))))
    return sorted(out)


def band_values(series, lo, hi):
    """Peak and RMS over [lo, hi] of a sampled |a(x)| (trapezoidal rule on |a|^2)."""
    pts = [(x, a) for x, a in series if lo - 1e-9 <= x <= hi + 1e-9]
    if len(pts) < 2:
        return float("nan"), float("nan"), float("nan")
    peak_x, peak = max(pts, key=lambda p: p[1])
    area = sum(0.5 * (a0 * a0 + a1 * a1) * (x1 - x0) for (x0, a0), (x1, a1) in zip(pts, pts[1:]))
    return peak, peak_x, math.sqrt(area / (pts[-1][0] - pts[0][0]))


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out")
    p.add_argument("--seat", type=int, required=True)
    p.add_argument("--band", nargs=2, type=float, default=[6.0, 9.0])
    a = p.parse_args(argv)
    out, missing = a.out, []

    def need(rel):
        path = os.path.join(out, rel)
        if not os.path.exists(path):
            missing.append(rel)
            return None
        return path

    lo, hi = a.band
    print("=" * 78)
    print("cvm 4x2 tractor demo (FE cab, frame and cab Craig-Bampton superelements)")
    print("=" * 78)
    modes = need("modes/truck_modes.csv")
    if modes:
        f = [float(r["cycles"]) for r in rows_of(modes)]
        print(f"Real modes (SOL 103): {len(f)} modes {f[0]:.2f} .. {f[-1]:.2f} Hz")
        print("  " + " ".join(f"{x:.2f}" for x in f[:24]) + (" ..." if len(f) > 24 else ""))
    roots = need("complex/truck_complex_roots.csv")
    if roots:
        osc = [r for r in rows_of(roots) if float(r["imag"]) > 0 and float(r["frequency_hz"]) > 0.1]
        osc.sort(key=lambda r: float(r["frequency_hz"]))
        low = [r for r in osc if float(r["frequency_hz"]) <= 20.0]
        least = min(low, key=lambda r: float(r["damping_coefficient"])) if low else None
        print(f"Complex modes at 80 km/h (SOL 110): {len(low)} oscillating roots below 20 Hz", end="")
        if least:
            print(f"; least damped {float(least['frequency_hz']):.2f} Hz, g = "
                  f"{float(least['damping_coefficient']):.4f}", end="")
        unstable = [r for r in low if float(r["damping_coefficient"]) < 0]
        print(f"; {len(unstable)} unstable")
    frf = need("runout/truck_frf.csv")
    if frf:
        rows = rows_of(frf)
        print(f"Seat mount (grid {a.seat}) acceleration, 1 mm first-order run-out, left front wheel, 80 km/h:")
        for comp, name in ((3, "vertical"), (2, "lateral ")):
            s = seat_acceleration(rows, a.seat, comp, "frequency")
            peak, at, rms = band_values(s, lo, hi)
            print(f"  {name}: peak {peak:.4g} m/s^2 at {at:.2f} Hz, RMS over {lo:g}-{hi:g} Hz {rms:.4g} m/s^2")
    speed = need("runout_speed/truck_speed_response.csv")
    if speed:
        rows = rows_of(speed)
        print("Speed-consistent run-out response 60-110 km/h (f = V / (2 pi R_e)):")
        for comp, name in ((3, "vertical"), (2, "lateral ")):
            s = [(3.6 * v, acc) for v, acc in seat_acceleration(rows, a.seat, comp, "speed")]
            if s:
                v, acc = max(s, key=lambda t: t[1])
                print(f"  {name}: largest {acc:.4g} m/s^2 at {v:.1f} km/h")
    road = need("road/truck_rms.csv")
    if road:
        print("Class B road (ISO 8608, independent tracks), 80 km/h, seat mount acceleration:")
        for r in rows_of(road):
            if int(r["grid"]) == a.seat and r["quantity"] == "ACCELERATION" and r["component"] in ("3", "2"):
                name = "vertical" if r["component"] == "3" else "lateral "
                w = f", ISO 2631-1 {r['weighting']}-weighted {float(r['weighted_rms']):.4g} m/s^2" if r["weighted_rms"] else ""
                print(f"  {name}: RMS {float(r['rms']):.4g} m/s^2 over {float(r['f_low']):g}-{float(r['f_high']):g} Hz{w}")
    log = need("logs/run_variant.log")
    if log:
        text = open(log).read()
        reused = len(re.findall(r"reused from the cache", text))
        print(f"Variant (soft front cab mounts): {reused} superelements reused from the cache")
    times = need("stage_times.csv")
    if times:
        t = {r["stage"]: float(r["seconds"]) for r in rows_of(times)}
        runs = [k for k in t if k.startswith("run_")]
        print("Stage times [s]: " + ", ".join(f"{k[4:]} {t[k]:.2f}" for k in runs))
        if "run_runout" in t and "run_variant" in t and "run_modes" in t:
            print(f"  first run (modes, reduces the parts) {t['run_modes']:.2f} s; variant run-out FRF "
                  f"{t['run_variant']:.2f} s = {100 * t['run_variant'] / t['run_modes']:.1f} % of it")
        plots = sum(t.get(k, 0.0) for k in t if k.startswith("plot_"))
        builds = sum(t.get(k, 0.0) for k in t if k.startswith("build_"))
        print(f"  vehicle builds {builds:.2f} s, plots {plots:.2f} s, truck total {t.get('truck_total', float('nan')):.1f} s")
    print("Plots: " + ", ".join(sorted(os.listdir(os.path.join(out, "plots")))) if os.path.isdir(
        os.path.join(out, "plots")) else "Plots: none")
    if missing:
        print("missing: " + ", ".join(missing), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
