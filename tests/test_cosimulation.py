"""The head-neck in a seat: the SSP system fmu/HeadNeckSeat.ssp (TorsoSeat + HeadNeck coupled by
equal names), the masters of python/headneck_tools/cosim.py, fmpy's own SSP simulator, OSP libcosim
(an outside engine, PyPI libcosimpy), what the .ssd says to tools (OMSimulator's annotation, the
step bound), and scripts/cosimulate.py as a user runs it."""

import re
import subprocess
import sys
import xml.etree.ElementTree as ElementTree
import zipfile
from pathlib import Path

import numpy as np
import pytest

from conftest import built
from doc_figures import check
from headneck_tools import cosim, cosim_report, results

ROOT = Path(__file__).resolve().parents[1]

SSP = ROOT / "fmu" / "HeadNeckSeat.ssp"
COUPLING = {
    ("TorsoSeat", "HeadNeck"): {"T1.ax", "T1.az", "T1.alpha", "T1.pulseScale", "headRestraint.x", "headRestraint.z",
                                "headRestraint.angle", "headRestraint.vx", "headRestraint.vz", "headRestraint.omega",
                                "headRestraint.contactStiffness", "headRestraint.contactDamping"},
    ("HeadNeck", "TorsoSeat"): {"lowerNeck.Fx", "lowerNeck.Fz", "lowerNeck.My", "headRestraint.Fx", "headRestraint.Fz",
                                "headRestraint.My"},
}
# Channels compared between runs: the head's motion, the neck loads, the restraint (its normal is
# fixed in the T1 frame, so the reaction's Fz there is 0 up to roundoff: Fx and My), T1.
CHANNELS = ["HeadNeck.head.angleRelT1", "HeadNeck.OC.xRelT1", "HeadNeck.upperNeck.Fx", "HeadNeck.upperNeck.Fz",
            "HeadNeck.upperNeck.My", "HeadNeck.lowerNeck.Fx", "HeadNeck.lowerNeck.Fz", "HeadNeck.lowerNeck.My",
            "HeadNeck.headRestraint.Fx", "HeadNeck.headRestraint.My", "TorsoSeat.T1.ax", "TorsoSeat.T1.alpha"]


@pytest.fixture(scope="module")
def ssp():
    return built(SSP)


def run(ssp, master, step, settings=None, **kw):
    with cosim.read_system(ssp) as system:
        for (component, name), value in (settings or {}).items():
            system.components[component][1][name] = value
        return cosim.simulate(system, master=master, step=step, **kw)


@pytest.fixture(scope="module")
def reference(ssp):
    """The iterative master at 0.1 ms: the converged coupled solution."""
    return run(ssp, "iterative", 1e-4)


def errors(result, reference):
    """Largest difference from the reference over the run, per channel, relative to its peak."""
    return {c: float(np.max(np.abs(result[c] - np.interp(result.time, reference.time, reference[c])))
                     / np.max(np.abs(reference[c]))) for c in CHANNELS}


def test_the_system_connects_exactly_the_coupling_names(ssp):
    with cosim.read_system(ssp) as system:  # validated against the SSP 1.0 schema by fmpy
        found = {}
        for c in system.connections:
            assert c.output == c.input, f"{c}: coupled by equal names"
            found.setdefault((c.source, c.target), set()).add(c.output)
        parameters = {name: values for name, (_, values) in system.components.items()}
        print(f"components {list(system.components)}, {len(system.connections)} connections, parameters "
              f"{parameters}, experiment {system.experiment}")
    assert found == COUPLING
    assert parameters["HeadNeck"] == {"pulse": "0"}, "HeadNeck's own pulse is off: the seat has the sled pulse"
    assert system.experiment == (0.0, 0.3)


def test_two_way_coupling_converges_with_the_communication_step(ssp, reference):
    coarse = errors(run(ssp, "iterative", 1e-3), reference)
    worst = max(coarse, key=coarse.get)
    print("iterative master, 1 ms against 0.1 ms, difference / peak: "
          + ", ".join(f"{c.split('.', 1)[1]} {e:.2e}" for c, e in coarse.items()))
    assert coarse[worst] < 0.01, worst  # 3x the 0.30 % measured and quoted below
    check("docs/coupling.md", r"\(1 ms within {n} % of the 0.1 ms run in every channel\)", 100 * coarse[worst])
    check("README.md", r"at 1 ms is within {n} % of peak of the 0.1 ms run", 100 * coarse[worst])


def test_the_iterative_scheme_removes_the_coupling_error_of_the_explicit_ones(ssp, reference):
    """At 1 ms, against the converged solution: Jacobi and Gauss-Seidel pass every coupled value
    one step late (an algebraic loop runs through the neck loads and the restraint's force); the
    iteration solves it at every communication point."""
    worst = {}
    for master, derivatives in (("jacobi", False), ("jacobi", True), ("gauss-seidel", True), ("iterative", True)):
        e = errors(run(ssp, master, 1e-3, input_derivatives=derivatives), reference)
        worst[(master, derivatives)] = max(e.values())
    print("1 ms, worst difference / peak from the converged solution: "
          + ", ".join(f"{m}{' + derivatives' if d else ''} {w:.3g}" for (m, d), w in worst.items()))
    explicit = min(w for (m, _), w in worst.items() if m != "iterative")
    assert worst[("iterative", True)] < 0.1 * explicit
    assert worst[("iterative", True)] < 0.01
    check("docs/coupling.md", r"\| Jacobi, inputs held \| {n} \(was 2.27, unstable\) \|\n\| Jacobi, input derivatives \| {n} \|\n"
          r"\| Gauss–Seidel, input derivatives \| {n} \|\n\| iterative, input derivatives \| {n} \|",
          worst[("jacobi", False)], worst[("jacobi", True)], worst[("gauss-seidel", True)], worst[("iterative", True)])


def test_a_head_restraint_20_mm_behind_the_head_gives_a_tenth_of_the_peak_head_rotation(ssp):
    """What docs/coupling.md and the README claim, read back from them: the peaks at 20 mm, 40 mm
    and without a restraint, and 20 mm giving a tenth of the rotation without one."""
    peaks = {}
    for backset in (0.02, 0.04, 10.0):  # 10 m: out of reach, no head restraint
        r = run(ssp, "iterative", 1e-3, {("TorsoSeat", "headRestraint.backset"): backset})
        peaks[backset] = float(np.max(r["HeadNeck.head.angleRelT1"]))
        force = float(np.max(-r["HeadNeck.headRestraint.Fx"]))
        start = float(r["HeadNeck.head.contact.tStart"][-1])
        print(f"backset {backset * 1e3:.0f} mm: peak head extension relative to T1 {np.degrees(peaks[backset]):.1f} deg, "
              f"restraint force peak {force:.0f} N, " + (f"contact from {start * 1e3:.1f} ms" if start >= 0 else "no contact"))
        if backset < 1.0:
            assert start > 0.0 and force > 100.0
        else:
            assert start == -1.0 and force == 0.0
    assert peaks[0.02] < peaks[0.04] < peaks[10.0], "a closer restraint holds the head back more"
    ratio = peaks[0.02] / peaks[10.0]
    print(f"20 mm against none: {ratio:.3f} of the peak")
    assert round(ratio, 1) == 0.1, "a tenth"
    deg = {b: float(np.degrees(p)) for b, p in peaks.items()}
    check("docs/coupling.md", r"peak head extension relative to T1 {n}° with\nthe restraint 20 mm behind the head, {n}° at "
          r"the default 40 mm, {n}° with no restraint", deg[0.02], deg[0.04], deg[10.0])
    check("README.md", r"A restraint 20 mm\nbehind the head: {n}° peak head extension, against {n}° without one", deg[0.02], deg[10.0])


def test_the_neck_loads_fed_back_change_the_answer(ssp):
    """One-way (the torso feels nothing of the neck) against two-way: the difference the
    lowerNeck.* connections make is what docs/coupling.md says, read back from it (T1.ax by 37 %
    of its peak, the peak head rotation by -4.8 %)."""
    with cosim.read_system(ssp) as system:
        two = cosim.simulate(system, "iterative", 1e-3)
        one = cosim.simulate(system.without(cosim.is_neck_load_feedback), "iterative", 1e-3)
    diff = {c: float(np.max(np.abs(two[c] - one[c])) / np.max(np.abs(two[c]))) for c in CHANNELS}
    head = "HeadNeck.head.angleRelT1"
    peak_change = float(np.max(one[head]) / np.max(two[head]) - 1.0)
    print("one-way against two-way, largest difference / peak: " + ", ".join(f"{c.split('.', 1)[1]} {d:.3f}" for c, d in diff.items())
          + f"; peak head rotation {100 * peak_change:+.2f} %")
    check("docs/coupling.md", r"changes T1's\nacceleration by up to {n} % of its peak and the peak head rotation by {n} %",
          100 * diff["TorsoSeat.T1.ax"], 100 * peak_change)


def test_fmpy_s_own_ssp_simulator_gives_the_system_s_answer_from_the_file_and_a_step(ssp, reference):
    """fmpy.ssp.simulation.simulate_ssp called as a user calls it, the file and a step: fmpy applies
    none of the SSP's parameter bindings, so HeadNeck's own pulse would run under the seat's; the
    seat's T1.pulseScale output (0) turns it off through a connection. fmpy runs to its default stop
    time (1 s, past the SSP's 0.3 s); compared over 0-0.3 s (a row has the outputs at its time + h)."""
    from fmpy.ssp.simulation import simulate_ssp

    r = simulate_ssp(str(ssp), step_size=1e-3)
    fmpy_peak = float(np.max(r["HeadNeck.head.angleRelT1"][r["time"] + 1e-3 <= 0.3 + 1e-9]))
    ours = float(np.max(reference["HeadNeck.head.angleRelT1"]))
    print(f"fmpy simulate_ssp(file, step_size=1e-3), to {r['time'][-1] + 1e-3:.3f} s: peak head extension "
          f"{np.degrees(fmpy_peak):.2f} deg; cosim iterative at 0.1 ms: {np.degrees(ours):.2f} deg")
    assert abs(fmpy_peak - ours) < 0.02 * ours  # 0.6 % measured (the doubled pulse gave 114 deg)


def test_libcosim_runs_the_ssp_as_the_project_s_jacobi_master_holding_inputs(ssp):
    """OSP libcosim (libcosimpy 0.0.6) loads the .ssp itself, applies its bindings and connections
    and steps with inputs held: the scheme of the project's Jacobi master without input
    derivatives, so the two agree to roundoff: libcosim's communication times are whole
    nanoseconds, the project's multiples of 1 ms, so step sizes differ in their last bits
    (measured: 8.3e-12 of peak at worst; bound 1e-10)."""
    from headneck_tools import libcosim

    with cosim.read_system(ssp) as system:
        outside = libcosim.simulate(system, step=1e-3)
        ours = cosim.simulate(system, "jacobi", 1e-3, input_derivatives=False)
    assert np.allclose(outside.time, ours.time, rtol=0, atol=1e-12)  # ns counts against multiples of 1 ms
    diff = {c: float(np.max(np.abs(outside[c] - ours[c])) / np.max(np.abs(ours[c]))) for c in CHANNELS}
    print("libcosim against the project's Jacobi master, inputs held, 1 ms: largest difference / peak "
          + ", ".join(f"{c.split('.', 1)[1]} {d:.1e}" for c, d in diff.items()))
    assert max(diff.values()) < 1e-10


def ssd(ssp):
    return ElementTree.fromstring(zipfile.ZipFile(ssp).read("SystemStructure.ssd"))


def test_the_ssd_carries_the_annotation_omsimulator_needs_and_the_step_bound(ssp):
    """OMSimulator (src/OMSimulatorLib/Model.cpp, getSystemType) loads a system as a co-simulation
    only from an ssc:Annotation of type org.openmodelica under the system's ssd:Annotations holding
    oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster with a description naming its
    master (oms-ma); the project's own annotation states the step bound HeadNeck warns past."""
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
          "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"}
    root = ssd(ssp)
    annotations = root.find("ssd:System/ssd:Annotations", ns)
    oms = annotations.find("ssc:Annotation[@type='org.openmodelica']", ns)
    master = oms.find("oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster", ns)
    step = annotations.find("ssc:Annotation[@type='org.headneck.communicationStep']", ns)[0]
    print(f"oms:FixedStepMaster {master.attrib}; {step.tag.split('}')[1]} {dict(step.attrib)}")
    assert master.get("description") == "oms-ma" and float(master.get("stepSize")) > 0
    assert float(step.get("heldInputsMaximum")) == float(master.get("stepSize")) == 1e-4
    assert "heldInputsMaximum" in step.get("description")


def test_headneck_warns_a_master_that_holds_inputs_past_the_bound(ssp):
    """A master stepping past the bound with T1's inputs held gets fmi2Warning (logged once) while
    the head restraint pushes; with input derivatives, or at the bound, none."""
    runs = {}
    for label, step, derivatives in (("held 1 ms", 1e-3, False), ("held 0.1 ms", 1e-4, False),
                                     ("derivatives 1 ms", 1e-3, True)):
        warnings = [line for line in run(ssp, "jacobi", step, input_derivatives=derivatives).log if "held" in line]
        runs[label] = warnings
        print(f"{label}: {warnings}")
    assert len(runs["held 1 ms"]) == 1 and "docs/coupling.md" in runs["held 1 ms"][0]
    assert runs["held 0.1 ms"] == [] and runs["derivatives 1 ms"] == []


def test_cosimulate_script_writes_results_and_reports(tmp_path):
    out = tmp_path / "cosim"
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "cosimulate.py"), "--out", str(out)],
                       capture_output=True, text=True, timeout=600)
    print(p.stdout)
    assert p.returncode == 0, p.stderr
    assert (out / "headneck_seat.png").stat().st_size > 10_000
    two_way, units = results.read_csv(out / "headneck_seat.csv")
    one_way, one_way_units = results.read_csv(out / "headneck_seat_one_way.csv")
    assert list(two_way)[0] == "time" and units == one_way_units and list(two_way) == list(one_way)
    assert units["time"] == "s" and units["HeadNeck.head.angleRelT1"] == "rad" and units["HeadNeck.headRestraint.Fx"] == "N"
    assert units["TorsoSeat.seatback.angle"] == "rad" and units["HeadNeck.ROM.exceeded"] is None
    # The default case stays inside every range of motion; ROM.exceeded is a column of 0/1.
    assert set(two_way["HeadNeck.ROM.exceeded"]) == {0.0}
    assert "ROM.exceeded           false" in p.stdout and "head restraint           contact from" in p.stdout
    # The one-way file is the run without the neck's loads on the torso, not a copy of the two-way one.
    assert np.max(two_way["HeadNeck.head.angleRelT1"]) != np.max(one_way["HeadNeck.head.angleRelT1"])
    lines = {line.split()[0]: line for line in p.stdout.splitlines() if re.match(r"\S", line)}  # not the criteria block
    for name, (positive, negative) in [("head.angleRelT1", ("extension", "flexion")), ("seatback.angle", ("rearward", "forward"))]:
        column = next(c for c in two_way if c.endswith("." + name))
        for side, peak, other in ((positive, np.max, np.max), (negative, np.min, np.min)):
            value, one_way_value = np.degrees(peak(two_way[column])), np.degrees(other(one_way[column]))
            m = re.search(rf"{side} ([+-][0-9.]+) deg \(\S+ rad\) at \d+ ms \(one-way ([+-][0-9.]+) %\)", lines[name])
            assert m, lines[name]
            assert float(m[1]) == pytest.approx(value, rel=5e-3)
            assert float(m[2]) == pytest.approx(100 * (one_way_value - value) / abs(value), abs=0.06)
    assert lines["NIC"].split(None, 1)[1].startswith(f"max +{np.max(two_way['HeadNeck.NIC']):.3g} m²/s²")
    assert lines["NICmax"].endswith("(the maximum of NIC over 0-150 ms, NIC.window)")


def test_a_20_mm_backset_prints_its_extension_headline_beside_the_rebound_s_flexion(tmp_path):
    """The head angle's line of cosimulate.py at a 20 mm backset, as README.md and
    docs/torso-seat.md quote it: the 8.8 deg extension peak is printed, not only the rebound."""
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "cosimulate.py"), "--set",
                        "TorsoSeat.headRestraint.backset=0.02", "--out", str(tmp_path)], capture_output=True, text=True,
                       timeout=600)
    assert p.returncode == 0, p.stderr
    [line] = [l for l in p.stdout.splitlines() if l.startswith("head.angleRelT1 ")]
    printed = line.split(None, 1)[1]
    print(printed)
    assert printed.startswith("extension +8.78 deg") and "; flexion -8.92 deg" in printed
    for doc in ("README.md", "docs/torso-seat.md"):
        assert f"`{printed}`" in (ROOT / doc).read_text(), doc


def test_the_cosimulate_plot_shows_the_seatback_the_gap_and_the_contact_point_relative_to_t1():
    """Panels a seat engineer looks for, the contact point without the sled travel that T1 shares."""
    titles = [title for title, *_ in cosim_report.PANELS]
    print(titles)
    assert "Seatback (and torso) angle" in titles and any("gap" in t for t in titles)
    contact = next(curves for title, _, curves, _ in cosim_report.PANELS if title.startswith("Head contact point"))
    assert [cosim_report.DERIVED[column] for column, _ in contact] == [("HeadNeck.head.contact.x", "HeadNeck.T1.x"),
                                                                      ("HeadNeck.head.contact.z", "HeadNeck.T1.z")]


def test_cosimulate_script_runs_libcosim_with_the_same_outputs(tmp_path):
    out = tmp_path / "libcosim"
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "cosimulate.py"), "--engine", "libcosim", "--step", "1e-4",
                        "--out", str(out)], capture_output=True, text=True, timeout=600)
    print(p.stdout)
    assert p.returncode == 0, p.stderr
    assert "OSP libcosim, 0.1 ms communication step, inputs held" in p.stdout
    assert (out / "headneck_seat.png").stat().st_size > 10_000
    columns, units = results.read_csv(out / "headneck_seat.csv")
    assert units["HeadNeck.headRestraint.Fx"] == "N" and units["TorsoSeat.T1.ax"] == "m/s2"
    assert (out / "headneck_seat_one_way.csv").is_file()
    assert set(columns["HeadNeck.ROM.exceeded"]) == {0.0} and "ROM.exceeded           false" in p.stdout
    assert "head restraint           contact from" in p.stdout and "one-way" in p.stdout


def test_libcosim_records_rom_exceeded_as_the_project_s_master_does(ssp):
    """Out of the restraint's reach the neck passes its range (C7-T1 at 78 ms, docs/torso-seat.md):
    libcosim's ROM.exceeded, read after every step, latches at the same step as the project's."""
    from headneck_tools import libcosim

    with cosim.read_system(ssp) as system:
        cosim.apply_settings(system, [("TorsoSeat", "headRestraint.backset", 10.0)])
        outside = libcosim.simulate(system, step=1e-3)
        ours = cosim.simulate(system, "jacobi", 1e-3, input_derivatives=False)
    times = [results.rom_exceeded_time(r, "HeadNeck.ROM.exceeded") for r in (outside, ours)]
    print(f"ROM.exceeded from {times} s (libcosim, Jacobi)")
    assert times[0] == times[1] and 0.07 < times[0] < 0.09
    assert np.array_equal(outside["HeadNeck.ROM.exceeded"], ours["HeadNeck.ROM.exceeded"])


@pytest.mark.parametrize("arguments, message", [
    (["--master", "newton"], "invalid choice"),
    (["--set", "Seat.backset=0.02"], "no component Seat"),
    (["--set", "TorsoSeat.headRestraint.backset"], "COMPONENT.PARAMETER=VALUE"),
    (["--set", "TorsoSeat.noSuchParameter=1"], "is not a parameter of the FMU"),
    (["--step", "0.0007"], "does not divide"),
    (["--engine", "libcosim", "--master", "jacobi"], "no --master"),
    (["--engine", "libcosim", "--step", "0.0007"], "does not divide"),
    (["--ssp", "/nonexistent.ssp"], "no such file"),
])
def test_cosimulate_script_refuses_bad_arguments(arguments, message, tmp_path):
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "cosimulate.py"), "--out", str(tmp_path), *arguments],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode != 0
    assert message in p.stderr, p.stderr


BACKSET_ROWS = {10.0: "out of reach (10 m)", 0.02: "20 mm", 0.03: "30 mm", 0.04: "40 mm (default)", 0.05: "50 mm",
                0.06: "60 mm", 0.07: "70 mm"}


def test_the_backset_table_of_torso_seat_md_is_what_the_coupled_runs_give(ssp):
    """docs/torso-seat.md's table against the backset, each row written again from a run with
    cosimulate.py's defaults (iterative master, 1 ms, input derivatives): contact interval, the
    restraint force's peak magnitude and its time, the peak head rotation relative to T1 and when
    ROM.exceeded turns true (from the FMU's warning). A stale figure fails the row."""
    doc = (ROOT / "docs" / "torso-seat.md").read_text()
    missing = []
    for backset, label in BACKSET_ROWS.items():
        r = run(ssp, "iterative", 1e-3, {("TorsoSeat", "headRestraint.backset"): backset})
        t = r["time"]
        interval = cosim_report.contact_interval(r)
        force = np.hypot(r["HeadNeck.headRestraint.Fx"], r["HeadNeck.headRestraint.Fz"])
        k = int(np.argmax(force))
        head = np.degrees(r["HeadNeck.head.angleRelT1"])
        i = int(np.argmax(head))
        # ROM.exceeded is a Boolean (the master records Reals): its time is the FMU's own Warning's.
        found = [float(m[1]) for m in (re.search(r"ROM\.exceeded: at t = ([0-9.e+-]+) s", line) for line in r.log) if m]
        rom = f" (`ROM.exceeded` at {1e3 * found[0]:.0f} ms)" if found else ""
        contact = "–" if interval is None else f"{1e3 * interval[0]:.1f}–{1e3 * interval[1]:.1f} ms"
        peak_force = "0" if interval is None else f"{force[k]:.0f} N at {1e3 * t[k]:.0f} ms"
        row = f"| {label} | {contact} | {peak_force} | {head[i]:.1f}° at {1e3 * t[i]:.0f} ms{rom} |"
        print(row)
        if row not in doc:
            missing.append(row)
    assert not missing, "docs/torso-seat.md does not have the measured rows\n" + "\n".join(missing)
