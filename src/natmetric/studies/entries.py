"""Registry entries of scenes whose committed kernel is their declaration's own.

A 2-D label scene's kernel is generated from its declaration (there is no paper's
route with floating-point rewrites to compare it with), so its entry's kernel spec,
committed module and parameters all follow from the declaration: :func:`declared_entry`
builds that :class:`~natmetric.declaration.entry.SceneEntry`.  Light on import (no sympy):
the command line lists scenes without deriving them.
"""

from __future__ import annotations

from collections.abc import Callable

from natmetric.declaration.entry import Committed, SceneEntry


def declared_entry(name: str, doc: str, declaration: Callable[[], object],
                   commands: Callable[[object], None] | None = None) -> SceneEntry:  # fmt: skip
    """The entry of scene ``name``: its declaration, the kernel ``natmetric/generated/
    NAME_kernel.py`` generated from it (its spec: the declaration derived and turned into
    a kernel spec) and its parameters in the declaration's order."""

    def spec():
        from natmetric.codegen.declared import kernel_spec
        from natmetric.declaration.law import derive

        return kernel_spec(derive(declaration()))

    def kernels():
        return ((f"{name}_kernel", spec),)

    def committed() -> Committed:
        import importlib

        module = importlib.import_module(f"natmetric.generated.{name}_kernel")
        names = tuple(declaration().params)

        def parameters(values: dict, drive: float) -> tuple[float, ...]:
            return tuple(float(values[n]) for n in names)

        return Committed(module, parameters)

    return SceneEntry(name, doc, declaration=declaration, committed=committed, kernels=kernels,
                      commands=commands)  # fmt: skip
