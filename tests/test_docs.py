"""The documentation kept honest, cheaply: the README's promises and the site's table of contents.

The site itself is built in CI (``.ci/run``: Sphinx with warnings as errors); these tests check
what a reader meets first without building it: the README is short, holds the two commands CI
and a newcomer run, its links and figure exist and its Python example runs; every page a
toctree of ``docs/`` lists exists (or is one the build generates).
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
DOCS = ROOT / "docs"

README_MAX_LINES = 150
"""The README is a page a newcomer reads in a minute; the manual is the site."""

COMMANDS = (
    "python -m pip install -e . && railbridge run paper-n5",
    "python -m pip install -e '.[test,distributed]' && python -m pytest",
)
"""The README's two commands: install and the paper's scenario; the tests (CI runs the second)."""

PAPER_MOMENT_TOLERANCE = 0.05
"""The example's mid-span moment against the paper's Table 4 (n = 5) [-]: the dynamic column
depends on irregularity amplitudes and notch sizes the paper does not give (railbridge's are in
models/irregularities/; the verification manual states the difference row by row)."""

GENERATED = {"auto_gallery/index", "reference/api/railbridge"}
"""Toctree entries the build writes (sphinx-gallery's index, the API pages of docs/_ext)."""


def _readme() -> str:
    return README.read_text(encoding="utf-8")


def test_readme_is_short():
    lines = _readme().splitlines()
    assert len(lines) <= README_MAX_LINES, f"README.md has {len(lines)} lines"


@pytest.mark.parametrize("command", COMMANDS)
def test_readme_holds_the_commands(command):
    blocks = re.findall(r"```bash\n(.*?)```", _readme(), flags=re.S)
    assert any(command in block.splitlines() for block in blocks), command


def test_readme_links_and_figure_exist():
    targets = re.findall(r"\]\(([^)#\s]+)\)", _readme())
    local = [t for t in targets if not re.match(r"[a-z]+://", t)]
    assert any(t.endswith(".png") for t in local), "the README shows no figure"
    missing = [t for t in local if not (ROOT / t).exists()]
    assert not missing, f"README.md links to missing files: {missing}"


def _toctree_entries(page: Path) -> list[str]:
    text = page.read_text(encoding="utf-8")
    entries = []
    for block in re.findall(r"```\{toctree\}\n(.*?)```", text, flags=re.S):
        for line in block.splitlines():
            line = line.strip()
            if line and not line.startswith(":"):
                entries.append(line)
    return entries


def test_every_toctree_page_exists():
    pages = sorted(DOCS.rglob("*.md"))
    pages = [p for p in pages if "_build" not in p.parts and "_generated" not in p.parts]
    missing, listed = [], 0
    for page in pages:
        for entry in _toctree_entries(page):
            listed += 1
            name = (page.parent / entry).resolve().relative_to(DOCS.resolve()).as_posix()
            if name in GENERATED:
                continue
            if not any((DOCS / f"{name}{suffix}").is_file() for suffix in (".md", ".rst")):
                missing.append(f"{page.relative_to(ROOT)}: {entry}")
    assert listed > 20, f"only {listed} toctree entries found: is the index read?"
    assert not missing, f"toctree entries without a page: {missing}"


def test_gallery_examples_have_a_title():
    examples = sorted((DOCS / "gallery").glob("plot_*.py"))
    assert examples
    for example in examples:
        docstring = example.read_text(encoding="utf-8").split('"""')[1]
        title = docstring.strip().splitlines()
        assert len(title) > 2 and set(title[1]) == {"="}, f"{example.name}: no title"


def test_readme_python_example_runs(tmp_path):
    blocks = re.findall(r"```python\n(.*?)```", _readme(), flags=re.S)
    assert len(blocks) == 1
    code = blocks[0]
    assert len(code.strip().splitlines()) <= 12, "the README's example is a ten-line one"
    completed = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, check=False
    )
    assert completed.returncode == 0, completed.stderr[-2000:]
    # it printed the paper's mid-span moment, within 5 % of the paper's Table 4 (n = 5)
    printed = re.search(r"vertical bending moment midspan: (\S+) N m", completed.stdout)
    assert printed, completed.stdout
    assert float(printed.group(1)) == pytest.approx(-24913e3, rel=PAPER_MOMENT_TOLERANCE)
    assert (tmp_path / "results" / "paper-n5" / "report.md").is_file()


def test_the_guide_s_minimal_bridge_file_is_the_simply_supported_beam_of_its_numbers():
    """The check page's bridge file (material, section, span, damping, nothing else) loads without
    a warning and is the simply supported Euler-Bernoulli beam of its numbers: its first vertical
    bending frequency against pi / (2 L^2) sqrt(E I / m) (Blevins 1979, table 8-1a)."""
    import math
    import warnings

    from railbridge.bridge.beam import beam_model
    from railbridge.bridge.files import load_bridge
    from railbridge.bridge.modes import beam_modes

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        bridge = load_bridge(DOCS / "examples" / "composite-22m.toml")
    section, length = bridge.section, bridge.geometry.span_length
    stiffness = bridge.material.elastic_modulus * section.vertical_bending_inertia
    closed_form = math.pi / (2 * length**2) * math.sqrt(stiffness / section.mass_per_length)
    first = beam_modes(beam_model(bridge), 6).family("vertical bending")[0]
    assert first == pytest.approx(closed_form, rel=1e-4)  # 44 elements: 7e-8 measured
