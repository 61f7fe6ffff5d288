#!/usr/bin/env python3
"""Every .cpp of src/ is in cmake/sources.cmake and every test .cpp in tests/CMakeLists.txt
(the build lists its sources instead of globbing them). Prints the missing and exits 1."""
import pathlib
import sys

root = pathlib.Path(sys.argv[1])
listed = (root / "cmake/sources.cmake").read_text() + (root / "tests/CMakeLists.txt").read_text()
missing = []
for path in sorted((root / "src").rglob("*.cpp")):
    rel = path.relative_to(root).as_posix()
    if rel != "src/app/main.cpp" and rel not in listed:
        missing.append(rel)
for path in sorted((root / "tests").rglob("*.cpp")):
    rel = path.relative_to(root / "tests").as_posix()
    if not rel.startswith("install/") and f"  {rel}\n" not in listed:
        missing.append("tests/" + rel)
for m in missing:
    print(f"{m}: not listed in the build (cmake/sources.cmake or tests/CMakeLists.txt)")
sys.exit(1 if missing else 0)
