#!/usr/bin/env bash
# Runs the C-ABI test suite (tests/test_abi.py) under valgrind memcheck and fails if any error or
# definite leak has the FMU binary in its stack. Python, numpy and ld.so report their own
# one-time allocations and reads; those are not ours and are ignored.
set -euo pipefail
cd "$(dirname "$0")/.."
log=$(mktemp)
PYTHONMALLOC=malloc valgrind --leak-check=full --show-leak-kinds=definite,indirect --num-callers=30 \
  .venv/bin/python -m pytest -q -p no:cacheprovider tests/test_abi.py -k "not injected" >"$log" 2>&1 || { tail -30 "$log"; exit 1; }
.venv/bin/python - "$log" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
blocks = re.split(r"\n==\d+== \n", text)
ours = [b for b in blocks if "HeadNeck.so" in b and re.search(r"Invalid|uninitialised|Conditional jump|definitely lost|indirectly lost|Mismatched|free\(\)", b)]
summary = re.findall(r"\d+ passed[^\n]*", text)
print("valgrind over tests/test_abi.py:", summary[-1] if summary else "no pytest summary",
      f"- {len(ours)} error or leak records involving HeadNeck.so")
for b in ours[:5]:
    print(b)
sys.exit(1 if ours or not summary else 0)
PY
