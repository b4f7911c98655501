"""The message table: a valid call of each public function, then each numeric argument made bad in turn.

robolib's rule is that a bad argument is refused with a TypeError or ValueError
whose message begins with the argument's name.  A module's tests list one valid
keyword call per public function; :func:`bad_arguments` makes each numeric
argument a string, NaN, and (for an array) an array with two more axes, a shape
that nothing takes; :func:`assert_named_first` checks the refusal.
"""

import re

import numpy as np
import pytest


def bad_values(value, any_shape=False):
    """A string, NaN in every entry, and (for an array, unless it may take any shape) a shape nothing takes."""
    if np.ndim(value) == 0:
        return ["x", float("nan")]
    a = np.asarray(value, dtype=float)
    return ["x", np.full(a.shape, np.nan)] + ([] if any_shape else [a[None, ..., None]])


def bad_arguments(valid_calls, not_numbers, any_shape=()):
    """pytest params (f, kwargs, name, bad) for every numeric argument of every call; any_shape: (f name, arg)."""
    return [
        pytest.param(f, kwargs, name, bad, id=f"{f.__name__}-{name}-{i}")
        for f, kwargs in valid_calls
        for name in kwargs
        if name not in not_numbers
        for i, bad in enumerate(bad_values(kwargs[name], (f.__name__, name) in any_shape))
    ]


def valid_calls_params(valid_calls):
    """pytest params (f, kwargs) of the valid calls, to check that each runs."""
    return [pytest.param(f, kwargs, id=f.__name__) for f, kwargs in valid_calls]


def assert_named_first(f, kwargs, name, bad):
    """f(**kwargs) with ``name`` made ``bad`` raises TypeError or ValueError, and its message begins with name."""
    with pytest.raises((TypeError, ValueError)) as err:
        f(**{**kwargs, name: bad})
    assert re.match(rf"{name}\b", str(err.value)), str(err.value)
