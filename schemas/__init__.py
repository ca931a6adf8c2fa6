"""The schemas that sedris-light publishes, shipped as package data.

The folder is installed as the package ``sedris_light_schemas`` so that ``sedris-light schema`` prints the
committed files whether the project is installed editable or from a wheel.
"""
from importlib import resources


def path(name: str):
    """A traversable for one file in this folder (``transmittal.schema.json``, ``usd/plugInfo.json``, ...)."""
    return resources.files(__name__).joinpath(name)


def text(name: str) -> str:
    return path(name).read_text(encoding="utf-8")
