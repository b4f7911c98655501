"""Input checks shared by every robolib module.

Each helper converts its argument to a float array and raises a ``TypeError``
or ``ValueError`` that names the argument, what was expected and what came.
"""

import math
import numbers

import numpy as np

#: Tolerance on ``R @ R.T - I`` (largest absolute entry) below which a matrix
#: counts as orthonormal.  Why 1e-6: a rotation computed in floating point,
#: even through thousands of products, is orthonormal to about 1e-13, so it
#: always passes; a matrix with one entry wrong in its sixth decimal, or one
#: that is not a rotation at all, fails, rather than being used silently.
#: Hand-typed matrices with four decimals, like the ones printed in the
#: notes, are off by about 1e-4, so they need an explicit, looser ``tol``.
ROTATION_TOL = 1e-6


def _describe(x):
    arr = np.asarray(x) if not isinstance(x, np.ndarray) else x
    return f"{type(x).__name__} of shape {arr.shape}" if arr.ndim else repr(x)


def as_float_array(x, name):
    """``x`` as a float ndarray; non-numeric input is a ``TypeError``.

    Examples
    --------
    >>> as_float_array([1, 2], "q")
    array([1., 2.])
    >>> as_float_array("1", "q")
    Traceback (most recent call last):
        ...
    TypeError: q must be numeric, got str '1'
    """
    if isinstance(x, (str, bytes)) or x is None:
        raise TypeError(f"{name} must be numeric, got {type(x).__name__} {x!r}")
    try:
        arr = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be numeric, got {type(x).__name__}: {exc}") from None
    return arr


def check_finite(arr, name):
    """``arr`` itself if every entry is finite, else a ``ValueError`` naming it.

    Examples
    --------
    >>> check_finite(np.array([1.0, np.inf]), "qd")
    Traceback (most recent call last):
        ...
    ValueError: qd must be finite, got a value that is NaN or infinite: array([ 1., inf])
    """
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got a value that is NaN or infinite: {arr!r}")
    return arr


def as_scalar(x, name):
    """A finite real number.

    Examples
    --------
    >>> as_scalar(np.float32(0.5), "dt")
    0.5
    >>> as_scalar([0.5], "dt")
    Traceback (most recent call last):
        ...
    TypeError: dt must be a real number, got list of shape (1,)
    """
    if (type(x) is float or type(x) is np.float64) and math.isfinite(x):
        return float(x)  # the usual argument, without the array round trip (a third of a float IK solve)
    if isinstance(x, (bool, str, bytes)) or x is None or not (isinstance(x, numbers.Real) or np.ndim(x) == 0):
        raise TypeError(f"{name} must be a real number, got {_describe(x)}")
    value = float(as_float_array(x, name))
    check_finite(np.array(value), name)
    return value


def as_vector(x, n, name):
    """A finite float vector of shape ``(n,)``.

    Examples
    --------
    >>> as_vector((0, 0, -9.81), 3, "gravity")
    array([ 0.  ,  0.  , -9.81])
    >>> as_vector([0, -9.81], 3, "gravity")
    Traceback (most recent call last):
        ...
    ValueError: gravity must have shape (3,), got shape (2,)
    """
    arr = as_float_array(x, name)
    if arr.shape != (n,):
        raise ValueError(f"{name} must have shape ({n},), got shape {arr.shape}")
    return check_finite(arr, name)


def as_matrix(x, shape, name):
    """A finite float array of exactly ``shape``.

    Examples
    --------
    >>> as_matrix(np.eye(2), (3, 3), "R")
    Traceback (most recent call last):
        ...
    ValueError: R must have shape (3, 3), got shape (2, 2)
    """
    arr = as_float_array(x, name)
    if arr.shape != tuple(shape):
        raise ValueError(f"{name} must have shape {tuple(shape)}, got shape {arr.shape}")
    return check_finite(arr, name)


def as_rotation(R, name="R", tol=ROTATION_TOL):
    """A proper rotation matrix: 3 x 3, finite, orthonormal within ``tol``, det = +1.

    Examples
    --------
    A reflection is orthonormal but not a rotation:

    >>> as_rotation(np.diag([1.0, 1.0, -1.0]))
    Traceback (most recent call last):
        ...
    ValueError: R must be a proper rotation with det = +1, got a reflection (det = -1)
    """
    R = as_matrix(R, (3, 3), name)
    err = np.max(np.abs(R @ R.T - np.eye(3)))
    if err > tol:
        raise ValueError(
            f"{name} must be orthonormal (max |R R^T - I| <= {tol:g}), got max |R R^T - I| = {err:.3g}"
        )
    det = np.linalg.det(R)
    if det < 0:
        raise ValueError(f"{name} must be a proper rotation with det = +1, got a reflection (det = {det:.6g})")
    return R


def as_transform(T, name="T", tol=ROTATION_TOL, batch=False):
    """A homogeneous transform: 4 x 4, last row (0, 0, 0, 1), rotation block orthonormal.

    With ``batch=True``, ``T`` may also be a stack (m, 4, 4); the result is
    then always (m, 4, 4), and a message names the first bad one, ``T[k]``.

    Examples
    --------
    >>> as_transform(np.eye(4), batch=True).shape
    (1, 4, 4)
    >>> bad = np.stack([np.eye(4), np.diag([2.0, 1.0, 1.0, 1.0])])
    >>> as_transform(bad, batch=True)
    Traceback (most recent call last):
        ...
    ValueError: the rotation block of T[1] must be orthonormal (max |R R^T - I| <= 1e-06), got 3
    """
    if batch:
        return _as_transform_stack(T, name, tol)
    T = as_matrix(T, (4, 4), name)
    if np.max(np.abs(T[3] - [0.0, 0.0, 0.0, 1.0])) > tol:
        raise ValueError(f"{name} must be homogeneous with last row [0, 0, 0, 1], got {T[3].tolist()}")
    as_rotation(T[:3, :3], f"the rotation block of {name}", tol)
    return T


def _as_transform_stack(T, name, tol):
    T = check_finite(as_float_array(T, name), name)
    if T.ndim == 2:
        T = T[None]
    if T.ndim != 3 or T.shape[1:] != (4, 4):
        raise ValueError(f"{name} must have shape (4, 4) or (m, 4, 4), got shape {T.shape}")
    bottom = np.max(np.abs(T[:, 3] - [0.0, 0.0, 0.0, 1.0]), axis=1)
    if np.any(bottom > tol):
        k = int(np.argmax(bottom))
        raise ValueError(f"{name}[{k}] must be homogeneous with last row [0, 0, 0, 1], got {T[k, 3].tolist()}")
    R = T[:, :3, :3]
    err = np.max(np.abs(R @ np.swapaxes(R, 1, 2) - np.eye(3)), axis=(1, 2))
    if np.any(err > tol):
        k = int(np.argmax(err))
        raise ValueError(
            f"the rotation block of {name}[{k}] must be orthonormal (max |R R^T - I| <= {tol:g}), got {err[k]:.3g}"
        )
    det = np.linalg.det(R)
    if np.any(det < 0):
        k = int(np.argmin(det))
        raise ValueError(f"the rotation block of {name}[{k}] must be a proper rotation with det = +1, got a reflection")
    return T


def as_float_list(x, n, name):
    """A finite vector of shape (n,) as a list of Python floats, for the single-state fast paths.

    Examples
    --------
    >>> as_float_list(np.array([1, 2]), 2, "q")
    [1.0, 2.0]
    """
    arr = as_float_array(x, name)
    if arr.shape != (n,):
        raise ValueError(f"{name} must have shape ({n},), got shape {arr.shape}")
    out = arr.tolist()
    if not all(map(math.isfinite, out)):
        raise ValueError(f"{name} must be finite, got a value that is NaN or infinite: {out}")
    return out


def as_joint_array(q, n, name="q", check=True):
    """Joint values of shape ``(n,)`` or a batch ``(m, n)``; returns ``(q2d, batched)``.

    ``check=False`` only reshapes, for callers in a loop that validated ``q`` already.

    Examples
    --------
    >>> q2, batched = as_joint_array([0.1, 0.2], 2)
    >>> q2.shape, batched
    ((1, 2), False)
    >>> as_joint_array([[0.1, 0.2, 0.3]], 2)
    Traceback (most recent call last):
        ...
    ValueError: q must have shape (2,) or (m, 2), got shape (1, 3)
    """
    if not check:
        arr = np.asarray(q, dtype=float)
        return (arr, True) if arr.ndim == 2 else (arr[None, :], False)
    arr = as_float_array(q, name)
    if arr.ndim == 1 and arr.shape == (n,):
        return check_finite(arr[None, :], name), False
    if arr.ndim == 2 and arr.shape[1] == n:
        return check_finite(arr, name), True
    raise ValueError(f"{name} must have shape ({n},) or (m, {n}), got shape {arr.shape}")


def as_positive(x, name):
    """A finite real number > 0.

    Examples
    --------
    >>> as_positive(0, "dt")
    Traceback (most recent call last):
        ...
    ValueError: dt must be > 0, got 0.0
    """
    value = as_scalar(x, name)
    if value <= 0:
        raise ValueError(f"{name} must be > 0, got {value}")
    return value


def as_nonnegative(x, name):
    """A finite real number >= 0.

    Examples
    --------
    >>> as_nonnegative(-1, "ki")
    Traceback (most recent call last):
        ...
    ValueError: ki must be >= 0, got -1.0
    """
    value = as_scalar(x, name)
    if value < 0:
        raise ValueError(f"{name} must be >= 0, got {value}")
    return value


def whole_steps(duration, dt):
    """The number of steps ``dt`` in ``duration`` (both checked floats, s), refused unless it is whole.

    The relative slack is for the rounding of duration / dt: 0.3 / 0.1 is off
    by about 1e-16 of the duration.  A duration that really ends a fraction f
    of a step past the grid is off by f / steps; 1e-9 lets that through only
    when f < 1e-9 steps, a negligible part of a step.

    Examples
    --------
    >>> whole_steps(0.3, 0.1)
    3
    >>> whole_steps(1.0, 0.3)
    Traceback (most recent call last):
        ...
    ValueError: duration must be a whole number of steps dt, got duration = 1 s and dt = 0.3 s (3.33333 steps)
    """
    steps = int(round(duration / dt))
    if abs(steps * dt - duration) > 1e-9 * duration:
        raise ValueError(
            f"duration must be a whole number of steps dt, got duration = {duration:g} s and dt = {dt:g} s "
            f"({duration / dt:g} steps)"
        )
    return steps


def check_arm(arm, name="arm"):
    """``arm`` must be a :class:`robolib.kinematics.SerialArm`; returns it.

    Examples
    --------
    >>> check_arm("puma", "model")
    Traceback (most recent call last):
        ...
    TypeError: model must be a SerialArm, got str
    """
    from .kinematics import SerialArm  # here, not at the top: kinematics itself imports this module

    if not isinstance(arm, SerialArm):
        raise TypeError(f"{name} must be a SerialArm, got {type(arm).__name__}")
    return arm
