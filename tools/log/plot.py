#!/usr/bin/python3
"""./rpc plot IN.lcm CHANNEL.FIELD... -o out.png: report-quality time plots from an LCM log.

Reads the `series,t,value` rows of `rpc_log csv` on stdin (every type decoded from the lcmtypes
schema), one line per series, one panel per channel field given, shared time axis in robot time
[s] (the messages' utime)."""
import argparse
import collections
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--out", required=True, help="PNG file to write")
    ap.add_argument("--title", default="")
    ap.add_argument("specs", nargs="+", help="CHANNEL.FIELD as given to rpc_log csv (one panel each)")
    a = ap.parse_args()
    series = collections.OrderedDict()
    for row in csv.DictReader(sys.stdin):
        s = series.setdefault(row["series"], ([], []))
        s[0].append(float(row["t"]))
        s[1].append(float(row["value"]))
    if not series:
        sys.exit("rpc plot: no samples")
    fig, axes = plt.subplots(len(a.specs), 1, sharex=True, figsize=(10, 2.6 * len(a.specs)), squeeze=False)
    for ax, spec in zip(axes[:, 0], a.specs):
        for name, (t, v) in series.items():
            if name == spec or name.startswith(spec + "["):
                ax.plot(t, v, linewidth=1.0, label=name)
        ax.set_ylabel(spec)
        ax.grid(True, alpha=0.3)
        if len([n for n in series if n == spec or n.startswith(spec + "[")]) <= 8:
            ax.legend(loc="best", fontsize=8)
    axes[-1, 0].set_xlabel("robot time [s]")
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.out, dpi=150)
    print(f"rpc plot: wrote {a.out} ({sum(len(t) for t, _ in series.values())} samples, {len(series)} series)")


if __name__ == "__main__":
    main()
