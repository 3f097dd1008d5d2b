"""Validation report, defaults and calibration tool (issue 4)."""

import json
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import ROOT
from headneck_tools import calibration, corridors, validation

DOCS = ROOT / "docs" / "validation"


def test_polygon_is_split_into_two_bounds():
    # Out along y = t, back along y = 2t (times in ms).
    # The outline closes with edges at both ends, which are not bounds: 2 ms are trimmed there.
    times = [0, 10, 20, 30, 31, 32] + [30, 20, 10, 0]
    values = [0, 10, 20, 30, 50, 60] + [60, 40, 20, 0]
    grid, lower, upper = corridors.polygon_to_bounds(times, values, samples=3)
    assert np.allclose(grid, [0.002, 0.016, 0.030])
    assert np.allclose(lower, [2, 16, 30]) and np.allclose(upper, [4, 32, 60])
    c = corridors.Corridor("q", "deg", grid, lower, upper)
    assert abs(c.inside_fraction(grid, [3, 40, 45]) - 2 / 3) < 1e-12


def test_the_stemper_polygons_are_kept_apart_from_other_datasets():
    """The 2.6 m/s file also holds Humm et al. 2021 polygons with the same point indices."""
    c = corridors.load(validation.CASES["2.6 m/s"][1])["C2-C3_segmental_angle"]
    assert np.all(c.upper - c.lower >= 0) and c.average is not None
    # Stemper's C2-C3 corridor stays within a few degrees: no jumps between interleaved outlines.
    assert np.max(np.abs(np.diff(c.midline))) < 0.1


def test_cadaver_start_values_set_every_parameter_but_pulse(fmu_path):
    md = read_model_description(str(fmu_path))
    parameters = {v.name for v in md.modelVariables if v.causality == "parameter"}
    values = validation.cadaver_start_values()
    assert set(values) == parameters - {"pulse"}
    assert values["muscleActivity"] is False and values["stiffness.scale"] == 1.0


def test_fmu_defaults_are_the_calibrated_values(fmu_path):
    md = read_model_description(str(fmu_path))
    start = {v.name: v.start for v in md.modelVariables if v.start is not None}
    cadaver = validation.cadaver_start_values()
    record = lambda name: calibration.record_values(json.loads((DOCS / name).read_text()))  # noqa: E731
    # The rear-impact calibration's law (not the active damping peak, which it did not fit), with the
    # subaxial flexion weight and the active damping peak of front 4 of the calibration on both data
    # sets (docs/model.md, "Muscle damping from the volunteers").
    calibrated = {name: value for name, value in record("calibration.json").items() if name not in calibration.OPT_IN}
    front_4 = json.loads((DOCS / "calibration-muscle.json").read_text())["front"][3]["start_values"]
    calibrated.update({name: front_4[name] for name in ("stiffness.flexion.subaxialFactor", "damping.peak")})
    for name, value in calibrated.items():
        assert float(start[name]) == cadaver[name], name
        assert abs(cadaver[name] - value) <= 5e-4 * abs(value), name
    assert float(start["stiffness.scale"]) == 0.75 and start["muscleActivity"] in (True, "true")


@pytest.fixture(scope="module")
def shipped(fmu_path):
    """The shipped FMU's scores and responses against the Stemper corridors, cadaver configuration."""
    return validation.score_all(validation.cadaver_start_values(), fmu=fmu_path)


# The aims of docs/validation/README.md: ISO/TS 18571 per channel (validation.AIMS, from the case files) and, for the
# head angle and retraction, the share of the corridor's span inside the corridor (calibration.INSIDE_AIM).
KNOWN_MISSES = {("2.6 m/s", "head_rel_T1_retraction_x"): "ISO 0.814 against the aim of 0.82, stated as missed in README "
                "and docs/validation/README.md",
                ("2.6 m/s", "head_rel_T1_angle"): "ISO 0.815 against the aim of 0.82 since the subaxial flexion weight "
                "(0.821 before), stated as missed in README and docs/validation/README.md"}
AIM_CASES = [(case, q) for case in validation.CASES for q in validation.CHANNELS]


@pytest.mark.parametrize("case, quantity", [
    pytest.param(c, q, marks=pytest.mark.xfail(strict=True, reason=KNOWN_MISSES[(c, q)])) if (c, q) in KNOWN_MISSES
    else (c, q) for c, q in AIM_CASES], ids=[f"{c} {q}" for c, q in AIM_CASES])
def test_shipped_defaults_meet_the_aims_against_the_corridors(shipped, case, quantity):
    """Against the measured corridors (not the stored report): a channel below its aim fails; a
    miss the docs state is a strict xfail, which fails once the aim is met (the docs must then say so)."""
    s = shipped[0][case][quantity]
    iso, inside = s["iso18571"]["overall"], s["inside_fraction"]
    print(f"{case} {quantity}: ISO/TS 18571 {iso:.3f} (aim {calibration.aim_of(quantity)}), inside {inside:.3f}")
    assert iso >= calibration.aim_of(quantity)
    if quantity in ("head_rel_T1_angle", "head_rel_T1_retraction_x"):
        assert inside >= calibration.INSIDE_AIM


def test_shipped_defaults_reach_the_scores_the_report_claims(shipped):
    """Regression against the stored report (scripts/validate.py wrote it from this FMU)."""
    claimed = json.loads((DOCS / "scores.json").read_text())
    scores, responses = shipped
    for case, channels in claimed["corridors"].items():
        for quantity, s in channels.items():
            got = scores[case][quantity]
            print(f"{case} {quantity}: ISO {got['iso18571']['overall']:.3f} (report {s['iso18571']['overall']:.3f}), "
                  f"inside {got['inside_fraction']:.3f} (report {s['inside_fraction']:.3f})")
            assert abs(got["iso18571"]["overall"] - s["iso18571"]["overall"]) <= 0.002
            assert abs(got["inside_fraction"] - s["inside_fraction"]) <= 0.005
    sets = corridors.load(validation.CASES["2.6 m/s"][1])
    average = validation.average_curve_scores(responses["2.6 m/s"], sets)
    for q, s in claimed["average_curves_2p6"].items():
        assert abs(average[q]["overall"] - s["overall"]) <= 0.002, q


@pytest.mark.timeout(600)
def test_small_calibration_on_a_two_worker_local_cluster(tmp_path):
    """A handful of evaluations, once on the built-in pulses and once on user files (a pulse CSV
    and a corridor CSV); the same seed gives the same result."""
    data = ROOT / "data" / "stemper2004"
    runs = []
    for name, cases in (("builtin", ["--case", f"2={data / 'corridors_2p6ms.csv'}"]),
                        ("user files", ["--case", f"{data / 'T1_x_accel_2p58ms.csv'}={data / 'corridors_2p6ms.csv'}"])):
        out = tmp_path / f"{len(runs)}.json"
        cmd = [sys.executable, str(ROOT / "scripts" / "calibrate.py"), "--workers", "2", "--popsize", "1",
               "--maxiter", "0", "--seed", "7", "--out", str(out)] + cases
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, done.stderr[-2000:]
        assert "evaluations, best objective" in done.stderr  # the progress line
        record = json.loads(out.read_text())
        print(name, record["result"])
        # popsize 1: one candidate per free parameter
        assert record["result"]["evaluations"] == len([n for n, _, _ in calibration.PARAMETERS if calibration.is_free(n)])
        for (pname, lo, hi) in calibration.PARAMETERS:
            assert lo <= record["result"]["start_values"][pname] <= hi
        assert 0 < record["result"]["mean_iso18571"] <= 1
        runs.append(record["result"])
    # Same seed, same corridors, the pulse as built-in or as a file: the same candidates, and
    # the same scores to within what the two drives of T1 differ by.
    assert runs[0]["start_values"] == runs[1]["start_values"]
    assert abs(runs[0]["mean_iso18571"] - runs[1]["mean_iso18571"]) < 0.01
