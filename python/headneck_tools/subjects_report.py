"""The report of a subjects case (headneck_tools.subjects): one figure per channel (the subjects in
grey, the ARCGen corridor and characteristic average, the model driven by each subject's T1 and by
the average T1) and the markdown tables, for scripts/validate.py."""

import re

import numpy as np


def slug(text):
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


def figure(case, channel, runs, corridors, path, before_runs=None):
    """The channel's figure; `before_runs`, the runs of the case's [before] configuration, dashed."""
    import matplotlib.pyplot as plt
    c = case.channels[channel]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for i, (name, (data, model)) in enumerate(runs["subjects"].items()):
        ax.plot(1e3 * data["time"], data[channel], color="0.6", lw=1, label="subjects (measured)" if i == 0 else None)
        ax.plot(1e3 * model["time"], model[channel], color="C0", lw=0.8, alpha=0.5,
                label="model, each driven by its subject's T1" if i == 0 else None)
    for i, (_, model) in enumerate((before_runs or {}).get("subjects", {}).values()):
        ax.plot(1e3 * model["time"], model[channel], color="C1", lw=0.8, ls="--", alpha=0.6,
                label="model before, each driven by its subject's T1" if i == 0 else None)
    if corridors is not None and channel in corridors:
        k = corridors[channel]
        ax.plot(1e3 * k["average"][:, 0], k["average"][:, 1], "k-", lw=1.8, label="ARCGen characteristic average")
        for j, curve in enumerate(("inner", "outer")):
            ax.plot(1e3 * k[curve][:, 0], k[curve][:, 1], "k--", lw=1, label="ARCGen corridor" if j == 0 else None)
    if "average" in runs:
        m = runs["average"]
        ax.plot(1e3 * m["time"], m[channel], "C3", lw=2, label="model driven by the average T1")
    ax.set_xlim(1e3 * case.window[0], 1e3 * case.window[1])
    ax.set_xlabel("time (ms)")
    ax.set_ylabel(c.label)
    ax.set_title(f"{case.name}: {c.label}", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def _yes(met):
    return "yes" if met else "**no**"


def section(case, scores, figure_names, configuration, before_scores=None):
    """Markdown lines of the scores of `case`; with `before_scores` (its [before] configuration's)
    each table gets their figures beside the case's."""
    f3 = lambda x: f"{x:.3f}"  # noqa: E731
    before = before_scores is not None
    lines = [f"## {case.title}", "", f"Case file `{case.path.name}` ({configuration}); window "
             f"{1e3 * case.window[0]:.0f}–{1e3 * case.window[1]:.0f} ms; ISO/TS 18571 overall rating (10 kHz). "
             "Per subject: the model driven by that subject's own T1 against that subject's own response; "
             "mean and worst over the subjects. Average: the model driven by the ARCGen characteristic average "
             "of the T1 channels against the characteristic average of the response."
             + (f" Before: {case.before.label}, the same runs otherwise." if before else ""), "",
             "| channel | mean over subjects | worst (subject) | against the characteristic average | aim (mean) | met |"
             + (" before: mean | met before |" if before else ""),
             "|---|---|---|---|---|---|" + ("---|---|" if before else "")]
    for name, c in case.channels.items():
        worst, who = scores["worst"][name]
        avg = scores.get("average", {}).get(name)
        aim = "" if c.aim is None else f"≥ {c.aim:.2f}"
        met = lambda s, n=name, c=c: "" if c.aim is None else _yes(s["mean"][n] >= c.aim)  # noqa: E731
        lines.append(f"| {c.label} | **{f3(scores['mean'][name])}** | {f3(worst)} ({who}) | "
                     f"{f3(avg['iso18571']['overall']) if avg else '–'} | {aim} | {met(scores)} |"
                     + (f" {f3(before_scores['mean'][name])} | {met(before_scores)} |" if before else ""))
    lines.append("")
    if "peak_channel" in case.aims:
        lines += _peak_lines(case, scores, before_scores)
    for name in case.channels:
        lines += [f"![{name}]({figure_names[name]})", ""]
    return lines


def _peak_lines(case, scores, before_scores):
    from .subjects import peak_figures
    before = before_scores is not None
    p = peak_figures(case, scores)
    b = peak_figures(case, before_scores) if before else None
    label = case.channels[p["channel"]].label
    lines = [f"Peak of {label}, per subject (model driven by the subject's own T1, and the subject):", "",
             "| subject | model | subject | error | ROM.exceeded |" + (" before: model | error | ROM.exceeded |" if before else ""),
             "|---|---|---|---|---|" + ("---|---|---|" if before else "")]
    flag = lambda s, n: "true" if s["rom_exceeded"][n] else "false"  # noqa: E731
    at = lambda figures, n, i: f"{figures['peaks'][n][i]:.1f} at {figures['peak_times_ms'][n][i]:.0f} ms"  # noqa: E731
    for n, (m, r) in p["peaks"].items():
        lines.append(f"| {n} | {at(p, n, 0)} | {at(p, n, 1)} | {m - r:+.1f} | {flag(scores, n)} |"
                     + (f" {at(b, n, 0)} | {b['peaks'][n][0] - r:+.1f} | {flag(before_scores, n)} |" if before else ""))
    a, count = case.aims, len(p["peaks"])
    aims = [(f"peak bias within ±{a['peak_bias']:.0f}°", lambda f, s: (f"{f['bias']:+.1f}°", abs(f["bias"]) <= a["peak_bias"])),
            (f"peak mean absolute error ≤ {a['peak_mean_abs_error']:.0f}°",
             lambda f, s: (f"{f['mean_abs_error']:.1f}°", f["mean_abs_error"] <= a["peak_mean_abs_error"])),
            (f"ROM.exceeded in at most {a['rom_exceeded_at_most']} of {count}",
             lambda f, s: (f"{sum(s['rom_exceeded'].values())} of {count}", sum(s["rom_exceeded"].values()) <= a["rom_exceeded_at_most"]))]
    lines += ["", "| aim | figure | met |" + (" before | met before |" if before else ""),
              "|---|---|---|" + ("---|---|" if before else "")]
    for name, figure in aims:
        value, met = figure(p, scores)
        row = f"| {name} | {value} | {_yes(met)} |"
        if before:
            value, met = figure(b, before_scores)
            row += f" {value} | {_yes(met)} |"
        lines.append(row)
    own_peaks = np.array([r for _, r in p["peaks"].values()])

    def spread(figures):
        model_peaks = np.array([m for m, _ in figures["peaks"].values()])
        return np.ptp(model_peaks), 100 * float(np.corrcoef(model_peaks, own_peaks)[0, 1] ** 2)
    model_spread, explained = spread(p)
    earlier = " (before: over {:.1f}°, {:.0f} %)".format(*spread(b)) if before else ""
    end_ms = 1e3 * case.window[1]
    when = lambda f: f"{abs(f['time_bias_ms']):.0f} ms {'before' if f['time_bias_ms'] < 0 else 'after'}"  # noqa: E731
    timing = (f"The model's peak comes {when(p)} the subjects' on average" + (f" (before: {when(b)})" if before else "")
              + f"; at {end_ms:.0f} ms the model is at {p['window_end_means'][0]:.1f}° on average"
              + (f" (before: {b['window_end_means'][0]:.1f}°)" if before else "")
              + f", the subjects at {p['window_end_means'][1]:.1f}°.")
    lines += ["", timing, "", f"The subjects' own peaks spread over {np.ptp(own_peaks):.1f}°, the model's (each driven by its subject's "
              f"T1) over {model_spread:.1f}°; the model's peaks explain {explained:.0f} % of the variance "
              f"of the subjects' peaks (squared correlation){earlier}: the rest is the subjects' own, not their T1 motion as "
              "this model turns it into head motion.", ""]
    return lines
