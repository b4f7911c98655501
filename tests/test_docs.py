"""Every public function and class of robolib has a docstring with an example, numpydoc sections and type hints.

Public means listed in the ``__all__`` of a module no part of whose dotted name starts with ``_``, and defined in
that module (not re-exported from another); for a public class, also the functions of its body (methods, static and
class methods) whose names do not start with ``_``.  Properties and ``__init__`` are not checked.

* every public function and class has its own docstring, with an example (``>>>``);
* every public function with parameters (other than ``self`` and ``cls``) has a numpydoc ``Parameters`` section,
  and every one whose return annotation is not ``None`` a ``Returns`` (or ``Yields``) section;
* every public function has type hints on each parameter (but ``self``, ``cls``, ``*args`` and ``**kwargs``) and
  on its return.

Each test collects every offender, so that one run names them all.
"""

import importlib
import inspect
import pkgutil
import re

import matplotlib

matplotlib.use("Agg")

import robolib  # noqa: E402

def _public_modules():
    yield robolib
    for info in pkgutil.walk_packages(robolib.__path__, "robolib."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            yield importlib.import_module(info.name)


def _public_objects():
    """(dotted name, object) for every public class and function, and every public method of those classes."""
    seen = set()
    for mod in _public_modules():
        for name in getattr(mod, "__all__", []):
            obj = getattr(mod, name)
            if not (inspect.isclass(obj) or inspect.isfunction(obj)) or obj.__module__ != mod.__name__:
                continue
            dotted = f"{mod.__name__}.{name}"
            if dotted in seen:
                continue
            seen.add(dotted)
            yield dotted, obj
            if inspect.isclass(obj):
                for attr, member in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    if isinstance(member, (staticmethod, classmethod)):
                        member = member.__func__
                    if inspect.isfunction(member):
                        yield f"{dotted}.{attr}", member


PUBLIC = list(_public_objects())
FUNCTIONS = [(name, obj) for name, obj in PUBLIC if inspect.isfunction(obj)]


def _doc(obj):
    """The object's own docstring (not one inherited from a base class), dedented; "" if it has none."""
    return inspect.cleandoc(obj.__doc__) if isinstance(obj.__doc__, str) else ""


def _has_section(doc, *names):
    """Whether ``doc`` has a numpydoc section called one of ``names``: the name alone on a line, then dashes."""
    return any(re.search(rf"^[ \t]*{name}[ \t]*\n[ \t]*-{{3,}}[ \t]*$", doc, flags=re.MULTILINE) for name in names)


def _parameters(func):
    """The parameters a caller names: all but self/cls and *args/**kwargs."""
    params = list(inspect.signature(func).parameters.values())
    if params and params[0].name in ("self", "cls"):
        params = params[1:]
    return [p for p in params if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]


def _returns_none(func):
    annotation = inspect.signature(func).return_annotation
    return annotation is None or annotation == "None"


def _check(offenders, what):
    """Fail, naming every offender."""
    assert not offenders, f"{len(offenders)} public name(s) {what}:\n  " + "\n  ".join(offenders)


def test_the_walk_finds_the_public_api_and_only_it():
    names = {name for name, _ in PUBLIC}
    assert {"robolib.kinematics.fk", "robolib.kinematics.SerialArm", "robolib.kinematics.SerialArm.dh_table",
            "robolib.plotting.ArmDrawing.update", "robolib.widgets.figure_to_png",
            "robolib.widgets.web.joint_sliders", "robolib.figures.vision.show_image"} <= names
    assert not [name for name in names if "._" in name]


def test_every_public_function_and_class_has_a_docstring_with_an_example():
    offenders = [name for name, obj in PUBLIC if ">>>" not in _doc(obj)]
    _check(offenders, "without a docstring with an example (>>>)")


def test_every_public_function_with_parameters_documents_them():
    offenders = [name for name, func in FUNCTIONS if _parameters(func) and not _has_section(_doc(func), "Parameters")]
    _check(offenders, "with parameters but no numpydoc Parameters section")


def test_every_public_function_that_returns_something_documents_it():
    offenders = [
        name
        for name, func in FUNCTIONS
        if not _returns_none(func) and not _has_section(_doc(func), "Returns", "Yields")
    ]
    _check(offenders, "not annotated -> None but without a numpydoc Returns (or Yields) section")


def test_every_public_function_has_type_hints():
    offenders = []
    for name, func in FUNCTIONS:
        missing = [p.name for p in _parameters(func) if p.annotation is inspect.Parameter.empty]
        if inspect.signature(func).return_annotation is inspect.Signature.empty:
            missing.append("return")
        if missing:
            offenders.append(f"{name}: {', '.join(missing)}")
    _check(offenders, "without type hints (name: the parameters, and return, that lack one)")
