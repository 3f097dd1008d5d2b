"""scripts/calibrate.py as a user runs it: bad input is refused before any evaluation, a candidate
the FMU rejects is reported with the FMU's message, any other error stops the run."""

import json
import shutil
import subprocess
import sys

import pytest

from headneck_tools import calibration, validation

from conftest import ROOT
from own_cluster import own_cluster

CALIBRATE = ROOT / "scripts" / "calibrate.py"
DATA = ROOT / "data" / "stemper2004"
NBDL_CASE = ROOT / "validation" / "nbdl.toml"
PROGRESS = "evaluations, best objective"  # the progress line: printed once an evaluation is done


def calibrate(*args, out):
    done = subprocess.run([sys.executable, str(CALIBRATE), *map(str, args), "--out", str(out)],
                          capture_output=True, text=True, timeout=300)
    print(f"exit {done.returncode}; stderr: {done.stderr.strip()[-600:]}")
    return done


def corridor_subset(tmp_path, quantities):
    """The real 2.6 m/s corridor file reduced to some quantities' rows."""
    lines = (DATA / "corridors_2p6ms.csv").read_text().splitlines()
    kept = [l for l in lines if l.startswith("#") or l.startswith("dataset,") or l.split(",")[1] in quantities]
    path = tmp_path / "subset.csv"
    path.write_text("\n".join(kept) + "\n")
    return path


def bad_cases(tmp_path):
    corridors = DATA / "corridors_2p6ms.csv"
    not_json = tmp_path / "start.json"
    not_json.write_text("stiffness.scale = 1\n")
    return {
        "unknown built-in pulse": (["--case", f"7={corridors}"], "unknown pulse 7: the FMU's built-in pulses are 1, 2"),
        "pulse CSV that is no pulse table": (["--case", f"{corridors}={corridors}"], "is not a T1 x-acceleration table"),
        "corridor file that is none": (["--case", f"2={DATA / 'T1_x_accel_2p58ms.csv'}"], "is not a corridor file"),
        "corridors without the rated quantities": (
            ["--case", f"2={corridor_subset(tmp_path, ['head_rel_T1_angle'])}"],
            "has no corridor for head_rel_T1_retraction_x, C2-C3_segmental_angle"),
        "start values that are not JSON": (["--start-values", not_json], f"--start-values {not_json}: Expecting value"),
        "a held-out subject no case has": (["--case-file", NBDL_CASE, "--hold-out", "1640"],
                                           "--hold-out 1640: no such subject (subjects: 1635, 1636,"),
        "a free parameter that is not calibrated": (["--free", "stiffness.scale"],
                                                    "--free stiffness.scale: not a calibrated parameter (stiffness.flexion.a,"),
    }


@pytest.mark.parametrize("case", ["unknown built-in pulse", "pulse CSV that is no pulse table", "corridor file that is none",
                                  "corridors without the rated quantities", "start values that are not JSON",
                                  "a held-out subject no case has", "a free parameter that is not calibrated"])
def test_bad_input_is_refused_before_any_evaluation(fmu_path, tmp_path, case):
    args, message = bad_cases(tmp_path)[case]
    out = tmp_path / "calibration.json"
    done = calibrate(*args, "--fmu", fmu_path, out=out)
    assert done.returncode == 2
    lines = done.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("calibrate.py: ") and message in lines[0], done.stderr
    assert PROGRESS not in done.stderr and not out.exists()


@pytest.mark.parametrize("record", ["calibration.json", "calibration-start-point.json", "calibration-nbdl.json",
                                    "calibration-subaxial-x0.json", "calibration-subaxial.json", "calibration-muscle.json"])
def test_every_record_the_docs_start_from_is_a_start_point(record):
    """--x0 takes the project's records, also those written before a parameter was calibrated: an
    opt-in parameter starts at the value it was held at (the record's fixed start values, or for a
    plain start point the run's), one the record predates in the law at its neutral value; the
    rest at the record's."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("calibrate", CALIBRATE)
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    read_x0 = script.read_x0
    data = json.loads((ROOT / "docs" / "validation" / record).read_text())
    base = validation.cadaver_start_values()
    values, fixed = (data["result"]["start_values"], data["fixed_start_values"]) if "result" in data else (data, base)
    x0 = read_x0(ROOT / "docs" / "validation" / record, base)
    print(record, x0)
    assert list(x0) == [name for name, _, _ in calibration.PARAMETERS]
    for name, value in x0.items():
        expected = (values[name] if name in values else fixed[name] if name in calibration.OPT_IN
                    else calibration.NEUTRAL[name])
        assert value == float(expected), name


def test_a_start_point_without_a_calibrated_parameter_is_refused(fmu_path, tmp_path):
    values = json.loads((ROOT / "docs" / "validation" / "calibration-subaxial-x0.json").read_text())
    del values["rom.onset"]
    x0 = tmp_path / "x0.json"
    x0.write_text(json.dumps(values))
    done = calibrate("--x0", x0, "--fmu", fmu_path, out=tmp_path / "out.json")
    assert done.returncode != 0 and f"--x0 {x0}: no value for rom.onset" in done.stderr
    assert not (tmp_path / "out.json").exists() and PROGRESS not in done.stderr


def test_candidates_the_fmu_rejects_are_counted_and_listed_with_its_message(fmu_path, tmp_path):
    # A joint limit of 0.01 rad: every candidate leaves the model's validity within ~30 ms.
    start = dict(validation.cadaver_start_values(), jointAngleLimit=0.01)
    (tmp_path / "start.json").write_text(json.dumps(start))
    out = tmp_path / "calibration.json"
    done = calibrate("--start-values", tmp_path / "start.json", "--popsize", 1, "--maxiter", 0, "--workers", 1,
                     "--fmu", fmu_path, out=out)
    record = json.loads(out.read_text())["result"]
    print(f"{len(record['rejected'])} of {record['evaluations']} rejected; first: {record['rejected'][0]['message']}")
    assert done.returncode == 1 and "the FMU rejected every candidate" in done.stderr
    n = len([name for name, _, _ in calibration.PARAMETERS if calibration.is_free(name)])  # popsize 1: one candidate per free parameter
    assert f"{n} rejected by the FMU (last: fmi2DoStep" in done.stderr
    assert record["evaluations"] == n and len(record["rejected"]) == n
    for r in record["rejected"]:
        assert "beyond jointAngleLimit = 0.01 rad" in r["message"]
        assert set(r["start_values"]) == {name for name, _, _ in calibration.PARAMETERS}
    # Without --free, the opt-in parameters (the volunteer's alone) keep their start values.
    for name in calibration.OPT_IN:
        assert {r["start_values"][name] for r in record["rejected"]} == {start[name]}, name


def rejected_candidates(fmu_path, tmp_path, *args):
    """The record of a quick run: each candidate is rejected (a joint limit every one passes), with
    its start values in the record."""
    start = dict(validation.cadaver_start_values(), jointAngleLimit=0.01)
    (tmp_path / "start.json").write_text(json.dumps(start))
    out = tmp_path / "calibration.json"
    calibrate("--start-values", tmp_path / "start.json", "--maxiter", 0, "--workers", 1, *args, "--fmu", fmu_path, out=out)
    return start, json.loads(out.read_text())


@pytest.mark.parametrize("name", ["stiffness.flexion.subaxialFactor", "damping.peak"])
def test_only_the_free_parameters_move(fmu_path, tmp_path, name):
    """--free: the optimizer varies the named parameter alone; every candidate keeps the others at
    their x0 values (here the FMU's defaults)."""
    start, record = rejected_candidates(fmu_path, tmp_path, "--popsize", 6, "--free", name)
    candidates = [r["start_values"] for r in record["result"]["rejected"]]
    moved = sorted({c[name] for c in candidates})
    print(f"{len(candidates)} candidates; {name}: {', '.join(f'{v:.3f}' for v in moved)}")
    assert len(candidates) == 6 and len(moved) == 6
    for other, _, _ in calibration.PARAMETERS:
        if other != name:
            assert {c[other] for c in candidates} == {start[other]}, other
    assert [p["name"] for p in record["parameters"] if p["free"]] == [name]


def test_an_error_that_is_not_a_rejection_stops_the_run_with_its_message(fmu_path, tmp_path):
    start = dict(validation.cadaver_start_values(), **{"stiffness.scale": -1.0})
    (tmp_path / "start.json").write_text(json.dumps(start))
    out = tmp_path / "calibration.json"
    done = calibrate("--start-values", tmp_path / "start.json", "--popsize", 1, "--maxiter", 0, "--workers", 1,
                     "--fmu", fmu_path, out=out)
    assert done.returncode == 1
    last = done.stderr.strip().splitlines()[-1]
    assert last.startswith("calibrate.py: an evaluation failed, the run is stopped: FMUError")
    assert "'stiffness.scale' = -1 is outside its range [0, 10]" in last
    assert PROGRESS not in done.stderr and not out.exists()


def test_calibration_on_a_scheduler_and_two_workers_of_their_own(fmu_path, tmp_path):
    """calibrate.py against the cluster of own_cluster: the FMU is named by a path relative to the
    client's working directory, which the workers (in another one) cannot open, so the run works
    only if the FMU and the corridors reach them as bytes. The best candidate's objective, computed
    again in this process, equals the one the workers reported."""
    client_dir = tmp_path / "client"
    client_dir.mkdir()
    shutil.copy(fmu_path, client_dir / "HeadNeck.fmu")
    shutil.copy(DATA / "corridors_2p6ms.csv", client_dir / "corridors.csv")
    with own_cluster(tmp_path) as (address, workdir):
        assert not (workdir / "HeadNeck.fmu").exists()
        out = tmp_path / "calibration.json"
        done = subprocess.run([sys.executable, str(CALIBRATE), "--scheduler", address, "--fmu", "HeadNeck.fmu",
                               "--case", "2=corridors.csv", "--popsize", "1", "--maxiter", "0", "--no-volunteer",
                               "--out", str(out)], capture_output=True, text=True, timeout=600, cwd=client_dir)
        print(f"exit {done.returncode}; stdout: {done.stdout.strip()}; stderr: {done.stderr.strip()[-600:]}")
        assert done.returncode == 0
    record = json.loads(out.read_text())
    result = record["result"]
    n = len([name for name, _, _ in calibration.PARAMETERS if calibration.is_free(name)])  # popsize 1: one per free parameter
    assert result["evaluations"] == n and result["rejected"] == []
    x = [result["start_values"][name] for name, _, _ in calibration.PARAMETERS]
    cases = {name: (c["pulse"], c["corridors"]) for name, c in record["cases"].items()}
    again = calibration.evaluate(x, record["fixed_start_values"], cases, fmu_path, check_volunteer=False)
    print(f"objective on the workers {result['objective']!r}, again here {again.value!r}")
    assert again.value == result["objective"]


@pytest.mark.timeout(900)
def test_held_out_subjects_stay_out_of_the_fit_and_are_reported_apart(fmu_path, tmp_path):
    """--hold-out: the fit sees four NBDL subjects, the record rates the three others apart, and
    the trade-off front is made of evaluated candidates none of which another beats on both sides."""
    out = tmp_path / "calibration.json"
    done = calibrate("--case-file", NBDL_CASE, "--hold-out", "1636", "--hold-out", "1638", "--hold-out", "1641",
                     "--subjects-rating", "peaks", "--no-volunteer", "--popsize", "1", "--maxiter", "0", "--seed", "3",
                     "--fmu", fmu_path,
                     out=out)
    assert done.returncode == 0
    record = json.loads(out.read_text())
    assert record["subjects"]["fitted"] == {"NBDL 15 g frontal": ["1635", "1637", "1639", "1644"]}
    assert record["subjects"]["held_out"] == {"NBDL 15 g frontal": ["1636", "1638", "1641"]}
    fitted = record["result"]["subjects_fitted"]["NBDL 15 g frontal"]
    held_out = record["result"]["subjects_held_out"]["NBDL 15 g frontal"]
    print("fitted", fitted, "held out", held_out)
    assert fitted["peak_bias"] != held_out["peak_bias"] and 0 <= held_out["rom_exceeded"] <= 3
    assert 0 < record["result"]["held_out_mean_iso18571"] <= 1
    front = [(p["corridor_mean_iso18571"], p["subjects_shortfall"]) for p in record["front"]]
    assert front and all(a[0] >= b[0] and a[1] > b[1] for a, b in zip(front, front[1:]))

    # scripts/calibration_front.py re-runs every front point and finds the calibration's own terms.
    figure = tmp_path / "front.png"
    shown = subprocess.run([sys.executable, str(ROOT / "scripts" / "calibration_front.py"), str(out), "--fmu", str(fmu_path),
                            "--out", str(figure)], capture_output=True, text=True, timeout=600)
    print(shown.stdout)
    assert shown.returncode == 0, shown.stderr[-2000:]
    rows = [line.split(" | ") for line in shown.stdout.splitlines() if line.startswith("| front ")]
    assert len(rows) == len(front) and figure.stat().st_size > 10_000
    for (rating, shortfall), row in zip(front, rows):
        assert abs(float(row[1]) - rating) < 1e-3 and abs(float(row[2]) - shortfall) < 1e-3
