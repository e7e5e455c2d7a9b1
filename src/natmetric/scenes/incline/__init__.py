"""A finite layer of paste on an incline, on the 2-D label space."""

from natmetric.studies.entries import declared_entry


def _scene():
    from natmetric.scenes.incline.declaration import scene

    return scene()


def _commands(sub) -> None:
    from natmetric.scenes.incline.cli import add_commands

    add_commands(sub)


ENTRIES = (
    declared_entry("incline", "a finite layer on an incline thinning to its yield thickness "
                              "(2-D labels)", _scene, _commands),
)  # fmt: skip

#: The package's names in natmetric's top-level API (name -> module:attribute).
PUBLIC = {
    "run_incline": "natmetric.scenes.incline.flow:run_incline",
}
