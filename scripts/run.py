"""The main job: simulate the FMU's default experiment (built-in Stemper 2.58 m/s T1 pulse, 0-0.3 s)
with fmpy, write results/ (CSV of every output, overview PNG) and print peaks and criteria."""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))

from headneck_tools import fmu, plot, results  # noqa: E402

PEAK_CHANNELS = ["head.angleRelT1", "head.angle", "OC.xRelT1", "OC.zRelT1", "head.ax", "head.az",
                 "head.omega", "head.alpha", "upperNeck.Fx", "upperNeck.Fz", "upperNeck.My",
                 "lowerNeck.Fx", "lowerNeck.Fz", "lowerNeck.My", "NIC"]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--fmu", default=str(fmu.FMU_PATH))
    parser.add_argument("--out", default=str(fmu.ROOT / "results"))
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    result = fmu.simulate(args.fmu)
    csv_path = out / "headneck_default.csv"
    png_path = out / "headneck_default.png"
    results.write_csv(result, csv_path)
    plot.overview(result, png_path, "HeadNeck FMU, default experiment: Stemper et al. 2004 2.58 m/s T1 pulse, muscle activity on")
    print("HeadNeck default experiment (SI units; angles in rad, extension +):")
    for line in results.summary(result, PEAK_CHANNELS):
        print("  " + line)
    print(f"wrote {csv_path} and {png_path}")


if __name__ == "__main__":
    main()
