"""Hypothesis strategies for random serial arms, shared by the velocity and dynamics tests."""

import numpy as np
from hypothesis import strategies as st

from robolib.dynamics import box_inertia, rotate_inertia
from robolib.kinematics import Link
from robolib.transforms import rot_axis

angle = st.floats(-np.pi, np.pi, allow_nan=False)


@st.composite
def dh_links(draw, max_links, massive=False):
    """1 to ``max_links`` links with any DH parameters, revolute or prismatic.

    With ``massive=True`` each link also gets a mass, a centre of mass and the
    inertia of a box of random size in a random orientation.
    """
    links = []
    for _ in range(draw(st.integers(1, max_links))):
        mass_properties = {}
        if massive:
            mass = draw(st.floats(0.1, 5.0))
            box = box_inertia(mass, *(draw(st.floats(0.02, 0.5)) for _ in range(3)))
            R = rot_axis(draw(st.lists(st.floats(-1, 1), min_size=3, max_size=3).filter(lambda k: np.linalg.norm(k) > 0.1)), draw(angle))
            mass_properties = dict(
                mass=mass,
                com=draw(st.lists(st.floats(-0.3, 0.3), min_size=3, max_size=3)),
                inertia=rotate_inertia(box, R),
            )
        links.append(
            Link(
                draw(st.sampled_from([0.0, np.pi / 2, -np.pi / 2, draw(angle)])),
                draw(st.floats(0.0, 0.5)),
                draw(st.floats(-0.3, 0.3)),
                draw(angle),
                joint=draw(st.sampled_from(["revolute", "revolute", "prismatic"])),
                **mass_properties,
            )
        )
    return links


#: Every joint of the PUMA 560 and each of its two limits, (joint, 0 for the lower or 1 for the upper).
JOINT_LIMITS = [(joint, side) for joint in range(6) for side in (0, 1)]


def on_limit(arm, joint, side, q_deg=(10.0, -40.0, 30.0, 20.0, 30.0, 40.0)):
    """A configuration of ``arm`` (rad) with ``joint`` exactly on its lower (side 0) or upper (side 1) limit."""
    q = np.radians(q_deg)
    q[joint] = arm.qlim[joint, side]
    return q
