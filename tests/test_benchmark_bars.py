"""benchmarks/run.py holds every figure to its bar: a tagged figure (one per layout) to its name's bar, a missing
one is a failure, and the areas of a million lights stay out of a quick run unless named."""
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
import run  # noqa: E402


def test_tagged_figures_meet_the_bar_of_their_name(capsys):
    figures = {"scale_validate_json_ratio": "2.1", "scale_validate_json_ratio[json-top,100000]": "3.2",
               "scale_validate_time_ratio": "0.9", "scale_evaluate_time_ratio[xml-top]": "1.3",
               "scale_evaluate_time_ratio": "1.0", "scale_convert_time_ratio": "0.8"}
    failed = run.check_bars(figures, ["scale"])
    assert failed == ["scale_validate_json_ratio[json-top,100000]", "scale_tiled_convert_time_ratio (missing)",
                      "scale_evaluate_time_ratio[xml-top]", "scale_import_time_ratio (missing)"]
    assert "bar_scale_validate_json_ratio: pass (2.1 <= 3)" in capsys.readouterr().out


@pytest.mark.parametrize("figure, area", [("tiled_open_all_ratio", "tiles"), ("srf_convert_overhead", "srf"),
                                          ("scale_import_time_ratio", "scale"), ("eval_cone_stream_ratio", "lobes"),
                                          ("host_parallel_speedup", "host")])
def test_each_figure_belongs_to_the_area_that_prints_it(figure, area):
    assert run.area(figure) == area
    assert area in run.commands(False, 1, None)


def test_the_million_light_areas_run_only_in_a_full_run(monkeypatch):
    ran = []
    monkeypatch.setattr(run, "run_section", lambda name, command, env, figures: ran.append(name) or True)
    monkeypatch.setattr(run, "check_bars", lambda figures, only: [])
    assert run.main(["--quick", "--no-chart"]) == 0
    assert not set(ran) & set(run.FULL_ONLY) and "host" in ran
    ran.clear()
    assert run.main(["--no-chart"]) == 0
    assert ran == list(run.SECTIONS)
    ran.clear()
    assert run.main(["--quick", "--only", "tiles"]) == 0
    assert ran == ["tiles"]


def test_the_scale_benchmark_runs_and_measures_the_smallest_size_twice(tmp_path, capsys):
    # The benchmark itself, on a few lights: every figure printed, and the smallest size's faster run counts.
    import scale_bench
    assert scale_bench.main(["--sizes", "10,30", "--layouts", "json-top", "--commands", "validate",
                             "--keep", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert out.count("json-top 10 lights") == 2 and "json-top 10 lights again" in out
    per_light = [float(line.split("(")[1].split()[0]) for line in out.splitlines() if line.startswith("  validate")]
    assert len(per_light) == 3      # 10, 30, 10 lights
    ratio = float(out.split("scale_validate_time_ratio: ")[1].split()[0])
    assert ratio == pytest.approx(per_light[1] / min(per_light[0], per_light[2]), rel=0.01)
    assert "scale_validate_memory_per_light: " in out and "scale_validate_json_ratio: " in out
