"""Validation cases as data (issue 15, step 4): the case files load, bad ones are refused with one
message before any simulation, the documented worked example runs on an ISO-MME test, and
calibrate.py takes the same files."""

import json
import re
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from conftest import ROOT
from headneck_tools import cases, nbdl, subjects, validation

NBDL = ROOT / "validation" / "nbdl.toml"
ISOMME_UNITS = {"T1_x_accel": "g", "T1_z_accel": "g", "T1_y_rot": "deg", "head_x_accel": "g", "head_z_accel": "g",
                "head_y_rot_accel": "rad/s2", "head_x_disp": "mm", "head_z_disp": "mm", "head_y_rot": "deg"}


def test_the_project_case_files_load():
    loaded = {c.path.name: c for c in cases.load_all()}
    assert set(loaded) == {"stemper-1p8.toml", "stemper-2p6.toml", "nbdl.toml"}
    assert validation.CASES == {"1.8 m/s": (1, ROOT / "data" / "stemper2004" / "corridors_1p8ms.csv"),
                                "2.6 m/s": (2, ROOT / "data" / "stemper2004" / "corridors_2p6ms.csv")}
    nbdl_case = loaded["nbdl.toml"]
    assert nbdl_case.kind == "subjects" and len(nbdl_case.subjects) == 7 and nbdl_case.start_values == {"pulse": 0}
    assert set(nbdl_case.inputs) == {"T1.ax", "T1.alpha"}  # T1_z_accel is not used (docs/validation)
    # The report's "before": the defaults before the subaxial flexion weight, the same subjects.
    before = nbdl_case.as_before()
    assert nbdl_case.before.start_values == {"stiffness.flexion.subaxialFactor": 1.0, "damping.peak": 9.295}
    assert before.start_values == {"pulse": 0, "stiffness.flexion.subaxialFactor": 1.0, "damping.peak": 9.295}
    assert before.subjects == nbdl_case.subjects and before.before is None


BAD = [
    ("stop_time_s = 0.25\n", "no 'name'"),
    ('name = "x"\nstop_time_s = 0.1\nbogus = 1\n[channels.a]\nmodel = "head.angle"\nunit = "deg"\n', "unknown key(s) bogus"),
    ('name = "x"\nstop_time_s = 0.1\n[input]\npulse = 7\n[corridors]\nfile = "{stemper}"\n[channels.head_rel_T1_angle]\nmodel = "head.angleRelT1"\nunit = "deg"\n',
     "unknown pulse 7"),
    ('name = "x"\nstop_time_s = 0.1\n[input]\npulse = 1\n[corridors]\nfile = "{stemper}"\n[channels.head_rel_T1_angle]\nmodel = "head.angleRelT2"\nunit = "deg"\n',
     "head.angleRelT2 is not an output of the FMU"),
    ('name = "x"\nstop_time_s = 0.1\n[input]\npulse = 1\n[corridors]\nfile = "{stemper}"\n[channels.head_rel_T1_angle]\nmodel = "head.angleRelT1"\nunit = "mm"\n',
     "is in rad, which cannot be shown in mm"),
    ('name = "x"\nstop_time_s = 0.1\n[input]\npulse = 1\n[corridors]\nfile = "{stemper}"\n[channels.nothing]\nmodel = "head.angleRelT1"\nunit = "deg"\n',
     "has no corridor for channel(s) nothing"),
    ("name = [\n", "is not TOML"),
    ('name = "x"\nstop_time_s = 0.1\n[input]\npulse = 1\n[corridors]\nfile = "{stemper}"\n[channels.head_rel_T1_angle]\nmodel = "head.angleRelT1"\nunit = "deg"\n'
     '[before]\nlabel = "earlier"\nstart_values = { "stiffness.scale" = 1.0 }\n', "[before] belongs to a subjects case"),
    ('name = "x"\nstop_time_s = 0.1\n[input]\npulse = 1\n[corridors]\nfile = "{stemper}"\n[channels.head_rel_T1_angle]\nmodel = "head.angleRelT1"\nunit = "deg"\n[before]\nstart_values = { "stiffness.scale" = 1.0 }\n',
     "[before] needs 'label'"),
    ('name = "x"\nstop_time_s = 0.1\n[input]\npulse = 1\n[corridors]\nfile = "{stemper}"\n[channels.head_rel_T1_angle]\nmodel = "head.angleRelT1"\nunit = "deg"\n[before]\nlabel = "earlier"\nstart_values = { "stiffness.scal" = 1.0 }\n',
     "[before] start_values: stiffness.scal not a parameter of the FMU"),
]


@pytest.mark.parametrize("text, message", BAD, ids=[m for _, m in BAD])
def test_a_bad_case_file_is_refused_with_one_message(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text.replace("{stemper}", str(ROOT / "data" / "stemper2004" / "corridors_1p8ms.csv")))
    with pytest.raises(cases.CaseError) as e:
        cases.load(path)
    print(e.value)
    assert str(e.value).startswith(f"case file {path}: ") and message in str(e.value)


def test_a_subjects_case_needs_pulse_zero_and_its_columns(tmp_path):
    text = NBDL.read_text().replace("../data", str(ROOT / "data")).replace('"nbdl/arcgen', f'"{ROOT}/validation/nbdl/arcgen')
    path = tmp_path / "case.toml"
    path.write_text(text.replace("start_values = { pulse = 0 }", "start_values = {}"))
    with pytest.raises(cases.CaseError, match="need pulse = 0"):
        cases.load(path, require_corridors=False)
    path.write_text(text.replace('measured = "head_y_rot"', 'measured = "head_yy_rot"'))
    with pytest.raises(cases.CaseError, match="has no column.s. head_yy_rot"):
        cases.load(path, require_corridors=False)


def test_validate_refuses_a_bad_case_before_running(tmp_path):
    """One line on stderr, exit 2, no traceback, and nothing written."""
    path = tmp_path / "bad.toml"
    path.write_text('name = "x"\nstop_time_s = 0.1\n')
    out = tmp_path / "report"
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "validate.py"), "--case", str(path), "--out", str(out)],
                          capture_output=True, text=True, timeout=120)
    print(done.stderr)
    assert done.returncode == 2 and "Traceback" not in done.stderr and "no 'channels'" in done.stderr
    assert not out.exists()


def write_isomme(table, folder):
    """An NBDL subject as an ISO-MME test (pyisomme), the channels of nbdl.CODES."""
    import pyisomme
    dt = float(table.time[1] - table.time[0])
    channels = [pyisomme.Channel(code, pd.DataFrame({"v": table[column]}, index=table.time), unit=ISOMME_UNITS[column],
                                 info={"Time of first sample": 0.0, "Sampling interval": dt})
                for column, code in nbdl.CODES.items()]
    path = folder / f"NBDL{table.name}.mme"
    pyisomme.Isomme(test_number=f"NBDL{table.name}", channels=channels).write(path)
    return path


def worked_example():
    """The TOML block of validation/README.md's worked example."""
    text = (ROOT / "validation" / "README.md").read_text()
    blocks = re.findall(r"```toml\n(.*?)```", text, re.S)
    assert len(blocks) == 1
    return blocks[0]


def test_the_worked_example_runs_on_an_iso_mme_test(tmp_path, fmu_path):
    """The README's block, as written, on subject 1635 written as ISO-MME: the same response as
    the CSV subject driven the same way, to what ISO-MME's six decimals leave (pyisomme writes
    values rounded to 1e-6 in their unit)."""
    table = nbdl.subjects()[0]
    (tmp_path / "my_tests").mkdir()
    write_isomme(table, tmp_path / "my_tests")
    path = tmp_path / "my_tests.toml"
    path.write_text(worked_example())
    case = cases.load(path, fmu_path)
    scores, runs = subjects.score(case, fmu=fmu_path)
    (data, model), = runs["subjects"].values()
    rating = scores["mean"]["head_rot_rel_T1"]
    print(f"worked example on NBDL 1635 as ISO-MME: head rotation relative to T1, ISO/TS 18571 {rating:.3f}")
    rounding = np.max(np.abs(data["head_rot_rel_T1"] - (table["head_y_rot"] - table["T1_y_rot"])))
    print(f"ISO-MME against CSV, head rotation relative to T1: {rounding:.1e} deg")
    assert rounding <= 1.01e-6
    # The same subject from its CSV with the same two inputs: the same model response.
    csv_case = cases.load(NBDL, fmu_path, require_corridors=False)
    _, signal = subjects.input_signals(csv_case, table)
    csv_model = subjects.run(csv_case, signal, fmu_path)
    n = len(model["time"])  # the example stops at 200 ms, the NBDL case at 250 ms
    difference = np.max(np.abs(csv_model["head_rot_rel_T1"][:n] - model["head_rot_rel_T1"]))
    print(f"largest difference to the CSV subject's run: {difference:.2e} deg")
    assert difference < 1e-3
    assert 0 < rating <= 1


@pytest.mark.timeout(900)
def test_calibrate_takes_a_subjects_case_file(tmp_path):
    """calibrate.py --case-file on a one-subject ISO-MME case (the worked example): a handful of
    evaluations on a two-worker cluster, each rating the subject's channel."""
    (tmp_path / "my_tests").mkdir()
    write_isomme(nbdl.subjects()[0], tmp_path / "my_tests")
    path = tmp_path / "my_tests.toml"
    path.write_text(worked_example())
    out = tmp_path / "calibration.json"
    cmd = [sys.executable, str(ROOT / "scripts" / "calibrate.py"), "--workers", "2", "--popsize", "1", "--maxiter", "0",
           "--seed", "7", "--no-volunteer", "--case-file", str(path), "--out", str(out)]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-2000:]
    record = json.loads(out.read_text())
    print(record["result"]["mean_iso18571"], record["result"]["shortfalls"])
    assert record["case_files"] == [str(path)] and record["cases"] == {}
    assert 0 < record["result"]["mean_iso18571"] <= 1
