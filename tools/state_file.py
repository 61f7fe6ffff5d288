"""Reading rdem state files (final_state.toml, state.toml) from the experiments' scripts."""
import re

_POSITION = re.compile(r"position = \[([^\]]+)\]")


def grain_positions(path):
    """The position [x, y, z] of every [[grain]] table of a state file, in its order."""
    out = []
    for block in open(path).read().split("[[grain]]")[1:]:
        out.append([float(v) for v in _POSITION.search(block).group(1).split(",")])
    return out
