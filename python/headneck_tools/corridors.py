"""Response corridors in the long CSV format of data/stemper2004 (dataset, quantity, curve_type,
point_index, time_ms, value, unit): closed corridor polygons and average curves."""

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np


@dataclass
class Corridor:
    """One channel's corridor: two bounds on a common time grid (s), in the file's unit."""
    quantity: str
    unit: str
    time: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    average_time: np.ndarray = None
    average: np.ndarray = None

    @property
    def midline(self):
        return 0.5 * (self.lower + self.upper)

    @property
    def span(self):
        return float(self.time[0]), float(self.time[-1])

    def inside_fraction(self, t, values):
        """Fraction of the corridor's time span where `values` (sampled at `t`) lie inside it."""
        v = np.interp(self.time, t, values)
        return float(np.mean((v >= self.lower) & (v <= self.upper)))


def _bound(points):
    points = sorted(points)  # digitized outlines step back in time by a hair here and there
    return np.array([p[0] for p in points]), np.array([p[1] for p in points])


def polygon_to_bounds(times_ms, values, samples=1000):
    """A closed outline that runs out along one bound and back along the other: the two bounds
    interpolated on their common time span (s)."""
    times = np.asarray(times_ms, dtype=float) * 1e-3
    values = np.asarray(values, dtype=float)
    turn = int(np.argmax(times))
    t_out, v_out = _bound(zip(times[: turn + 1], values[: turn + 1]))
    t_back, v_back = _bound(zip(times[turn:], values[turn:]))
    start, end = max(t_out[0], t_back[0]), min(t_out[-1], t_back[-1])
    grid = np.linspace(start, end, samples)
    a, b = np.interp(grid, t_out, v_out), np.interp(grid, t_back, v_back)
    return grid, np.minimum(a, b), np.maximum(a, b)


def load(path):
    """{quantity: Corridor} from one corridor CSV."""
    rows = [r for r in csv.DictReader(l for l in Path(path).read_text().splitlines() if l.strip() and not l.startswith("#"))]
    by_kind = {}
    for r in rows:
        by_kind.setdefault((r["quantity"], r["curve_type"]), []).append(r)
    corridors = {}
    for (quantity, kind), points in by_kind.items():
        if kind != "corridor_polygon":
            continue
        points.sort(key=lambda r: int(r["point_index"]))
        t, lower, upper = polygon_to_bounds([float(r["time_ms"]) for r in points], [float(r["value"]) for r in points])
        corridors[quantity] = Corridor(quantity, points[0]["unit"], t, lower, upper)
    for (quantity, kind), points in by_kind.items():
        if kind == "average_curve" and quantity in corridors:
            points.sort(key=lambda r: int(r["point_index"]))
            corridors[quantity].average_time = np.array([float(r["time_ms"]) for r in points]) * 1e-3
            corridors[quantity].average = np.array([float(r["value"]) for r in points])
    return corridors
