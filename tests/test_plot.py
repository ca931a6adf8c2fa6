"""The lobe picture (sedris_light.plot)."""
from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest

from sedris_light import plot
from sedris_light.errors import OutputError, SedrisLightError
from test_numerics import make_light, seed_example_1, seed_example_2

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("light", [seed_example_1(), seed_example_2(), make_light(omni=True),
                                   make_light(widths=(0.0, 1.0)), make_light(widths=(2 * math.pi, math.pi),
                                                                             invisible_behind=True, minimum=0.2)],
                         ids=["seed-1", "seed-2", "omni", "width-0", "wide"])
def test_plot_writes_a_png(tmp_path, light):
    target = tmp_path / "lobe.png"
    plot.plot_lobe(light, target)
    data = target.read_bytes()
    assert data.startswith(PNG_MAGIC) and len(data) > 10_000
    assert [p.name for p in tmp_path.iterdir()] == ["lobe.png"]       # no temporary file left behind


def test_plot_other_formats_and_a_bad_suffix(tmp_path):
    plot.plot_lobe(seed_example_1(), tmp_path / "lobe.svg")
    assert (tmp_path / "lobe.svg").read_text().lstrip().startswith("<?xml")
    with pytest.raises(plot.PlotError, match=".png"):
        plot.plot_lobe(seed_example_1(), tmp_path / "lobe.jpg")


def test_plot_into_a_missing_folder_is_an_output_error(tmp_path):
    with pytest.raises(OutputError):
        plot.plot_lobe(seed_example_1(), tmp_path / "missing" / "lobe.png")


def test_lobe_image_is_the_evaluation():
    light = seed_example_1()
    angles, intensity, source, valid, extent = plot.lobe_image(light, grid=201)
    centre = 100
    assert angles[centre] == 0.0 and intensity[centre, centre] == 0.9 and source[centre, centre] == 1
    assert extent == pytest.approx(1.6 * 0.52 + math.radians(5))
    assert valid.all()                          # the window stays in front of the light's plane
    inside = (np.abs(angles)[None, :] < 0.52) & (np.abs(angles)[:, None] < 0.52)
    assert ((source == 1) == inside).all() and (source[~inside] == 2).all()


def test_lobe_image_marks_pairs_that_are_no_direction():
    angles, intensity, source, valid, extent = plot.lobe_image(make_light(widths=(6.0, 6.0)), grid=101)
    assert extent == math.pi
    ah, av = np.abs(angles)[None, :], np.abs(angles)[:, None]
    mixed = ((ah < math.pi / 2) != (av < math.pi / 2)) & (ah != math.pi / 2) & (av != math.pi / 2)
    assert (~valid == mixed).all() and np.isnan(intensity[~valid]).all()


def test_missing_matplotlib_says_what_to_install(tmp_path, monkeypatch):
    for name in [n for n in sys.modules if n == "matplotlib" or n.startswith("matplotlib.")]:
        monkeypatch.setitem(sys.modules, name, None)
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    with pytest.raises(plot.PlotError, match=r"install sedris-light\[plot\]") as info:
        plot.plot_lobe(seed_example_1(), tmp_path / "lobe.png")
    assert isinstance(info.value, SedrisLightError)
    assert not (tmp_path / "lobe.png").exists()


def test_importing_plot_does_not_import_matplotlib():
    code = "import sys, sedris_light.plot; assert 'matplotlib' not in sys.modules"
    subprocess.run([sys.executable, "-c", code], check=True, cwd=os.path.dirname(os.path.dirname(__file__)))
