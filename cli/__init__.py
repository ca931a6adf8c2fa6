"""The ``sedris-light`` command line (installed as the package ``sedris_light_cli``)."""
