"""The docs' class tables (``docs/CLASSES.md``), written from the class description (:mod:`sedris_light.model`)."""
from __future__ import annotations

import typing

from . import model as description


range_text = description.range_text
unit_text = description.unit_text


def _type_text(info) -> str:
    kind = description.value_kind(info.annotation)
    if kind == "enum":
        values = typing.get_args(info.annotation)
        return "one of " + ", ".join(f"`{v}`" for v in values) if len(values) <= 3 else \
            f"enumerant ({len(values)} names)"
    return _KIND_TEXT[kind]


_KIND_TEXT = {"bool": "boolean", "int": "integer", "real": "real", "vector": "vector of 3 reals",
              "set": "set of names", "str": "text"}


def _cardinality(least: int, most: int | None) -> str:
    if most is None:
        return f"{least}..*"
    return str(least) if least == most else f"{least}..{most}"


def render_classes_markdown() -> str:
    out = ["# Classes modelled", "",
           "Generated from the class description (`sedris_light/model.py`) by `python schemas/regenerate.py`;",
           "a test fails when this file is stale. Every other DRM 4.1 class is passed over with a warning "
           "(containers are looked through for lights).", ""]
    for name in description.MODELLED:
        model = description.NODE_BY_CLASS[name]
        if model.drm_class != name:
            continue
        out += [f"## {name}", ""]
        aliases = [n for n in model.drm_names if n != name]
        if aliases:
            out += [f"Also read as: {', '.join(aliases)} (each only in a transmittal of its SRF).", ""]
        if model.TOP_LEVEL:
            out += ["Stands at the top level or inside a DRM container.", ""]
        rows = []
        for fields_model in description.field_models(name):
            for field_name, info in fields_model.model_fields.items():
                default = "required" if info.is_required() else repr(info.default)
                rows.append(f"| `{field_name}` | {_type_text(info)} | {range_text(info)} | {unit_text(info)} | "
                            f"{default} |")
        if rows:
            out += ["| field | type | range | unit | default |", "|---|---|---|---|---|", *rows, ""]
        if model.COMPONENTS:
            out += ["| component | count |", "|---|---|"]
            out += [f"| {child} | {_cardinality(*bounds)} |" for child, bounds in model.COMPONENTS.items()]
            out.append("")
        if model.ASSOCIATED_TO:
            out += [f"Associated to exactly one {model.ASSOCIATED_TO}.", ""]
        if model.check.__func__ is not description.DRMObject.check.__func__:
            out += [f"Rules of its own: see `{model.__name__}.check` in `sedris_light/model.py`.", ""]
    return "\n".join(out).rstrip("\n") + "\n"
