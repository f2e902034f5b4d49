#!/usr/bin/python3
"""PNG plots of a cvm study table, <name>_study.csv of `cvm study run` (docs/studies.md). Run with
Debian's own interpreter, /usr/bin/python3 (python3-matplotlib, python3-numpy), as
scripts/plot_results.py.

  plot_study.py out/study/cab_mounts_study.csv --parameters 3 [--response NAME ...] [-o PREFIX]

For every response: one panel per parameter with the response against that parameter (the ok
rows; the other parameters vary along the scatter, so each column of points is a slice of the
design), written to PREFIX_<response>.png. With more than two parameters also a scatter matrix
of the parameters coloured by the response, PREFIX_<response>_matrix.png. Failed rows are left
out and counted in the titles.

Exit status 2 with a message naming the file and column for unusable input.
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


class InputError(Exception):
    pass


def read_table(path):
    """(parameter names, response names, ok rows as dicts of floats, failed count)."""
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            rows = list(reader)
            header = reader.fieldnames or []
    except OSError as e:
        raise InputError(f"{path}: cannot read ({e.strerror})")
    if len(header) < 4 or header[0] != "index" or header[-2:] != ["status", "error"]:
        raise InputError(f"{path}: not a study table (header must be index,...,status,error; got {','.join(header)})")
    columns = header[1:-2]
    ok, failed = [], 0
    for line, r in enumerate(rows, start=2):
        if r["status"] != "ok":
            failed += 1
            continue
        values = {}
        for c in columns:
            try:
                values[c] = float(r[c])
            except (TypeError, ValueError):
                raise InputError(f"{path}:{line}: column {c}: '{r.get(c)}' is not a number")
        ok.append(values)
    return columns, ok, failed


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("csv")
    p.add_argument("--parameters", type=int, required=True,
                   help="number of parameter columns (the first N after index; the rest are responses)")
    p.add_argument("--response", action="append", help="plot these responses only (default: all)")
    p.add_argument("-o", "--output", help="output prefix (default: the CSV path without .csv)")
    a = p.parse_args(argv)
    try:
        columns, rows, failed = read_table(a.csv)
        if not rows:
            raise InputError(f"{a.csv}: no ok rows to plot ({failed} failed)")
        # The table has the parameters first, then the responses; the count is given, not guessed.
        if not 1 <= a.parameters < len(columns):
            raise InputError(f"--parameters {a.parameters}: the table has {len(columns)} value columns")
        params, responses = columns[:a.parameters], columns[a.parameters:]
        for r in a.response or []:
            if r not in responses:
                raise InputError(f"{a.csv}: no response column {r} (responses: {','.join(responses)})")
        chosen = a.response or responses
        prefix = a.output or (a.csv[:-4] if a.csv.endswith(".csv") else a.csv)
        written = []
        for resp in chosen:
            y = np.array([r[resp] for r in rows])
            keep = np.isfinite(y)
            n = len(params)
            fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.6), squeeze=False)
            for ax, par in zip(axes[0], params):
                x = np.array([r[par] for r in rows])
                ax.scatter(x[keep], y[keep], s=12, alpha=0.7)
                ax.set_xlabel(par)
                ax.set_ylabel(resp)
                ax.grid(True, alpha=0.3)
            fig.suptitle(f"{resp}: {int(keep.sum())} ok variants" + (f", {failed} failed" if failed else ""))
            fig.tight_layout()
            out = f"{prefix}_{resp}.png"
            fig.savefig(out, dpi=120)
            plt.close(fig)
            written.append(out)
            if n > 2:
                fig, axes = plt.subplots(n, n, figsize=(2.6 * n, 2.6 * n), squeeze=False)
                for i, pi in enumerate(params):
                    for j, pj in enumerate(params):
                        ax = axes[i][j]
                        xi = np.array([r[pi] for r in rows])[keep]
                        xj = np.array([r[pj] for r in rows])[keep]
                        if i == j:
                            ax.hist(xi, bins=min(20, max(3, int(math.sqrt(len(xi))))))
                        else:
                            sc = ax.scatter(xj, xi, c=y[keep], s=10, cmap="viridis")
                        if i == n - 1:
                            ax.set_xlabel(pj)
                        if j == 0:
                            ax.set_ylabel(pi)
                fig.colorbar(sc, ax=axes, label=resp, shrink=0.8)
                fig.suptitle(f"parameters coloured by {resp}")
                out = f"{prefix}_{resp}_matrix.png"
                fig.savefig(out, dpi=110)
                plt.close(fig)
                written.append(out)
        for w in written:
            print(f"wrote {w}")
        return 0
    except InputError as e:
        print(f"plot_study.py: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
