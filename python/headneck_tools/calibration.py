"""Calibration of the joint stiffness curve and passive damping to corridors.

Objective (maximized): the mean ISO/TS 18571 overall rating against the corridor midline over
every channel of every case (by default the seven Stemper et al. 2004 channels at both
severities, cadaver configuration). Optimizer: scipy.optimize.differential_evolution, seeded,
`updating="deferred"` so each generation's candidates are evaluated in parallel, here on
dask.distributed, and no local polish (every evaluation goes through the cluster)."""

import math
import time

import numpy as np

from . import validation

# Calibrated parameters: FMU name, lower and upper bound.
PARAMETERS = [
    ("stiffness.flexion.a", 0.05, 20.0),
    ("stiffness.flexion.b", 1.0, 40.0),
    ("stiffness.extension.a", 0.05, 20.0),
    ("stiffness.extension.b", 1.0, 40.0),
    ("damping.passive", 0.005, 2.0),
]


def start_values_for(x, base):
    return dict(base, **{name: float(v) for (name, _, _), v in zip(PARAMETERS, x)})


def mean_rating(scores):
    ratings = [ch["iso18571"]["overall"] for case in scores.values() for ch in case.values()]
    return float(np.mean(ratings))


def evaluate(x, base, cases, fmu):
    """1 − mean rating for parameter vector x (what the minimizer sees); failures score 1."""
    try:
        scores, _ = validation.score_all(start_values_for(x, base), fmu=fmu, cases=cases)
        value = 1.0 - mean_rating(scores)
        return value if math.isfinite(value) else 1.0
    except Exception:  # a candidate the FMU rejects (e.g. a discarded step) is simply bad
        return 1.0


class Objective:
    """Picklable objective for the workers."""

    def __init__(self, base, cases, fmu):
        self.base, self.cases, self.fmu = base, cases, str(fmu)

    def __call__(self, x):
        return evaluate(x, self.base, self.cases, self.fmu)


class Progress:
    """One status line: evaluations done, best score so far."""

    def __init__(self, total, stream):
        self.total, self.stream, self.done, self.best = total, stream, 0, -math.inf
        self.start = time.monotonic()

    def update(self, value):
        self.done += 1
        self.best = max(self.best, 1.0 - value)
        width = 30
        filled = min(width, int(width * self.done / max(self.total, 1)))
        self.stream.write(f"\r[{'#' * filled}{' ' * (width - filled)}] {self.done}/{self.total} evaluations, "
                          f"best mean ISO 18571 {self.best:.4f}, {time.monotonic() - self.start:.0f} s")
        self.stream.flush()


def dask_map(client, progress):
    """A map-like callable for differential_evolution's `workers` running on a dask client."""
    from distributed import as_completed

    def mapper(func, candidates):
        candidates = [np.asarray(c) for c in candidates]
        futures = client.map(func, candidates, pure=False)
        for future in as_completed(futures):
            progress.update(future.result())
        return client.gather(futures)

    return mapper


def calibrate(client, base, cases, fmu, seed, popsize, maxiter, stream):
    """Runs the optimizer; returns (best x, best rating, generations' best ratings, evaluations)."""
    from scipy.optimize import differential_evolution
    bounds = [(lo, hi) for _, lo, hi in PARAMETERS]
    total = popsize * len(bounds) * (maxiter + 1)
    progress = Progress(total, stream)
    history = []
    result = differential_evolution(
        Objective(base, cases, fmu), bounds, seed=seed, popsize=popsize, maxiter=maxiter, polish=False,
        updating="deferred", workers=dask_map(client, progress), tol=0.0, init="latinhypercube",
        callback=lambda intermediate_result: history.append(1.0 - float(intermediate_result.fun)),
    )
    stream.write("\n")
    return result.x, 1.0 - float(result.fun), history, int(result.nfev)
