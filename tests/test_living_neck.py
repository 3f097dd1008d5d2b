"""The living neck through the FMU as importers see it: ROM.exceeded latches with one warning,
paperModel restores the paper's law, the volunteer default stays inside the ranges of motion and
rebounds (docs/model.md, "A living neck")."""

import ctypes as C

import numpy as np
import pytest
from fmpy import simulate_fmu

from doc_figures import check
from fmi2_abi import OK, WARNING, Slave, vrs

RANGES = [f"joint[{n}].rom.{d}" for n in range(1, 9) for d in ("extension", "flexion")]


def rom_exceeded(s):
    value = (C.c_int * 1)()
    assert s.lib.fmi2GetBoolean(s.c, vrs(s.vr["ROM.exceeded"]), 1, value) == OK
    return bool(value[0])


def test_rom_exceeded_latches_with_one_warning(unpacked):
    lib, md, resources = unpacked
    s = Slave(lib, md, resources)
    try:
        # 10 g forward on T1 for 100 ms (a rear impact's direction, held; no head restraint): the head
        # extends far past the extension ranges. (Held backwards, the same 10 g flexes the head to
        # 88 degrees relative to T1 with every joint inside its range.)
        s.start({"pulse": 0})
        assert s.set("T1.ax", 98.1) == OK
        statuses, first_true = [], None
        for i in range(400):
            if i == 100:
                assert s.set("T1.ax", 0.0) == OK
            statuses.append(s.step(i * 1e-3, 1e-3))
            if first_true is None and rom_exceeded(s):
                first_true = i
        warnings = [m for m in s.messages if m[0] == WARNING]
        print(f"ROM.exceeded from step {first_true} ({(first_true + 1)} ms); DoStep statuses {sorted(set(statuses))}; "
              f"warning: {warnings[0][3] if warnings else None}")
        assert first_true is not None
        assert statuses.count(WARNING) == 1 and statuses[first_true] == WARNING
        assert set(statuses) == {OK, WARNING}
        assert rom_exceeded(s)  # still latched after the motion
        assert len(warnings) == 1 and "ROM.exceeded" in warnings[0][3] and warnings[0][1] == "logStatusWarning"
        assert "joint[" in warnings[0][3]
        # Reset clears the latch.
        assert s.lib.fmi2Reset(s.c) == OK
        s.start({"pulse": 0})
        assert not rom_exceeded(s)
    finally:
        s.free()


def test_rom_exceeded_survives_a_saved_state(unpacked):
    lib, md, resources = unpacked
    s = Slave(lib, md, resources)
    try:
        s.start({"pulse": 0})
        s.set("T1.ax", 98.1)
        for i in range(100):
            s.step(i * 1e-3, 1e-3)
        assert rom_exceeded(s)
        state = C.c_void_p()
        assert lib.fmi2GetFMUstate(s.c, C.byref(state)) == OK
        assert lib.fmi2Reset(s.c) == OK
        s.start({"pulse": 0})
        assert not rom_exceeded(s)
        assert lib.fmi2SetFMUstate(s.c, state) == OK
        assert rom_exceeded(s)
        lib.fmi2FreeFMUstate(s.c, C.byref(state))
    finally:
        s.free()


def degrees_of(result, name):
    return np.degrees(result[name])


def test_the_volunteer_default_peaks_inside_the_ranges_and_rebounds(fmu_path):
    outputs = ["head.angleRelT1", "ROM.exceeded"] + [f"joint[{n}].angle" for n in range(1, 9)]
    r = simulate_fmu(str(fmu_path), output=outputs)
    head = degrees_of(r, "head.angleRelT1")
    i = int(np.argmax(head))
    from fmpy import read_model_description
    md = read_model_description(str(fmu_path))
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in RANGES}
    def share_of_range(n):
        angle = degrees_of(r, f"joint[{n}].angle")
        return max(angle.max() / np.degrees(start[f"joint[{n}].rom.extension"]),
                   -angle.min() / np.degrees(start[f"joint[{n}].rom.flexion"]))
    worst = max((share_of_range(n), n) for n in range(1, 9))
    print(f"volunteer default: head rotation relative to T1 peaks at {head[i]:.1f} deg at {1e3 * r['time'][i]:.0f} ms, "
          f"ends at {head[-1]:.1f} deg at {1e3 * r['time'][-1]:.0f} ms; closest joint to its range: joint[{worst[1]}] "
          f"at {100 * worst[0]:.0f} % ; ROM.exceeded {bool(r['ROM.exceeded'][-1])}")
    assert not r["ROM.exceeded"].any()
    assert r["time"][i] < r["time"][-1] - 0.05, "the peak must come well before the end of the experiment"
    assert head[-1] < 0.5 * head[i], "the head must rebound: less than half the peak at the end"


def steepest_2ms_change_of_axial_loads(fmu_path, start_values, stop_time):
    """N: the largest change of upper- or lower-neck Fz over 2 ms, sampled at 0.1 ms."""
    r = simulate_fmu(str(fmu_path), start_values=start_values, stop_time=stop_time, output_interval=1e-4,
                     output=["upperNeck.Fz", "lowerNeck.Fz"])
    return max(float(np.max(np.abs(r[name][20:] - r[name][:-20]))) for name in ["upperNeck.Fz", "lowerNeck.Fz"])


@pytest.mark.xfail(strict=True, reason="issue 15, open: the shipped end-range stiffening (from 89.9 % of the range, "
                   "k = 1.04e5 N·m/rad²) is nearly a stop; a smoother zone costs the Stemper retraction ratings unless "
                   "the joint law is recalibrated with it (docs/model.md, 'The trade-off')")
@pytest.mark.parametrize("configuration", ["volunteer default, up to the muscles' onset", "cadaver, 2.6 m/s"])
def test_the_end_range_law_puts_no_step_into_the_neck_loads(fmu_path, configuration):
    """A joint entering its end-range zone stiffens smoothly (issue 15): the neck's axial forces
    change at most twice as fast as with the end-range torque off. The law of 2026-12 made the
    upper-neck Fz jump from 7 to 46 N in 2 ms as C7-T1 entered its zone, eleven times faster."""
    from headneck_tools import validation
    if configuration.startswith("volunteer"):
        start, stop = {}, 0.075  # damping.tOn: the muscles' damping ramp has steps of its own
    else:
        start, stop = dict(validation.cadaver_start_values(), pulse=2), 0.15
    with_law = steepest_2ms_change_of_axial_loads(fmu_path, start, stop)
    without = steepest_2ms_change_of_axial_loads(fmu_path, dict(start, **{"rom.endStiffness": 0.0}), stop)
    print(f"{configuration}: steepest 2 ms change of the neck's axial forces {with_law:.1f} N with the end-range law, "
          f"{without:.1f} N without it (ratio {with_law / without:.2f})")
    assert with_law <= 2.0 * without


def test_paper_model_reproduces_the_falling_head(fmu_path):
    """The paper's law alone cannot hold the head up (the instability the living neck removes)."""
    t = np.array([0.0, 0.01, 0.01 + 1e-9, 2.0])
    signal = np.array(list(zip(t, [0.5, 0.5, 0.0, 0.0], [0.0] * 4, [0.0] * 4)),
                      dtype=[("time", float), ("T1.ax", float), ("T1.az", float), ("T1.alpha", float)])
    ends = {}
    for paper in (False, True):
        r = simulate_fmu(str(fmu_path), start_values={"pulse": 0, "paperModel": paper}, input=signal,
                         stop_time=2.0, output=["head.angleRelT1"])
        ends[paper] = np.degrees(np.abs(r["head.angleRelT1"]).max())
    print(f"0.5 m/s2 nudge for 10 ms: largest head rotation over 2 s {ends[False]:.3f} deg (living neck), "
          f"{ends[True]:.1f} deg (paperModel)")
    assert ends[False] < 1.0 and ends[True] > 45.0
    check("docs/model.md", r"head fall backwards by {n}° within 2 s", ends[True])
    check("docs/model.md", r"\| the same nudge, `paperModel = true` \| the head falls backwards, {n}° \|", ends[True])
