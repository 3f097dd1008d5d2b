"""README and docs/ against the code and the measured results: a figure that departs fails here.
The parameter tables of docs/model.md against the modelDescription (default, range, unit); the
test names the docs cite against the test files; the exported symbol counts and the glibc floor
against the packaged library (objdump, as docs/conformance.md says); the integrator's name
against the FMU's own documentation page; the default experiment's peak against a run; the
validation scores against docs/validation/scores.json, with every missed aim said to be missed.
(Figures a test measures itself are read back by that test: tests/doc_figures.py.)"""

import json
import math
import re
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import ROOT
from doc_figures import _normalized, as_quoted, check

DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
SOURCES = ["tests/*.py", "tests/*.rs", "src/**/*.rs", "benchmarks/**/*.py", "benchmarks/**/*.rs", "examples/**/*.rs"]
CITATION = re.compile(r"`((?:[\w./-]+\.(?:py|rs))?)::([\w:]+)`")

# FMI 2.0.4 §2.1.x, §3.2.x and §4.2.x: the functions only Co-Simulation and only Model Exchange have.
FMI2_CO_SIMULATION = {"fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep",
                      "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus",
                      "fmi2GetStringStatus"}
FMI2_MODEL_EXCHANGE = {"fmi2EnterEventMode", "fmi2NewDiscreteStates", "fmi2EnterContinuousTimeMode",
                       "fmi2CompletedIntegratorStep", "fmi2SetTime", "fmi2SetContinuousStates", "fmi2GetDerivatives",
                       "fmi2GetEventIndicators", "fmi2GetContinuousStates", "fmi2GetNominalsOfContinuousStates"}


def test_every_test_the_docs_cite_exists():
    sources = {p: p.read_text() for pattern in SOURCES for p in ROOT.glob(pattern)}
    missing = []
    for doc in DOCS:
        for number, line in enumerate(doc.read_text().splitlines(), 1):
            current = None
            for m in CITATION.finditer(line):
                file, name = m.groups()
                current = file or current  # `file::a`, `::b`: b is in the same file
                if current:
                    candidates = [p for p in sources if (str(p.relative_to(ROOT)) == current if "/" in current
                                                         else p.name == current)]
                else:
                    candidates = list(sources)
                function = name.split("::")[-1]
                if not any(re.search(rf"\b(?:def|fn) {re.escape(function)}\b", sources[p]) for p in candidates):
                    missing.append(f"{doc.relative_to(ROOT)}:{number}: {m.group(0)}")
    assert missing == []


@pytest.fixture(scope="module")
def library(fmu_path, tmp_path_factory):
    folder = tmp_path_factory.mktemp("so")
    with zipfile.ZipFile(fmu_path) as z:
        z.extract("binaries/linux64/HeadNeck.so", folder)
        page = z.read("documentation/index.html").decode()
    return folder / "binaries" / "linux64" / "HeadNeck.so", page


def test_symbol_counts_and_glibc_floor_are_the_librarys(library):
    so, _ = library
    nm = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True).stdout
    exported = {line.split()[-1] for line in nm.splitlines() if " T " in line}
    fmi2 = {e for e in exported if e.startswith("fmi2")}
    fmi3 = {e for e in exported if e.startswith("fmi3")}
    assert FMI2_CO_SIMULATION | FMI2_MODEL_EXCHANGE <= fmi2
    common = fmi2 - FMI2_CO_SIMULATION - FMI2_MODEL_EXCHANGE
    check("README.md", r"export the functions of both standards \({n}\n`fmi2\*`, {n} `fmi3\*`\)", len(fmi2), len(fmi3))
    check("docs/conformance.md", r"the {n} of FMI 2.0 \({n} common, {n} Co-Simulation, {n} Model Exchange\)",
          len(fmi2), len(common), len(FMI2_CO_SIMULATION), len(FMI2_MODEL_EXCHANGE))
    check("docs/conformance.md", r"share the binaries, the {n} of FMI 3.0", len(fmi3))
    # The command docs/conformance.md gives.
    dump = subprocess.run(["objdump", "-T", str(so)], capture_output=True, text=True, check=True).stdout
    floor = max((tuple(map(int, v.split("."))) for v in re.findall(r"GLIBC_([0-9.]+)", dump)))
    print(f"{len(fmi2)} fmi2 ({len(common)} common) + {len(fmi3)} fmi3 exports; glibc floor {floor}")
    glibc = ".".join(map(str, floor))
    for path, pattern in [("README.md", r"needs glibc ≥ ([0-9.]+)\."), ("docs/conformance.md", r"the loader, glibc ≥ ([0-9.]+)\."),
                          ("docs/conformance.md", r"minimum glibc \*\*([0-9.]+)\*\*")]:
        [stated] = re.findall(pattern, (ROOT / path).read_text())
        assert stated == glibc, f"{path} says glibc {stated}; the library needs {glibc}"


def test_the_docs_name_the_integrator_the_fmu_documents(library):
    _, page = library
    name = re.search(r"Integrator: Rosenbrock-W (\w+)", page)[1]
    d1 = next(line for line in (ROOT / "docs" / "conformance.md").read_text().splitlines() if line.startswith("| D1 |"))
    assert f"Rosenbrock-W {name}" in d1 and "Dormand" not in d1
    assert f"error-controlled Rosenbrock-W method ({name}" in (ROOT / "README.md").read_text()
    assert f"the Rosenbrock-W method {name} (Rang & Angermann 2005" in (ROOT / "docs" / "model.md").read_text()


def cells(line):
    return [c.strip() for c in re.split(r"(?<!\\)\|", line.strip())[1:-1]]


def table(path, header):
    """The rows (lists of cells) of the table in `path` whose header line starts with `header`."""
    lines = (ROOT / path).read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(header))
    rows = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        rows.append(cells(line))
    return rows


def names_of(cell):
    """The variables a first cell names: `a`, `.b` (a sibling of the previous), `x.a/b/c`,
    `joint[n].…` (n = 1 … 8)."""
    names = []
    for raw in re.findall(r"`([^`]+)`", cell):
        if raw.startswith(".") and names:
            raw = names[-1].rsplit(".", 1)[0] + raw
        if "/" in raw:
            prefix, first = raw.split("/")[0].rsplit(".", 1)
            names += [f"{prefix}.{part}" for part in [first, *raw.split("/")[1:]]]
        else:
            names.append(raw)
    return names


TOKEN = re.compile(r"(−?π/2|−?π|−?[0-9]+(?:\.[0-9]+)?(?:e[−-]?[0-9]+)?|true|false)")


def tokens(cell):
    """The values a default cell gives, without the parenthesized remarks and 'for n = …'."""
    cell = re.sub(r"\(.*?\)", "", cell)
    cell = re.split(r"\bfor n =", cell)[0]
    cell = re.sub(r"/rad|m/s²|N·m/rad²|N·m·s/rad|N·m", "", cell)  # units whose digits or slashes are no values
    return TOKEN.findall(cell), ("ms" in cell.split()[-1:] or cell.rstrip().endswith(" ms")), "°" in cell


def agrees(token, value, scale=1.0, degrees=False):
    if token in ("true", "false"):
        return str(value).lower() == token
    if "π" in token:
        exact = (-1 if token.startswith("−") else 1) * math.pi / (2 if "/2" in token else 1)
        return abs(float(value) - exact) < 1e-12
    number = float(value) / scale
    if degrees:
        number = math.degrees(number)
    return as_quoted(number, token) == _normalized(token)


def expanded(names, count):
    """`joint[n].x` names expanded to n = 1 … 8 when the cell gives 8 values per name."""
    if any("[n]" in n for n in names):
        return [[n.replace("[n]", f"[{k}]") for n in names] for k in range(1, count + 1)]
    return [[n] for n in names]


@pytest.fixture(scope="module")
def variables(fmu_path):
    return {v.name: v for v in read_model_description(str(fmu_path)).modelVariables}


@pytest.mark.parametrize("header, value_column", [("| name | unit | default | range | meaning |", 2),
                                                  ("| parameter | default | provenance |", 1)])
def test_parameter_tables_give_the_fmus_defaults_and_ranges(variables, header, value_column):
    wrong, seen = [], 0
    for row in table("docs/model.md", header):
        names = names_of(row[0])
        if not names:
            continue  # "geometry, masses, inertias": a reference, no value
        values, milliseconds, degrees = tokens(row[value_column])
        groups = expanded(names, len(values))
        if len(groups) != len(values):
            wrong.append(f"{row[0]}: {len(values)} values for {len(groups)} names")
            continue
        for group, token in zip(groups, values):
            for name in group:
                seen += 1
                v = variables[name]
                if not agrees(token, v.start, 1e-3 if milliseconds else 1.0, degrees):
                    wrong.append(f"{name}: the table says {token}, the FMU's start is {v.start}")
        if value_column == 2:
            for name in (n.replace("[n]", "[1]") for n in names):
                v = variables[name]
                unit = v.unit or (v.declaredType.unit if v.declaredType is not None else None)
                stated = row[1].replace("·", ".").replace("²", "2")
                if stated != (v.type if v.type in ("Boolean", "Integer") else unit or "1"):
                    wrong.append(f"{name}: unit {row[1]} in the table, {unit or v.type} in the FMU")
        if value_column == 2 and row[3]:
            bounds = TOKEN.findall(row[3])
            v = variables[names[0].replace("[n]", "[1]")]
            for token, bound in zip(bounds, (v.min, v.max)):
                if bound is None or not agrees(token, bound):
                    wrong.append(f"{names[0]}: range {row[3]}, the FMU's is [{v.min}, {v.max}]")
    print(f"{seen} defaults checked")
    assert seen > 30
    assert wrong == []


@pytest.fixture(scope="module")
def default_run(fmu_path):
    r = simulate_fmu(str(fmu_path), output=["head.angleRelT1"], output_interval=1e-3)
    angle = np.degrees(r["head.angleRelT1"])
    i = int(np.argmax(angle))
    return angle[i], 1e3 * r["time"][i], angle[-1]


def test_the_default_experiments_figures_are_the_fmus(default_run):
    peak, at, end = default_run
    print(f"default experiment: peak head rotation {peak:.2f} deg at {at:.0f} ms, {end:.2f} deg at 300 ms")
    check("README.md", r"peak head rotation {n}° at {n} ms, back to {n}°\nat 300 ms", peak, at, end)
    check("docs/model.md", r"peak head rotation relative to T1 {n}° at {n} ms; {n}° at 300 ms", peak, at, end)
    check("docs/model.md", r"the default experiment's peak\n\({n} ms\)", at)


def test_the_validation_scores_quoted_are_the_reports_and_missed_aims_say_so():
    from headneck_tools.calibration import aim_of

    scores = json.loads((ROOT / "docs" / "validation" / "scores.json").read_text())["corridors"]
    iso = {(case, q): s["iso18571"]["overall"] for case, channels in scores.items() for q, s in channels.items()}
    head = [iso["1.8 m/s", "head_rel_T1_angle"], iso["2.6 m/s", "head_rel_T1_angle"]]
    retraction = [iso["1.8 m/s", "head_rel_T1_retraction_x"], iso["2.6 m/s", "head_rel_T1_retraction_x"]]
    segmental = [v for (_, q), v in iso.items() if q.endswith("segmental_angle")]
    missed = sorted(f"{case} {q}" for (case, q), v in iso.items() if v < aim_of(q))
    print("ISO/TS 18571 of the report:", iso, "missed:", missed)
    readme = r"ISO/TS 18571 {n} / {n} \(1.8 / 2.6 m/s\)\non the head angle, {n} / {n} on retraction"
    check("README.md", readme, *head, *retraction)
    check("README.md", r"and {n}–{n} on the segmental angles", min(segmental), max(segmental))
    model = r"head angle {n} \(1.8 m/s\) and {n} \(2.6 m/s\), retraction\n{n} and {n}"
    check("docs/model.md", model, *head, *retraction)
    check("docs/model.md", r"segmental angles {n}–{n} \(aim", min(segmental), max(segmental))
    # The aims missed today are the 2.6 m/s head angle and retraction: both pages say so, and no other.
    assert missed == ["2.6 m/s head_rel_T1_angle", "2.6 m/s head_rel_T1_retraction_x"]
    assert "the 2.6 m/s head angle and retraction missing their aim of 0.82" in (ROOT / "README.md").read_text()
    assert "the aim of 0.82 missed at 2.6 m/s by both" in (ROOT / "docs" / "model.md").read_text()
    assert min(segmental) >= aim_of("C2-C3_segmental_angle")  # "aim 0.6: met" on both pages
