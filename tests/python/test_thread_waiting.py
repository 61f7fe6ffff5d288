"""The package chooses how OpenMP threads wait before it loads the engine, as the rdem
executable does (src/app/thread_waiting.hpp): a short spin alone, passive waits when other
tasks are runnable, the user's choice when there is one. libgomp prints the values it runs
with (OMP_DISPLAY_ENV=verbose) when `import rdem` loads it."""
import os
import re
import subprocess
import sys


def shown(**environment):
    env = {k: v for k, v in os.environ.items() if k not in ("GOMP_SPINCOUNT", "OMP_WAIT_POLICY")}
    env.update(environment, OMP_DISPLAY_ENV="verbose")
    text = subprocess.run([sys.executable, "-c", "import rdem"], env=env, capture_output=True, text=True,
                          check=True).stderr
    return (re.findall(r"OMP_WAIT_POLICY = '(\w+)'", text)[-1], re.findall(r"GOMP_SPINCOUNT = '(\d+)'", text)[-1])


def test_import_makes_rdems_choice_unless_the_user_chose():
    policy, spin = shown()
    assert spin == "1000" or (policy == "PASSIVE" and spin == "0"), (policy, spin)
    assert shown(GOMP_SPINCOUNT="77")[1] == "77"
    assert shown(OMP_WAIT_POLICY="active")[0] == "ACTIVE"
