"""The trade-off a calibration on corridors and subjects found (scripts/calibrate.py --case-file ...
with a subjects case): every candidate on its front (no other candidate evaluated was better on
both the corridor cases' mean ISO/TS 18571 and the subjects' shortfall below their peak and
range-of-motion aims), and the FMU's defaults, each re-run on every case: the Stemper head-angle
and retraction ratings, the volunteer default experiment's constraints it misses (calibrate.py's:
ranges of motion, rebound, the end-range step: a record's front holds only candidates that meet
them, but docs/validation/calibration-nbdl.json's was drawn before that rule), and each subjects case's peak bias, mean absolute error and runs with
ROM.exceeded over its fitted and its held-out subjects. Prints the table (markdown) and writes one
figure. The two terms are recomputed for every row, so the defaults sit on the same axes; --iso
adds each subjects case's channels rated with ISO/TS 18571 over all its subjects.

  .venv/bin/python scripts/calibration_front.py docs/validation/calibration-nbdl.json \\
      --out docs/validation/calibration-front.png"""

import json
from dataclasses import replace
from pathlib import Path

from headneck_tools import calibration, cases as case_files, cli, subjects, validation, volunteer
from headneck_tools.fmu import FMU_PATH

HEADLINE = ["head_rel_T1_angle", "head_rel_T1_retraction_x"]


def rerun(start_values, fmu, subject_cases, iso=False):
    """The calibration's two terms (the corridor cases' mean ISO/TS 18571, the fitted subjects'
    shortfall below the peak and ROM aims), the Stemper head angle and retraction per severity,
    per subjects case and subject group its peak figures and ROM.exceeded count, and with `iso`
    per subjects case each channel's mean ISO/TS 18571 over all its subjects."""
    scores, _ = validation.score_all(dict(validation.cadaver_start_values(), **start_values), fmu=fmu)
    run = volunteer.run(start_values, fmu)
    constraints = volunteer.shortfalls(volunteer.summary(run, volunteer.ranges(fmu, start_values)), calibration.RANGE_MARGIN,
                                       volunteer.end_range_step(run, start_values, fmu))
    out = {"corridor": calibration.mean_rating(scores), "shortfall": 0.0, "missed": [k for k, v in constraints.items() if v],
           "stemper": {case: {q: scores[case][q]["iso18571"]["overall"] for q in HEADLINE} for case in scores}, "groups": {}}
    for name, groups in subject_cases.items():
        for group, case in groups.items():
            case = replace(case, start_values=dict(case.start_values, **start_values))
            s, _ = subjects.score(case, fmu=fmu, iso=False)
            p = subjects.peak_figures(case, s)
            if group == "fitted":
                out["shortfall"] += sum(subjects.peak_shortfalls(case, s).values())
            out["groups"][f"{name}, {group}"] = {"bias": p["bias"], "mean_abs_error": p["mean_abs_error"],
                                                 "rom_exceeded": sum(s["rom_exceeded"].values()), "subjects": len(s["rom_exceeded"])}
        if iso:
            every = [path for case in groups.values() for path in case.subjects]
            case = replace(groups["fitted"], subjects=every, start_values=dict(groups["fitted"].start_values, **start_values))
            out.setdefault("iso", {})[name] = subjects.score(case, fmu=fmu)[0]["mean"]
    return out


def groups_of(record, fmu):
    """{case name: {"fitted" | "held out": the case with those subjects}} from the record."""
    out = {}
    for path in record["case_files"]:
        case = case_files.load(path, fmu)
        if case.kind != "subjects":
            continue
        named = lambda names: [p for p in case.subjects if p.stem.removeprefix("subject_") in names]  # noqa: E731
        out[case.name] = {"fitted": replace(case, subjects=named(record["subjects"]["fitted"][case.name]))}
        held_out = record["subjects"]["held_out"].get(case.name)
        if held_out:
            out[case.name]["held out"] = replace(case, subjects=named(held_out))
    return out


def figure(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    front = [r["figures"] for r in rows[1:]]
    ax.plot([f["corridor"] for f in front], [f["shortfall"] for f in front], "-", color="C0", label="front of the calibration")
    for met, style in ((True, dict(color="C0")), (False, dict(markerfacecolor="white", markeredgecolor="C0"))):
        points = [f for f in front if (not f["missed"]) == met]
        ax.plot([f["corridor"] for f in points], [f["shortfall"] for f in points], "o", **style,
                label="meets the volunteer constraints" if met else "misses a volunteer constraint")
    ax.plot(rows[0]["figures"]["corridor"], rows[0]["figures"]["shortfall"], "*", color="C3", ms=14, label=rows[0]["label"])
    ax.set_xlabel("Stemper corridors: mean ISO/TS 18571 (higher is better)")
    ax.set_ylabel("fitted subjects: shortfall below the peak and ROM aims\n(0: every aim met)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def table(rows):
    groups = list(rows[0]["figures"]["groups"])
    lines = ["| candidate | Stemper mean ISO | subjects shortfall | head angle 1.8 / 2.6 | retraction 1.8 / 2.6 | "
             + " | ".join(f"{g}: peak bias, MAE, ROM.exceeded" for g in groups)
             + " | a_f·b_f (N·m/rad) | rom.onset | volunteer constraints missed |",
             "|" + "---|" * (8 + len(groups))]
    for r in rows:
        f, sv = r["figures"], r["start_values"]
        angle = " / ".join(f"{v['head_rel_T1_angle']:.3f}" for v in f["stemper"].values())
        retraction = " / ".join(f"{v['head_rel_T1_retraction_x']:.3f}" for v in f["stemper"].values())
        cells = " | ".join(f"{g['bias']:+.1f}°, {g['mean_abs_error']:.1f}°, {g['rom_exceeded']} of {g['subjects']}"
                           for g in f["groups"].values())
        lines.append(f"| {r['label']} | {f['corridor']:.3f} | {f['shortfall']:.3f} | {angle} | {retraction} | {cells} | "
                     f"{sv['stiffness.flexion.a'] * sv['stiffness.flexion.b']:.1f} | {sv['rom.onset']:.3f} | "
                     f"{', '.join(f['missed']) or 'none'} |")
    if "iso" in rows[0]["figures"]:
        for name in rows[0]["figures"]["iso"]:
            channels = list(rows[0]["figures"]["iso"][name])
            lines += ["", f"{name}: each channel's mean ISO/TS 18571 over all its subjects", "",
                      "| candidate | " + " | ".join(channels) + " |", "|" + "---|" * (1 + len(channels))]
            lines += [f"| {r['label']} | " + " | ".join(f"{r['figures']['iso'][name][c]:.3f}" for c in channels) + " |"
                      for r in rows]
    return lines


def main(argv=None):
    p = cli.Parser(description=__doc__)
    p.add_argument("record", type=cli.input_file, help="a calibration record of scripts/calibrate.py with a subjects case")
    p.add_fmu(FMU_PATH)
    p.add_argument("--out", type=cli.output_file, default="calibration-front.png", help="the figure (default: %(default)s)")
    p.add_argument("--iso", action="store_true", help="rate every subjects case's channels with ISO/TS 18571 too "
                   "(about 7 s per subject and row)")
    args = p.parse_args(argv)
    try:
        record = json.loads(Path(args.record).read_text())
        front = record["front"]
    except (ValueError, KeyError) as e:
        p.error(f"{args.record}: not a calibration record with a front ({type(e).__name__}: {e})")
    if not front:
        p.error(f"{args.record}: its front is empty (a calibration without a subjects case)")
    groups = groups_of(record, args.fmu)
    defaults = {name: volunteer.start_value(args.fmu, name) for name, _, _ in calibration.PARAMETERS}
    rows = [{"label": "the FMU's defaults", "start_values": defaults}]
    # A record written before a parameter was calibrated evaluated its candidates at its fixed or neutral value.
    rows += [{"label": f"front {i + 1}", "start_values": calibration.record_values(record, f["start_values"])} for i, f in enumerate(front)]
    for r in rows:
        r["figures"] = rerun(r["start_values"], args.fmu, groups, args.iso)
    print("\n".join(table(rows)))
    figure(rows, args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
