"""Generated documentation agrees with its source."""
from pathlib import Path

from sedris_light.issues import CODES, render_markdown

ROOT = Path(__file__).parents[1]


def test_issues_md_is_generated_from_the_registry():
    assert (ROOT / "docs" / "ISSUES.md").read_text() == render_markdown(), \
        "regenerate: python schemas/regenerate.py"


def test_every_code_is_listed_once():
    text = (ROOT / "docs" / "ISSUES.md").read_text()
    for code in CODES:
        assert text.count(f"| `{code}` |") == 1


def test_library_never_imports_click_or_prints():
    for path in (ROOT / "sedris_light").rglob("*.py"):
        source = path.read_text()
        assert "import click" not in source, path
        assert "print(" not in source, path


def test_pointer_tokens_round_trip():
    from sedris_light.issues import escape_token, pointer_tokens
    keys = ["a/b", "~x", "~1", "plain", ""]
    pointer = "".join("/" + escape_token(k) for k in keys)
    assert pointer == "/a~1b/~0x/~01/plain/"
    assert pointer_tokens(pointer) == keys
    assert pointer_tokens("") == []
