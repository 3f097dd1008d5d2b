"""The main job as a user meets it: scripts/run.sh answers --help and bad arguments before any set-up,
says what the first run installs; scripts/run.py prints peaks in the plot's units and which of them
fall outside the validated window."""

import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

from headneck_tools import fmu as tools, results, validation

from conftest import ROOT


def fresh_clone(tmp_path):
    """The scripts of the project without .venv, target/ or fmu/: what a fresh clone has."""
    for d in ("scripts", "python"):
        shutil.copytree(ROOT / d, tmp_path / d, ignore=shutil.ignore_patterns("__pycache__"))
    for f in ("pyproject.toml", "requirements.lock", "requirements-test.lock"):
        shutil.copy(ROOT / f, tmp_path)
    return tmp_path


@pytest.mark.parametrize("args, code, expected", [(["--help"], 0, "usage: run.py"),
                                                  (["--out", "x", "--bogus"], 2, "unrecognized arguments: --bogus")])
def test_run_sh_answers_before_installing_or_building(tmp_path, args, code, expected):
    clone = fresh_clone(tmp_path)
    done = subprocess.run([str(clone / "scripts" / "run.sh"), *args], capture_output=True, text=True, timeout=60)
    print(done.stdout, done.stderr)
    assert done.returncode == code
    assert expected in done.stdout + done.stderr
    assert not any((clone / d).exists() for d in (".venv", "target", "fmu", "results"))
    if code == 0:
        assert "installs the pinned" in done.stdout and "builds fmu/HeadNeck.fmu" in done.stdout


def backend_entry(lock):
    """The lines of `lock` that pin setuptools, the build backend, with its hashes."""
    lines = lock.read_text().splitlines(keepends=True)
    start = next(i for i, line in enumerate(lines) if line.startswith("setuptools=="))
    end = next(i for i in range(start + 1, len(lines)) if not lines[i].startswith("    --hash"))
    return "".join(lines[start:end])


def test_setup_says_what_it_installs_and_how_long_it_took(tmp_path):
    clone = fresh_clone(tmp_path)
    # Only the build backend's entry of the lock (hashes and all; pip's cache has it after the
    # project's own set-up): the messages, the venv, the stamp and the package install are tested.
    (clone / "requirements.lock").write_text(backend_entry(ROOT / "requirements.lock"))
    done = subprocess.run([str(clone / "scripts" / "setup.sh")], capture_output=True, text=True, timeout=300)
    print(done.stderr)
    assert done.returncode == 0
    assert ("setup: installing the locked Python packages of requirements.lock into .venv "
            "(first run only, about 2 minutes)") in done.stderr
    assert re.search(r"setup: \.venv ready after \d+ s", done.stderr)
    imported = subprocess.run([str(clone / ".venv" / "bin" / "python"), "-c",
                               "import headneck_tools; print(headneck_tools.__file__)"],
                              capture_output=True, text=True, cwd="/", timeout=60)
    assert imported.stdout.strip() == str(clone / "python" / "headneck_tools" / "__init__.py")
    again = subprocess.run([str(clone / "scripts" / "setup.sh")], capture_output=True, text=True, timeout=60)
    assert again.returncode == 0 and again.stderr == ""  # set up once: later runs are quiet
    (clone / "requirements.lock").write_text("# changed\n" + backend_entry(ROOT / "requirements.lock"))
    changed = subprocess.run([str(clone / "scripts" / "setup.sh")], capture_output=True, text=True, timeout=300)
    assert changed.returncode == 0
    assert "a lock file changed since .venv was made: making it afresh" in changed.stderr


def test_setup_refuses_an_unknown_option_before_installing(tmp_path):
    clone = fresh_clone(tmp_path)
    done = subprocess.run([str(clone / "scripts" / "setup.sh"), "--tests"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2
    assert done.stderr == "setup.sh: unknown option '--tests' (allowed: --test)\n"
    assert not (clone / ".venv").exists()


@pytest.fixture(scope="module")
def main_job(tmp_path_factory):
    out = tmp_path_factory.mktemp("results")
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "run.py"), "--out", str(out)],
                          capture_output=True, text=True, check=True)
    print(done.stdout)
    csv_columns, csv_units = results.read_csv(out / "headneck_default.csv")
    # The summary's lines (indented by two; the criteria block below them by four).
    lines = {line.split()[0]: line for line in done.stdout.splitlines()[2:] if re.match(r"  \S", line)}
    return done.stdout, lines, csv_columns, csv_units


def test_the_csv_header_gives_each_column_s_si_unit(fmu_path, main_job):
    """Every header field is "name [unit]" with the modelDescription's SI unit (angles in rad),
    or the bare name of a column without one; the values are SI: the printed degrees are the
    file's radians."""
    stdout, lines, csv_columns, csv_units = main_job
    declared = tools.si_units(fmu_path)
    print({name: csv_units[name] for name in ("time", "head.angleRelT1", "OC.xRelT1", "NIC", "Nkm.NFA", "ROM.exceeded")})
    assert csv_units == {name: "s" if name == "time" else declared.get(name) for name in csv_columns}
    assert csv_units["head.angleRelT1"] == "rad" and csv_units["ROM.exceeded"] is None
    printed = float(re.search(r"extension \+(\S+) deg", lines["head.angleRelT1"])[1])
    assert printed == pytest.approx(np.degrees(np.max(csv_columns["head.angleRelT1"])), rel=5e-3)


def printed_peaks(line, name, display):
    """{side: (display value, SI value or None, time ms, rest)} of a summary line."""
    peaks = {}
    for part in line.strip()[len(name):].strip().split("; "):
        m = re.fullmatch(rf"(\w+) ([+-]\S+) {re.escape(display)}(?: \((\S+) (\S+)\))? at (\d+) ms(.*)", part)
        assert m, part
        peaks[m[1]] = (float(m[2]), m[3] and float(m[3]), int(m[5]), m[6])
    return peaks


def test_both_signed_peaks_are_printed_in_the_plots_units_with_si_beside_and_their_validity(fmu_path, main_job):
    """Each channel's maximum and minimum, named for the sign convention where it has names, with
    its sign: a run's headline and its rebound are both there, neither hidden by the other."""
    stdout, lines, csv_columns, _ = main_job
    window = validation.validated_window()
    print(f"validated window {window.start}-{window.end} s")
    assert window.describe() in stdout
    t = csv_columns["time"]
    for name, display, factor, sides in [("head.angleRelT1", "deg", np.degrees(1), ("extension", "flexion")),
                                         ("OC.zRelT1", "mm", 1e3, ("up", "down")),
                                         ("head.ax", "g", 1 / 9.80665, ("max", "min")),
                                         ("upperNeck.Fx", "N", 1, ("anterior", "posterior")),
                                         ("upperNeck.My", "N·m", 1, ("flexion", "extension"))]:
        v = csv_columns[name]
        line = lines[name]
        print(line)
        peaks = printed_peaks(line, name, display)
        assert list(peaks) == list(sides)
        for side, i in zip(sides, (int(np.argmax(v)), int(np.argmin(v)))):
            shown, si, at, rest = peaks[side]
            assert shown == pytest.approx(v[i] * factor, rel=5e-3)
            if factor != 1:  # SI beside the display unit
                assert si == pytest.approx(v[i], rel=5e-3)
            assert at == round(t[i] * 1e3)
            outside = f"(after the corridors end at {1e3 * window.end:.0f} ms: not validated)"
            assert (outside in rest) == (t[i] > window.end)
    assert "not validated" in lines["head.angleRelT1"]  # the default experiment runs well beyond the corridors
    # OC never moves forward of its start relative to T1: that side is "none", not "+0 mm".
    assert lines["OC.xRelT1"].split(None, 1)[1].startswith("forward none; retraction -64.0 mm")


def test_nic_prints_its_maximum_and_nicmax_its_window(fmu_path, main_job):
    _, lines, csv_columns, _ = main_job
    print(lines["NIC"], lines["NICmax"], sep="\n")
    nic = csv_columns["NIC"]
    assert lines["NIC"].split(None, 1)[1].startswith(f"max +{np.max(nic):.3g} m²/s² at {1e3 * csv_columns['time'][np.argmax(nic)]:.0f} ms")
    assert "min" not in lines["NIC"]
    assert lines["NICmax"].endswith("(the maximum of NIC over 0-150 ms, NIC.window)")


def test_the_plotted_t1_input_is_the_pulse_table_the_fmu_ships(fmu_path):
    r = tools.simulate(fmu_path)
    t_table, a_table = tools.read_pulse(ROOT / "data" / "stemper2004" / "T1_x_accel_2p58ms.csv")  # the default pulse 2
    error = (results.t1_acceleration(r) - np.interp(r["time"], t_table, a_table, left=0.0, right=0.0))[1:-1]
    print(f"largest difference {np.max(np.abs(error)):.3f} m/s^2 at {r['time'][1 + np.argmax(np.abs(error))]:.3f} s, "
          f"peak of the table {np.max(np.abs(a_table)):.2f} m/s^2")
    assert np.max(np.abs(error)) < 0.02 * np.max(np.abs(a_table))


def test_rom_exceeded_is_printed_with_the_time_it_became_true(fmu_path, main_job):
    """The README's claim: the default experiment stays inside every joint's range of motion, and
    the main job says so; a run in which ROM.exceeded latches at 120 ms is printed as such."""
    assert results.ROM in tools.output_names(fmu_path), f"the FMU has no output {results.ROM}"
    _, lines, csv_columns, _ = main_job
    print(lines[results.ROM])
    assert not np.any(csv_columns[results.ROM])
    assert lines[results.ROM].split(None, 1)[1] == "false: every joint stayed within its physiological range of motion"
    names = list(csv_columns)
    latched = np.zeros(len(csv_columns["time"]), dtype=[(n, float) for n in names])
    for n in names:
        latched[n] = csv_columns[n]
    latched[results.ROM] = latched["time"] >= 0.120 - 1e-9
    units = tools.display_units(fmu_path)
    [line] = [l for l in results.summary(latched, [], units, validation.validated_window(), 0.15) if l.startswith(results.ROM)]
    print(line)
    assert line.split(None, 1)[1].startswith("true from 120 ms: a joint passed its physiological range of motion")


def test_the_readme_s_lines_of_the_main_job_are_what_it_prints(main_job):
    stdout, *_ = main_job
    readme = (ROOT / "README.md").read_text()
    block = readme[readme.index("Some of its lines"):]
    quoted = block[block.index("```text\n") + 8:block.index("```", block.index("```text\n") + 8)].splitlines()
    print("\n".join(quoted))
    assert len(quoted) >= 5
    printed = stdout.splitlines()
    for line in quoted:
        assert line in printed, line
