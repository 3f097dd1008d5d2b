"""The worked seat study of docs/seat-study.md: HeadNeck in TorsoSeat (the SSP system) over the
head restraint's backset (20-80 mm) x its contact stiffness (10-80 kN/m, the range
docs/torso-seat.md documents) x three severities of TorsoSeat's triangular sled pulse: its
default (16 km/h, 10 g, 90.6 ms) scaled by 0.5, 1 and 1.5 in delta-V and peak together (8 km/h at
5 g, 16 km/h at 10 g, 24 km/h at 15 g, the same duration). The Euro NCAP / RCAR-IIWPG low and
high corridors could not be read, so these are not the protocols' pulses (docs/torso-seat.md). One sweep.py --ssp --criteria run (Gauss-Seidel with
first-order input derivatives, 1 ms), then the study's figure and the table the doc quotes.

  .venv/bin/python scripts/seat_study.py                 # writes docs/seat-study.png, results/seat-study/
  .venv/bin/python scripts/seat_study.py --quick --figure /tmp/study.png   # 2 x 3 x 3 cases

No points or ratings: the protocols' thresholds belong to the BioRID dummy, not to this human model."""

import csv
import subprocess
import sys
from pathlib import Path

import numpy as np

from headneck_tools import cli
from headneck_tools.results import read_rows

ROOT = Path(__file__).resolve().parents[1]
SSP = ROOT / "fmu" / "host" / "HeadNeckSeat.ssp"
KMH = 1 / 3.6
G = 9.80665  # TorsoSeat's g: its pulse.peak default is 10 g
# name: (pulse.deltaV, pulse.peak), the default triangle scaled by 0.5, 1, 1.5
SEVERITIES = {f"x{f:g} ({16 * f:g} km/h, {10 * f:g} g)": (16 * KMH * f, 10 * G * f) for f in (0.5, 1.0, 1.5)}
BACKSETS = np.arange(20, 81, 10) * 1e-3
STIFFNESSES = np.arange(10, 81, 10) * 1e3
QUICK = (np.array([0.02, 0.08]), np.array([1e4, 4e4, 8e4]))
BACKSET, STIFFNESS, DELTA_V, PEAK = ("TorsoSeat.headRestraint.backset", "TorsoSeat.headRestraint.stiffness",
                                     "TorsoSeat.pulse.deltaV", "TorsoSeat.pulse.peak")
# (column, label, factor to the plotted unit)
PANELS = [("HeadNeck.head.angleRelT1.extension", "peak head extension rel. T1 [deg]", 180 / np.pi),
          ("protocol.NICmax", "NICmax (CFC 60, to T-HRC end) [m²/s²]", 1.0),
          ("protocol.upperNeck.Fx.anterior", "upper-neck shear, anterior (CFC 1000) [N]", 1.0),
          ("protocol.THRC.start", "head-restraint contact start [ms]", 1e3)]


def parse(argv):
    p = cli.Parser(description=__doc__.split("\n\n")[0], epilog=__doc__)
    p.add_argument("--ssp", type=cli.input_file, default=SSP, help="the system (default: %(default)s)")
    p.add_argument("--out", type=cli.output_folder, default=ROOT / "results" / "seat-study",
                   help="the sweep's table, report and cases (default: %(default)s)")
    p.add_argument("--figure", type=cli.output_file, default=ROOT / "docs" / "seat-study.png", help="default: %(default)s")
    p.add_argument("--quick", action="store_true", help="2 backsets x 3 stiffnesses x 3 severities, for a test")
    p.add_argument("--workers", type=cli.count, default=2)
    return p.parse_args(argv)


def value(row, column):
    return float(row[column]) if row.get(column) not in (None, "") else np.nan


def figure(rows, backsets, stiffnesses, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(PANELS), len(SEVERITIES), figsize=(4.2 * len(SEVERITIES), 2.9 * len(PANELS)),
                             sharex=True, sharey="row", squeeze=False)
    colours = plt.get_cmap("viridis")(np.linspace(0, 0.9, len(stiffnesses)))
    for j, (severity, (dv, _)) in enumerate(SEVERITIES.items()):
        for i, (column, label, factor) in enumerate(PANELS):
            ax = axes[i][j]
            for k, stiffness in zip(colours, stiffnesses):
                points = sorted((float(r[BACKSET]), factor * value(r, column)) for r in rows
                                if np.isclose(float(r[DELTA_V]), dv) and np.isclose(float(r[STIFFNESS]), stiffness)
                                and r["status"] == "ok")
                if points:
                    x, y = zip(*points)
                    ax.plot(1e3 * np.array(x), y, "o-", ms=3, color=k, label=f"{stiffness / 1e3:g} kN/m")
            ax.grid(alpha=0.3)
            if i == 0:
                ax.set_title(f"pulse {severity}", fontsize=10)
            if j == 0:
                ax.set_ylabel(label, fontsize=8)
            if i == len(PANELS) - 1:
                ax.set_xlabel("backset [mm]")
    axes[0][-1].legend(title="restraint stiffness", fontsize=7, title_fontsize=7, loc="upper left")
    fig.suptitle("HeadNeck in TorsoSeat: Gauss-Seidel master, 1 ms; TorsoSeat's triangular sled pulse scaled "
                 "(not the protocols' corridors); no points or ratings", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    args = parse(argv)
    backsets, stiffnesses = QUICK if args.quick else (BACKSETS, STIFFNESSES)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    cases = out / "cases.csv"
    with open(cases, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([BACKSET, STIFFNESS, DELTA_V, PEAK])
        for dv, peak in SEVERITIES.values():
            for b in backsets:
                for k in stiffnesses:
                    w.writerow([repr(float(b)), repr(float(k)), repr(dv), repr(peak)])
    table = out / "seat-study.csv"
    command = [sys.executable, str(ROOT / "scripts" / "sweep.py"), "--ssp", str(args.ssp), "--cases", str(cases),
               "--criteria", "--workers", str(args.workers), "--batch", "4", "--out", str(table),
               "--limit", "HeadNeck.head.angleRelT1.extension<=0.35", "--limit", "protocol.NICmax<=15"]
    print("seat_study:", " ".join(command[1:]))
    if subprocess.run(command).returncode != 0:
        sys.exit("seat_study.py: the sweep failed (see above)")
    rows, _ = read_rows(table)
    figure(rows, backsets, stiffnesses, args.figure)
    print(f"seat_study: wrote {args.figure}; the sweep's table {table} and report {table.with_suffix('.html')}")
    failed = [r for r in rows if r["status"] != "ok"]
    print(f"seat_study: {len(rows)} cases, {len(failed)} not ok")
    print("severity                 backset  head extension [deg] at 10 / 40 / 80 kN/m   NICmax [m2/s2] at 40 kN/m   T-HRC start [ms] at 40 kN/m")
    for severity, (dv, _) in SEVERITIES.items():
        for b in backsets:
            def at(stiffness, column, factor=1.0):
                found = [factor * value(r, column) for r in rows if np.isclose(float(r[DELTA_V]), dv)
                         and np.isclose(float(r[BACKSET]), b) and np.isclose(float(r[STIFFNESS]), stiffness)]
                return found[0] if found else np.nan
            ext = " / ".join(f"{at(k, PANELS[0][0], PANELS[0][2]):.1f}" for k in (1e4, 4e4, 8e4))
            print(f"{severity:24s} {1e3 * b:4.0f} mm  {ext:>34s}   {at(4e4, 'protocol.NICmax'):.1f}"
                  f"   {at(4e4, 'protocol.THRC.start', 1e3):.1f}")


if __name__ == "__main__":
    main()
