"""The chapters' drawings: one module per topic, each figure a named function.

A notebook's figure cell shows the lines of the equation it illustrates and one
call to a function here; the drawing's plumbing (arrows, labels, limits) stays
out of the student's way.  Every function draws on axes or a figure it is given
and returns what it drew, so that tests can check it without looking at pixels.
"""
