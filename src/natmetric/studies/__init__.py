"""Studies over scenes: generic runs of a declared scene, figure helpers."""
