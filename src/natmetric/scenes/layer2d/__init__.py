"""The slope's uniform layer on the 2-D label space: the check that it reduces to the column."""

from natmetric.studies.entries import declared_entry


def _scene():
    from natmetric.scenes.layer2d.declaration import scene

    return scene()


def _commands(sub) -> None:
    from natmetric.scenes.layer2d.cli import add_commands

    add_commands(sub)


ENTRIES = (
    declared_entry("layer2d", "the slope's layer on the 2-D label space, against the 1-D column",
                   _scene, _commands),
)  # fmt: skip

#: The package's names in natmetric's top-level API (name -> module:attribute).
PUBLIC = {
    "run_layer2d": "natmetric.scenes.layer2d.flow:run_layer2d",
}
