"""The packaged FMU driven by fmpy as a user drives it."""

import numpy as np
import pytest
from fmpy import read_model_description

from headneck_tools import fmu as tools
from headneck_tools import volunteer

OUTPUTS_CHECKED = ["head.angleRelT1", "OC.xRelT1", "head.ax", "upperNeck.Fx", "upperNeck.My", "lowerNeck.Fx", "NIC"]
# Channels that depend on the states only, not directly on the input value now.
STATE_CHANNELS = ["head.angleRelT1", "OC.xRelT1", "joint[6].angle", "upperNeck.My", "lowerNeck.My"]


def relative_difference(a, b, names):
    """Worst |a − b| over time, relative to the channel's peak in a."""
    return {n: float(np.max(np.abs(a[n] - b[n])) / np.max(np.abs(a[n]))) for n in names}


@pytest.fixture(scope="module")
def default_run(fmu_path):
    return tools.simulate(fmu_path)


def test_default_experiment_is_a_real_rear_impact(default_run):
    r = default_run
    assert r["time"][0] == 0.0 and abs(r["time"][-1] - 0.3) < 1e-12
    for name in r.dtype.names:
        assert np.all(np.isfinite(r[name])), name
    # The T1 pulse integrates to the table's 2.385 m/s; T1 moves forward.
    assert r["T1.x"][-1] > 0.3
    # Rear impact: the head lags, the neck extends (extension +) and the OC retracts (x < 0).
    assert np.max(r["head.angleRelT1"]) > np.radians(10)
    assert np.min(r["OC.xRelT1"]) < -0.005
    assert r["NICmax"][-1] > 0 and r["Nkm.NEA"][-1] > 0
    # joint[1].torque is the upper-neck moment and joint[8].torque the lower-neck moment.
    assert np.array_equal(r["joint[1].torque"], r["upperNeck.My"])
    assert np.array_equal(r["joint[8].torque"], r["lowerNeck.My"])


def stemper_input(fmu_path):
    """The built-in 2.58 m/s pulse as an fmpy input table."""
    return tools.pulse_input(tools.ROOT / "data" / "stemper2004" / "T1_x_accel_2p58ms.csv", 0.3)


def test_fmpy_input_run_equals_built_in_pulse(fmu_path, default_run):
    """simulate_fmu(input=...) holds each input over a communication step (sample and hold), so
    the response lags by about half a step: a difference of at most ½·h·max|df/dt| per channel.
    Channels that contain the input acceleration itself (NIC, accelerations, forces) show the held
    value at each point instead, an error of slope × step, and are checked with derivatives below."""
    h = 1e-4
    signal = stemper_input(fmu_path)
    driven = tools.simulate(fmu_path, start_values={"pulse": 0}, input=signal, output_interval=h)
    diff = relative_difference(default_run, driven[::int(round(1e-3 / h))], STATE_CHANNELS)
    t = default_run["time"]
    for name in STATE_CHANNELS:
        f = default_run[name]
        lag_bound = 0.5 * h * np.max(np.abs(np.diff(f) / np.diff(t))) / np.max(np.abs(f))
        print(f"fmpy input= at 0.1 ms vs built-in pulse, {name}: difference {diff[name]:.2e} of peak, half-step lag bound {lag_bound:.2e}")
        assert diff[name] < 1.5 * lag_bound
        assert diff[name] < 0.01


def test_input_derivatives_reproduce_the_built_in_pulse(fmu_path, default_run):
    """With first-order input derivatives the FMU sees the table's linear segments exactly."""
    signal = stemper_input(fmu_path)
    sloped = tools.simulate_driven(signal, fmu=fmu_path, step=1e-3, start_values={"pulse": 0})
    held = tools.simulate_driven(signal, fmu=fmu_path, step=1e-3, start_values={"pulse": 0}, input_derivatives=False)
    e_sloped = relative_difference(default_run, sloped, OUTPUTS_CHECKED)
    e_held = max(relative_difference(default_run, held, OUTPUTS_CHECKED).values())
    print(f"1 ms steps vs built-in pulse: piecewise-constant inputs {e_held:.2e}, with input derivatives {max(e_sloped.values()):.2e}")
    assert max(e_sloped.values()) < 1e-4
    assert max(e_sloped.values()) < e_held / 10


def test_start_values_change_the_result(fmu_path, default_run):
    cadaver = tools.simulate(fmu_path, start_values={"muscleActivity": False})
    stiff = tools.simulate(fmu_path, start_values={"stiffness.scale": 1.5})
    damped = tools.simulate(fmu_path, start_values={"damping.peak": 1.5 * volunteer.start_value(fmu_path, "damping.peak")})
    mild = tools.simulate(fmu_path, start_values={"pulse": 1})
    peak = lambda r: np.max(r["head.angleRelT1"])
    print("peak head angle rel T1 (deg): default %.2f, no muscle %.2f, scale 1.5 %.2f, damping peak x1.5 %.2f, "
          "1.83 m/s pulse %.2f" % tuple(np.degrees(peak(r)) for r in (default_run, cadaver, stiff, damped, mild)))
    # With the volunteers' reflex damping the default pulse's peak is set by the damping and C7-T1's
    # end-range zone: the stiffness scale moves it by tenths of a degree, either way.
    assert not np.allclose(stiff["head.angleRelT1"], default_run["head.angleRelT1"])
    assert peak(damped) < peak(default_run)
    assert peak(mild) < peak(default_run)
    assert not np.allclose(cadaver["head.angleRelT1"], default_run["head.angleRelT1"])
    assert np.all(cadaver["damping.coefficient"] == cadaver["damping.coefficient"][0])


def test_start_values_read_back_in_initialization_mode(fmu_path):
    """Every start value in the XML is what the binary reports in Initialization Mode."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave
    md = read_model_description(str(fmu_path))
    unzipped = extract(str(fmu_path))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="HeadNeck", instanceName="a")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    try:
        for v in md.modelVariables:
            if v.start is None:
                continue
            getter = {"Real": slave.getReal, "Integer": slave.getInteger, "Boolean": slave.getBoolean}[v.type]
            got = getter([v.valueReference])[0]
            want = {"Real": float, "Integer": int, "Boolean": lambda s: s in (True, "true", "1")}[v.type](v.start)
            assert got == want, (v.name, got, want)
    finally:
        slave.exitInitializationMode()
        slave.terminate()
        slave.freeInstance()


def test_serialized_state_continues_a_run_through_simulate_fmu(fmu_path, default_run):
    """Run to 0.1 s, serialize the state, and let simulate_fmu(fmu_state=bytes) continue in a new
    instance: the continuation equals the uninterrupted default run."""
    from fmpy import extract, instantiate_fmu, simulate_fmu
    md = read_model_description(str(fmu_path))
    unzipped = extract(str(fmu_path))
    first = instantiate_fmu(unzipped, md, fmi_type="CoSimulation")
    simulate_fmu(unzipped, stop_time=0.1, output_interval=1e-3, fmu_instance=first, terminate=False,
                 set_stop_time=False)  # the saved state keeps stopTime: leave it open
    state = first.serializeFMUState(first.getFMUState())
    first.freeInstance()
    rest = simulate_fmu(unzipped, start_time=0.1, stop_time=0.3, output_interval=1e-3, fmu_state=state,
                        output=tools.output_names(fmu_path))
    for name in OUTPUTS_CHECKED:
        want = np.interp(rest["time"], default_run["time"], default_run[name])
        err = np.max(np.abs(rest[name] - want)) / np.max(np.abs(default_run[name]))
        print(f"{name}: continued run vs uninterrupted, max difference {err:.1e} of peak")
        # fmpy's time points 0.1 + k·1e-3 and k·1e-3 differ in the last bits, so the integrator's
        # steps end at slightly different times: agreement to within the tolerance (1e-6), not
        # bitwise (bitwise restore with identical steps: test_abi.py).
        assert err < 1e-6, name


def test_reference_results_are_reproduced(fmu_path):
    """reference/ holds the default experiment in FMI cross-check format; fmpy's band check."""
    from fmpy.util import read_csv, read_ref_opt_file, validate_result
    ref_dir = tools.ROOT / "reference"
    opt = read_ref_opt_file(str(ref_dir / "HeadNeck_ref.opt"))
    reference = read_csv(str(ref_dir / "HeadNeck_ref.csv"))
    inputs = read_csv(str(ref_dir / "HeadNeck_in.csv"))
    result = tools.simulate(fmu_path, input=inputs, stop_time=opt["StopTime"], output_interval=opt["StepSize"],
                            relative_tolerance=opt["RelTol"])
    outliers = validate_result(result, reference, stop_time=opt["StopTime"])
    print("fmpy validate_result: largest fraction of outliers", outliers)
    assert outliers == 0
