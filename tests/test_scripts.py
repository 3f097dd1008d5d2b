"""The scripts as a user runs them."""

import csv
import json
import subprocess
import sys

from headneck_tools import fmu as tools, validation

from conftest import ROOT


def test_main_job_writes_every_output_a_figure_and_the_peaks(fmu_path, tmp_path):
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "run.py"), "--out", str(tmp_path)],
                          capture_output=True, text=True, check=True)
    with open(tmp_path / "headneck_default.csv") as f:
        header = next(csv.reader(f))
        rows = sum(1 for _ in f)
    assert header[0] == "time" and set(tools.output_names(fmu_path)) <= set(header)
    assert rows == 301
    assert (tmp_path / "headneck_default.png").stat().st_size > 10_000
    for word in ("head.angleRelT1", "peak", " ms", "NICmax", "Nkm.NFA", "Nkm.NFP", "Nkm.NEA", "Nkm.NEP"):
        assert word in done.stdout, word


def test_validation_report_is_written_by_one_command(fmu_path, tmp_path):
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "validate.py"), "--out", str(tmp_path)],
                          capture_output=True, text=True, check=True)
    assert "mean ISO/TS 18571" in done.stdout
    for quantity in validation.CHANNELS:
        assert (tmp_path / f"{quantity}.png").exists(), quantity
    scores = json.loads((tmp_path / "scores.json").read_text())
    assert set(scores["corridors"]) == set(validation.CASES)
    report = (tmp_path / "README.md").read_text()
    assert "SAFER HBM v11.0" in report and "occipital condyles" in report
    # The committed report is what the command produces.
    assert report == (ROOT / "docs" / "validation" / "README.md").read_text()
