#!/usr/bin/python3
"""ctest plot_results: scripts/plot_results.py on CSVs made here (a 1-DOF FRF in closed form, a
Campbell table, complex roots) and on the <stem>_frf.csv of a cvm SOL 108 run of the 3-mass chain
(tests/app/sol108_run_test.cpp), a response PSD with its weighted column, a road profile with its
PSD check, and (with cvm) a `cvm road synth` profile; each PNG must exist, be non-trivial (size, drawn pixels) and show
the shaded 6-9 Hz band. Exit 77 (skipped) when Debian's matplotlib is not importable.
Usage: plot_results_test.py SOURCE_DIR WORK_DIR [CVM_BINARY]"""
import math
import os
import subprocess
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image
    import numpy as np
except ImportError as e:
    print(f"SKIP: matplotlib/numpy not importable by {sys.executable} ({e})")
    sys.exit(77)

SOURCE, WORK = sys.argv[1], sys.argv[2]
CVM = sys.argv[3] if len(sys.argv) > 3 else None
SCRIPT = os.path.join(SOURCE, "scripts", "plot_results.py")
os.makedirs(WORK, exist_ok=True)
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def run(*args):
    return subprocess.run(["/usr/bin/python3", SCRIPT, *args], capture_output=True, text=True)


# The band colour: tab:orange at alpha 0.18 over white.
BAND = np.array([1.0, 1.0 - 0.18 * (1.0 - 0.498), 1.0 - 0.18 * (1.0 - 0.055)])


# The first curve's colour (tab:blue): the data itself was drawn, not only axes and text.
LINE = np.array([0.122, 0.467, 0.706])


def check_png(name, result, curve=True):
    path = os.path.join(WORK, name)
    check(result.returncode == 0, f"{name}: exit 0 ({result.stderr.strip()})")
    if not os.path.exists(path):
        check(False, f"{name} exists")
        return
    check(os.path.getsize(path) > 20000, f"{name}: {os.path.getsize(path)} bytes > 20000")
    rgb = matplotlib.image.imread(path)[:, :, :3]
    drawn = np.mean(np.any(rgb < 0.75, axis=2))  # darker than the band: lines, text
    band = np.mean(np.all(np.abs(rgb - BAND) < 0.03, axis=2))
    check(drawn > 0.01, f"{name}: {100 * drawn:.1f}% drawn pixels > 1%")
    check(band > 0.01, f"{name}: {100 * band:.1f}% band-coloured pixels > 1%")
    line = np.mean(np.all(np.abs(rgb - LINE) < 0.05, axis=2))
    if curve:  # the scatter plots colour by damping or draw few markers
        check(line > 0.001, f"{name}: {100 * line:.2f}% first-curve pixels > 0.1%")


def write(name, text):
    with open(os.path.join(WORK, name), "w") as f:
        f.write(text)
    return os.path.join(WORK, name)


# A 1-DOF receptance with f_n = 7.5 Hz, zeta = 0.05: H = 1 / (k (1 - r^2 + 2 i zeta r)).
lines = ["subcase,frequency,point,component,real,imag,magnitude,phase_deg"]
for i in range(1, 201):
    f = 0.1 * i
    r = f / 7.5
    h = 1.0 / (1.0e5 * complex(1.0 - r * r, 0.1 * r))
    lines.append(f"1,{f},100,3,{h.real},{h.imag},{abs(h)},{math.degrees(math.atan2(h.imag, h.real))}")
frf = write("oneDof_frf.csv", "\n".join(lines) + "\n")
accel = ["--point", "100", "--components", "3", "--derivative", "2", "--scale", "1e-3",
         "--quantity", "cab vertical acceleration", "--unit", "m/s^2 per mm run-out"]
check_png("frf.png", run("frf", frf, *accel, "-o", os.path.join(WORK, "frf.png")))
check_png("frf_speed.png", run("frf", frf, *accel, "--speed", "--rolling-radius", "0.5",
                               "-o", os.path.join(WORK, "frf_speed.png")))

speed = ["speed_kmh,point,component,real,imag"]
for v in range(60, 111, 2):
    f = (v / 3.6) / (2 * math.pi * 0.5)
    z = complex(1.0, -0.2 * f) / (1 + (f - 7.5) ** 2)
    speed.append(f"{v},100,3,{z.real},{z.imag}")
sp = write("oneDof_speed.csv", "\n".join(speed) + "\n")
check_png("speed.png", run("frf", "--speed-csv", sp, "--point", "100", "--rolling-radius", "0.5",
                           "--quantity", "cab acceleration", "--unit", "m/s^2 per mm", "-o",
                           os.path.join(WORK, "speed.png")))

camp = ["track,speed,frequency_hz,damping_g,extra"]
for t, (f0, slope, g0) in enumerate([(1.6, 0.002, 0.08), (7.2, 0.01, 0.15), (11.0, -0.01, 0.3)], 1):
    camp += [f"{t},{v},{f0 + slope * (v - 60)},{g0 + 0.001 * (v - 60)},0" for v in range(60, 111, 10)]
cp = write("oneDof_campbell.csv", "\n".join(camp) + "\n")
check_png("campbell.png", run("campbell", cp, "--rolling-radius", "0.5", "-o", os.path.join(WORK, "campbell.png")),
          curve=False)

roots = ["subcase,root,extraction_order,real,imag,frequency_hz,damping_coefficient"]
for k, (f, g) in enumerate([(1.5, 0.04), (7.4, 0.12), (8.8, 0.2), (12.0, 0.35)], 1):
    w = 2 * math.pi * f
    roots.append(f"1,{k},{k},{-g * w / 2},{w},{f},{g}")
rp = write("oneDof_complex_roots.csv", "\n".join(roots) + "\n")
check_png("roots.png", run("roots", rp, "-o", os.path.join(WORK, "roots.png")), curve=False)

# A response PSD CSV as cvm writes it: base acceleration of a 1-DOF isolator (f_n = 1.2 Hz,
# zeta = 0.3) on a white 1e-3 (m/s^2)^2/Hz input, plus its W_k-weighted column.
def wk(f):  # ISO 2631-1 Annex A W_k (band limiting, a-v transition, upward step), |W(f)|
    p = 2j * math.pi * f
    w = lambda x: 2 * math.pi * x
    q = 1 / math.sqrt(2)
    hh = 1 / (1 + w(0.4) / (q * p) + (w(0.4) / p) ** 2)
    hl = 1 / (1 + p / (q * w(100)) + (p / w(100)) ** 2)
    ht = (1 + p / w(12.5)) / (1 + p / (0.63 * w(12.5)) + (p / w(12.5)) ** 2)
    hs = (1 + p / (0.91 * w(2.37)) + (p / w(2.37)) ** 2) / (1 + p / (0.91 * w(3.35)) + (p / w(3.35)) ** 2) * (2.37 / 3.35) ** 2
    return abs(hh * hl * ht * hs)


psd = ["subcase,grid,component,quantity,frequency_hz,psd,weighting,weighted_psd"]
for i in range(1, 301):
    f = 0.1 * i
    r = f / 1.2
    t = abs(complex(1, 0.6 * r) / complex(1 - r * r, 0.6 * r)) ** 2
    for q, s in (("ACCELERATION", 1e-3 * t), ("DISPLACEMENT", 1e-3 * t / (2 * math.pi * f) ** 4)):
        psd.append(f"1,9001,3,{q},{f},{s},Wk,{s * wk(f) ** 2}")
        psd.append(f"1,9001,1,{q},{f},{0.5 * s},Wd,{0.5 * s * 0.9}")
pp = write("seat_psd.csv", "\n".join(psd) + "\n")
check_png("psd.png", run("psd", pp, "--point", "9001", "--components", "3,1", "-o", os.path.join(WORK, "psd.png")))
plain = write("seat_psd_plain.csv", "\n".join(",".join(l.split(",")[:6]) for l in psd) + "\n")
check_png("psd_plain.png", run("psd", plain, "--point", "9001", "-o", os.path.join(WORK, "psd_plain.png")))
r = run("psd", pp, "--point", "9001", "--response", "VELOCITY", "-o", os.path.join(WORK, "x.png"))
check(r.returncode == 2 and "VELOCITY" in r.stderr, f"psd: unknown quantity named: {r.stderr.strip()}")

# A road profile pair as cvm road synth writes it (a few harmonics, PSD check rows by hand).
V = 80 / 3.6
prof = ["x_m,z_m,z_right_m"] + [f"{0.1 * k},{0.005 * math.sin(0.2 * k) + 0.002 * math.sin(0.05 * k)},"
                                f"{0.004 * math.sin(0.2 * k + 1)}" for k in range(4000)]
pf = write("road_profile.csv", "\n".join(prof) + "\n")
chk = ["spatial_frequency_cpm,class_psd_m3,welch_psd_m3,frequency_hz,class_psd_m2_per_hz,welch_psd_m2_per_hz"]
for i in range(1, 400):
    n = 0.011 * 1.02 ** i
    g = 64e-6 * (n / 0.1) ** -2
    e = g * (1 + 0.1 * math.sin(3 * i))
    chk.append(f"{n},{g},{e},{n * V},{g / V},{e / V}")
write("road_psd_check.csv", "\n".join(chk) + "\n")
check_png("profile.png", run("profile", pf, "-o", os.path.join(WORK, "profile.png")))

bad = write("bad_campbell.csv", "track,speed,freq\n1,60,2.0\n")
r = run("campbell", bad, "-o", os.path.join(WORK, "bad.png"))
check(r.returncode == 2 and "bad_campbell.csv" in r.stderr and "frequency_hz" in r.stderr,
      f"missing column named: exit {r.returncode}, {r.stderr.strip()}")

if CVM:  # the chain of modal_vs_direct_3dof.md, solved by cvm, point 3 (scalar point: component 0)
    deck = write("chain.bdf", "SOL 108\nCEND\nDLOAD = 40\nFREQUENCY = 7\nBEGIN BULK\nSPOINT,1,2,3\n"
                 "CELAS2,1,1000.,1\nCELAS2,2,1000.,1,,2\nCELAS2,3,1000.,2,,3\n"
                 "CMASS2,11,1.,1\nCMASS2,12,1.,2\nCMASS2,13,1.,3\n"
                 "CDAMP2,21,0.6,1\nCDAMP2,22,0.5,2\nCDAMP2,23,0.5,3\nCDAMP2,24,0.1,1,,2\nCDAMP2,25,0.1,2,,3\n"
                 "DAREA,5,3,,1.\nRLOAD1,40,5,,,1.\nFREQ1,7,0.2,0.05,300\nENDDATA\n")
    out = os.path.join(WORK, "cvm_out")
    r = subprocess.run([CVM, "run", deck, "--out", out], capture_output=True, text=True)
    check(r.returncode == 0, f"cvm run chain.bdf: exit {r.returncode} {r.stderr.strip()[:300]}")
    check_png("chain.png", run("frf", os.path.join(out, "chain_frf.csv"), "--point", "3", "--components", "0",
                               "--band", "4", "7", "--unit", "m/N", "-o", os.path.join(WORK, "chain.png")))

    road = os.path.join(WORK, "road_out")
    r = subprocess.run([CVM, "road", "synth", "--class", "B", "--length", "3276.8", "--dx", "0.1", "--speed", "80",
                        "--seed", "1", "-o", road], capture_output=True, text=True)
    check(r.returncode == 0, f"cvm road synth: exit {r.returncode} {r.stderr.strip()[:300]}")
    check_png("road.png", run("profile", os.path.join(road, "road_profile.csv"), "-o", os.path.join(WORK, "road.png")))

# Each subcommand keeps its own default band (6-9 Hz run-out for frf/campbell/roots, 0.5-30 Hz for
# psd/profile): argparse shares parent-parser actions, so a per-command default once leaked into all.
sys.path.insert(0, os.path.join(SOURCE, "scripts"))
import plot_results  # noqa: E402

for argv, band in ((["frf", "x.csv", "--point", "1", "-o", "x.png"], [6.0, 9.0]),
                   (["campbell", "x.csv", "-o", "x.png"], [6.0, 9.0]),
                   (["psd", "x.csv", "--point", "1", "-o", "x.png"], [0.5, 30.0]),
                   (["frf", "x.csv", "--point", "1", "--band", "4", "7", "-o", "x.png"], [4.0, 7.0])):
    got = plot_results.parse(argv).band
    check(list(got) == band, f"default band of {argv[0]}: {got} == {band}")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
