"""Validation cases as data: one TOML file per case (validation/*.toml; the format is described in
validation/README.md, with a worked example of a user's own sled tests). Two kinds:

- a corridor case (`[corridors]`): one input (a built-in pulse or a T1 x-acceleration table), the
  model against published corridors (data/stemper2004's long CSV format);
- a subjects case (`[subjects]`): every subject's own measured T1 drives the FMU
  (`[inputs."T1.ax"]` ...) and the model is rated against that subject's own response, and against
  the characteristic average of an ARCGen corridor file. Subjects are CSV tables (columns by name)
  or ISO-MME tests (ISO/TS 13499, read with pyisomme; columns by channel code).

load() checks a whole case (keys, files, units, FMU variables, expressions) and raises CaseError
with one message naming the file before anything is simulated."""

import glob
import json
import math
import re
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from .fmu import ROOT

CASE_DIR = ROOT / "validation"
G = 9.80665
# Units a channel or an input may be given in: factor from the SI unit (value in unit = factor * SI).
UNITS = {"rad": ("rad", 1.0), "deg": ("rad", math.degrees(1.0)), "m": ("m", 1.0), "mm": ("m", 1e3),
         "m/s2": ("m/s2", 1.0), "g": ("m/s2", 1.0 / G), "rad/s2": ("rad/s2", 1.0), "deg/s2": ("rad/s2", math.degrees(1.0)),
         "s": ("s", 1.0), "ms": ("s", 1e3), "N": ("N", 1.0), "N.m": ("N.m", 1.0)}
# Model quantities that are not FMU outputs: the head CG's acceleration turned from the head frame
# into the sled frame S (head.angle is the head frame's rotation in S, extension +).
VIRTUAL = {
    "head.axS": (("head.ax", "head.az", "head.angle"), "m/s2",
                 lambda r: r["head.ax"] * np.cos(r["head.angle"]) - r["head.az"] * np.sin(r["head.angle"])),
    "head.azS": (("head.ax", "head.az", "head.angle"), "m/s2",
                 lambda r: r["head.ax"] * np.sin(r["head.angle"]) + r["head.az"] * np.cos(r["head.angle"])),
}
INPUTS = ("T1.ax", "T1.az", "T1.alpha")
FILTER_CLASSES = {60: "D", 180: "C", 600: "B", 1000: "A"}  # SAE J211-1 / ISO 6487 CFC -> ISO-MME filter class


class CaseError(ValueError):
    """A case file that cannot be run; the message names the file and what is wrong."""


EXPRESSION = re.compile(r"^\s*(-)?\s*([A-Za-z0-9_.\[\]?]+)\s*(?:-\s*([A-Za-z0-9_.\[\]?]+))?\s*$")


@dataclass
class Expression:
    """`[-]A[ - B]`: a column or output, optionally negated, optionally minus another."""
    text: str
    negate: bool
    a: str
    b: str = None

    @classmethod
    def parse(cls, text, bad):
        m = EXPRESSION.match(text) if isinstance(text, str) else None
        if not m:
            raise bad(f"{text!r} is not NAME, -NAME, NAME - NAME or -NAME - NAME")
        return cls(text, bool(m[1]), m[2], m[3])

    @property
    def names(self):
        return [n for n in (self.a, self.b) if n]

    def __call__(self, get):
        v = get(self.a) - (get(self.b) if self.b else 0.0)
        return -v if self.negate else v


@dataclass
class Channel:
    name: str
    model: Expression
    unit: str
    label: str
    measured: Expression = None  # subjects cases: the subject's columns, in `unit`
    aim: float = None            # ISO/TS 18571 aim (mean over subjects, or per corridor)

    def from_model(self, result):
        si, factor = UNITS[self.unit]
        return factor * self.model(lambda n: VIRTUAL[n][2](result) if n in VIRTUAL else result[n])


@dataclass
class Input:
    """One FMU input from a subject's column: filtered (CFC), negated, differentiated."""
    name: str
    column: str
    unit: str
    sign: float = 1.0
    derivative: int = 0
    cfc: int = None


@dataclass
class Case:
    path: Path
    name: str
    title: str
    start_values: dict
    stop_time: float
    window: tuple
    channels: dict
    pulse: object = None          # corridor case: built-in pulse number or table path
    corridors: Path = None        # corridor case: long CSV; subjects case: ARCGen CSV (optional)
    subjects: list = None         # subjects case: files or ISO-MME paths
    subject_format: str = None    # "csv" or "isomme"
    time_column: tuple = None     # ("time_ms", "ms") for csv subjects
    inputs: dict = field(default_factory=dict)
    aims: dict = field(default_factory=dict)
    notes: str = ""
    before: "Before" = None       # subjects case: an earlier configuration reported beside this one

    @property
    def kind(self):
        return "subjects" if self.subjects is not None else "corridors"

    def as_before(self):
        """This case in its [before] configuration: the same subjects with the earlier start values."""
        return replace(self, start_values=dict(self.start_values, **self.before.start_values), before=None)


@dataclass
class Before:
    """A subjects case's [before]: what the configuration was, and the start values that make it."""
    label: str
    start_values: dict


def _resolve(base, value):
    p = Path(value)
    return p if p.is_absolute() else (base / p).resolve()


MODEL_DESCRIPTION = ROOT / "modelDescription" / "modelDescription.xml"  # the committed one, for checks without a built FMU


def _known_outputs(fmu):
    from fmpy import read_model_description
    md = read_model_description(str(fmu or MODEL_DESCRIPTION))
    return ({v.name: v for v in md.modelVariables if v.causality == "output"},
            {v.name: v for v in md.modelVariables if v.causality == "parameter"}, md)


def load(path, fmu=None, require_corridors=True):
    """The case in `path`, checked against the FMU's variables (`fmu`, default the committed
    modelDescription/modelDescription.xml);
    require_corridors=False accepts a subjects case whose ARCGen file is still to be written."""
    from .fmu import read_pulse
    path = Path(path)

    def bad(reason):
        return CaseError(f"case file {path}: {reason}")

    try:
        data = tomllib.loads(path.read_text())
    except (OSError, UnicodeDecodeError) as e:
        raise bad(f"cannot be read ({e})") from None
    except tomllib.TOMLDecodeError as e:
        raise bad(f"is not TOML ({e})") from None
    base = path.parent
    allowed = {"name", "title", "notes", "start_values", "stop_time_s", "window_ms", "input", "corridors", "subjects",
               "inputs", "channels", "aims", "before"}
    unknown = set(data) - allowed
    if unknown:
        raise bad(f"unknown key(s) {', '.join(sorted(unknown))} (allowed: {', '.join(sorted(allowed))})")
    for key in ("name", "stop_time_s", "channels"):
        if key not in data:
            raise bad(f"no '{key}'")
    if ("corridors" in data and "input" in data) == ("subjects" in data):
        raise bad("needs either [input] with [corridors] (a corridor case) or [subjects] with [inputs] (a subjects case)")
    outputs, parameters, _ = _known_outputs(fmu)

    start_values = data.get("start_values", {})
    if isinstance(start_values, str):
        try:
            start_values = json.loads(_resolve(base, start_values).read_text())
        except (OSError, ValueError) as e:
            raise bad(f"start_values {data['start_values']}: {e}") from None
    if not isinstance(start_values, dict):
        raise bad("start_values is neither a table nor the path of a JSON object")
    wrong = [n for n in start_values if n not in parameters]
    if wrong:
        raise bad(f"start_values: {', '.join(wrong)} not a parameter of the FMU")
    before = data.get("before")
    if before is not None:
        if not isinstance(before, dict) or set(before) != {"label", "start_values"} or not isinstance(before["label"], str) \
                or not isinstance(before["start_values"], dict) or not before["start_values"]:
            raise bad("[before] needs 'label' (what the earlier configuration was) and 'start_values' (a table of the "
                      "parameters it sets otherwise)")
        wrong = [n for n in before["start_values"] if n not in parameters]
        if wrong:
            raise bad(f"[before] start_values: {', '.join(wrong)} not a parameter of the FMU")
        if "subjects" not in data:
            raise bad("[before] belongs to a subjects case (a corridor case reports one configuration)")
        before = Before(before["label"], before["start_values"])
    stop = data["stop_time_s"]
    if not isinstance(stop, (int, float)) or not 0 < stop <= 10:
        raise bad(f"stop_time_s {stop!r} is not a number in (0, 10]")
    window = data.get("window_ms")
    if window is not None:
        if (not isinstance(window, list) or len(window) != 2 or not all(isinstance(w, (int, float)) for w in window)
                or not 0 <= window[0] < window[1] <= 1e3 * stop):
            raise bad(f"window_ms {window!r} is not [start, end] within 0-stop_time_s")
        window = (window[0] * 1e-3, window[1] * 1e-3)

    subjects_case = "subjects" in data
    channels = {}
    if not isinstance(data["channels"], dict) or not data["channels"]:
        raise bad("[channels] is empty")
    for name, spec in data["channels"].items():
        where = lambda reason, n=name: bad(f"channel {n}: {reason}")  # noqa: E731
        keys = {"model", "unit", "label", "aim_iso18571"} | ({"measured"} if subjects_case else set())
        if not isinstance(spec, dict) or set(spec) - keys or not {"model", "unit"} <= set(spec):
            raise where(f"needs 'model' and 'unit' and may have {', '.join(sorted(keys - {'model', 'unit'}))}")
        if spec["unit"] not in UNITS:
            raise where(f"unit {spec['unit']!r} not one of {', '.join(UNITS)}")
        model = Expression.parse(spec["model"], where)
        for n in model.names:
            if n not in outputs and n not in VIRTUAL:
                raise where(f"{n} is not an output of the FMU (nor one of {', '.join(VIRTUAL)})")
            si = VIRTUAL[n][1] if n in VIRTUAL else outputs[n].unit or (outputs[n].declaredType.unit if outputs[n].declaredType else None)
            if si != UNITS[spec["unit"]][0]:
                raise where(f"{n} is in {si}, which cannot be shown in {spec['unit']}")
        measured = None
        if subjects_case:
            if "measured" not in spec:
                raise where("a subjects case needs 'measured' (the subject's columns, in the channel's unit)")
            measured = Expression.parse(spec["measured"], where)
        aim = spec.get("aim_iso18571")
        if aim is not None and not (isinstance(aim, (int, float)) and 0 <= aim <= 1):
            raise where(f"aim_iso18571 {aim!r} not in [0, 1]")
        channels[name] = Channel(name, model, spec["unit"], spec.get("label", name), measured, aim)

    case = Case(path, data["name"], data.get("title", data["name"]), start_values, float(stop), window, channels,
                notes=data.get("notes", ""), aims=data.get("aims", {}), before=before)
    if not subjects_case:
        spec = data["input"]
        if not isinstance(spec, dict) or set(spec) != {"pulse"} and set(spec) != {"table"}:
            raise bad("[input] needs exactly one of 'pulse' (a built-in pulse number) or 'table' (a T1 x-acceleration CSV)")
        if "pulse" in spec:
            built_in = range(1, int(parameters["pulse"].max) + 1)
            if spec["pulse"] not in built_in:
                raise bad(f"unknown pulse {spec['pulse']!r}: the FMU's built-in pulses are {', '.join(map(str, built_in))}")
            case.pulse = spec["pulse"]
        else:
            table = _resolve(base, spec["table"])
            try:
                read_pulse(table)
            except ValueError as e:
                raise bad(str(e)) from None
            case.pulse = str(table)
        corridors = data["corridors"]
        if not isinstance(corridors, dict) or set(corridors) != {"file"}:
            raise bad("[corridors] needs 'file' (a corridor CSV in data/stemper2004's format)")
        from . import corridors as corridor_files
        case.corridors = _resolve(base, corridors["file"])
        try:
            available = corridor_files.load(case.corridors)
        except ValueError as e:
            raise bad(str(e)) from None
        missing = [c for c in channels if c not in available]
        if missing:
            raise bad(f"{case.corridors} has no corridor for channel(s) {', '.join(missing)}")
        return case

    spec = data["subjects"]
    keys = {"files", "isomme", "time", "corridors"}
    if not isinstance(spec, dict) or set(spec) - keys or ("files" in spec) == ("isomme" in spec):
        raise bad("[subjects] needs one of 'files' (CSV tables, a glob) or 'isomme' (ISO-MME tests, a list of paths "
                  "or a glob); it may have 'time' (CSV: {column, unit}) and 'corridors' (an ARCGen corridor CSV)")
    if "files" in spec:
        case.subject_format = "csv"
        case.subjects = sorted(Path(p) for p in glob.glob(str(_resolve(base, spec["files"]))))
        time = spec.get("time", {"column": "time_ms", "unit": "ms"})
        if not isinstance(time, dict) or set(time) != {"column", "unit"} or time["unit"] not in ("s", "ms"):
            raise bad("[subjects] time needs 'column' and 'unit' (s or ms)")
        case.time_column = (time["column"], time["unit"])
    else:
        case.subject_format = "isomme"
        paths = spec["isomme"] if isinstance(spec["isomme"], list) else [spec["isomme"]]
        case.subjects = sorted(Path(p) for item in paths for p in glob.glob(str(_resolve(base, item))))
    if not case.subjects:
        raise bad(f"no subject found at {spec.get('files', spec.get('isomme'))!r} (relative to {base})")
    if start_values.get("pulse") != 0:
        raise bad("a subjects case drives T1 through the inputs: its start_values need pulse = 0 (the FMU adds its "
                  f"built-in pulse, default {parameters['pulse'].start}, to T1.ax)")
    if "corridors" in spec:
        case.corridors = _resolve(base, spec["corridors"])
        if require_corridors and not case.corridors.is_file():
            raise bad(f"corridor file {case.corridors} does not exist (scripts/nbdl_corridors.py writes it)")
    inputs = data.get("inputs", {})
    if not isinstance(inputs, dict) or not inputs or set(inputs) - set(INPUTS):
        raise bad(f"[inputs] needs one or more of {', '.join(INPUTS)}")
    for name, ispec in inputs.items():
        where = lambda reason, n=name: bad(f"input {n}: {reason}")  # noqa: E731
        ikeys = {"column", "unit", "sign", "derivative", "cfc"}
        if not isinstance(ispec, dict) or set(ispec) - ikeys or not {"column", "unit"} <= set(ispec):
            raise where("needs 'column' and 'unit' and may have 'sign' (+1/-1), 'derivative' (0-2), 'cfc' (60, 180, 600, 1000)")
        inp = Input(name, ispec["column"], ispec["unit"], float(ispec.get("sign", 1)), int(ispec.get("derivative", 0)), ispec.get("cfc"))
        if inp.unit not in UNITS or inp.sign not in (1.0, -1.0) or inp.derivative not in (0, 1, 2) or (inp.cfc is not None and inp.cfc not in FILTER_CLASSES):
            raise where(f"unit in {', '.join(UNITS)}, sign +1 or -1, derivative 0-2, cfc one of {', '.join(map(str, FILTER_CLASSES))}")
        si = UNITS[inp.unit][0]
        want = {"T1.ax": "m/s2", "T1.az": "m/s2", "T1.alpha": "rad/s2"}[name]
        derived = {"rad": {0: "rad", 2: "rad/s2"}, "m": {0: "m", 2: "m/s2"}}.get(si, {0: si}).get(inp.derivative)
        if derived != want:
            raise where(f"{inp.derivative} derivative(s) of a signal in {inp.unit} is not in {want}")
        case.inputs[name] = inp
    if case.window is None:
        raise bad("a subjects case needs window_ms")
    for s in case.subjects:  # every column the case names must be in every subject
        try:
            table = read_subject(case, s)
        except (ValueError, OSError) as e:
            raise bad(str(e)) from None
        needed = {i.column for i in case.inputs.values()} | {n for c in channels.values() for n in c.measured.names}
        missing = sorted(needed - set(table.columns))
        if missing:
            raise bad(f"subject {s} has no column(s) {', '.join(missing)}")
        if table.time[-1] < case.window[1] - 1e-9:
            raise bad(f"subject {s} ends at {1e3 * table.time[-1]:.0f} ms, before the window's end")
    known = {"peak_channel", "peak_bias", "peak_mean_abs_error", "rom_exceeded_at_most"}
    if set(case.aims) - known:
        raise bad(f"[aims]: unknown key(s) {', '.join(sorted(set(case.aims) - known))} (known: {', '.join(sorted(known))})")
    if "peak_channel" in case.aims and case.aims["peak_channel"] not in channels:
        raise bad(f"[aims] peak_channel {case.aims['peak_channel']!r} is not a channel")
    return case


@dataclass
class Table:
    """A subject's measurements: time (s) and {column: values}."""
    name: str
    time: np.ndarray
    columns: dict

    def __getitem__(self, column):
        return self.columns[column]


def read_subject(case, path):
    """One subject of a subjects case as a Table; ValueError naming the file when it cannot be."""
    path = Path(path)
    if case.subject_format == "csv":
        from .nbdl import read_table
        time_column, unit = case.time_column
        columns = read_table(path)
        if time_column not in columns:
            raise ValueError(f"{path}: no time column {time_column}")
        time = columns.pop(time_column) * (1e-3 if unit == "ms" else 1.0)
        return Table(path.stem.removeprefix("subject_"), time, columns)
    import pyisomme
    tests = pyisomme.read(str(path))
    if len(tests) != 1:
        raise ValueError(f"{path}: not one ISO-MME test ({len(tests)} read)")
    test = tests[0]
    needed = {i.column: i.unit for i in case.inputs.values()}
    for c in case.channels.values():
        needed.update({n: c.unit for n in c.measured.names})
    columns, time = {}, None
    for code, unit in needed.items():
        channel = test.get_channel(code)
        if channel is None:
            continue  # reported by load() as a missing column
        t = channel.data.index.to_numpy(dtype=float)
        from pyisomme.unit import g0
        try:
            values = channel.get_data(unit=g0 if unit == "g" else unit)  # astropy's "g" is the gram
        except Exception as e:  # astropy's UnitConversionError, or a unit it does not know
            raise ValueError(f"{path}: channel {code} is in {channel.unit}, not convertible to {unit} ({e})") from None
        if time is None:
            time = t
        columns[code] = np.interp(time, t, values)
    if time is None:
        raise ValueError(f"{path}: none of the channels {', '.join(needed)}")
    return Table(test.test_number or path.stem, time, columns)


def load_all(folder=CASE_DIR, fmu=None):
    return [load(p, fmu) for p in sorted(Path(folder).glob("*.toml"))]
