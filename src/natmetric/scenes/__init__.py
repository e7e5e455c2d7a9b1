"""Scenes: a kinematic ansatz, a natural-metric parametrization and forcing.

A scene models only what it needs; its unknowns are fields of (some of) the
labels and t.  The slope scene (section IV of the paper) is in :mod:`.slope`.
"""
