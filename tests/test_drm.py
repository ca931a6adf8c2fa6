"""Class names: near misses of a modelled class are suggested; DRM names not modelled are warnings."""
import json

import pytest

from sedris_light import drm, model
from sedris_light.api import check_bytes


@pytest.mark.parametrize("name, hint", [("Pyramid_Directional_Ligth", "Pyramid_Directional_Light"),
                                        ("point", "Point"), ("LOBE_DATA", "Lobe_Data"),
                                        ("Colour_Indx", "Colour_Index"), ("Banana", None),
                                        ("Pyramid_Directional_Lite", None)])  # three edits: too far
def test_suggestion_within_two_edits(name, hint):
    assert model.suggest_class(name) == hint


def test_message_carries_the_suggestion(seed_tree):
    seed_tree["objects"][0]["components"][1]["components"][0]["class"] = "Pyramid_Directional_Ligth"
    issue = check_bytes(json.dumps(seed_tree).encode(), "x.json").issues[0]
    assert issue.code == "class-unknown"
    assert issue.message.endswith("did you mean Pyramid_Directional_Light?")


def test_classification():
    assert model.classify("Point") == "modelled"
    assert model.classify("Cone_Directional_Light") == "modelled"
    assert model.classify("Volume_Light_Behaviour") == "not-supported"
    assert model.classify("Aggregate_Geometry") == "not-modelled"
    assert model.classify("Conical_Directional_Light") == "unknown"  # not a DRM name: the sibling is Cone_Directional_Light
    assert len(drm.drm_class_names()) > 290
