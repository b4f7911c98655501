"""The lock's marker handling, and the supported Pythons named alike everywhere.

Whether each pin has a wheel for each supported Python needs the package
index; `make lockcheck` (part of `make test`) asks it.
"""

import importlib.util
import re
import tomllib
from pathlib import Path

from packaging.specifiers import SpecifierSet

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("check_lock", ROOT / "tools" / "check_lock.py")
check_lock = importlib.util.module_from_spec(spec)
spec.loader.exec_module(check_lock)


def test_markers_are_evaluated_for_the_target_python_not_this_one():
    lock = "\n".join([
        "old==1 ; python_full_version < '3.11.5'",
        "new==2 ; python_full_version >= '3.11.5'",
        "windows==3 ; sys_platform == 'win32'",
        "plain==4",
        "-e .",
    ])
    assert check_lock.pins_for(lock, "3.11.0") == ["old==1", "plain==4"]
    assert check_lock.pins_for(lock, "3.13.0") == ["new==2", "plain==4"]


def test_every_pin_of_the_real_lock_is_exact():
    for version in check_lock.SUPPORTED:
        pins = check_lock.pins_for((ROOT / "requirements.txt").read_text(), version)
        assert len(pins) > 100
        assert all(re.fullmatch(r"[A-Za-z0-9_.-]+==[^=,<>]+", pin) for pin in pins), pins


def test_supported_versions_agree_with_pyproject_and_the_setup_script():
    requires = SpecifierSet(tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["requires-python"])
    for version in check_lock.SUPPORTED:
        assert version in requires
    assert "3.10.13" not in requires and "3.14.0" not in requires
    setup = (ROOT / "tools" / "setup_venv.sh").read_text()
    minors = sorted({".".join(v.split(".")[:2]) for v in check_lock.SUPPORTED})
    assert re.search(r"\|".join(m + r"\.\*" for m in minors), setup)
    assert "3.11" in (ROOT / "README.md").read_text() and "3.13" in (ROOT / "README.md").read_text()
