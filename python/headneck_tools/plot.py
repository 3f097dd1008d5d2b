"""The biomechanist's overview figure of one run."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

G = 9.80665

# (title, y label, [(column, scale, legend)])
PANELS = [
    ("Head angle", "deg (extension +)", [("head.angleRelT1", np.degrees(1), "relative to T1"), ("head.angle", np.degrees(1), "relative to sled")]),
    ("OC displacement relative to T1", "mm", [("OC.xRelT1", 1e3, "x (retraction < 0)"), ("OC.zRelT1", 1e3, "z")]),
    ("Head CG acceleration (head frame)", "g", [("head.ax", 1 / G, "ax"), ("head.az", 1 / G, "az")]),
    ("Upper neck forces (C1 on head)", "N", [("upperNeck.Fx", 1, "Fx (anterior +)"), ("upperNeck.Fz", 1, "Fz (tension +)")]),
    ("Upper neck moment", "N·m (My > 0: flexion loading)", [("upperNeck.My", 1, "My")]),
    ("Lower neck forces (T1 on C7)", "N", [("lowerNeck.Fx", 1, "Fx (anterior +)"), ("lowerNeck.Fz", 1, "Fz (tension +)")]),
    ("Lower neck moment", "N·m", [("lowerNeck.My", 1, "My")]),
    ("Joint damping coefficient", "N·m·s/rad", [("damping.coefficient", 1, "c(t)")]),
    ("NIC", "m²/s²", [("NIC", 1, "NIC(t)"), ("NICmax", 1, "NICmax")]),
]


def overview(result, path, title):
    fig, axes = plt.subplots(3, 3, figsize=(15, 11), sharex=True)
    t_ms = result["time"] * 1e3
    for ax, (name, ylabel, curves) in zip(axes.flat, PANELS):
        for column, scale, label in curves:
            ax.plot(t_ms, result[column] * scale, label=label)
        ax.set_title(name)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    for ax in axes[-1]:
        ax.set_xlabel("time (ms)")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
