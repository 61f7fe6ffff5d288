#!/usr/bin/env python3
"""Every C++ file of src/, tests/, bench/ and fuzz/ is formatted as .clang-format says
(clang-format --dry-run); prints the files that are not and exits 1. Format them with
`clang-format -i FILE`."""
import pathlib
import subprocess
import sys

root = pathlib.Path(sys.argv[1])
clang_format = sys.argv[2]
files = sorted(str(p) for d in ("src", "tests", "bench", "fuzz") for p in (root / d).rglob("*") if p.suffix in (".cpp", ".hpp"))
wrong = []
for f in files:
    result = subprocess.run([clang_format, "--dry-run", "-Werror", f], capture_output=True, text=True)
    if result.returncode != 0:
        wrong.append(f)
for f in wrong:
    print(f"{f}: not formatted (clang-format -i {f})")
sys.exit(1 if wrong else 0)
