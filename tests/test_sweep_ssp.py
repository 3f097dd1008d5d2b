"""scripts/sweep.py --ssp: the coupled system (fmu/HeadNeckSeat.ssp) swept on dask. The lean
driver (headneck_tools.native_system) gives cosim.py's masters' answer; the script's rows are the
driver's, a failing case is a row with its error, values are checked against each FMU before
anything runs, and a sweep of a few hundred cases on 2 workers prints its throughput and the
workers' memory and ends without dask's warnings."""

import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, built
from headneck_tools import cosim, native_system, results, sweep_ssp

SSP = ROOT / "fmu" / "HeadNeckSeat.ssp"
SCRIPT = ROOT / "scripts" / "sweep.py"
CHANNELS = ["HeadNeck.head.angleRelT1", "HeadNeck.OC.xRelT1", "HeadNeck.upperNeck.Fx", "HeadNeck.upperNeck.Fz",
            "HeadNeck.upperNeck.My", "HeadNeck.lowerNeck.Fx", "HeadNeck.lowerNeck.My", "HeadNeck.headRestraint.Fx",
            "HeadNeck.NICmax", "TorsoSeat.T1.ax", "TorsoSeat.T1.alpha", "TorsoSeat.seatback.angle"]
RECORD = {"HeadNeck": [c.split(".", 1)[1] for c in CHANNELS if c.startswith("HeadNeck.")],
          "TorsoSeat": [c.split(".", 1)[1] for c in CHANNELS if c.startswith("TorsoSeat.")]}


@pytest.fixture(scope="module")
def ssp():
    return built(SSP)


@pytest.fixture(scope="module")
def system(ssp):
    s = native_system.NativeSystem(ssp.read_bytes(), native_system.describe(ssp), RECORD)
    yield s
    s.close()


def fmpy_master(ssp, master, settings):
    with cosim.read_system(ssp) as s:
        cosim.apply_settings(s, [(*name.split(".", 1), value) for name, value in settings.items()])
        return cosim.simulate(s, master=master, step=1e-3)


@pytest.mark.parametrize("master", ["gauss-seidel", "jacobi", "iterative"])
@pytest.mark.parametrize("settings", [{}, {"TorsoSeat.headRestraint.backset": 0.02,
                                           "TorsoSeat.headRestraint.stiffness": 1e4}])
def test_the_lean_driver_gives_the_masters_of_cosim_py(ssp, system, master, settings):
    """The same master on fmpy (cosim.simulate) and through ctypes: every channel within 1e-12 of
    its peak (the same calls with the same values; the driver runs after other cases on the same
    instances, reset between them)."""
    lean = system.run(settings, master=master, step=1e-3)
    reference = fmpy_master(ssp, master, settings)
    assert lean["status"] == "ok"
    assert np.array_equal(lean["time"], reference.time)
    worst = 0.0
    for c in CHANNELS:
        difference = float(np.max(np.abs(lean["columns"][c] - reference[c])) / np.max(np.abs(reference[c])))
        worst = max(worst, difference)
        assert difference <= 1e-12, c
    if master == "iterative":
        assert np.array_equal(lean["iterations"], reference.iterations)
    print(f"{master} {settings}: worst channel difference {worst:.3g} of its peak")


def test_a_sweep_s_rows_are_the_driver_s_and_a_failing_case_is_a_row(ssp, tmp_path):
    """Three cases through the script on 2 workers: the rows equal sweep_ssp.run_case in this
    process field by field (repr of the floats); the third, which HeadNeck refuses at
    initialization (its damping would rise after its peak), is a row with the FMU's message."""
    cases = tmp_path / "cases.csv"
    cases.write_text("TorsoSeat.headRestraint.backset,TorsoSeat.headRestraint.stiffness,HeadNeck.damping.tOn\n"
                     "0.02,40000,0.075\n0.07,10000,0.075\n0.04,40000,0.2\n")
    out = tmp_path / "sweep.csv"
    r = subprocess.run([sys.executable, str(SCRIPT), "--ssp", str(ssp), "--cases", str(cases), "--workers", "2",
                        "--batch", "1", "--criteria", "--out", str(out)], capture_output=True, text=True, timeout=600)
    print(r.stdout, r.stderr[-1500:])
    assert r.returncode == 0
    # Workers that imported the criteria's stack exit slowly: the nanny used to kill them, warning.
    assert "still alive" not in r.stderr and "lose already computed" not in r.stderr
    rows, units = results.read_rows(out)
    assert [row["status"] for row in rows] == ["ok", "ok", "error"]
    assert "damping.tOn" in rows[2]["error"]
    assert units["HeadNeck.head.angleRelT1.extension"] == "rad" and units["TorsoSeat.headRestraint.backset"] == "m"
    layout = native_system.describe(ssp)
    system = native_system.NativeSystem(ssp.read_bytes(), layout, sweep_ssp.recorded(True))
    try:
        for row, values in zip(rows[:2], [(0.02, 40000.0, 0.075), (0.07, 10000.0, 0.075)]):
            case = dict(zip(["TorsoSeat.headRestraint.backset", "TorsoSeat.headRestraint.stiffness",
                             "HeadNeck.damping.tOn"], values))
            expected = sweep_ssp.run_case(system, case, "gauss-seidel", 1e-3, with_criteria=True)
            for name, value in expected.items():
                field = "" if value is None else (repr(value) if isinstance(value, float) else str(value))
                assert row[name] == field, name
            print(f"backset {values[0]}: extension {float(row['HeadNeck.head.angleRelT1.extension']):.4f} rad, "
                  f"T-HRC {row['HeadNeck.head.contact.tStart']}-{row['HeadNeck.head.contact.tEnd']} s, "
                  f"protocol NICmax {row['protocol.NICmax']}")
    finally:
        system.close()


@pytest.mark.parametrize("arguments, message", [
    (["--grid", "TorsoSeat.headRestraint.backset=-0.5:0.02:2"], "outside its range"),
    (["--grid", "Seat.headRestraint.backset=0.02:0.04:2"], "Seat.headRestraint.backset is not a parameter"),
    (["--grid", "pulseScale=0.5:1:2"], "pulseScale is not a parameter"),
    (["--lhs", "4", "--range", "TorsoSeat.pulse=0:1"], "a parameter of type Integer"),
    (["--grid", "TorsoSeat.headRestraint.backset=0.02:0.04:2", "--fmu", str(ROOT / "fmu" / "HeadNeck.fmu")], "no --fmu"),
])
def test_refusals_come_before_anything_runs(ssp, arguments, message, tmp_path):
    r = subprocess.run([sys.executable, str(SCRIPT), "--ssp", str(ssp), *arguments, "--out", str(tmp_path / "x.csv")],
                       capture_output=True, text=True, timeout=120)
    print(r.stderr)
    assert r.returncode == 2 and message in r.stderr
    assert not (tmp_path / "x.csv").exists()


def test_a_few_hundred_coupled_cases_on_two_workers_print_throughput_and_memory_and_end_quietly(ssp, tmp_path):
    """A Latin hypercube of 400 cases (backset 20-80 mm, restraint stiffness 10-80 kN/m) at 1 ms
    with the default master: every case ok, the throughput against the aim (>= 40 cases/s on 2
    workers) and each worker's RSS printed (no timed assert), and nothing of dask's on stderr
    about lost tasks."""
    out = tmp_path / "sweep.csv"
    r = subprocess.run([sys.executable, str(SCRIPT), "--ssp", str(ssp), "--lhs", "400",
                        "--range", "TorsoSeat.headRestraint.backset=0.02:0.08",
                        "--range", "TorsoSeat.headRestraint.stiffness=10000:80000", "--workers", "2",
                        "--progress", "--out", str(out)], capture_output=True, text=True, timeout=900)
    print(r.stdout)
    print(r.stderr[-600:])
    assert r.returncode == 0
    assert "lose already computed" not in r.stderr and "still alive" not in r.stderr and "Traceback" not in r.stderr
    rows, _ = results.read_rows(out)
    assert len(rows) == 400 and all(row["status"] == "ok" for row in rows)
    assert "cases/s" in r.stderr  # the progress bar with its throughput
    assert "aim >= 40 coupled cases/s" in r.stdout and r.stdout.count("RSS") == 2


def test_the_report_lists_the_cases_within_the_limits_and_re_runs_the_worst_with_cosimulate(ssp, tmp_path):
    """A 3-backset sweep with a limit on the head's extension: the HTML report is one file with its
    plots embedded, lists exactly the cases within the limit, and the command it gives for the worst
    case, run as written, gives that row's peak extension (cosimulate.py's CSV, the same master)."""
    import html
    import re
    import shlex

    out = tmp_path / "sweep.csv"
    r = subprocess.run([sys.executable, str(SCRIPT), "--ssp", str(ssp), "--grid", "TorsoSeat.headRestraint.backset=0.02:0.08:3",
                        "--limit", "HeadNeck.head.angleRelT1.extension<=0.35", "--workers", "1", "--out", str(out)],
                       capture_output=True, text=True, timeout=600)
    print(r.stdout, r.stderr[-500:])
    assert r.returncode == 0
    rows, _ = results.read_rows(out)
    page = (tmp_path / "sweep.html").read_text()
    assert page.count("data:image/png;base64,") == 2 and "src=\"http" not in page
    within = [row["case"] for row in rows if float(row["HeadNeck.head.angleRelT1.extension"]) <= 0.35]
    print("within the limit:", within)
    assert 0 < len(within) < len(rows)
    assert f"Cases within the limits (HeadNeck.head.angleRelT1.extension &lt;= 0.35): {len(within)} of 3" in page
    commands = [html.unescape(c) for c in re.findall(r"<code>(\.venv/bin/python scripts/cosimulate\.py[^<]*)</code>", page)]
    worst = max(rows, key=lambda row: float(row["HeadNeck.head.angleRelT1.extension"]))
    command = shlex.split(commands[0])
    assert command[-1] == f"results/cosim-case-{worst['case']}"
    command = [sys.executable] + command[1:-1] + [str(tmp_path / "rerun")]
    print(" ".join(command))
    rerun = subprocess.run(command, capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert rerun.returncode == 0, rerun.stderr[-1000:]
    columns, _ = results.read_csv(tmp_path / "rerun" / "headneck_seat.csv")
    peak = float(np.max(columns["HeadNeck.head.angleRelT1"]))
    print(f"worst case {worst['case']}: sweep {worst['HeadNeck.head.angleRelT1.extension']} rad, cosimulate.py {peak!r} rad")
    assert peak == pytest.approx(float(worst["HeadNeck.head.angleRelT1.extension"]), rel=1e-12)


def test_a_system_sweep_on_a_scheduler_and_two_workers_of_their_own(ssp, tmp_path):
    """The workers of own_cluster get the SSP as bytes and its layout as a pickle: their rows equal
    sweep_ssp.run_case in this process, field by field."""
    from own_cluster import own_cluster

    cases = tmp_path / "cases.csv"
    cases.write_text("TorsoSeat.headRestraint.backset,HeadNeck.stiffness.scale\n0.03,0.75\n0.06,1.0\n")
    out = tmp_path / "sweep.csv"
    with own_cluster(tmp_path) as (address, _):
        r = subprocess.run([sys.executable, str(SCRIPT), "--ssp", str(ssp), "--cases", str(cases), "--scheduler", address,
                            "--batch", "1", "--out", str(out)], capture_output=True, text=True, timeout=600)
    print(r.stdout, r.stderr[-1000:])
    assert r.returncode == 0 and "on 2 workers" in r.stdout
    rows, _ = results.read_rows(out)
    system = native_system.NativeSystem(ssp.read_bytes(), native_system.describe(ssp), sweep_ssp.recorded(False))
    try:
        for row, (backset, scale) in zip(rows, [(0.03, 0.75), (0.06, 1.0)]):
            expected = sweep_ssp.run_case(system, {"TorsoSeat.headRestraint.backset": backset,
                                                   "HeadNeck.stiffness.scale": scale}, "gauss-seidel", 1e-3)
            assert expected["status"] == "ok"
            for name, value in expected.items():
                assert row[name] == ("" if value is None else (repr(value) if isinstance(value, float) else str(value))), name
    finally:
        system.close()


def test_the_seat_study_script_runs_its_sweep_and_draws_its_figure(ssp, tmp_path):
    """scripts/seat_study.py --quick (2 backsets x 3 stiffnesses x 3 pulse severities): one sweep,
    every case ok, the figure and the table it prints; the head's extension falls with a stiffer
    restraint and rises with the backset in every severity."""
    figure = tmp_path / "study.png"
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "seat_study.py"), "--quick", "--ssp", str(ssp),
                        "--figure", str(figure), "--out", str(tmp_path / "study")], capture_output=True, text=True,
                       timeout=900)
    print(r.stdout, r.stderr[-800:])
    assert r.returncode == 0
    assert "18 cases, 0 not ok" in r.stdout and figure.stat().st_size > 10_000
    rows, _ = results.read_rows(tmp_path / "study" / "seat-study.csv")
    assert (tmp_path / "study" / "seat-study.html").exists()
    for peak in {row["TorsoSeat.pulse.peak"] for row in rows}:
        ext = {(float(row["TorsoSeat.headRestraint.backset"]), float(row["TorsoSeat.headRestraint.stiffness"])):
               float(row["HeadNeck.head.angleRelT1.extension"]) for row in rows if row["TorsoSeat.pulse.peak"] == peak}
        assert ext[(0.02, 1e4)] > ext[(0.02, 8e4)] and ext[(0.08, 4e4)] > ext[(0.02, 4e4)]
