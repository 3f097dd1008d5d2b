"""Figures quoted in README and docs/, read back by the tests that measure them: a test finds the
number by the words around it and checks that the measurement, written with the same digits, is
that number. A figure that goes stale (or a sentence that loses it) fails the test."""

import re

from conftest import ROOT

NUMBER = r"(−?-?[0-9]+(?:\.[0-9]+)?(?:e[−-]?[0-9]+)?)"


def quoted(path, pattern):
    """The numbers of `pattern` (a regex with the placeholder {n} where each number stands) in the
    file `path` (relative to the project root), as strings; the pattern must match once."""
    text = (ROOT / path).read_text()
    found = re.findall(pattern.replace("{n}", NUMBER), text)
    assert len(found) == 1, f"{path}: expected one match of {pattern!r}, found {found}"
    return found[0] if isinstance(found[0], tuple) else (found[0],)


def _normalized(text):
    text = text.replace("−", "-")
    if "e" in text:
        m, e = text.split("e")
        return f"{m}e{int(e)}"
    return text


def as_quoted(value, text):
    """`value` written as the quoted `text` is: the same number of decimals, or of significant
    digits in e-notation."""
    text = text.replace("−", "-")
    if "e" in text:
        mantissa = text.split("e")[0]
        decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
        return _normalized(f"{value:.{decimals}e}")
    decimals = len(text.split(".")[1]) if "." in text else 0
    written = f"{value:.{decimals}f}"
    return "0" if written in ("-0", "0") and decimals == 0 else written


def check(path, pattern, *values):
    """Fails unless the figures of `pattern` in `path` are `values`, each to its printed digits."""
    texts = quoted(path, pattern)
    assert len(texts) == len(values), (pattern, texts, values)
    stale = [f"{text} where the measurement is {value!r} ({as_quoted(value, text)})" for text, value in zip(texts, values)
             if as_quoted(value, text) != _normalized(text)]
    assert not stale, f"{path}: quotes {'; '.join(stale)} ({pattern!r})"
