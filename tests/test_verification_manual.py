"""The verification manual is true to the code: regenerated, every check passes (or is a known,
explained difference), and the committed ``docs/VERIFICATION.md`` lists the same checks with the
same outcomes.

Oracle: each check's own reference (closed forms, Frýba's series, Tables 3 and 4, the linear car,
the FE bridge, the fine-step car run: see :mod:`railbridge.verification`); this test only asserts
that the manual's verdicts hold and that the committed manual is not stale.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from railbridge.verification.imported_chain import CHAIN_RUN_KNOWN
from railbridge.verification.quasi_static import QUASI_STATIC_KNOWN
from railbridge.verification.registry import SECTIONS

ROOT = Path(__file__).resolve().parent.parent
ROW = re.compile(r"^\| (?P<name>[^|]+) \|.*\| (?P<status>pass|known difference|\*\*FAIL\*\*) \|$")


def _rows(text: str) -> list[tuple[str, str]]:
    return [(m["name"], m["status"]) for m in map(ROW.match, text.splitlines()) if m]


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory, load_script):
    output = tmp_path_factory.mktemp("docs")
    summary = load_script("verification").run(output)
    return summary, (output / "VERIFICATION.md").read_text(encoding="utf-8"), output


def test_every_check_passes_or_is_a_known_difference(regenerated):
    summary, text, _ = regenerated
    assert summary["failed"] == []
    assert summary["checks"] >= 60
    known = {name.removeprefix("Table 4 quasi-static: ") for name in summary["known_differences"]}
    # the chain's modes against its FE decks: only the quantities whose difference is explained
    chain = {name for name in known if name.startswith("chain-2x18m")}
    for name in chain:
        assert any(f"{end}, modes" in name for end in CHAIN_RUN_KNOWN), name
    assert known - chain == set(QUASI_STATIC_KNOWN)
    for section in SECTIONS:
        assert f"## {section.title}" in text


def test_the_committed_manual_is_current(regenerated):
    _, text, output = regenerated
    committed = (ROOT / "docs" / "VERIFICATION.md").read_text(encoding="utf-8")
    assert _rows(committed) == _rows(text)
    for figure in (output / "verification").iterdir():
        assert (ROOT / "docs" / "verification" / figure.name).is_file()


def test_the_readme_links_the_manual():
    assert "docs/VERIFICATION.md" in (ROOT / "README.md").read_text(encoding="utf-8")
