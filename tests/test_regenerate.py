"""Every generated file is what its generator makes (compared in memory: the tests never write the checkout)."""
from sedris_light import regenerate


def test_no_generated_file_is_stale():
    assert regenerate.stale() == [], "run: python schemas/regenerate.py"


def test_the_class_tables_list_every_modelled_class():
    from sedris_light import model
    text = regenerate.render_all(include_cases=False)["docs/CLASSES.md"].decode()
    for name in model.MODELLED:
        if model.NODE_BY_CLASS[name].drm_class == name:
            assert f"## {name}\n" in text
