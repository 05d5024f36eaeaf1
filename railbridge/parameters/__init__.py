"""Parameter files: the schema of their tables and the catalogue that finds and reads them.

- :mod:`railbridge.parameters.schema`: :func:`quantity_field` and :func:`choice_field` fields,
  :class:`Parameters` (self-checking value objects), :class:`Meta`, the table builders;
- :mod:`railbridge.parameters.catalogue`: the bundled models, name and reference resolution,
  reading TOML, the published data sets;
- :mod:`railbridge.parameters.templates`: commented templates of parameter files written from
  the schema (``railbridge new``).

The parameter classes of each model live with the model: the bridge's in
:mod:`railbridge.bridge.parameters`, a vehicle type's beside it in :mod:`railbridge.vehicles`, the
train's in :mod:`railbridge.vehicles.train`, the irregularities' in
:mod:`railbridge.track.irregularities`, the scenario's in :mod:`railbridge.scenario`.
"""

from __future__ import annotations

from .catalogue import (
    catalogue,
    load_published,
    models_directory,
    published_part,
    read_toml,
    resolve,
    resolve_reference,
)
from .schema import (
    Meta,
    Parameters,
    build_document,
    build_table,
    choice_field,
    coerce,
    quantity_field,
)

__all__ = [
    "Meta",
    "Parameters",
    "build_document",
    "build_table",
    "catalogue",
    "choice_field",
    "coerce",
    "load_published",
    "models_directory",
    "published_part",
    "quantity_field",
    "read_toml",
    "resolve",
    "resolve_reference",
]
