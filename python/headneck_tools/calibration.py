"""Calibration of the joint law to corridors, under the volunteer configuration's constraints.

Objective (minimized): 1 − the mean ISO/TS 18571 overall rating against the corridor midline over
every channel of every case (by default the seven Stemper et al. 2004 channels at both
severities, cadaver configuration), plus penalties for every aim missed: each channel's rating
below its aim plus AIM_MARGIN (AIMS), and, with the volunteer check on, the volunteer default
experiment's misses (volunteer.shortfalls: a joint within RANGE_MARGIN of its range of motion, no
rebound). The muscle tone acts only in the volunteer configuration, so only that check constrains
it, and among the tones that meet it the objective prefers the lowest (TONE_COST per unit of
posture.toneFactor: the least muscle effort, as the nervous system selects a low active stiffness
in quiet stance, Jiang et al. 2016, PLoS ONE 11:e0163212). Optimizer: scipy.optimize.differential_evolution, seeded,
`updating="deferred"` so each generation's candidates are evaluated in parallel, here on
dask.distributed, and no local polish (every evaluation goes through the cluster).

A candidate the FMU rejects with a discarded step (the model left its validity, e.g. a joint
beyond jointAngleLimit) scores WORST and is reported with the FMU's message; any other error in an
evaluation stops the run. check_cases refuses cases the objective cannot use before any run."""

import atexit
import hashlib
import math
import shutil
import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
from fmpy import read_model_description

from . import corridors as corridor_files
from . import validation, volunteer
from .fmu import Discarded, read_pulse

# Calibrated parameters: FMU name, lower and upper bound.
PARAMETERS = [
    ("stiffness.flexion.a", 0.05, 20.0),
    ("stiffness.flexion.b", 1.0, 40.0),
    ("stiffness.extension.a", 0.05, 20.0),
    ("stiffness.extension.b", 1.0, 40.0),
    ("damping.passive", 0.005, 2.0),
    ("rom.endStiffness", 1e3, 2e5),
    ("rom.onset", 0.5, 1.0),
    ("posture.toneFactor", 1.1, 4.0),
    # Up to 12: a subaxial joint's small-angle flexion stiffness then reaches the ~1 N·m/deg measured
    # on single cadaveric mid and lower cervical joints in quasi-static flexion (Voo et al. 1998).
    ("stiffness.flexion.subaxialFactor", 1.0, 12.0),
    # The active (muscle) damping peak: the volunteer configuration's alone, so only the subjects
    # cases and the volunteer check see it; fitted only when named (OPT_IN).
    ("damping.peak", 1.0, 40.0),
]

# Parameters fitted only when `free` names them: a fit to cadaver corridors alone cannot see them.
OPT_IN = ("damping.peak",)

# Parameters added to the law after older calibration records were written, with the value that
# leaves the law those records calibrated.
NEUTRAL = {"stiffness.flexion.subaxialFactor": 1.0}


def calibrated_values(values, fixed=None):
    """{parameter: value} for every calibrated parameter from `values` (a start point or a record's
    start values): an OPT_IN parameter they lack takes its value in `fixed` (the fixed start
    values it was held at), one they predate its NEUTRAL value; ValueError naming any other gap."""
    known = {**NEUTRAL, **{name: v for name, v in (fixed or {}).items() if name in OPT_IN}, **values}
    missing = [name for name, _, _ in PARAMETERS if name not in known]
    if missing:
        raise ValueError(f"no value for {', '.join(missing)}")
    return {name: float(known[name]) for name, _, _ in PARAMETERS}


def record_values(record, start_values=None):
    """calibrated_values of a calibration record's result (or of `start_values`, one of its
    candidates), held parameters from its fixed start values."""
    return calibrated_values(record["result"]["start_values"] if start_values is None else start_values,
                             record.get("fixed_start_values"))


def is_free(name, free=None):
    """Whether the calibration fits parameter `name`: the ones `free` names, by default every one but OPT_IN."""
    return name in free if free else name not in OPT_IN

# The other aim of the head angle and retraction: this share of the corridor's span inside it.
INSIDE_AIM = 0.90
AIM_MARGIN = 0.005
AIM_WEIGHT = 10.0
# The volunteer's joints stay this share of their range inside it; misses weigh VOLUNTEER_WEIGHT.
RANGE_MARGIN = 0.02
VOLUNTEER_WEIGHT = 10.0
TONE_COST = 0.01


def aim_of(quantity, aims=None):
    """The ISO/TS 18571 aim of a quantity: `aims`, default the Stemper case files' (validation.AIMS)."""
    return (aims if aims is not None else validation.AIMS).get(quantity)


def start_values_for(x, base):
    return dict(base, **{name: float(v) for (name, _, _), v in zip(PARAMETERS, x)})


WORST = 1.0  # objective value of a rejected candidate: mean rating 0


def check_cases(cases, fmu):
    """Raises ValueError with a message for the user unless every case (name: (pulse,
    corridors path)) can be rated: a built-in pulse of the FMU or a T1 x-acceleration table,
    and a corridor file with every quantity the objective rates (the Stemper channels)."""
    pulse = next(v for v in read_model_description(str(fmu)).modelVariables if v.name == "pulse")
    built_in = range(1, int(pulse.max) + 1)  # 0 is "no pulse"
    for name, (pulse, path) in cases.items():
        if isinstance(pulse, int) and pulse not in built_in:
            raise ValueError(f"{name}: unknown pulse {pulse}: the FMU's built-in pulses are "
                             f"{', '.join(map(str, built_in))}; or give a T1 x-acceleration CSV")
        if not isinstance(pulse, int):
            read_pulse(pulse)
        missing = [q for q in validation.CHANNELS if q not in corridor_files.load(path)]
        if missing:
            raise ValueError(f"{name}: {path} has no corridor for {', '.join(missing)}; the objective rates "
                             f"{', '.join(validation.CHANNELS)}")


def mean_rating(scores):
    ratings = [ch["iso18571"]["overall"] for case in scores.values() for ch in case.values()]
    return float(np.mean(ratings))


def aim_shortfall(scores, aims=None):
    """Sum over cases and channels of how far each rating is below its aim plus AIM_MARGIN."""
    return sum(max(0.0, aim_of(q, aims) + AIM_MARGIN - ch["iso18571"]["overall"])
               for case in scores.values() for q, ch in case.items() if aim_of(q, aims) is not None)


@dataclass
class Evaluation:
    """One candidate's objective value (minimized), its mean rating, the aims it misses, and, if
    the FMU rejected it, why."""
    value: float
    rejected: str = None
    rating: float = float("nan")
    misses: dict = None
    corridor_rating: float = float("nan")  # the mean rating of the corridor cases alone
    subjects: dict = None                  # {subjects case: peak figures, runs with ROM.exceeded}


def subject_ratings(x, subject_cases, fmu, iso=True):
    """Subjects cases (headneck_tools.cases) with the candidate's parameters over each case's start
    values: ({case: {channel: mean ISO/TS 18571 over its subjects}} (empty with iso=False),
    the shortfall: each channel mean below its aim plus AIM_MARGIN and the case's peak and
    range-of-motion aims (subjects.peak_shortfalls), {case: the peak figures and runs with
    ROM.exceeded})."""
    from . import subjects
    ratings, shortfall, figures = {}, 0.0, {}
    for case in subject_cases:
        scores, _ = subjects.score(replace(case, start_values=start_values_for(x, case.start_values)), fmu=fmu, iso=iso)
        peaks = subjects.peak_shortfalls(case, scores)
        shortfall += sum(peaks.values())
        if iso:
            ratings[case.name] = scores["mean"]
            shortfall += sum(max(0.0, c.aim + AIM_MARGIN - scores["mean"][n]) for n, c in case.channels.items() if c.aim is not None)
        figures[case.name] = {"rom_exceeded": sum(scores["rom_exceeded"].values()), "shortfalls": peaks}
        if "peak_channel" in case.aims:
            p = subjects.peak_figures(case, scores)
            figures[case.name].update(peak_bias=p["bias"], peak_mean_abs_error=p["mean_abs_error"])
    return ratings, shortfall, figures


def evaluate(x, base, cases, fmu, check_volunteer=True, subject_cases=(), channels=None, aims=None, subjects_iso=True):
    """The objective of parameter vector x; a discarded step scores WORST with the FMU's message.
    Other errors propagate and stop the run. `cases`: corridor cases (name: (pulse, corridors));
    `subject_cases`: subjects cases, each channel's mean over its subjects counting as one rating
    (subjects_iso=False: their peak and range-of-motion aims only, without ISO/TS 18571);
    `channels` and `aims`: the corridor cases' (default the Stemper case files')."""
    try:
        scores, _ = validation.score_all(start_values_for(x, base), fmu=fmu, cases=cases, channels=channels)
        corridor_rating = mean_rating(scores)
        subject_means, subject_shortfall, subject_figures = subject_ratings(x, subject_cases, fmu, subjects_iso)
        scores.update({f"{name} (mean over subjects)": {c: {"iso18571": {"overall": v}} for c, v in means.items()}
                       for name, means in subject_means.items()})
        misses = {"aims": aim_shortfall({k: v for k, v in scores.items() if k in cases}, aims) + subject_shortfall}
        if check_volunteer:
            run = volunteer.run(start_values_for(x, {}), fmu)
            misses.update(volunteer.shortfalls(volunteer.summary(run, volunteer.ranges(fmu, start_values_for(x, {}))),
                                               RANGE_MARGIN, volunteer.end_range_step(run, start_values_for(x, {}), fmu)))
    except Discarded as e:
        return Evaluation(WORST + AIM_WEIGHT, str(e))
    rating = mean_rating(scores)
    value = (1.0 - rating + AIM_WEIGHT * misses["aims"] + VOLUNTEER_WEIGHT * sum(v for k, v in misses.items() if k != "aims")
             + (TONE_COST * start_values_for(x, {})["posture.toneFactor"] if check_volunteer else 0.0))
    if not math.isfinite(value):
        raise ValueError(f"the objective of {start_values_for(x, {})} is {value} (mean rating {rating})")
    return Evaluation(value, rating=rating, misses=misses, corridor_rating=corridor_rating, subjects=subject_figures)


def shipped(path):
    """What a worker needs of a file an evaluation reads: the file, or for an ISO-MME test given by
    its .mme file the test's folder (its channel files lie beside it)."""
    path = Path(path)
    return path.parent if path.suffix.lower() == ".mme" else path


@dataclass(frozen=True)
class Files:
    """The files an evaluation reads (the FMU, pulse tables, corridor files, subjects' tests) as
    bytes, so that a worker anywhere (another machine, another working directory) can run it. The
    client scatters them once; each worker process writes them once into a folder of its own and
    reads them there."""

    contents: tuple  # ((the client's path, ((path inside it or "", bytes), ...)), ...)
    digest: str

    @classmethod
    def read(cls, fmu, cases, subject_cases=()):
        paths = [fmu] + [p for pulse, corridors in cases.values()
                         for p in ([corridors] if isinstance(pulse, int) else [pulse, corridors])]
        paths += [shipped(p) for case in subject_cases for p in case.subjects]
        contents = []
        for path in dict.fromkeys(map(Path, paths)):
            files = [("", path)] if path.is_file() else sorted(
                (str(f.relative_to(path)), f) for f in path.rglob("*") if f.is_file())
            contents.append((str(path), tuple((inside, f.read_bytes()) for inside, f in files)))
        digest = hashlib.sha256(repr([(path, [(inside, hashlib.sha256(data).hexdigest()) for inside, data in files])
                                      for path, files in contents]).encode()).hexdigest()
        return cls(tuple(contents), digest)

    def stage(self):
        """Writes this process's copies, at the first call in the process."""
        if self.digest not in _LOCAL_COPIES:
            folder = Path(tempfile.mkdtemp(prefix="headneck-calibration-"))
            atexit.register(shutil.rmtree, folder, True)
            copies = {}
            for i, (path, files) in enumerate(self.contents):
                copies[path] = folder / str(i) / Path(path).name  # a file keeps its name (the FMU its .fmu)
                for inside, data in files:
                    target = copies[path] / inside if inside else copies[path]
                    target.parent.mkdir(parents=True, exist_ok=True)
                    target.write_bytes(data)
            _LOCAL_COPIES[self.digest] = copies


_LOCAL_COPIES = {}  # Files.digest -> {the client's path: this process's copy}


def local_copy(copies, path):
    """This process's copy of a path the client named (an .mme file inside its shipped folder)."""
    path = Path(path)
    return copies[str(shipped(path))] / path.name if shipped(path) != path else copies[str(path)]


class Objective:
    """Picklable objective for the workers, small: it names the files by the client's paths and
    reads this process's copies of the staged Files (evaluate_staged); it carries the channels
    and aims the client read from the case files, which a worker does not have."""

    def __init__(self, base, cases, fmu, files, check_volunteer=True, subject_cases=(), subjects_iso=True):
        self.base, self.cases, self.fmu, self.check_volunteer = base, cases, str(fmu), check_volunteer
        self.subject_cases, self.subjects_iso = list(subject_cases), subjects_iso
        self.channels, self.aims = dict(validation.CHANNELS), dict(validation.AIMS)
        self.digest = files.digest

    def __call__(self, x):
        copies = _LOCAL_COPIES[self.digest]
        here = lambda p: local_copy(copies, p)  # noqa: E731
        cases = {name: (pulse if isinstance(pulse, int) else here(pulse), here(corridors))
                 for name, (pulse, corridors) in self.cases.items()}
        subject_cases = [replace(case, subjects=[here(p) for p in case.subjects]) for case in self.subject_cases]
        return evaluate(x, self.base, cases, here(self.fmu), self.check_volunteer, subject_cases, self.channels, self.aims,
                        self.subjects_iso)


def evaluate_staged(x, objective, files):
    """What a worker runs: stages `files` (once per process), then evaluates the candidate."""
    files.stage()
    return objective(x)


class Progress:
    """One status line: evaluations done, the best candidate so far (objective, mean rating, aims
    missed), candidates the FMU rejected (with the latest message); keeps every rejection for
    the record."""

    def __init__(self, total, stream):
        self.total, self.stream, self.done, self.best = total, stream, 0, None
        self.rejected, self.evaluated = [], []
        self.start = time.monotonic()

    def update(self, x, evaluation):
        self.done += 1
        if evaluation.rejected:
            self.rejected.append({"start_values": start_values_for(x, {}), "message": evaluation.rejected})
        else:
            self.evaluated.append((start_values_for(x, {}), evaluation))
            if self.best is None or evaluation.value < self.best.value:
                self.best = evaluation
        width = 30
        filled = min(width, int(width * self.done / max(self.total, 1)))
        best = "none yet" if self.best is None else (
            f"{self.best.value:.4f} (mean ISO 18571 {self.best.rating:.4f}, "
            f"{'all aims met' if not any(self.best.misses.values()) else 'aims missed'})")
        rejected = (f", {len(self.rejected)} rejected by the FMU (last: {self.rejected[-1]['message'][:100]})"
                    if self.rejected else "")
        self.stream.write(f"\r[{'#' * filled}{' ' * (width - filled)}] {self.done}/{self.total} evaluations, "
                          f"best objective {best}, {time.monotonic() - self.start:.0f} s{rejected}")
        self.stream.flush()


def dask_map(client, progress, files, expand=np.asarray):
    """A map-like callable for differential_evolution's `workers` running on a dask client, with
    `files` scattered to every worker once; `expand` turns the minimizer's candidate into the whole
    parameter vector; the minimizer sees the values, progress the whole evaluations."""
    from distributed import as_completed
    staged = client.scatter(files, broadcast=True, hash=False)

    def mapper(func, candidates):
        candidates = [expand(c) for c in candidates]
        futures = client.map(evaluate_staged, candidates, objective=func, files=staged, pure=False)
        x_of = {f.key: x for f, x in zip(futures, candidates)}
        for future in as_completed(futures):
            progress.update(x_of[future.key], future.result())
        return [e.value for e in client.gather(futures)]

    return mapper


def calibrate(client, base, cases, fmu, seed, popsize, maxiter, stream, check_volunteer=True, polish=0, x0=None,
              subject_cases=(), subjects_iso=True, free=None):
    """Runs the optimizer (x0: {parameter: value} of one member of the first population; default
    the FMU's start values) over the parameters named in `free` (default all of PARAMETERS but
    OPT_IN; the others stay at x0), then, if `polish` > 0, a bounded Nelder–Mead search of at most that many
    evaluations from the best candidate (deterministic; one evaluation at a time on the cluster);
    returns (best x, best objective, generations' best objectives, evaluations, the rejected
    candidates with the FMU's messages, every accepted candidate as (start values, Evaluation)).
    x is always the whole parameter vector."""
    from scipy.optimize import differential_evolution
    moving = [i for i, (name, _, _) in enumerate(PARAMETERS) if is_free(name, free)]
    every_bound = [(lo, hi) for _, lo, hi in PARAMETERS]
    bounds = [every_bound[i] for i in moving]
    total = popsize * len(bounds) * (maxiter + 1) + polish
    progress = Progress(total, stream)
    history = []
    # x0 (by default the FMU's current start values) joins the seeded Latin hypercube as one member
    # of the first population.
    x0 = np.clip([x0[name] if x0 else volunteer.start_value(fmu, name) for name, _, _ in PARAMETERS], *np.transpose(every_bound))

    def expand(y):
        x = x0.copy()
        x[moving] = y
        return x

    files = Files.read(fmu, cases, subject_cases)
    objective = Objective(base, cases, fmu, files, check_volunteer, subject_cases, subjects_iso)
    on_cluster = dask_map(client, progress, files, expand)
    result = differential_evolution(
        objective, bounds, seed=seed, popsize=popsize, maxiter=maxiter, polish=False,
        updating="deferred", workers=on_cluster, tol=0.0, init="latinhypercube", x0=x0[moving],
        callback=lambda intermediate_result: history.append(float(intermediate_result.fun)),
    )
    x, value, evaluations = result.x, float(result.fun), int(result.nfev)
    if polish > 0:
        from scipy.optimize import minimize
        local = minimize(lambda y: on_cluster(objective, [y])[0], x, method="Nelder-Mead", bounds=bounds,
                         options={"maxfev": polish, "xatol": 1e-4, "fatol": 1e-5})
        evaluations += int(local.nfev)
        if local.fun < value:
            x, value = local.x, float(local.fun)
        history.append(value)
    stream.write("\n")
    return expand(x), value, history, evaluations, progress.rejected, progress.evaluated


def front(evaluated):
    """The trade-off between the corridor cases and the subjects cases among the evaluated
    candidates that meet the volunteer constraints (every shortfall but the aims' zero): those no
    other beats on both the corridor cases' mean rating (higher is better) and the subjects'
    shortfall sum (peak and range-of-motion aims, lower is better), by rating; [(start values,
    corridor rating, subjects shortfall)]."""
    points = [(sv, e.corridor_rating, sum(sum(f["shortfalls"].values()) for f in e.subjects.values()))
              for sv, e in evaluated if not any(v for k, v in e.misses.items() if k != "aims")]
    points.sort(key=lambda p: (-p[1], p[2]))
    kept, best_shortfall = [], float("inf")
    for p in points:
        if p[2] < best_shortfall:
            kept.append(p)
            best_shortfall = p[2]
    return kept
