"""`sedris-light validate` and `schema`: exit codes, the JSON shape of README.md's command line, the text report."""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import jsonschema
import pytest

import sedris_light_schemas
from conftest import ROOT, SAMPLES, run_cli, sample_files

REPORT_SCHEMA = json.loads(sedris_light_schemas.text("report.schema.json"))
CASES = ROOT / "tests" / "cases"


def check_report(out: str) -> dict:
    report = json.loads(out)
    jsonschema.validate(report, REPORT_SCHEMA)
    return report


def test_samples_validate(cli):
    code, out, err = cli("validate", *sample_files())
    assert code == 0, out + err
    assert "valid" in err


def test_json_report_shape(cli):
    code, out, _ = cli("validate", "--format", "json", SAMPLES / "pyramid-example-1.json",
                       CASES / "invalid" / "index-zero.json")
    assert code == 1
    report = check_report(out)
    first, second = report["files"]
    assert first == {"path": str(SAMPLES / "pyramid-example-1.json"), "ok": True, "issues": [], "issues_left_out": 0}
    assert second["ok"] is False
    issue = second["issues"][0]
    assert issue["code"] == "field-range"
    assert issue["pointer"] == "/objects/0/components/2/fields/index"
    assert isinstance(issue["line"], int) and isinstance(issue["column"], int)
    assert report["errors"] == 1 and report["warnings"] == 0


def test_text_report_is_located(cli):
    path = CASES / "invalid" / "index-zero.xml"
    code, out, _ = cli("validate", path)
    assert code == 1
    line = out.splitlines()[0]
    column = path.read_text().splitlines()[12].index(' index="') + 2  # the attribute's name, 1-based
    assert line.startswith(f"{path}:13:{column} /objects/0/components/2/fields/index "
                           "(/Transmittal/Point/Colour_Index/@index) — error:")
    assert line.endswith("[field-range]")


def test_missing_file_is_that_files_error_not_a_usage_error(cli):
    code, out, err = cli("validate", "--format", "json", SAMPLES / "pyramid-example-1.json", "no/such/file.json")
    assert code == 1
    report = check_report(out)
    assert report["files"][1]["issues"][0]["code"] == "file-not-found"
    assert report["files"][0]["ok"] is True


def test_warnings_pass_unless_strict(cli):
    path = CASES / "warning" / "lobe-width-zero.json"
    assert cli("validate", path)[0] == 0
    code, out, _ = cli("validate", "--strict", "--format", "json", path)
    assert code == 1
    assert check_report(out)["files"][0]["ok"] is False


def test_max_issues_counts_what_it_leaves_out(cli):
    path = CASES / "invalid" / "lobe-and-colour-errors-together.json"
    code, out, _ = cli("validate", "--format", "json", "--max-issues", "1", path)
    report = check_report(out)
    assert code == 1
    assert len(report["files"][0]["issues"]) == 1
    assert report["files"][0]["issues_left_out"] == 1
    assert report["errors"] == 2


def test_ignore_and_only(cli):
    path = CASES / "warning" / "lobe-width-zero.json"
    code, out, _ = cli("validate", "--strict", "--ignore", "lobe-width-zero", "--format", "json", path)
    assert code == 0 and check_report(out)["warnings"] == 0
    code, out, _ = cli("validate", "--only", "field-range", "--format", "json",
                       CASES / "invalid" / "index-beyond-table.json")
    assert code == 0 and check_report(out)["files"][0]["issues"] == []


def test_unknown_code_is_a_usage_error(cli):
    code, _, err = cli("validate", "--ignore", "no-such-code", SAMPLES / "pyramid-example-1.json")
    assert code == 2 and "unknown issue code" in err


def test_usage_errors_exit_2(cli):
    assert cli("validate")[0] == 2
    assert cli("validate", "--bogus", "x.json")[0] == 2
    assert cli("validate", "--format", "yaml", "x.json")[0] == 2


def test_folders_and_globs_in_sorted_order(cli, tmp_path):
    (tmp_path / "b").mkdir()
    for name in ("b/z.json", "a.json", "b/a.xml"):
        shutil.copy(SAMPLES / ("pyramid-example-1" + Path(name).suffix), tmp_path / name)
    (tmp_path / "notes.txt").write_text("not a transmittal")
    code, out, _ = cli("validate", "--format", "json", tmp_path, str(tmp_path / "b" / "*.json"))
    paths = [f["path"] for f in check_report(out)["files"]]
    assert paths == sorted(str(tmp_path / n) for n in ("a.json", "b/a.xml", "b/z.json")) + [str(tmp_path / "b/z.json")]
    assert code == 0


def test_empty_folder_and_empty_file(cli, tmp_path):
    (tmp_path / "empty").mkdir()
    (tmp_path / "blank.json").write_text("  \n")
    code, out, _ = cli("validate", "--format", "json", tmp_path / "empty", tmp_path / "blank.json")
    report = check_report(out)
    assert code == 1
    assert [f["issues"][0]["code"] for f in report["files"]] == ["no-transmittals", "file-empty"]


def test_every_case_gives_a_valid_report_and_no_traceback():
    result = run_cli("validate", "--format", "json", CASES / "invalid", CASES / "warning")
    assert result.returncode == 1
    assert "Traceback" not in result.stderr
    report = check_report(result.stdout)
    assert len(report["files"]) == len(json.loads((CASES / "expected.json").read_text()))


def test_jobs_do_not_change_the_report():
    one = run_cli("validate", "--format", "json", "--jobs", "1", CASES / "invalid", CASES / "warning")
    two = run_cli("validate", "--format", "json", "--jobs", "2", CASES / "invalid", CASES / "warning")
    assert one.returncode == two.returncode == 1
    assert one.stdout == two.stdout


@pytest.mark.parametrize("kind, name", [("json", "transmittal.schema.json"), ("xsd", "transmittal.xsd")])
def test_schema_prints_the_committed_file(cli, kind, name):
    code, out, _ = cli("schema", kind)
    assert code == 0
    assert out == (ROOT / "schemas" / name).read_text()
    if kind == "json":
        jsonschema.Draft202012Validator.check_schema(json.loads(out))
