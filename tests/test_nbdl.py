"""The NBDL 15 g frontal case (issue 15): the frames read from the data, the T1 processing, the
scores of the shipped volunteer configuration and of the case's [before] configuration against
docs/validation/, and issue 15's aims; those the shipped defaults miss are strict xfails, so a
test fails as soon as a claim changes."""

import json

import numpy as np
import pytest

from conftest import ROOT
from doc_figures import check
from headneck_tools import cases, nbdl, subjects

CASE = ROOT / "validation" / "nbdl.toml"
SCORES = ROOT / "docs" / "validation" / "nbdl-15-g-frontal-scores.json"
WINDOW = (0.0, 0.250)


@pytest.fixture(scope="module")
def tables():
    return nbdl.subjects()


def test_the_displacements_are_the_double_integrals_of_the_accelerations(tables):
    """The reading of docs/validation ("NBDL: frames and signs"): head CG displacements are the
    double integral of head minus T1 acceleration in one laboratory frame; T1 z likewise. The
    measured worst is 0.2 mm at 150 ms (scripts/check_nbdl_frames.py): 0.5 mm leaves room for
    the trapezoidal rule, not for another frame (a head frame turning 80° is off by metres)."""
    worst = 0.0
    for s in tables:
        inside = s.time <= WINDOW[1]
        integral = {c: 1e3 * nbdl.integrate_twice(s.time, nbdl.G * s[c]) for c in ("T1_z_accel", "head_x_accel", "head_z_accel")}
        T1_x = 1e3 * nbdl.integrate_twice(s.time, nbdl.G * s["T1_x_accel"])
        errors = [s["head_x_disp"] - (integral["head_x_accel"] - T1_x), s["head_z_disp"] - (integral["head_z_accel"] - integral["T1_z_accel"]),
                  s["T1_z_disp"] - integral["T1_z_accel"]]
        worst = max(worst, max(np.max(np.abs(e[inside])) for e in errors))
        # T1 x displacement is not T1's own double integral: it moves with the sled.
        assert np.max(np.abs(s["T1_x_disp"] - T1_x)) > 300
        # x forward: the sled decelerates; the head drops relative to T1 in flexion (z up).
        assert np.trapezoid(s["T1_x_accel"], s.time) < 0 and s["head_z_disp"].min() < -100 and s["head_y_rot"].max() > 60
    print(f"largest difference between displacement and double integral over 0-250 ms: {worst:.2f} mm")
    assert worst < 0.5


def test_the_head_rotation_is_the_double_integral_of_its_angular_acceleration(tables):
    """Degrees and rad/s², same sign (flexion +): within 1.5° up to 150 ms (measured worst 0.82°);
    the integral drifts later (up to 7.6° by 250 ms), as integrated signals do."""
    worst = 0.0
    for s in tables:
        inside = s.time <= 0.150
        rotation = np.degrees(nbdl.integrate_twice(s.time, s["head_y_rot_accel"]))
        worst = max(worst, float(np.max(np.abs(rotation - s["head_y_rot"])[inside])))
    print(f"head rotation against the double integral of its angular acceleration, 0-150 ms: {worst:.2f} deg")
    assert worst < 1.5


def test_t1_alpha_integrates_back_to_the_measured_rotation():
    """The case's T1.alpha (CFC 60 rotation differentiated twice) integrated twice is the measured
    T1 rotation within 0.5° (issue 15; measured worst 0.04°), the filter's smoothing included."""
    case = cases.load(CASE, require_corridors=False)
    worst = 0.0
    for path in case.subjects:
        table = cases.read_subject(case, path)
        signals, _ = subjects.input_signals(case, table)
        back = np.degrees(nbdl.integrate_twice(table.time, signals["T1.alpha"]))
        worst = max(worst, float(np.max(np.abs(back + table["T1_y_rot"]))))  # extension + against flexion +
    print(f"largest difference between the integrated T1.alpha and the measured T1 rotation: {worst:.3f} deg")
    assert worst < 0.5


def test_the_cfc_60_filter_passes_slow_motion_and_stops_fast():
    """pyisomme's CFC 60 (ISO 6487): flat at 10 Hz, strongly attenuating at 400 Hz."""
    t = np.arange(0, 0.5, 5e-4)
    slow, fast = np.sin(2 * np.pi * 10 * t), np.sin(2 * np.pi * 400 * t)
    middle = slice(200, 800)
    assert np.max(np.abs(nbdl.cfc(t, slow)[middle] - slow[middle])) < 0.02
    assert np.max(np.abs(nbdl.cfc(t, fast)[middle])) < 0.05


@pytest.fixture(scope="module")
def shipped(fmu_path):
    """The shipped volunteer configuration on the NBDL case, as scripts/validate.py runs it."""
    case = cases.load(CASE, fmu_path)
    scores, _ = subjects.score(case, fmu=fmu_path, corridors=nbdl.read_corridors(case.corridors))
    return case, scores


@pytest.fixture(scope="module")
def before(fmu_path):
    """The case's [before] configuration: the defaults before the subaxial flexion weight."""
    case = cases.load(CASE, fmu_path).as_before()
    scores, _ = subjects.score(case, fmu=fmu_path)
    return case, scores


def test_the_reported_scores_are_the_fmus(shipped, before):
    claimed = json.loads(SCORES.read_text())
    for configuration, (case, scores), report in (("shipped", shipped, claimed), ("before", before, claimed["before"])):
        for c in case.channels:
            print(f"{configuration}, {c}: mean ISO {scores['mean'][c]:.3f} (report {report['mean'][c]:.3f}), "
                  f"worst {scores['worst'][c][0]:.3f} ({scores['worst'][c][1]})")
            assert abs(scores["mean"][c] - report["mean"][c]) <= 0.002
        assert scores["rom_exceeded"] == report["rom_exceeded"]
    case, scores = shipped
    for c in case.channels:
        assert abs(scores["average"][c]["iso18571"]["overall"] - claimed["average"][c]["iso18571"]["overall"]) <= 0.002


def _quote_figures(configuration, case, scores):
    """The README's NBDL sentence of one configuration ("shipped" or "before")."""
    m = scores["mean"]
    p = subjects.peak_figures(case, scores)
    exceeded = sum(scores["rom_exceeded"].values())
    sentence = (configuration + r": ISO/TS 18571 {n} on head rotation relative to T1 \(aim 0.85\), {n} / {n} on the head "
                r"CG's x / z displacement relative to T1 \(aim 0.80\), {n} / {n} / {n} on its x, z and angular accelerations "
                r"\(aim 0.70\); peak head flexion relative to T1 \+?{n}° from the subjects' on average \(mean absolute error {n}°\), "
                r"`ROM.exceeded` in {n} of the {n}")
    check("README.md", sentence.replace(" ", r"\s+"),
          m["head_rot_rel_T1"], m["head_x_rel_T1"], m["head_z_rel_T1"], m["head_x_accel"], m["head_z_accel"], m["head_alpha"],
          p["bias"], p["mean_abs_error"], exceeded, len(scores["rom_exceeded"]))


def test_the_readme_quotes_the_shipped_and_before_figures(shipped, before):
    _quote_figures("shipped", *shipped)
    _quote_figures("before", *before)


def test_the_readme_quotes_the_timing(shipped, before):
    """The peak's timing and the head's return at the window's end (README; docs/model.md's
    "Muscle damping from the volunteers" table has them for every configuration)."""
    p, b = (subjects.peak_figures(*c) for c in (shipped, before))
    model_end, subjects_end = p["window_end_means"]
    print(f"peak time difference {p['time_bias_ms']:+.1f} ms (before {b['time_bias_ms']:+.1f} ms); at 250 ms "
          f"{model_end:.1f} deg (before {b['window_end_means'][0]:.1f}), the subjects {subjects_end:.1f}")
    check("README.md", r"the peak comes {n} ms from the subjects' on average, and the head returns sooner\s+"
          r"\({n}° at 250 ms against their {n}°\)", abs(p["time_bias_ms"]), model_end, subjects_end)


def _mean(shipped, channels):
    case, scores = shipped
    return {c: scores["mean"][c] for c in channels}


MISSED = pytest.mark.xfail(strict=True, reason="issue 15: the shipped volunteer configuration misses this aim (docs/validation/README.md)")


@MISSED
def test_aim_head_rotation_relative_to_t1(shipped):
    got = _mean(shipped, ["head_rot_rel_T1"])
    print(got)
    assert got["head_rot_rel_T1"] >= 0.85


@MISSED
def test_aim_head_x_displacement_relative_to_t1(shipped):
    got = _mean(shipped, ["head_x_rel_T1"])
    print(got)
    assert got["head_x_rel_T1"] >= 0.80


@MISSED
def test_aim_head_z_displacement_relative_to_t1(shipped):
    """Met before the subaxial flexion weight (0.805), missed with it (docs/validation/README.md)."""
    got = _mean(shipped, ["head_z_rel_T1"])
    print(got)
    assert got["head_z_rel_T1"] >= 0.80


@MISSED
def test_aim_head_z_and_angular_accelerations(shipped):
    got = _mean(shipped, ["head_z_accel", "head_alpha"])
    print(got)
    assert min(got.values()) >= 0.70


def test_aim_head_x_acceleration_is_met(shipped):
    got = _mean(shipped, ["head_x_accel"])
    print(got)
    assert got["head_x_accel"] >= 0.70


def test_aim_peak_flexion_bias_is_met(shipped):
    case, scores = shipped
    p = subjects.peak_figures(case, scores)
    print(f"peak head flexion relative to T1: bias {p['bias']:+.1f} deg")
    assert abs(p["bias"]) <= case.aims["peak_bias"]


@MISSED
def test_aim_peak_flexion_mean_absolute_error(shipped):
    case, scores = shipped
    p = subjects.peak_figures(case, scores)
    print(f"peak head flexion relative to T1: mean absolute error {p['mean_abs_error']:.1f} deg")
    assert p["mean_abs_error"] <= case.aims["peak_mean_abs_error"]


def test_aim_rom_exceeded_in_at_most_one_subject_is_met(shipped):
    case, scores = shipped
    exceeded = sum(scores["rom_exceeded"].values())
    print(f"ROM.exceeded in {exceeded} of {len(scores['rom_exceeded'])}")
    assert exceeded <= case.aims["rom_exceeded_at_most"]


SUBAXIAL = ROOT / "docs" / "validation" / "calibration-subaxial.json"


# The release that shipped the subaxial weight alone (main at 18d2729) had the damping peak
# scripts/estimate_peak_damping.py derived on its law.
ESTIMATED_PEAK = 9.371


def weight_alone():
    """The release with the subaxial weight alone: its factor, its estimated damping peak."""
    factor = json.loads(SUBAXIAL.read_text())["result"]["start_values"]["stiffness.flexion.subaxialFactor"]
    return {"stiffness.flexion.subaxialFactor": factor, "damping.peak": ESTIMATED_PEAK}


@pytest.mark.parametrize("configuration", ["the defaults before", "the weight alone", "the whole result"])
def test_the_subaxial_calibration_meets_the_frontal_peak_aims(fmu_path, configuration):
    """docs/model.md, "Flexion distributed along the neck": the calibration that frees the subaxial
    joints' flexion weight (with the end-range zone and the tone) on Stemper and four NBDL subjects,
    with the estimated damping peak of then. Its weight alone and its whole result, over all seven
    subjects each driven by its own T1, meet the peak flexion bias and ROM.exceeded aims, which the
    defaults before the weight did not; the Stemper headline ratings and the mean absolute error
    are reported (the docs quote them all)."""
    from dataclasses import replace
    from headneck_tools import validation
    fitted = dict(json.loads(SUBAXIAL.read_text())["result"]["start_values"], **{"damping.peak": ESTIMATED_PEAK})
    case = cases.load(CASE, fmu_path)
    values = {"the defaults before": case.before.start_values, "the weight alone": weight_alone()}.get(configuration, fitted)
    case = replace(case, start_values=dict(case.start_values, **values))
    scores, _ = subjects.score(case, fmu=fmu_path, iso=False)
    p = subjects.peak_figures(case, scores)
    exceeded = sum(scores["rom_exceeded"].values())
    stemper, _ = validation.score_all(dict(validation.cadaver_start_values(), **values), fmu=fmu_path)
    angle = [stemper[c]["head_rel_T1_angle"]["iso18571"]["overall"] for c in stemper]
    retraction = [stemper[c]["head_rel_T1_retraction_x"]["iso18571"]["overall"] for c in stemper]
    print(f"{configuration}: NBDL peak flexion bias {p['bias']:+.1f} deg, mean absolute error {p['mean_abs_error']:.1f} deg, "
          f"ROM.exceeded {exceeded} of {len(scores['rom_exceeded'])}; Stemper head angle {angle[0]:.3f} / {angle[1]:.3f}, "
          f"retraction {retraction[0]:.3f} / {retraction[1]:.3f}")
    check("docs/model.md", rf"(?m)^\| {configuration}[^|]*\| {{n}} / {{n}} \| {{n}} / {{n}} \| \+?{{n}}°, {{n}}°, {{n}} of 7 \|$",
          angle[0], angle[1], retraction[0], retraction[1], p["bias"], p["mean_abs_error"], exceeded)
    if configuration == "the defaults before":
        check("README.md", r"for a rear-impact head angle of {n} / {n} and retraction {n} / {n}", *angle, *retraction)
    met = abs(p["bias"]) <= case.aims["peak_bias"] and exceeded <= case.aims["rom_exceeded_at_most"]
    assert met == (configuration != "the defaults before")


MUSCLE = ROOT / "docs" / "validation" / "calibration-muscle.json"


def rear_muscle_reduction(fmu_path, values):
    """The default pulse's peak head rotation relative to T1 over 0-150 ms (deg), and how much less
    it is than without the reflex phase (damping.peak = damping.passive): the measure of
    scripts/estimate_peak_damping.py, whose literature value is 30-35 %."""
    from headneck_tools.fmu import simulate
    from headneck_tools.volunteer import start_value

    def peak(extra):
        r = simulate(fmu_path, start_values=dict(values, **extra), stop_time=0.150)
        return float(np.degrees(np.max(r["head.angleRelT1"])))

    with_reflex = peak({})
    relaxed = peak({"damping.peak": start_value(fmu_path, "damping.passive", values)})
    return with_reflex, 1.0 - with_reflex / relaxed


def muscle_configuration(case, configuration):
    """The start values of a row of the docs' table: the case's [before], the FMU's defaults, the
    calibration's result or its front's 4th point (the weight and the damping peak alone)."""
    record = json.loads(MUSCLE.read_text())
    fitted = {"the calibration's best": record["result"]["start_values"],
              "front 4": record["front"][3]["start_values"] if len(record["front"]) > 3 else {}}
    if configuration in fitted:
        return {name: fitted[configuration][name] for name in ("stiffness.flexion.subaxialFactor", "damping.peak")}
    return {"the defaults before": case.before.start_values, "the weight alone": weight_alone()}[configuration]


@pytest.mark.parametrize("configuration", ["the defaults before", "the weight alone", "the calibration's best", "front 4"])
def test_the_muscle_calibration_figures(fmu_path, configuration):
    """docs/model.md, "Muscle damping from the volunteers": the calibration of the active damping
    peak with the subaxial flexion weight on Stemper and four NBDL subjects. Over all seven
    subjects, each driven by its own T1: the peak figures, its timing, the head rotation at 250 ms,
    the rotation's ISO/TS 18571; the Stemper headline ratings; on the default rear pulse, the peak
    and the reflex's reduction of it. The docs' table quotes them all; the weight alone and front 4
    (the shipped defaults) meet the bias and ROM aims, the calibration's best and the defaults
    before do not."""
    from dataclasses import replace
    from headneck_tools import validation
    from headneck_tools.subjects import iso18571
    case = cases.load(CASE, fmu_path)
    values = muscle_configuration(case, configuration)
    case = replace(case, start_values=dict(case.start_values, **values))
    scores, runs = subjects.score(case, fmu=fmu_path, iso=False)
    p = subjects.peak_figures(case, scores)
    exceeded = sum(scores["rom_exceeded"].values())
    channel = "head_rot_rel_T1"
    rotation_iso = float(np.mean([iso18571(data["time"], data[channel], model["time"], model[channel], case.window)["overall"]
                                  for data, model in runs["subjects"].values()]))
    stemper, _ = validation.score_all(dict(validation.cadaver_start_values(), **values), fmu=fmu_path)
    angle = [stemper[c]["head_rel_T1_angle"]["iso18571"]["overall"] for c in stemper]
    retraction = [stemper[c]["head_rel_T1_retraction_x"]["iso18571"]["overall"] for c in stemper]
    rear_peak, reduction = rear_muscle_reduction(fmu_path, values)
    model_end, subjects_end = p["window_end_means"]
    print(f"{configuration}: Stemper head angle {angle[0]:.3f} / {angle[1]:.3f}, retraction {retraction[0]:.3f} / "
          f"{retraction[1]:.3f}; NBDL bias {p['bias']:+.1f} deg, MAE {p['mean_abs_error']:.1f} deg, ROM.exceeded "
          f"{exceeded} of 7, peak {p['time_bias_ms']:+.0f} ms against the subjects', at 250 ms {model_end:.0f} deg "
          f"(subjects {subjects_end:.0f}), rotation ISO {rotation_iso:.3f}; rear default pulse peak {rear_peak:.1f} deg, "
          f"{100 * reduction:.0f} % below the relaxed neck's")
    check("docs/model.md", rf"\| {configuration}[^|]*\| {{n}} / {{n}} \| {{n}} / {{n}} \| \+?{{n}}°, {{n}}°, {{n}} of 7 \| "
          rf"\+?{{n}} ms, {{n}}° \| {{n}} \| {{n}}°, {{n}} % \|",
          angle[0], angle[1], retraction[0], retraction[1], p["bias"], p["mean_abs_error"], exceeded,
          p["time_bias_ms"], model_end, rotation_iso, rear_peak, 100 * reduction)
    met = abs(p["bias"]) <= case.aims["peak_bias"] and exceeded <= case.aims["rom_exceeded_at_most"]
    assert met == (configuration in ("the weight alone", "front 4"))
