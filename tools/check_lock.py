"""Check that requirements.txt installs on every supported Python.

    python tools/check_lock.py [requirements.txt]

For each supported version (the lowest patch release of the oldest minor
included) it keeps the pins whose environment markers hold on that version,
on this machine's platform, and asks pip, without installing anything,
whether each pin has a wheel for that Python.  A pin that needs a newer
Python than a supported one (the way soupsieve 4.1.5 needs 3.11.5) makes it
fail.  It needs the package index, as installing does.
"""

import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from packaging.markers import default_environment
from packaging.requirements import Requirement

#: Every release a student may have: 3.11.0 stands for all of 3.11 (Debian 12 ships 3.11.2).
#: Keep in step with requires-python in pyproject.toml and the README.
SUPPORTED = ("3.11.0", "3.12.0", "3.13.0")


def pins_for(lock_text, python_version):
    """The ``name==version`` pins of a lock whose markers hold on *python_version*.

    Markers are evaluated for the target Python on this machine's platform,
    not for the interpreter running this script.  Editable and option lines
    (``-e .``) are left out: they are not pins.

    >>> lock = "a==1 ; python_full_version < '3.11.5'\\nb==2\\n-e .\\n# c==3"
    >>> pins_for(lock, "3.11.0")
    ['a==1', 'b==2']
    >>> pins_for(lock, "3.12.0")
    ['b==2']
    """
    major_minor = ".".join(python_version.split(".")[:2])
    env = dict(default_environment(), python_version=major_minor, python_full_version=python_version)
    pins = []
    for line in lock_text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line or line.startswith("-"):
            continue
        req = Requirement(line)
        if req.marker is None or req.marker.evaluate(env):
            pins.append(f"{req.name}{req.specifier}")
    return pins


def check(lock_path, python_version):
    """Ask pip whether every pin for *python_version* has a wheel; return (ok, pip's complaint)."""
    pins = pins_for(Path(lock_path).read_text(), python_version)
    with tempfile.NamedTemporaryFile("w", suffix=".txt") as f:
        f.write("\n".join(pins) + "\n")
        f.flush()
        cmd = [sys.executable, "-m", "pip", "install", "--dry-run", "--quiet", "--ignore-installed",
               "--no-deps", "--only-binary=:all:", "--python-version", python_version, "-r", f.name]
        run = subprocess.run(cmd, capture_output=True, text=True)
    errors = [line for line in run.stderr.splitlines()
              if line.startswith("ERROR") and not line.startswith("ERROR: Ignored")]
    return run.returncode == 0, "\n".join(errors)


def main(argv):
    lock = argv[1] if len(argv) > 1 else "requirements.txt"
    failed = False
    with ThreadPoolExecutor(len(SUPPORTED)) as pool:
        results = list(pool.map(lambda version: check(lock, version), SUPPORTED))
    for version, (ok, why) in zip(SUPPORTED, results):
        print(f"{lock} on Python {version}: {'installs' if ok else 'FAILS'}")
        if not ok:
            print("    " + why.replace("\n", "\n    "))
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
