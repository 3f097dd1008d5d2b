"""Running and rating a subjects case (headneck_tools.cases): each subject's own measured T1 drives
the FMU; the model's response is rated against that subject's own, and, driven by the ARCGen
characteristic average of the T1 channels, against the characteristic average of each response.

Input processing, per input of the case: the subject's column, filtered by its channel frequency
class (pyisomme, SAE J211-1 / ISO 6487), negated if `sign = -1`, differentiated `derivative` times
(numpy.gradient, second order inside), then converted to SI."""

import numpy as np

from . import nbdl
from .cases import UNITS, read_subject
from .fmu import FMU_PATH, input_signal, simulate_driven
from .validation import ISO_DT, iso18571, peak

INPUT_STEP = ISO_DT  # the FMU's communication step: the rating library's 10 kHz


def process_input(inp, time, values):
    """One input's signal in SI from raw `values` (in inp.unit) sampled at `time` (s)."""
    v = nbdl.cfc(time, values, inp.cfc) if inp.cfc else np.asarray(values, float)
    v = inp.sign * v / UNITS[inp.unit][1]  # to SI (rad, m, m/s2 ...)
    for _ in range(inp.derivative):
        v = np.gradient(v, time)
    return v


def input_signals(case, table):
    """{input: SI signal} of one subject, and the input signal for simulate_driven."""
    signals = {name: process_input(inp, table.time, table[inp.column]) for name, inp in case.inputs.items()}
    return signals, input_signal(table.time, ax=signals.get("T1.ax"), az=signals.get("T1.az"), alpha=signals.get("T1.alpha"))


def measured(case, table):
    """{channel: the subject's response in the channel's unit}, with "time"."""
    return {"time": table.time, **{name: c.measured(lambda col: table[col]) for name, c in case.channels.items()}}


_SUBJECT_DATA = {}


def subject_data(case, path):
    """(subject name, the input signal, the measured response) of one subject, read and processed
    once per process: a calibration scores the same subjects for every candidate, and reading and
    filtering them costs as much as the run."""
    key = (str(path), repr(case.inputs), repr(case.channels), case.time_column, case.subject_format)
    if key not in _SUBJECT_DATA:
        table = read_subject(case, path)
        _SUBJECT_DATA[key] = (table.name, input_signals(case, table)[1], measured(case, table))
    return _SUBJECT_DATA[key]


def run(case, signal, fmu=FMU_PATH):
    """The FMU driven by `signal` with the case's start values; {"time", channel: values, "ROM.exceeded"}."""
    r = simulate_driven(signal, fmu=fmu, step=INPUT_STEP, stop_time=case.stop_time, start_values=dict(case.start_values))
    return {"time": r["time"], "ROM.exceeded": r["ROM.exceeded"], **{n: c.from_model(r) for n, c in case.channels.items()}}


def rate(case, reference, model, iso=True):
    """{channel: {"iso18571": sub-scores, "peak": model and reference peaks}} over the case window;
    reference: {"time", channel: values}. iso=False: the peaks only (ISO/TS 18571 costs about 1 s
    per channel and subject, the run itself 0.4 s)."""
    out = {}
    w = case.window
    for name in case.channels:
        t_ref, ref = reference[name] if isinstance(reference[name], tuple) else (reference["time"], reference[name])
        inside_ref = (t_ref >= w[0]) & (t_ref <= w[1] + 1e-9)
        inside = (model["time"] >= w[0]) & (model["time"] <= w[1] + 1e-9)
        ref_peak, ref_time = peak(t_ref[inside_ref], ref[inside_ref])
        model_peak, model_time = peak(model["time"][inside], model[name][inside])
        out[name] = {"peak": {"model": model_peak, "model_time_ms": 1e3 * model_time, "reference": ref_peak,
                              "reference_time_ms": 1e3 * ref_time, "error": model_peak - ref_peak},
                     "window_end": {"model": float(model[name][inside][-1]), "reference": float(ref[inside_ref][-1])}}
        if iso:
            out[name]["iso18571"] = iso18571(t_ref, ref, model["time"], model[name], w)
    return out


def average_signal(case, corridors):
    """The input signal from the ARCGen characteristic averages of the input columns (corridor
    channels named "input:COLUMN"), resampled at 0.5 ms over the case's window and stop time (held at
    its ends beyond the average's span) before the input processing."""
    signals = {}
    t = np.arange(case.window[0], case.stop_time + 1e-12, 5e-4)
    for name, inp in case.inputs.items():
        avg = corridors[f"input:{inp.column}"]["average"]
        if np.any(np.diff(avg[:, 0]) <= 0):
            raise ValueError(f"the characteristic average of {inp.column} does not advance in time: it cannot drive the FMU")
        signals[name] = process_input(inp, t, np.interp(t, avg[:, 0], avg[:, 1]))
    return input_signal(t, ax=signals.get("T1.ax"), az=signals.get("T1.az"), alpha=signals.get("T1.alpha"))


def score(case, fmu=FMU_PATH, corridors=None, iso=True):
    """Every subject driven by its own T1 against its own response, and (with `corridors`, the
    case's ARCGen file read) the average-driven model against the characteristic averages.
    Returns (scores, runs): scores {"subjects": {name: {channel: rating}}, "rom_exceeded": {name:
    bool}, "mean": {channel: ISO}, "worst": {channel: (ISO, subject)}, "average": {channel: rating}};
    runs {"subjects": {name: (measured, model)}, "average": model}. iso=False: peaks and
    ROM.exceeded only, no "mean" or "worst"."""
    subject_scores, runs, rom = {}, {}, {}
    for path in case.subjects:
        name, signal, data = subject_data(case, path)
        model = run(case, signal, fmu)
        subject_scores[name] = rate(case, data, model, iso)
        rom[name] = bool(np.any(model["ROM.exceeded"]))
        runs[name] = (data, model)
    scores = {"subjects": subject_scores, "rom_exceeded": rom}
    if iso:
        scores["mean"] = {c: float(np.mean([s[c]["iso18571"]["overall"] for s in subject_scores.values()])) for c in case.channels}
        scores["worst"] = {c: min((s[c]["iso18571"]["overall"], n) for n, s in subject_scores.items()) for c in case.channels}
    out_runs = {"subjects": runs}
    if corridors is not None:
        model = run(case, average_signal(case, corridors), fmu)
        scores["average"] = rate(case, {c: (corridors[c]["average"][:, 0], corridors[c]["average"][:, 1]) for c in case.channels}, model)
        out_runs["average"] = model
    return scores, out_runs


def peak_figures(case, scores):
    """The peak aims' figures over subjects of the case's [aims] peak_channel: mean bias, mean
    absolute error, each subject's (model, own) peak and its time, the mean peak time difference,
    and the (model, subjects) means at the window's end."""
    c = case.aims["peak_channel"]
    pairs = {n: (s[c]["peak"]["model"], s[c]["peak"]["reference"]) for n, s in scores["subjects"].items()}
    times = {n: (s[c]["peak"]["model_time_ms"], s[c]["peak"]["reference_time_ms"]) for n, s in scores["subjects"].items()}
    ends = np.array([(s[c]["window_end"]["model"], s[c]["window_end"]["reference"]) for s in scores["subjects"].values()])
    errors = np.array([m - r for m, r in pairs.values()])
    return {"channel": c, "bias": float(errors.mean()), "mean_abs_error": float(np.abs(errors).mean()), "peaks": pairs,
            "peak_times_ms": times, "time_bias_ms": float(np.mean([m - r for m, r in times.values()])),
            "window_end_means": tuple(map(float, ends.mean(axis=0)))}


def peak_shortfalls(case, scores):
    """How far the subjects' runs miss the case's [aims] on peaks and ranges of motion, each as a
    share: the peak bias and mean absolute error over their aims relative to the subjects' mean
    peak, the runs with ROM.exceeded beyond `rom_exceeded_at_most` relative to the subjects.
    {} for a case without those aims."""
    aims, out = case.aims, {}
    if "peak_channel" in aims:
        figures = peak_figures(case, scores)
        scale = float(np.mean([abs(r) for _, r in figures["peaks"].values()]))
        if "peak_bias" in aims:
            out["peak_bias"] = max(0.0, abs(figures["bias"]) - aims["peak_bias"]) / scale
        if "peak_mean_abs_error" in aims:
            out["peak_mean_abs_error"] = max(0.0, figures["mean_abs_error"] - aims["peak_mean_abs_error"]) / scale
    if "rom_exceeded_at_most" in aims:
        exceeded = sum(scores["rom_exceeded"].values())
        out["rom_exceeded"] = max(0, exceeded - aims["rom_exceeded_at_most"]) / len(scores["rom_exceeded"])
    return out
