"""Code generation: a kernel spec -> a Python module with the kernel and its integrator.

:mod:`.spec` (what a scene hands over), :mod:`.render` (the printer), :mod:`.committed`
(the built-in kernels under natmetric.generated, drift-checked), :mod:`.build` (user
scenes, generated into a per-user cache).
"""
