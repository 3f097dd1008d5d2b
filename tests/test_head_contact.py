"""Head contact (docs/model.md, "Head contact") through the C ABI as a seat model's master would
drive it: the force on the head is carried by the neck, the contact point's outputs are its
motion, the contact times latch, Model Exchange and saved states keep the force."""

import ctypes as C
import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from headneck_tools import fmu as tools
from doc_figures import check
from fmi2_abi import OK, reals, vrs

MODEL_MD = "docs/model.md"

HEAD_MASS = 4.6  # kg, the head of Table 3 (Himmetoglu et al. 2007)
HEAD_INERTIA = 0.0240  # kg·m², about its CG, Table 3
CHAIN_MASS = 6.23  # kg, head + C1…C7 of Table 3
HEAD_CG = (0.027, 0.043)  # m, head frame from the OC, Table 3
SETTLE = 10000  # 1 ms steps before the neck is at rest: its slowest modes take seconds


def head_frame_to_sled(angle, v):
    """A head-frame vector in the sled frame, for a head rotated `angle` (extension +)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def flexion_moment(r, f):
    """Planar moment of force f at lever r (sled frame), flexion + (the head pitching forward)."""
    return r[1] * f[0] - r[0] * f[1]


@pytest.mark.parametrize("force", [(30.0, 0.0), (20.0, -15.0)])
def test_a_constant_force_on_the_head_at_rest_is_carried_by_the_upper_neck(slave, force):
    """The loads against Newton and Euler written here on the paper's data (Table 3): on the head
    alone at every 100th step while the push sets the neck moving (the upper neck balances the
    force, the weight and the head's inertia: exact, to roundoff), and on the whole chain at rest
    after 10 s (the lower neck carries the force and the chain's weight)."""
    s = slave
    s.start({"pulse": 0})  # T1 fixed: the sled frame is inertial
    assert s.set("head.contact.Fx", force[0]) == OK and s.set("head.contact.Fz", force[1]) == OK
    names = ["head.angle", "head.omega", "head.alpha", "head.ax", "head.az", "upperNeck.Fx", "upperNeck.Fz", "upperNeck.My",
             "lowerNeck.Fx", "lowerNeck.Fz", "head.contact.px", "head.contact.pz", "gravity", "T1.angle"]
    f = np.array(force)
    upper_errors = []
    for i in range(SETTLE):
        assert s.step(i * 1e-3, 1e-3) == OK, s.log_text()
        if (i + 1) % 100:
            continue
        v = dict(zip(names, s.get(*names)))
        weight = np.array([0.0, -v["gravity"] * HEAD_MASS])
        theta = v["head.angle"]
        x_axis, z_axis = head_frame_to_sled(theta, (1, 0)), head_frame_to_sled(theta, (0, 1))
        accel = v["head.ax"] * x_axis + v["head.az"] * z_axis  # of the head CG, sled frame
        # Newton: C1's force on the head, the contact force and the weight accelerate the head.
        neck = HEAD_MASS * accel - (f + weight)
        expected_upper = np.array([neck @ x_axis, -(neck @ z_axis)])  # Fz: tension +
        upper = np.array([v["upperNeck.Fx"], v["upperNeck.Fz"]])
        # Euler about the OC: My (the neck's moment on the head, extension +) with the moments of
        # the force and the weight gives I·alpha plus the moment of m·a at the CG.
        point = head_frame_to_sled(theta, (v["head.contact.px"], v["head.contact.pz"]))
        cg = head_frame_to_sled(theta, HEAD_CG)
        expected_my = (HEAD_INERTIA * v["head.alpha"] - flexion_moment(cg, HEAD_MASS * accel)
                       + flexion_moment(point, f) + flexion_moment(cg, weight))
        upper_errors.append(max(np.linalg.norm(upper - expected_upper) / np.linalg.norm(expected_upper),
                                abs(v["upperNeck.My"] - expected_my) / abs(expected_my)))
    # Lower neck (T1 frame = sled frame at T1.angle 0): at rest, the force and the whole chain's
    # weight. Not quite at rest after 10 s: the residual accelerations of the chain's bodies add
    # their m·a, at most about the chain's mass times the head's acceleration (the head moves
    # most and carries 74 % of the mass), so the bound is twice that, relative to the load.
    assert v["T1.angle"] == 0.0
    chain = -(f + np.array([0.0, -v["gravity"] * CHAIN_MASS]))
    expected_lower = np.array([chain[0], -chain[1]])
    lower = np.array([v["lowerNeck.Fx"], v["lowerNeck.Fz"]])
    lower_error = np.linalg.norm(lower - expected_lower) / np.linalg.norm(expected_lower)
    residual = 2 * CHAIN_MASS * math.hypot(v["head.ax"], v["head.az"]) / np.linalg.norm(expected_lower)
    print(f"F = {force} N: upper neck against Newton-Euler on the head at {len(upper_errors)} points over "
          f"{SETTLE / 1000:.0f} s: worst {max(upper_errors):.1e}; at rest after {SETTLE / 1000:.0f} s (head "
          f"{math.degrees(theta):.2f} deg, omega {v['head.omega']:.1e} rad/s, ax {v['head.ax']:.1e} m/s2): lower neck "
          f"({lower[0]:.2f}, {lower[1]:.2f}) vs ({expected_lower[0]:.2f}, {expected_lower[1]:.2f}) N: {lower_error:.2e} "
          f"(residual-motion bound {residual:.1e})")
    # Roundoff only: loads of ~100 N from a recursion over 8 bodies, each sum ~1e-16 relative.
    assert max(upper_errors) < 1e-12
    assert lower_error < residual
    if force == (30.0, 0.0):
        check(MODEL_MD, r"to roundoff, {n} at worst over 100 points", max(upper_errors))
        check(MODEL_MD, r"carries the force and the chain's weight to {n}, the share", lower_error)


def half_sine(t, start, duration, peak):
    return peak * math.sin(math.pi * (t - start) / duration) if start <= t <= start + duration else 0.0


def run_with_pushes(s, h, stop=0.3):
    """The default pulse with two pushes on the head (200 N for 100 ms from 50 ms, 50 N for 20 ms
    from 200 ms), given as values and first derivatives at communication step h."""
    s.start()
    names = ["head.contact.x", "head.contact.z", "head.contact.vx", "head.contact.vz", "head.x", "head.z",
             "head.angle", "head.contact.tStart", "head.contact.tEnd"]
    fx = lambda t: half_sine(t, 0.05, 0.1, 200.0) + half_sine(t, 0.2, 0.02, 50.0)
    rows = [s.get(*names)]
    n = int(round(stop / h))
    for i in range(n):
        t = i * h
        assert s.set("head.contact.Fx", fx(t)) == OK
        assert s.lib.fmi2SetRealInputDerivatives(s.c, vrs(s.vr["head.contact.Fx"]), 1, (C.c_int * 1)(1),
                                                 reals((fx(t + h) - fx(t)) / h)) == OK
        assert s.step(t, h) == OK, s.log_text()
        rows.append(s.get(*names))
    return np.arange(n + 1) * h, {k: np.array(c) for k, c in zip(names, zip(*rows))}


def test_contact_point_outputs_are_its_motion_and_the_contact_times_latch(slave):
    t, r = run_with_pushes(slave, 1e-4)
    h = t[1] - t[0]
    # Velocities against central differences of the displacements (T1 moves with the pulse), their
    # leading error h²/6 of the third derivative (the velocity's second difference over 6) taken off.
    errors = {}
    for x, v in (("head.contact.x", "head.contact.vx"), ("head.contact.z", "head.contact.vz")):
        fd = (r[x][2:] - r[x][:-2]) / (2 * h) - (r[v][2:] - 2 * r[v][1:-1] + r[v][:-2]) / 6
        errors[v] = np.max(np.abs(r[v][1:-1] - fd)) / np.max(np.abs(r[v]))
    # The point is fixed to the head: its offset from the head CG turns with the head.
    px, pz = slave.get("head.contact.px", "head.contact.pz")
    d0 = np.array([px - HEAD_CG[0], pz - HEAD_CG[1]])
    offset = np.array([d0 + np.array([r["head.contact.x"][i] - r["head.x"][i], r["head.contact.z"][i] - r["head.z"][i]])
                       for i in range(len(t))])
    rigid = max(np.max(np.abs(np.linalg.norm(offset, axis=1) - np.linalg.norm(d0))),
                max(np.linalg.norm(offset[i] - head_frame_to_sled(r["head.angle"][i], d0)) for i in range(0, len(t), 100)))
    start_expected = 0.05 + 0.1 * math.asin(5.0 / 200.0) / math.pi  # |F| reaches the 5 N threshold
    end_expected = 0.15 - 0.1 * math.asin(5.0 / 200.0) / math.pi
    before = r["head.contact.tStart"][t < 0.05]
    during = r["head.contact.tEnd"][(t > 0.06) & (t < 0.14)]
    print(f"0.1 ms steps: |v - central difference| / peak v: {errors}; contact point off the rigid head by {rigid:.1e} m; "
          f"peak displacement x {np.max(np.abs(r['head.contact.x'])) * 1e3:.1f} mm; tStart {r['head.contact.tStart'][-1] * 1e3:.3f} ms "
          f"(threshold crossing {start_expected * 1e3:.3f}), tEnd {r['head.contact.tEnd'][-1] * 1e3:.3f} ms ({end_expected * 1e3:.3f})")
    # With the h²/6 term taken off, what is left is of order h⁴ (measured 1.6e-6 on head.contact.vz,
    # whose motion is the smaller: the larger relative error; 1.6e-4 without the correction).
    assert max(errors.values()) < 1e-5
    # A rigid offset of ~0.1 m rotated by the head: roundoff of the sled-frame positions (~0.6 m).
    assert rigid < 1e-15
    check(MODEL_MD, r"equal central differences of `head.contact.x/z` \(their h²/6 error taken off\) to {n} of their peak", max(errors.values()))
    check(MODEL_MD, r"the point stays fixed to\nthe head to {n} m", rigid)
    assert r["head.contact.x"][0] == 0.0 and r["head.contact.z"][0] == 0.0
    assert np.all(before == -1.0) and np.all(during == -1.0)
    # The threshold crossings, interpolated between accepted points (the force is linear between
    # communication points: the chord of the sine is 1e-9 s off here).
    assert abs(r["head.contact.tStart"][-1] - start_expected) <= 1e-6
    assert abs(r["head.contact.tEnd"][-1] - end_expected) <= 1e-6
    # The second push (200-220 ms) changes neither.
    assert np.all(r["head.contact.tEnd"][t > 0.16] == r["head.contact.tEnd"][-1])


def test_saved_states_keep_the_force_and_the_contact_times(slave):
    s = slave
    s.start()
    assert s.set("head.contact.Fx", 150.0) == OK
    assert s.lib.fmi2SetRealInputDerivatives(s.c, vrs(s.vr["head.contact.Fx"]), 1, (C.c_int * 1)(1), reals(-1000.0)) == OK
    for i in range(100):
        assert s.step(i * 1e-3, 1e-3) == OK
    s.state = state = C.c_void_p()
    assert s.lib.fmi2GetFMUstate(s.c, C.byref(state)) == OK
    runs = []
    for _ in range(2):
        for i in range(100, 200):
            assert s.step(i * 1e-3, 1e-3) == OK
        runs.append(s.outputs())
        assert s.lib.fmi2SetFMUstate(s.c, state) == OK
    start, end = s.get("head.contact.tStart", "head.contact.tEnd")
    for i in range(100, 200):
        assert s.step(i * 1e-3, 1e-3) == OK
    rerun_start, rerun_end = s.get("head.contact.tStart", "head.contact.tEnd")
    print(f"restored at 0.1 s: tStart {start} s, tEnd {end} s; rerun to 0.2 s: tStart {rerun_start} s, tEnd {rerun_end} s; "
          f"the rerun equals the first bitwise: {runs[0] == runs[1]}")
    assert runs[0] == runs[1]
    assert (start, end) == (0.0, -1.0)
    assert rerun_start == 0.0 and 0.145 <= rerun_end <= 0.1451  # 150 N falling at 1000 N/s is 5 N at 0.145 s
    assert s.lib.fmi2Reset(s.c) == OK
    s.start()
    assert s.get("head.contact.Fx", "head.contact.tStart") == [0.0, -1.0]


def test_model_exchange_applies_the_force_as_co_simulation_does(fmu_path):
    t = np.linspace(0.0, 0.3, 3001)
    signal = tools.input_signal(t, contact_fx=np.array([half_sine(ti, 0.05, 0.1, 200.0) for ti in t]))
    outputs = ["head.angleRelT1", "head.contact.x", "upperNeck.Fx", "head.contact.tStart"]
    kw = dict(input=signal, output=outputs, output_interval=1e-4, stop_time=0.3)
    me = simulate_fmu(str(fmu_path), fmi_type="ModelExchange", **kw)
    cs = simulate_fmu(str(fmu_path), fmi_type="CoSimulation", **kw)
    # ME's result also has rows at the time events (pulse samples): compare on CS's grid.
    diff = {n: np.max(np.abs(np.interp(cs["time"], me["time"], me[n]) - cs[n])) / np.max(np.abs(cs[n])) for n in outputs[:3]}
    base = simulate_fmu(str(fmu_path), output=outputs[:1], stop_time=0.3, output_interval=1e-4)
    pushed = np.max(np.abs(cs["head.angleRelT1"])) / np.max(np.abs(base["head.angleRelT1"]))
    print(f"200 N push on the head: ME (CVode) vs CS, difference / peak {diff}; peak head rotation {pushed:.2f} x without it; "
          f"tStart ME {me['head.contact.tStart'][-1] * 1e3:.2f} ms, CS {cs['head.contact.tStart'][-1] * 1e3:.2f} ms")
    # fmpy holds the CS input over each 0.1 ms step while CVode sees it interpolated: a lag of
    # half a step of a force rising 200 N in 50 ms; 2e-3 is 2.3x the measured 8.8e-4.
    assert max(diff.values()) < 2e-3
    assert pushed < 1.0  # pushing the head forward lowers its rearward rotation
    check(MODEL_MD, r"Co-Simulation agree to {n} of peak", max(diff.values()))
    check(MODEL_MD, r"lowers the peak head rotation relative to T1 to {n} of the run without it", pushed)
    assert abs(me["head.contact.tStart"][-1] - cs["head.contact.tStart"][-1]) < 2e-4
