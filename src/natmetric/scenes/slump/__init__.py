"""The slump: a block of paste collapsing on a horizontal wall, on the 2-D label space."""

from natmetric.studies.entries import declared_entry


def _scene():
    from natmetric.scenes.slump.declaration import scene

    return scene()


def _commands(sub) -> None:
    from natmetric.scenes.slump.cli import add_commands

    add_commands(sub)


ENTRIES = (
    declared_entry("slump", "a block of paste slumping on a wall to arrest (2-D labels)",
                   _scene, _commands),
)  # fmt: skip

#: The package's names in natmetric's top-level API (name -> module:attribute).
PUBLIC = {
    "run_slump": "natmetric.scenes.slump.flow:run_slump",
}
