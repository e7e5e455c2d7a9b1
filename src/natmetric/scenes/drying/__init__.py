"""Drying after a flow or a shaking: the stored memory, the shrinkage and the crack pattern."""

from natmetric.declaration.entry import Committed, SceneEntry


def _scene():
    from natmetric.scenes.drying.declaration import scene

    return scene()


def _committed() -> Committed:
    from natmetric.generated import drying_kernel

    return Committed(drying_kernel,
                     lambda v, drive: (drive, v["dry_rate"], v["yield"], v["t_end"]))  # fmt: skip


def _kernels():
    from natmetric.scenes.drying.declaration import kernel_spec

    return (("drying_kernel", kernel_spec),)


def _commands(sub) -> None:
    from natmetric.scenes.drying.cli import add_commands

    add_commands(sub)


ENTRIES = (
    SceneEntry("drying", "a layer drying on a substrate, and where and how it cracks",
               declaration=_scene, committed=_committed, kernels=_kernels, commands=_commands),
)  # fmt: skip

PUBLIC = {
    "DryingCase": "natmetric.scenes.drying.flow:DryingCase",
    "dry": "natmetric.scenes.drying.flow:dry",
    "crack": "natmetric.scenes.drying.history:crack",
    "residual_memory": "natmetric.scenes.drying.history:residual_memory",
    "release": "natmetric.scenes.drying.deposit:release",
    "supply_cut": "natmetric.scenes.drying.deposit:supply_cut",
    "dry_deposit": "natmetric.scenes.drying.deposit:dry_deposit",
    "Experiment": "natmetric.scenes.drying.predict:Experiment",
    "predict": "natmetric.scenes.drying.predict:predict",
}
