"""Writing simulation results and summarizing their peaks."""

import csv

import numpy as np

NKM = ["Nkm.NFA", "Nkm.NFP", "Nkm.NEA", "Nkm.NEP"]


def write_csv(result, path):
    """All columns of a structured result array, with a header row, SI units."""
    names = result.dtype.names
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(names)
        for row in result:
            writer.writerow([repr(float(row[n])) for n in names])


def peak(result, name):
    """(value, time) of the largest magnitude of a channel."""
    i = int(np.argmax(np.abs(result[name])))
    return float(result[name][i]), float(result["time"][i])


def summary(result, channels):
    """Printable lines: each channel's peak with its time, then the final criteria."""
    lines = []
    for name in channels:
        value, time = peak(result, name)
        lines.append(f"{name:22s} peak {value: .6g} at {time * 1e3:7.2f} ms")
    last = result[-1]
    lines.append(f"{'NICmax':22s} {float(last['NICmax']):.4g} m^2/s^2")
    for name in NKM:
        lines.append(f"{name:22s} {float(last[name]):.4g}")
    return lines
