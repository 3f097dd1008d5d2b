"""The scripts as a user runs them."""

import json
import subprocess
import sys

from headneck_tools import fmu as tools, results, validation

from conftest import ROOT
from doc_figures import check


def test_main_job_writes_every_output_a_figure_and_the_peaks(fmu_path, tmp_path):
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "run.py"), "--out", str(tmp_path)],
                          capture_output=True, text=True, check=True)
    columns, units = results.read_csv(tmp_path / "headneck_default.csv")
    assert list(columns)[0] == "time" and units["time"] == "s" and set(tools.output_names(fmu_path)) <= set(columns)
    assert len(columns["time"]) == 301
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


def test_the_damping_estimate_the_project_ships_is_what_the_script_derives(tmp_path):
    """scripts/estimate_peak_damping.py run afresh gives the shipped record's damping.peak and its
    figures, and docs/model.md quotes them beside the calibrated default it replaced."""
    out = tmp_path / "estimate.json"
    subprocess.run([sys.executable, str(ROOT / "scripts" / "estimate_peak_damping.py"), "--out", str(out)],
                   capture_output=True, text=True, check=True, timeout=300)
    fresh = json.loads(out.read_text())
    shipped = json.loads((ROOT / "docs" / "validation" / "peak-damping-estimate.json").read_text())
    print({k: (fresh[k], shipped[k]) for k in fresh if fresh[k] != shipped[k]})
    assert fresh["damping.peak"] == shipped["damping.peak"]
    for key in ("peak_head_rotation_relaxed_deg", "target_deg", "peak_head_rotation_with_estimate_deg", "reduction_reached"):
        # The shipped record was written by an earlier build whose integration differs from
        # today's by 2e-8 relative; a change of the physics that moves the estimate shows at 1e-6.
        assert abs(fresh[key] - shipped[key]) <= 1e-6 * abs(shipped[key]), key
    check("docs/model.md", r"{n} on today's \(`docs/validation/peak-damping-estimate.json`; the relaxed neck's peak {n}° → {n}°\)",
          fresh["damping.peak"], fresh["peak_head_rotation_relaxed_deg"], fresh["peak_head_rotation_with_estimate_deg"])

