"""``sedris-light schema``: print the input schemas that schemas/ holds."""
from __future__ import annotations

import click

SCHEMA_FILES = {"json": "transmittal.schema.json", "xsd": "transmittal.xsd"}


@click.command()
@click.argument("kind", type=click.Choice(list(SCHEMA_FILES)))
def schema(kind):
    """Print the input schema: the JSON Schema (json) or the XSD (xsd)."""
    import sedris_light_schemas
    click.echo(sedris_light_schemas.text(SCHEMA_FILES[kind]), nl=False)
    return 0
