#!/usr/bin/env python3
"""The include direction of ARCHITECTURE.md: a file of src/<folder>/ includes only headers of
its own folder or of folders before it in the pipeline
    support -> geometry -> contact -> physics -> boundary -> simulation -> analysis -> io -> run -> distributed -> app
(io/rockable and io/vtk are part of io). Prints every include that points the other way and
exits 1 when there is one."""
import pathlib
import re
import sys

ORDER = ["support", "geometry", "contact", "physics", "boundary", "simulation", "analysis", "io", "run", "distributed", "app"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/')


def main(src):
    root = pathlib.Path(src)
    wrong = []
    for path in sorted(root.rglob("*.[ch]pp")):
        folder = path.relative_to(root).parts[0]
        if folder not in ORDER:
            wrong.append(f"{path}: folder '{folder}' is not in the pipeline")
            continue
        for number, line in enumerate(path.read_text().splitlines(), 1):
            m = INCLUDE.match(line)
            if m and m.group(1) in ORDER and ORDER.index(m.group(1)) > ORDER.index(folder):
                wrong.append(f"{path}:{number}: {folder}/ includes {m.group(1)}/, which comes later")
    for w in wrong:
        print(w)
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
