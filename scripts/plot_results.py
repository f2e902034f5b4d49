#!/usr/bin/python3
"""PNG plots of cvm's CSV results (docs/plots.md). Run with Debian's own interpreter,
/usr/bin/python3 (python3-matplotlib, python3-numpy): a python3 found earlier on PATH may be a
separate installation without them.

  frf      magnitude (log) and phase against frequency, from <stem>_frf.csv (SOL 108:
           subcase,frequency,point,component,real,imag,magnitude,phase_deg), the excitation band
           shaded; --speed plots the same against vehicle speed, V = 2 pi R_e f / n (wheel order n,
           rolling radius R_e), or reads a speed-response CSV with a speed column.
  campbell frequency against speed, one line per track, markers coloured by damping g, from
           <stem>_campbell.csv (track,speed,frequency_hz,damping_g,...); optional wheel-order line.
  roots    damping against frequency of <stem>_complex_roots.csv (SOL 107/110).
  psd      log-log response PSD of chosen points from <stem>_psd.csv (subcase,grid,component,
           quantity,frequency_hz,psd[,weighting,weighted_psd]), the ISO 2631 weighted PSD dashed
           when present, RMS (trapezoid over the file's frequencies) in the legend.
  profile  a `cvm road synth` profile (x_m,z_m[,z_right_m]) and its PSD check (class PSD and
           Welch estimate, road_psd_check.csv), docs/road_comfort.md.

Exit status 2 with a message naming the file and column for unusable input.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COMPONENT_NAMES = {0: "scalar", 1: "T1 (x)", 2: "T2 (y)", 3: "T3 (z)", 4: "R1", 5: "R2", 6: "R3"}


class InputError(Exception):
    pass


def read_csv(path, required):
    """Rows of `path` as dicts; InputError naming the file when a required column is missing."""
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            rows = list(reader)
            header = reader.fieldnames or []
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror})")
    for group in required:  # each entry: a column name or a tuple of alternatives
        names = group if isinstance(group, tuple) else (group,)
        if not any(n in header for n in names):
            raise InputError(f"{path}: no column {' or '.join(names)} (header: {','.join(header)})")
    if not rows:
        raise InputError(f"{path}: no data rows")
    return rows, header


def number(row, name, path, line):
    try:
        return float(row[name])
    except (TypeError, ValueError):
        raise InputError(f"{path}:{line}: column {name}: '{row.get(name)}' is not a number")


def speed_of_frequency(f_hz, order, radius):
    """Vehicle speed in km/h at which wheel order n excites f: f = n V / (2 pi R_e)."""
    return 3.6 * 2.0 * math.pi * radius * np.asarray(f_hz) / order


def complex_series(rows, header, path, point, component, subcase, x_column, with_frequency=False):
    """(x, complex value) of one point/component, sorted by x; with_frequency: also the
    frequency_hz of each row (speed-response CSVs). Rows of a `quantity` column other than
    DISPLACEMENT are skipped (the derivative is applied by the caller)."""
    xs, zs, fs = [], [], []
    for line, r in enumerate(rows, start=2):
        if int(float(r["point"])) != point or int(float(r["component"])) != component:
            continue
        if "quantity" in header and r["quantity"] != "DISPLACEMENT":
            continue
        if subcase is not None and "subcase" in header and int(float(r["subcase"])) != subcase:
            continue
        if "real" in header and "imag" in header:
            z = complex(number(r, "real", path, line), number(r, "imag", path, line))
        else:
            phase = "phase_deg" if "phase_deg" in header else "phase"
            z = number(r, "magnitude", path, line) * np.exp(1j * math.radians(number(r, phase, path, line)))
        xs.append(number(r, x_column, path, line))
        zs.append(z)
        if with_frequency:
            fs.append(number(r, "frequency_hz", path, line))
    if not xs:
        raise InputError(f"{path}: no rows for point {point} component {component}"
                         + (f" subcase {subcase}" if subcase is not None else ""))
    order = np.argsort(xs)
    if with_frequency:
        return np.asarray(xs)[order], np.asarray(zs)[order], np.asarray(fs)[order]
    return np.asarray(xs)[order], np.asarray(zs)[order]


def shade(axes, lo, hi, label):
    for i, ax in enumerate(axes):
        ax.axvspan(lo, hi, color="tab:orange", alpha=0.18, label=label if i == 0 else None)


def plot_frf(a):
    speed_csv = a.speed_csv is not None
    path = a.speed_csv if speed_csv else a.csv
    x_alternatives = ("speed_kmh", "speed") if speed_csv else ("frequency",)
    rows, header = read_csv(path, ["point", "component", x_alternatives, ("real", "magnitude")])
    x_column = next(c for c in x_alternatives if c in header)
    if a.speed and not speed_csv and a.rolling_radius is None:
        raise InputError("--speed needs --rolling-radius R_e (m) to turn frequency into speed")
    fig, (ax_m, ax_p) = plt.subplots(2, 1, sharex=True, figsize=(8, 6.5))
    for comp in a.components:
        if speed_csv and "frequency_hz" in header:
            # Speed-response CSV: displacement rows at f(V); speeds in the CSV's unit.
            x, z, f = complex_series(rows, header, path, a.point, comp, a.subcase, x_column, True)
            z = z * (1j * 2.0 * math.pi * f) ** a.derivative
            if a.csv_speed_unit == "m/s":
                x = 3.6 * x
        else:
            x, z = complex_series(rows, header, path, a.point, comp, a.subcase, x_column)
        if not speed_csv:  # SOL 108 holds displacement: (i w)^k gives velocity (k=1), acceleration (k=2)
            z = z * (1j * 2.0 * math.pi * x) ** a.derivative
        z = z * a.scale
        if a.speed and not speed_csv:
            x = speed_of_frequency(x, a.order, a.rolling_radius)
        label = f"point {a.point} {COMPONENT_NAMES.get(comp, comp)}"
        magnitude = np.abs(z)
        ax_m.semilogy(x, np.where(magnitude > 0, magnitude, np.nan), label=label)  # log axis: no zeros
        ax_p.plot(x, np.degrees(np.angle(z)), label=label)
    lo, hi = a.band
    band_label = f"{lo:g}-{hi:g} Hz band"
    if a.speed or speed_csv:
        if a.rolling_radius is not None:
            lo, hi = speed_of_frequency([lo, hi], a.order, a.rolling_radius)
            band_label += f" ({lo:.0f}-{hi:.0f} km/h)"
            shade((ax_m, ax_p), lo, hi, band_label)
        x_label = "vehicle speed [km/h]"
    else:
        shade((ax_m, ax_p), lo, hi, band_label)
        x_label = "frequency [Hz]"
    ax_m.set_ylabel(f"|{a.quantity}| [{a.unit}]")
    ax_p.set_ylabel("phase [deg]")
    ax_p.set_ylim(-180, 180)
    ax_p.set_yticks(range(-180, 181, 90))
    ax_p.set_xlabel(x_label)
    ax_m.set_title(a.title or f"{a.quantity} at point {a.point}" + (" against speed" if x_label[0] == "v" else ""))
    for ax in (ax_m, ax_p):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    fig.savefig(a.out, dpi=a.dpi)


def plot_campbell(a):
    rows, header = read_csv(a.csv, ["track", "speed", "frequency_hz", "damping_g"])
    to_kmh = 3.6 if a.csv_speed_unit == "m/s" else 1.0
    tracks = {}
    for line, r in enumerate(rows, start=2):
        # One root of each conjugate pair (imag >= 0), and only oscillating roots: real roots
        # (slip states, rigid-body drift) have no frequency and a meaningless damping g.
        if "imag" in header and number(r, "imag", a.csv, line) < 0:
            continue
        if number(r, "frequency_hz", a.csv, line) < a.min_frequency:
            continue
        tracks.setdefault(r["track"], []).append(
            (to_kmh * number(r, "speed", a.csv, line), number(r, "frequency_hz", a.csv, line),
             number(r, "damping_g", a.csv, line)))
    if a.max_frequency is not None:
        tracks = {k: v for k, v in tracks.items() if min(p[1] for p in v) <= a.max_frequency}
    if not tracks:
        raise InputError(f"{a.csv}: no oscillating roots above {a.min_frequency:g} Hz")
    fig, ax = plt.subplots(figsize=(8, 6))
    g_all = np.asarray([p[2] for pts in tracks.values() for p in pts])
    # Colours over the 2nd-98th percentile: one heavily damped root would wash out the rest.
    g_lo, g_hi = (np.percentile(g_all, [2, 98]) if g_all.size > 20 else (g_all.min(), g_all.max()))
    norm = matplotlib.colors.Normalize(vmin=g_lo, vmax=max(g_hi, g_lo + 1e-12))
    markers = "osD^v<>ph*"
    scatter = None
    many = len(tracks) > 12  # a vehicle has dozens of tracks: one legend entry would hide the plot
    for i, (name, pts) in enumerate(sorted(tracks.items(), key=lambda t: min(p[1] for p in t[1]))):
        pts.sort()
        v, f, g = (np.asarray(c) for c in zip(*pts))
        ax.plot(v, f, color="0.55", linewidth=1.0, zorder=1)
        scatter = ax.scatter(v, f, c=g, cmap="viridis", norm=norm, marker=markers[i % len(markers)],
                             edgecolors="k", linewidths=0.4, zorder=2,
                             label=None if many else f"track {name}", s=14 if many else 36)
    lo, hi = a.band
    ax.axhspan(lo, hi, color="tab:orange", alpha=0.18, label=f"{lo:g}-{hi:g} Hz band")
    if a.rolling_radius is not None:  # wheel-order excitation line f = n V / (2 pi R_e)
        limits = ax.get_xlim()
        v = np.linspace(*limits, 50)
        ax.set_xlim(limits)
        ax.plot(v, a.order * (v / 3.6) / (2.0 * math.pi * a.rolling_radius), "r--",
                label=f"wheel order {a.order:g} (R_e = {a.rolling_radius:g} m)")
    fig.colorbar(scatter, ax=ax, label="damping g [-]")
    ax.set_xlabel("vehicle speed [km/h]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_title(a.title or "Campbell diagram")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), fontsize="small", ncol=3)
    fig.tight_layout()
    fig.savefig(a.out, dpi=a.dpi)


def plot_roots(a):
    rows, _ = read_csv(a.csv, ["subcase", "frequency_hz", "damping_coefficient"])
    fig, ax = plt.subplots(figsize=(8, 5))
    by_subcase = {}
    for line, r in enumerate(rows, start=2):
        by_subcase.setdefault(r["subcase"], []).append(
            (number(r, "frequency_hz", a.csv, line), number(r, "damping_coefficient", a.csv, line)))
    for sub, pts in sorted(by_subcase.items()):
        f, g = zip(*pts)
        ax.scatter(f, g, label=f"subcase {sub}", edgecolors="k", linewidths=0.4)
    lo, hi = a.band
    ax.axvspan(lo, hi, color="tab:orange", alpha=0.18, label=f"{lo:g}-{hi:g} Hz band")
    ax.axhline(0.0, color="k", linewidth=0.8)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("damping g = -2 Re / |Im| [-]")
    ax.set_title(a.title or "complex roots")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    fig.savefig(a.out, dpi=a.dpi)


def rms_of(f, s):
    """sqrt(int S df) by the trapezoid, as cvm integrates its PSD tables (docs/road_comfort.md)."""
    f, s = np.asarray(f), np.asarray(s)
    return math.sqrt(float(np.sum(0.5 * (s[1:] + s[:-1]) * np.diff(f)))) if f.size > 1 else 0.0


def plot_psd(a):
    point_col = ("grid", "point")
    rows, header = read_csv(a.csv, ["component", point_col, "frequency_hz", "psd"])
    point_col = next(c for c in point_col if c in header)
    weighted = "weighted_psd" in header
    quantities = sorted({r["quantity"] for r in rows}) if "quantity" in header else []
    quantity = a.response or ("ACCELERATION" if "ACCELERATION" in quantities else (quantities[0] if quantities else None))
    if quantity is not None and quantities and quantity not in quantities:
        raise InputError(f"{a.csv}: no rows of quantity {quantity} (the file has {', '.join(quantities)})")
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for comp in a.components:
        pts = []
        for line, r in enumerate(rows, start=2):
            if int(float(r[point_col])) != a.point or int(float(r["component"])) != comp:
                continue
            if quantity is not None and "quantity" in header and r["quantity"] != quantity:
                continue
            if a.subcase is not None and "subcase" in header and int(float(r["subcase"])) != a.subcase:
                continue
            w = number(r, "weighted_psd", a.csv, line) if weighted and r.get("weighted_psd", "") != "" else math.nan
            pts.append((number(r, "frequency_hz", a.csv, line), number(r, "psd", a.csv, line), w,
                        r.get("weighting", "") if weighted else ""))
        if not pts:
            raise InputError(f"{a.csv}: no rows for {point_col} {a.point} component {comp}"
                             + (f" quantity {quantity}" if quantity else ""))
        pts.sort()
        f = np.asarray([p[0] for p in pts])
        s = np.asarray([p[1] for p in pts]) * a.scale
        name = f"{point_col} {a.point} {COMPONENT_NAMES.get(comp, comp)}"
        line_, = ax.loglog(f, np.where(s > 0, s, np.nan), label=f"{name}: RMS {rms_of(f, s):.4g} {a.rms_unit}")
        ws = np.asarray([p[2] for p in pts]) * a.scale
        if weighted and np.isfinite(ws).any():
            ok = np.isfinite(ws)
            label = pts[int(np.argmax(ok))][3] or "weighted"
            ax.loglog(f[ok], np.where(ws[ok] > 0, ws[ok], np.nan), "--", color=line_.get_color(),
                      label=f"{name} {label}: weighted RMS {rms_of(f[ok], ws[ok]):.4g} {a.rms_unit}")
    lo, hi = a.band
    shade((ax,), lo, hi, f"{lo:g}-{hi:g} Hz band")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(f"PSD of {(quantity or 'response').lower()} [{a.unit}]")
    ax.set_title(a.title or f"response PSD at {point_col} {a.point}" + (f", subcase {a.subcase}" if a.subcase else ""))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    fig.savefig(a.out, dpi=a.dpi)


def plot_profile(a):
    rows, header = read_csv(a.csv, ["x_m", "z_m"])
    check_path = a.check or os.path.join(os.path.dirname(a.csv) or ".", "road_psd_check.csv")
    crow, cheader = read_csv(check_path, ["spatial_frequency_cpm", "class_psd_m3", "welch_psd_m3"])
    fig, (ax_z, ax_p) = plt.subplots(2, 1, figsize=(8, 7.5))
    x = np.asarray([number(r, "x_m", a.csv, i) for i, r in enumerate(rows, start=2)])
    keep = (x >= a.x_range[0]) & (x <= a.x_range[1])
    for col, label in (("z_m", "left track"), ("z_right_m", "right track")):
        if col in header:
            z = np.asarray([number(r, col, a.csv, i) for i, r in enumerate(rows, start=2)])
            ax_z.plot(x[keep], 1e3 * z[keep], label=f"{label} (RMS {1e3 * float(np.std(z)):.3g} mm)", linewidth=0.8)
    ax_z.set_xlabel("distance x [m]")
    ax_z.set_ylabel("elevation z [mm]")
    ax_z.set_title(a.title or "synthesised road profile")
    temporal = "frequency_hz" in cheader and not a.spatial
    cols = (("frequency_hz", "welch_psd_m2_per_hz", "class_psd_m2_per_hz") if temporal
            else ("spatial_frequency_cpm", "welch_psd_m3", "class_psd_m3"))
    data = np.asarray([[number(r, c, check_path, i) for c in cols] for i, r in enumerate(crow, start=2)])
    ax_p.loglog(data[:, 0], data[:, 1], label="Welch estimate of the profile", linewidth=0.8)
    ax_p.loglog(data[:, 0], data[:, 2], "k--", label="PSD the profile was built from")
    if temporal:
        lo, hi = a.band
        shade((ax_p,), lo, hi, f"{lo:g}-{hi:g} Hz band")
        ax_p.set_xlabel("frequency f = n V [Hz]")
        ax_p.set_ylabel("G_z [m^2/Hz]")
    else:  # synthesised without --speed: no frequency in Hz, so no band to shade
        ax_p.set_xlabel("spatial frequency n [cycles/m]")
        ax_p.set_ylabel("G_d [m^3]")
    for ax in (ax_z, ax_p):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    fig.savefig(a.out, dpi=a.dpi)


def parse(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="kind", required=True)
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("-o", "--out", required=True, help="PNG file to write")
    # No argparse default: parent-parser actions are shared by every subcommand, so a per-command
    # set_defaults would change the others' band too. parse() fills it per command below.
    common.add_argument("--band", nargs=2, type=float, default=None, metavar=("LO", "HI"),
                        help="shaded band in Hz (default 6 9, the run-out band; psd and profile 0.5 30)")
    common.add_argument("--title")
    common.add_argument("--dpi", type=int, default=120)
    common.add_argument("--order", type=float, default=1.0, help="wheel order n (default 1: run-out)")
    common.add_argument("--rolling-radius", type=float, help="effective rolling radius R_e in m")
    frf = sub.add_parser("frf", parents=[common], help="FRF magnitude and phase")
    frf.add_argument("csv", nargs="?", help="<stem>_frf.csv")
    frf.add_argument("--speed-csv", help="speed-response CSV (speed_kmh or speed column; frequency_hz and "
                     "quantity columns: its DISPLACEMENT rows, differentiated by --derivative)")
    frf.add_argument("--csv-speed-unit", choices=["km/h", "m/s"], default="km/h",
                     help="unit of the speed CSV's speed column (cvm writes the deck's length unit/s); plotted in km/h")
    frf.add_argument("--point", type=int, required=True)
    frf.add_argument("--components", type=lambda s: [int(c) for c in s.split(",")], default=[3],
                     help="comma-separated components 1-6 (0: scalar point); default 3")
    frf.add_argument("--subcase", type=int)
    frf.add_argument("--derivative", type=int, choices=[0, 1, 2], default=0,
                     help="multiply by (i w)^k: 1 velocity, 2 acceleration (frequency CSV only)")
    frf.add_argument("--scale", type=float, default=1.0, help="factor on the values, e.g. 1e-3 per mm run-out")
    frf.add_argument("--quantity", default="displacement", help="name on the axis and title")
    frf.add_argument("--unit", default="m", help="unit on the magnitude axis, e.g. 'm/s^2 per mm'")
    frf.add_argument("--speed", action="store_true", help="x axis: speed from f = n V / (2 pi R_e)")
    camp = sub.add_parser("campbell", parents=[common], help="Campbell diagram")
    camp.add_argument("csv", help="<stem>_campbell.csv")
    camp.add_argument("--csv-speed-unit", choices=["km/h", "m/s"], default="km/h",
                      help="unit of the CSV's speed column (TYRE sweeps in SI decks: m/s); plotted in km/h")
    camp.add_argument("--min-frequency", type=float, default=0.1, help="leave out roots below this (Hz)")
    camp.add_argument("--max-frequency", type=float, help="leave out tracks that start above this (Hz)")
    roots = sub.add_parser("roots", parents=[common], help="complex roots: damping against frequency")
    roots.add_argument("csv", help="<stem>_complex_roots.csv")
    psd = sub.add_parser("psd", parents=[common], help="response PSD, weighted dashed, RMS in the legend")
    psd.add_argument("csv", help="<stem>_psd.csv")
    psd.add_argument("--point", type=int, required=True, help="grid (or point) id")
    psd.add_argument("--components", type=lambda s: [int(c) for c in s.split(",")], default=[3],
                     help="comma-separated components 1-6; default 3")
    psd.add_argument("--subcase", type=int)
    psd.add_argument("--response", help="quantity column value to plot (default ACCELERATION when present)")
    psd.add_argument("--scale", type=float, default=1.0, help="factor on the PSD values")
    psd.add_argument("--unit", default="(m/s^2)^2/Hz", help="PSD unit on the axis")
    psd.add_argument("--rms-unit", default="m/s^2", help="unit of the RMS in the legend")
    prof = sub.add_parser("profile", parents=[common], help="road profile and its PSD check")
    prof.add_argument("csv", help="road_profile.csv of cvm road synth")
    prof.add_argument("--check", help="road_psd_check.csv (default: next to the profile)")
    prof.add_argument("--x-range", nargs=2, type=float, default=[0.0, 200.0], metavar=("X0", "X1"),
                      help="distance window of the profile panel in m (default 0 200)")
    prof.add_argument("--spatial", action="store_true", help="PSD panel in spatial frequency even with a speed")
    a = p.parse_args(argv)
    if a.band is None:
        a.band = [0.5, 30.0] if a.kind in ("psd", "profile") else [6.0, 9.0]
    if a.kind == "frf" and (a.csv is None) == (a.speed_csv is None):
        p.error("frf: give either a frequency CSV or --speed-csv")
    if a.rolling_radius is not None and a.rolling_radius <= 0:
        p.error("--rolling-radius must be positive")
    return a


def main(argv):
    a = parse(argv)
    try:
        {"frf": plot_frf, "campbell": plot_campbell, "roots": plot_roots, "psd": plot_psd,
         "profile": plot_profile}[a.kind](a)
    except InputError as e:
        print(f"plot_results.py: error: {e}", file=sys.stderr)
        return 2
    print(f"plot_results.py: wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
