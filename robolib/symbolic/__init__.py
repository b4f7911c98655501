"""Sympy twins of robolib's numeric functions.

``robolib.symbolic.kinematics`` holds the link transform, forward kinematics
and the PUMA 560 closed form (Chapter 3); ``robolib.symbolic.dynamics`` the
planar Jacobians and the 2-link M, V, G (Chapters 5 and 6).  Every result is
checked against its numeric twin in the tests.
"""
