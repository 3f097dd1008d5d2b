"""scripts/sweep.py: a sweep on a 2-worker LocalCluster equals the same cases run one after the
other in this process, bitwise (every CSV field), and a case the FMU fails is a row with its error."""

import subprocess
import sys

import numpy as np
import pytest

from headneck_tools import criteria, fmu as tools, results, sweep
from headneck_tools.fmu import read_pulse
from headneck_tools.native import NativeFMU

from conftest import ROOT
from own_cluster import own_cluster

# The last case passes every declared range but is inconsistent: the damping rises after it
# peaks (damping.tOn 0.2 s > damping.tPeak 0.1 s), which the FMU refuses at initialization.
CASES = [(8.0, 1.0, 0.75, 0.075), (13.35, 0.6, 0.75, 0.075), (20.0, 1.4, 1.0, 0.075), (13.35, 1.0, 0.75, 0.2)]
HEADER = ["damping.peak", "pulseScale", "stiffness.scale", "damping.tOn"]


def write_cases(path, rows=CASES):
    path.write_text(",".join(HEADER) + "\n" + "".join(",".join(map(str, r)) + "\n" for r in rows))
    return path


def sequential(fmu_path, rows=CASES):
    """The rows run_case gives in this process, as the CSV holds them."""
    t, a = read_pulse(ROOT / "data" / "stemper2004" / "T1_x_accel_2p58ms.csv")
    pulse = sweep.pulse_at_steps(t, a)
    with NativeFMU(fmu_path) as fmu:
        out = []
        for row in rows:
            seq = sweep.run_case(fmu, dict(zip(HEADER, row)), pulse)
            out.append({k: "" if v is None else (repr(v) if isinstance(v, float) else str(v)) for k, v in seq.items()})
    return out


def check_sweep(out, expected):
    swept, _ = results.read_rows(out)
    for i, row in enumerate(expected):
        got = {k: swept[i][k] for k in row}
        print(f"case {i}: status {got['status']!r}, NICmax {got.get('NICmax')}, error {got['error'][:100]!r}")
        assert got == row
    assert [row["status"] for row in swept] == ["ok", "ok", "ok", "error"]
    assert "damping.tOn" in swept[3]["error"]


def test_sweep_equals_sequential_runs_bitwise_and_keeps_failures(fmu_path, tmp_path):
    cases = write_cases(tmp_path / "cases.csv")
    out = tmp_path / "sweep.csv"
    r = subprocess.run([sys.executable, str(ROOT / "scripts/sweep.py"), "--cases", str(cases), "--workers", "2",
                        "--batch", "1", "--out", str(out)], capture_output=True, text=True, timeout=300)
    print(r.stdout, r.stderr[-500:])
    assert r.returncode == 0
    # A successful sweep ends quietly: no dask warnings about lost tasks or killed workers.
    assert "lose already computed" not in r.stderr and "still alive" not in r.stderr and "Traceback" not in r.stderr
    check_sweep(out, sequential(fmu_path))


def test_sweep_on_a_scheduler_and_two_workers_of_their_own(fmu_path, tmp_path):
    """The cluster of own_cluster: the workers get the FMU as bytes and the pulse as numbers."""
    with own_cluster(tmp_path) as (address, _):
        cases = write_cases(tmp_path / "cases.csv")
        out = tmp_path / "sweep.csv"
        r = subprocess.run([sys.executable, str(ROOT / "scripts/sweep.py"), "--cases", str(cases), "--scheduler", address,
                            "--batch", "1", "--out", str(out)], capture_output=True, text=True, timeout=300)
        print(r.stdout, r.stderr[-1000:])
        assert r.returncode == 0
        assert "on 2 workers" in r.stdout
        check_sweep(out, sequential(fmu_path))


def test_a_row_holds_each_output_s_signed_peaks_and_the_protocol_criteria_with_units(fmu_path, tmp_path):
    """The default case through sweep.py --criteria against fmpy's run of the default experiment:
    each output's maximum and minimum, signed, under the name of its side (OC's retraction is
    -64.0 mm, not +0.0640), every header with the modelDescription's SI unit, and the protocol.*
    columns equal to criteria.compute of fmpy's run at the same 1 ms samples."""
    out = tmp_path / "sweep.csv"
    r = subprocess.run([sys.executable, str(ROOT / "scripts/sweep.py"), "--grid", "stiffness.scale=0.75:0.75:1",
                        "--criteria", "--workers", "1", "--out", str(out)], capture_output=True, text=True, timeout=300)
    print(r.stdout, r.stderr[-500:])
    assert r.returncode == 0
    [row], units = results.read_rows(out)
    declared = tools.si_units(fmu_path)
    reference = tools.simulate(fmu_path, output_interval=sweep.STEP)
    assert row["status"] == "ok"
    for output in sweep.PEAK_OUTPUTS:
        high, low = sweep.peak_columns(output)
        assert units[high] == units[low] == declared[output]
        got = (float(row[high]), float(row[low]))
        expected = (float(np.max(reference[output])), float(np.min(reference[output])))
        print(f"{high}, {low} [{units[high]}]: {got}, fmpy {expected}")
        assert got == pytest.approx(expected, rel=1e-9, abs=1e-12)
    assert (units["head.angleRelT1.extension"], units["stiffness.scale"], units["Nkm.NFA"]) == ("rad", None, None)
    assert round(1e3 * float(row["OC.xRelT1.retraction"]), 1) == -64.0 and float(row["OC.xRelT1.forward"]) == 0.0
    processed = criteria.row(criteria.compute(criteria.signals(reference)))
    for name, unit, _ in criteria.COLUMNS:
        assert units[name] == unit
        print(f"{name} [{unit}]: {row[name]!r}, from fmpy's run {processed[name]!r}")
        if processed[name] is None:
            assert row[name] == ""  # no head restraint: no T-HRC
        else:
            assert float(row[name]) == pytest.approx(processed[name], rel=1e-6, abs=1e-9)
