"""Validation of the workflow configuration against its JSON schema.

The error names the offending key as a dotted path (``uav.eps``), so a bad config
fails before any job runs with a message a user can act on.
"""

from __future__ import annotations

import copy
from pathlib import Path

import jsonschema
import yaml

__all__ = ["ConfigError", "load_schema", "validate_config"]


class ConfigError(ValueError):
    """The configuration does not satisfy the schema."""


def load_schema(path: str | Path) -> dict:
    """Read a YAML (or JSON) schema file."""
    with open(path) as fh:
        return yaml.safe_load(fh)


def _key_path(error: jsonschema.ValidationError) -> str:
    path = ".".join(str(p) for p in error.absolute_path)
    if error.validator == "required":
        missing = error.message.split("'")[1] if "'" in error.message else "?"
        path = f"{path}.{missing}" if path else missing
    elif error.validator == "additionalProperties" and "'" in error.message:
        extra = error.message.split("'")[1]
        path = f"{path}.{extra}" if path else extra
    return path or "<top level>"


def _fill_defaults(validator, properties, instance, schema):
    """The draft's ``properties`` check, after inserting the defaults of missing keys."""
    if isinstance(instance, dict):
        for name, sub in properties.items():
            if "default" in sub and name not in instance:
                instance[name] = copy.deepcopy(sub["default"])
    yield from _PROPERTIES(validator, properties, instance, schema)


_PROPERTIES = jsonschema.Draft202012Validator.VALIDATORS["properties"]
#: A draft 2020-12 validator that fills in ``default`` values while it validates.
_WithDefaults = jsonschema.validators.extend(
    jsonschema.Draft202012Validator, {"properties": _fill_defaults}
)


def validate_config(config: dict, schema: dict | str | Path) -> dict:
    """Validate ``config`` and fill in schema defaults; raise :class:`ConfigError` if invalid.

    Parameters
    ----------
    config : dict
        The merged configuration (e.g. Snakemake's ``config``).
    schema : dict or path
        JSON schema (draft 2020-12), or the path of a YAML file holding it.

    Returns
    -------
    dict
        ``config`` itself, with every missing key that has a schema default filled in.
    """
    if not isinstance(schema, dict):
        schema = load_schema(schema)
    validator = _WithDefaults(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(e.absolute_path))
    if errors:
        lines = [f"config key '{_key_path(e)}': {e.message}" for e in errors]
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(lines))
    return config
