"""Fits the joint law (the stiffness curve a_f, b_f, a_e, b_e, the passive damping, the end-range
stiffening, the muscle tone and the subaxial joints' flexion weight: calibration.PARAMETERS) to
response corridors and subjects, evaluating candidates in parallel on dask.distributed; --free
PARAMETER (repeatable) fits only those, the others kept at their --x0 values. The active damping
peak (damping.peak) is fitted only when --free names it: it acts in the volunteer configuration
alone (the subjects cases and the volunteer check), never on cadaver corridors.

  .venv/bin/python scripts/calibrate.py --out calibration.json                # both Stemper severities
  .venv/bin/python scripts/calibrate.py --scheduler tcp://HOST:8786 ...       # an existing cluster
  .venv/bin/python scripts/calibrate.py --case 2=my_corridors.csv --case my_pulse.csv=other.csv

--case-file FILE.toml (repeatable) takes the case files of scripts/validate.py (validation/*.toml,
format in validation/README.md): a corridor case as a --case, a subjects case (each subject driven
by its own T1: several input channels, several response channels) with each channel's mean ISO/TS
18571 over its subjects as one rating, and the case's [aims] on peaks and ranges of motion; its
start values are the candidate's base. --hold-out SUBJECT leaves a subject out of the fit; the
record rates the held-out subjects apart, and lists the front of the trade-off between the
corridor cases and the subjects cases among every candidate evaluated.

A --case is PULSE=CORRIDORS: PULSE a built-in pulse number (1, 2) or a T1 x-acceleration CSV
(# comments, header, time_ms, m/s^2); CORRIDORS a CSV in the format of data/stemper2004 with a
corridor for every channel the objective rates (head angle, retraction, the five segmental
angles). Cases that are not so are refused before any evaluation. The objective and optimizer
are described in python/headneck_tools/calibration.py; a run is reproducible from its seed and
writes its settings and result to --out, with every candidate the FMU rejected (a discarded
step) and the FMU's message. Exit status: 0 done, 1 an evaluation failed (the run stops) or the
FMU rejected every candidate, 2 bad arguments."""

import json
import sys
import traceback
from dataclasses import replace
from pathlib import Path

from headneck_tools import calibration, cases as case_files, cli, dask_cluster, validation  # noqa: E402
from headneck_tools.fmu import FMU_PATH  # noqa: E402


def parse_case(text):
    pulse, _, corridors = text.partition("=")
    if not corridors:
        raise cli.Refused(f"case '{text}' is not PULSE=CORRIDORS")
    for path in [corridors] + ([] if pulse.isdigit() else [pulse]):
        if not Path(path).is_file():
            raise cli.Refused(f"case '{text}': {path} does not exist")
    return text, ((int(pulse) if pulse.isdigit() else str(Path(pulse).resolve())), str(Path(corridors).resolve()))


def read_x0(path, base):
    """{parameter: value} for every calibrated parameter, from a plain JSON object or a calibration
    record (its result's start values); an opt-in parameter the object lacks starts at its value
    in `base`, the fixed start values."""
    data = json.loads(Path(path).read_text())
    return calibration.record_values(data) if "result" in data else calibration.calibrated_values(data, base)


def subject_names(case):
    return [Path(path).stem.removeprefix("subject_") for path in case.subjects]


def split_subjects(subject_cases, held_out):
    """(the cases with only their fitted subjects, the same cases with only the held-out ones);
    ValueError for a held-out name no case has, or a case left without fitted subjects."""
    known = {name for case in subject_cases for name in subject_names(case)}
    unknown = sorted(set(held_out) - known)
    if unknown:
        raise ValueError(f"--hold-out {', '.join(unknown)}: no such subject (subjects: {', '.join(sorted(known)) or 'none'})")
    fitted, apart = [], []
    for case in subject_cases:
        keep = [p for p, n in zip(case.subjects, subject_names(case)) if n not in held_out]
        out = [p for p, n in zip(case.subjects, subject_names(case)) if n in held_out]
        if not keep:
            raise ValueError(f"{case.name}: every subject is held out, none is left to fit")
        fitted.append(replace(case, subjects=keep))
        if out:
            apart.append(replace(case, subjects=out))
    return fitted, apart


def main(argv=None):
    p = cli.Parser(description=__doc__)
    p.add_argument("--case", action="append", type=parse_case, help="PULSE=CORRIDORS (repeatable); default: both Stemper severities")
    p.add_argument("--case-file", action="append", default=[], help="a case file (validation/*.toml format; repeatable)")
    p.add_argument("--scheduler", help="address of an existing dask scheduler; default: a LocalCluster")
    p.add_argument("--workers", type=cli.count, default=2, help="LocalCluster workers (default 2)")
    p.add_argument("--seed", type=int, default=2026)
    p.add_argument("--popsize", type=cli.count, default=8, help="differential evolution population per parameter (default 8)")
    p.add_argument("--maxiter", type=cli.whole, default=10, help="generations after the initial population (default 10; 0: the initial one only)")
    p.add_argument("--start-values", default=str(validation.CADAVER_START_VALUES), help="JSON of the fixed start values")
    p.add_fmu(FMU_PATH)
    p.add_argument("--out", type=cli.output_file, default="calibration.json",
                   help="the record to write (default calibration.json in the working directory)")
    p.add_argument("--polish", type=cli.whole, default=0,
                   help="after the evolution, a Nelder-Mead search of at most this many evaluations from the best")
    p.add_argument("--x0", help="JSON of {parameter: value} (or a calibration record: its result's start values) "
                   "to join the first population instead of the FMU's start values")
    p.add_argument("--no-volunteer", action="store_true",
                   help="rate the corridors only, without the volunteer default experiment's constraints")
    p.add_argument("--hold-out", action="append", default=[], metavar="SUBJECT",
                   help="a subject of the subjects cases left out of the fit and reported apart (repeatable)")
    p.add_argument("--free", action="append", default=[], metavar="PARAMETER",
                   help="calibrate only this parameter (repeatable; default: all of calibration.PARAMETERS but "
                   f"{', '.join(calibration.OPT_IN)}, which acts in the volunteer configuration only); the others "
                   "keep their --x0 values (default: the FMU's start values)")
    p.add_argument("--subjects-rating", choices=("iso18571", "peaks"), default="iso18571",
                   help="what the fit rates of a subjects case: each channel's mean ISO/TS 18571 and the case's peak and "
                   "range-of-motion aims (default), or those aims only (peaks: 0.4 s per subject against about 7 s; "
                   "the record still rates the result with ISO/TS 18571)")
    args = p.parse_args(argv)

    try:
        loaded = [case_files.load(f, args.fmu) for f in args.case_file]
    except case_files.CaseError as e:
        p.error(str(e))
    subject_cases = [c for c in loaded if c.kind == "subjects"]
    try:
        fitted_cases, held_out_cases = split_subjects(subject_cases, args.hold_out)
    except ValueError as e:
        p.error(str(e))
    cases = {f"case {i + 1} ({text})": c for i, (text, c) in enumerate(args.case or [])}
    cases.update({c.name: (c.pulse, str(c.corridors)) for c in loaded if c.kind == "corridors"})
    if not args.case and not args.case_file:
        cases = {name: (pulse, str(path)) for name, (pulse, path) in validation.CASES.items()}
    try:
        base = validation.cadaver_start_values(args.start_values)
    except (OSError, ValueError) as e:  # json.JSONDecodeError is a ValueError
        p.error(f"--start-values {args.start_values}: {e}")
    try:
        calibration.check_cases(cases, args.fmu)
    except (OSError, ValueError) as e:
        p.error(str(e))
    names = [name for name, _, _ in calibration.PARAMETERS]
    unknown = [name for name in args.free if name not in names]
    if unknown:
        p.error(f"--free {', '.join(unknown)}: not a calibrated parameter ({', '.join(names)})")
    x0 = None
    if args.x0:
        try:
            x0 = read_x0(args.x0, base)
        except (OSError, ValueError, KeyError, TypeError) as e:
            p.error(f"--x0 {args.x0}: {e}")

    client, cluster = dask_cluster.connect("calibrate.py", args.scheduler, args.workers)
    try:
        x, best, history, nfev, rejected, evaluated = calibration.calibrate(client, base, cases, args.fmu, args.seed,
                                                                 args.popsize, args.maxiter, sys.stderr,
                                                                 check_volunteer=not args.no_volunteer,
                                                                 polish=args.polish, x0=x0, subject_cases=fitted_cases,
                                                                 subjects_iso=args.subjects_rating == "iso18571",
                                                                 free=args.free or None)
        final = calibration.evaluate(x, base, cases, args.fmu, not args.no_volunteer, fitted_cases)
        held_out = calibration.evaluate(x, base, {}, args.fmu, False, held_out_cases) if args.hold_out else None
    except Exception as e:  # a file error, a bug, a call the FMU refused: not a score
        traceback.print_exc()
        sys.exit(f"\ncalibrate.py: an evaluation failed, the run is stopped: {type(e).__name__}: {e}")
    finally:
        dask_cluster.close(client, cluster)
    fitted = calibration.start_values_for(x, {})
    record = {
        "objective": ("minimize 1 - the mean ISO/TS 18571 overall rating against the corridor midline over all channels "
                      f"and cases + {calibration.AIM_WEIGHT} x the ratings' shortfalls below their aims + {calibration.AIM_MARGIN} "
                      f"({validation.AIMS})" + ("" if args.no_volunteer else
                      f" + {calibration.VOLUNTEER_WEIGHT} x the volunteer default experiment's shortfalls (joint range share over "
                      f"{1 - calibration.RANGE_MARGIN}, end-of-experiment head rotation over "
                      f"{calibration.volunteer.REBOUND_SHARE} of its peak, peak later than "
                      f"{calibration.volunteer.REBOUND_TIME} s before the end) + {calibration.TONE_COST} x posture.toneFactor "
                      "(least muscle effort)")),
        "optimizer": {"method": "scipy.optimize.differential_evolution", "seed": args.seed, "popsize": args.popsize,
                      "maxiter": args.maxiter, "updating": "deferred", "init": "latinhypercube, with " + (f"{args.x0}'s values" if args.x0 else "the FMU's defaults") + " as one member",
                      "polish": f"Nelder-Mead, at most {args.polish} evaluations" if args.polish else False},
        "parameters": [{"name": n, "lower": lo, "upper": hi, "free": calibration.is_free(n, args.free)}
                       for n, lo, hi in calibration.PARAMETERS],
        "fixed_start_values": base,
        "cases": {name: {"pulse": pulse, "corridors": path} for name, (pulse, path) in cases.items()},
        "case_files": [str(c.path) for c in loaded],
        "subjects": {"fitted": {c.name: subject_names(c) for c in fitted_cases},
                     "held_out": {c.name: subject_names(c) for c in held_out_cases}, "rating": args.subjects_rating},
        "result": {"start_values": fitted, "objective": best, "mean_iso18571": final.rating, "shortfalls": final.misses,
                   "subjects_fitted": final.subjects,
                   "evaluations": nfev, "best_objective_per_generation": history, "rejected": rejected},
        "front": [{"start_values": sv, "corridor_mean_iso18571": rating, "subjects_shortfall": shortfall}
                  for sv, rating, shortfall in calibration.front(evaluated)] if subject_cases else [],
    }
    if held_out is not None:
        record["result"]["subjects_held_out"] = held_out.subjects
        record["result"]["held_out_mean_iso18571"] = held_out.rating
    Path(args.out).write_text(json.dumps(record, indent=2) + "\n")
    print(f"{len(rejected)} of {nfev} candidates rejected by the FMU (discarded step; messages in {args.out})")
    if len(rejected) == nfev:
        sys.exit(f"calibrate.py: the FMU rejected every candidate, first: {rejected[0]['message']}; wrote {args.out}")
    print(f"best objective {best:.4f} (mean ISO/TS 18571 {final.rating:.4f}, shortfalls {final.misses}) after "
          f"{nfev} evaluations: {json.dumps(fitted)}")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
