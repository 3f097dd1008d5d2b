"""Running the packaged HeadNeck FMU with fmpy."""

from pathlib import Path

import numpy as np
from fmpy import read_model_description, simulate_fmu

ROOT = Path(__file__).resolve().parents[2]
FMU_PATH = ROOT / "fmu" / "HeadNeck.fmu"


def output_names(fmu=FMU_PATH):
    """Names of all causality="output" variables, in modelDescription order."""
    md = read_model_description(str(fmu))
    return [v.name for v in md.modelVariables if v.causality == "output"]


def simulate(fmu=FMU_PATH, start_values=None, input=None, stop_time=None, output_interval=None, **kwargs):
    """fmpy.simulate_fmu recording every output; returns the structured result array."""
    return simulate_fmu(
        str(fmu),
        start_values=start_values or {},
        input=input,
        stop_time=stop_time,
        output_interval=output_interval,
        output=output_names(fmu),
        **kwargs,
    )


def input_signal(time, ax=None, az=None, alpha=None):
    """A structured array for simulate_fmu(input=...) with columns time, T1.ax, T1.az, T1.alpha."""
    time = np.asarray(time, dtype=float)
    zeros = np.zeros_like(time)
    columns = [("time", time), ("T1.ax", zeros if ax is None else ax),
               ("T1.az", zeros if az is None else az), ("T1.alpha", zeros if alpha is None else alpha)]
    signal = np.zeros(len(time), dtype=[(name, float) for name, _ in columns])
    for name, values in columns:
        signal[name] = values
    return signal


def read_pulse(path):
    """A pulse table of data/stemper2004 (time ms, acceleration m/s^2) as (time s, accel m/s^2)."""
    lines = [l for l in Path(path).read_text().splitlines() if l.strip() and not l.lstrip().startswith("#")]
    rows = np.array([[float(x) for x in l.split(",")[:2]] for l in lines[1:]])
    return rows[:, 0] * 1e-3, rows[:, 1]


def pulse_input(path, stop_time):
    """A T1 x-acceleration table as an input signal that reproduces the built-in pulse: linear
    between samples, dropping to zero after the last one (a repeated time is a jump)."""
    t, a = read_pulse(path)
    t = np.concatenate([t, [t[-1], max(stop_time, t[-1])]])
    a = np.concatenate([a, [0.0, 0.0]])
    return input_signal(t, ax=a)


def simulate_driven(signal, fmu=FMU_PATH, step=1e-3, stop_time=0.3, start_values=None, input_derivatives=True):
    """A minimal co-simulation master: at every communication point it sets T1.ax/az/alpha from
    `signal` (linear interpolation) and, with `input_derivatives`, their slopes over the coming
    step through fmi2SetRealInputDerivatives (fmpy 0.3.32's own set_input_derivatives only works
    for FMUs with exactly nine inputs). Returns {name: array} of every output, with "time"."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu))
    vr = {v.name: v for v in md.modelVariables}
    names = output_names(fmu)
    inputs = ["T1.ax", "T1.az", "T1.alpha"]
    in_vrs = [vr[n].valueReference for n in inputs]
    out_vrs = [vr[n].valueReference for n in names]
    unzipped = extract(str(fmu))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="driven")
    n = int(round(stop_time / step))
    times = np.arange(n + 1) * step
    t_sig = signal["time"]
    rows = []
    try:
        slave.instantiate()
        slave.setupExperiment(startTime=0.0, stopTime=stop_time)
        for name, value in (start_values or {}).items():
            v = vr[name]
            setter = {"Real": slave.setReal, "Integer": slave.setInteger, "Boolean": slave.setBoolean}[v.type]
            setter([v.valueReference], [value])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        rows.append(slave.getReal(out_vrs))
        for i in range(n):
            t0, t1 = times[i], times[i + 1]
            # Value just after t0 and just before t1: a repeated time in the table is a jump.
            start = [_one_sided(t_sig, signal[c], t0, after=True) for c in inputs]
            end = [_one_sided(t_sig, signal[c], t1, after=False) for c in inputs]
            slave.setReal(in_vrs, start)
            if input_derivatives:
                slave.setRealInputDerivatives(in_vrs, [1] * 3, [(e - s) / (t1 - t0) for s, e in zip(start, end)])
            slave.doStep(currentCommunicationPoint=t0, communicationStepSize=t1 - t0)
            rows.append(slave.getReal(out_vrs))
        slave.terminate()
    finally:
        slave.freeInstance()
    data = np.array(rows)
    result = {"time": times}
    result.update({name: data[:, j] for j, name in enumerate(names)})
    return result


def _one_sided(t, values, time, after):
    """Linear interpolation of a table whose repeated times are jumps, from the right or left."""
    if after:
        i = int(np.searchsorted(t, time, side="right"))
        return float(np.interp(time, t[max(i - 1, 0):], values[max(i - 1, 0):]))
    i = int(np.searchsorted(t, time, side="left"))
    return float(np.interp(time, t[: i + 1], values[: i + 1]))


def peak_head_angle(start_values, fmu=FMU_PATH):
    """Largest head rotation relative to T1 (rad) of the default experiment with `start_values`:
    the unit of work of parameter sweeps."""
    result = simulate_fmu(str(fmu), start_values=dict(start_values), output=["head.angleRelT1"])
    return float(np.max(result["head.angleRelT1"]))
