"""Writing simulation results and summarizing their peaks."""

import csv
import math
import re

import numpy as np

from .fmu import pretty_unit

NKM = ["Nkm.NFA", "Nkm.NFP", "Nkm.NEA", "Nkm.NEP"]
ROM = "ROM.exceeded"  # Boolean output, latched: a joint passed its physiological range of motion


def header(name, unit):
    """A CSV column's header: the name with its SI unit in brackets, "head.angleRelT1 [rad]"; a
    column without a unit (a Boolean as 0/1, a count, a status) is its bare name."""
    return f"{name} [{unit}]" if unit else name


def split_header(text):
    """(name, unit or None) of a header written by `header`."""
    match = re.fullmatch(r"(.*) \[(.*)\]", text)
    return (match[1], match[2]) if match else (text, None)


def write_csv(result, path, units):
    """All columns of a structured result array, SI values, one header row whose fields carry
    their units (`header`); `units` maps a column to its SI unit (time is in s; a column not in
    it has no unit)."""
    names = result.dtype.names
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow([header(n, "s" if n == "time" else units.get(n)) for n in names])
        for row in result:
            writer.writerow([repr(float(row[n])) for n in names])


def read_csv(path):
    """A CSV written by write_csv as ({name: float array}, {name: unit or None})."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names, units = zip(*(split_header(h) for h in rows[0]))
    values = np.array(rows[1:], dtype=float).T
    return dict(zip(names, values)), dict(zip(names, units))


def read_rows(path):
    """A table with `name [unit]` headers (a sweep's) as ([{name: cell text}], {name: unit or
    None}): the cells as written, so a failed case's empty cells and its message survive."""
    with open(path, newline="") as f:
        header, *rows = list(csv.reader(f))
    names, units = zip(*(split_header(h) for h in header))
    return [dict(zip(names, row)) for row in rows], dict(zip(names, units))


# The words for a channel's positive and negative sides (docs/model.md's signs), where they have
# a name; any other channel prints its maximum and minimum.
SIDES = {
    "head.angleRelT1": ("extension", "flexion"), "head.angle": ("extension", "flexion"),
    "OC.xRelT1": ("forward", "retraction"), "OC.zRelT1": ("up", "down"),
    "upperNeck.Fx": ("anterior", "posterior"), "upperNeck.Fz": ("tension", "compression"),
    "upperNeck.My": ("flexion", "extension"), "lowerNeck.Fx": ("anterior", "posterior"),
    "lowerNeck.Fz": ("tension", "compression"), "seatback.angle": ("rearward", "forward"),
    # NIC's negative side is the head outrunning T1, not a criterion: only its maximum, as NICmax.
    "NIC": ("max", None),
}


def extremes(time, values):
    """The channel's two signed peaks: ((maximum, its time), (minimum, its time)), each None
    when the channel never lies on that side of zero."""
    def furthest(direction):
        i = int(np.argmax(direction * values))
        return (float(values[i]), float(time[i])) if direction * values[i] > 0 else None
    return furthest(+1), furthest(-1)


def sides(name):
    """The words for the channel's (maximum, minimum): SIDES', else "max" and "min"; None: that
    side is not reported."""
    return SIDES.get(name, ("max", "min"))


def second_difference(t, x):
    """x'' by central second differences on the samples t (uniform or not); NaN at the first and
    last sample, where there is no second difference."""
    a = np.empty_like(x)
    a[1:-1] = 2 * ((x[2:] - x[1:-1]) / (t[2:] - t[1:-1]) - (x[1:-1] - x[:-2]) / (t[1:-1] - t[:-2])) / (t[2:] - t[:-2])
    a[0] = a[-1] = np.nan
    return a


def t1_acceleration(result):
    """T1's x acceleration (m/s^2) as the FMU applied it (built-in pulse plus T1.ax): the
    second difference of the output T1.x, so exact for the piecewise-linear pulse tables
    except within a sample of their corners; NaN at the first and last sample."""
    return second_difference(result["time"], result["T1.x"])


def rom_exceeded_time(result, column=ROM):
    """When ROM.exceeded (its `column` in the result) became true (s); None if it never did. Only
    for FMUs with that output."""
    on = np.flatnonzero(result[column])
    return float(result["time"][on[0]]) if len(on) else None


def quantity(value, unit):
    """A value in its display unit, with the SI value beside it where they differ:
    "55.6 deg (0.970 rad)". `unit` is (SI unit, display unit, factor) of fmu.display_units; a
    dimensionless value ("1") is printed without its unit."""
    si, display, factor = unit
    shown = value * factor
    digits = max(0, 2 - math.floor(math.log10(abs(shown)))) if shown else 0
    text = f"{shown:.{digits}f}" + ("" if display == "1" else f" {pretty_unit(display)}")
    return text if display == si else f"{text} ({value:.3g} {pretty_unit(si)})"


def signed(text):
    """A printed quantity with its sign, "+" too: a peak reads "extension +44.6 deg"."""
    return text if text.startswith("-") else "+" + text


def peaks_line(name, time, values, describe):
    """A summary line: the channel's name and its two signed peaks, each "side " and what
    `describe(side index (0: maximum, 1: minimum), value, time)` says of it; "side none" where the
    channel never reaches that side; a side SIDES leaves out is left out."""
    parts = []
    for index, (side, extreme) in enumerate(zip(sides(name), extremes(time, values))):
        if side is not None:
            parts.append(f"{side} none" if extreme is None else f"{side} {describe(index, *extreme)}")
    return f"{name:22s} " + "; ".join(parts)


def nic_window_note(nic_window):
    """What NICmax is the maximum of, `nic_window` (s) the FMU's NIC.window."""
    return f"(the maximum of NIC over 0-{1e3 * nic_window:.0f} ms, NIC.window)"


def summary(result, channels, units, window, nic_window):
    """Printable lines: each channel's two signed peaks (its maximum, then its minimum, named by
    SIDES) in display units (SI beside) with their times and, when outside the validated `window`
    (validation.Window), why; then the final criteria (NICmax over 0..`nic_window` s, the FMU's
    parameter NIC.window) and, if the FMU has it, ROM.exceeded."""
    end = float(result["time"][-1])

    def described(name):
        def describe(side, value, time):
            last = " (the last sample of the run)" if time == end else ""
            return f"{signed(quantity(value, units[name]))} at {time * 1e3:.0f} ms{last} {window.note(time)}".rstrip()
        return describe

    lines = [peaks_line(name, result["time"], result[name], described(name)) for name in channels]
    last = result[-1]
    lines.append(f"{'NICmax':22s} {quantity(float(last['NICmax']), units['NICmax'])} {nic_window_note(nic_window)}")
    for name in NKM:
        lines.append(f"{name:22s} {float(last[name]):.4g}")
    if ROM in result.dtype.names:
        t = rom_exceeded_time(result)
        lines.append(rom_line(t, "" if t is None else window.note(t)))
    return lines


def rom_line(time, note=""):
    """The printed ROM.exceeded line: `time` (s) it became true, None if it never did."""
    return f"{ROM:22s} " + ("false: every joint stayed within its physiological range of motion" if time is None else
                            f"true from {1e3 * time:.0f} ms: a joint passed its physiological range of motion {note}".rstrip())
