"""The wheel carries the parameter files, and an installed package finds them from anywhere; the
repository cites nothing a reader outside it cannot open.

Oracle: the files of models/ in the source tree. The wheel is built with hatchling's own builder,
unpacked (an unpacked wheel is what pip installs), and imported in a subprocess started in an
empty folder, so that neither the source tree nor the current directory can help it. The
citations: a regular expression over the tracked text files (the project's own rule: cite the
paper, the standards and the files of the repository, never a folder outside it nor an issue).
"""

from __future__ import annotations

import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    builder = pytest.importorskip("hatchling.builders.wheel")
    out = tmp_path_factory.mktemp("dist")
    (path,) = list(builder.WheelBuilder(str(ROOT)).build(directory=str(out), versions=["standard"]))
    return Path(path)


def test_wheel_contains_every_model_file(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    sources = sorted((ROOT / "models").rglob("*.toml"))
    assert sources
    for source in sources:
        assert f"railbridge/models/{source.relative_to(ROOT / 'models').as_posix()}" in names


def test_installed_package_finds_its_models_from_another_folder(wheel, tmp_path):
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    code = (
        f"import sys; sys.path = [p for p in sys.path if not p.startswith({str(ROOT)!r})];"
        f"sys.path.insert(0, {str(site)!r});"
        "import railbridge;"
        "from railbridge.parameters import models_directory;"
        "b = railbridge.load_bridge('box-girder-36m');"
        "t = railbridge.load_train('xia-emu-2x4');"
        "print(railbridge.__file__, models_directory(), b.geometry.span_length, t.number_of_cars)"
    )
    result = subprocess.run(
        [sys.executable, "-c", code],
        cwd=elsewhere,
        capture_output=True,
        text=True,
        check=True,
        env={"PATH": "/usr/bin:/bin", "PYTHONNOUSERSITE": "1"},
    )
    file, models, span, cars = result.stdout.split()
    assert file.startswith(str(site)) and models.startswith(str(site))
    assert float(span) == 36.0 and int(cars) == 8


CITED_FOLDERS = ("railbridge", "tests", "scripts", "examples", "models", "docs", ".ci")
"""The folders whose files may cite nothing outside the repository (with the files below)."""
CITED_FILES = ("pyproject.toml", "README.md", "CHANGELOG.md")

OUTSIDE_CITATIONS = re.compile(
    # the character classes keep this file from matching its own pattern
    r"\bshared[/]"  # the folder of notes beside the repository, by path or relative path
    r"|\b(?:TABLES|CODES|STYLE|ARCHITECTURE)[.]md\b|\bEXUDYN[_]NOTES\b"  # its notes, by name
    r"|\b[Ii]ssues?[ ]?#?[0-9]"  # an issue by number, one or several
    r"|\b(?i:the[ ](?:issue|brief)(?:'s)?)\b"  # an issue or a brief without its number
    r"|\b(?i:(?:issue|research)[ ]notes)\b"
    r"|\b(?i:session[ ][0-9])|\bCEO\b"
)
"""A citation a reader outside the repository cannot open."""

AWAITING_CLEAN_UP: tuple[str, ...] = ()
"""Files (or folders, ending in "/") still waiting for their citations to be mended."""


def _tracked_text_files() -> list[Path]:
    """The tracked files of the cited folders and files (every file there without git)."""
    try:
        listed = subprocess.run(
            ["git", "ls-files", "-z", "--", *CITED_FOLDERS, *CITED_FILES],
            cwd=ROOT,
            capture_output=True,
            text=True,
            check=True,
        ).stdout.split("\0")
        paths = [ROOT / name for name in listed if name]
    except (OSError, subprocess.CalledProcessError):
        paths = [p for folder in CITED_FOLDERS for p in (ROOT / folder).rglob("*") if p.is_file()]
        paths += [ROOT / name for name in CITED_FILES]
    return [p for p in paths if p.is_file() and "__pycache__" not in p.parts]


def _awaiting(name: str) -> str | None:
    """The entry of :data:`AWAITING_CLEAN_UP` that holds the file ``name``, if any."""
    for entry in AWAITING_CLEAN_UP:
        if name == entry or (entry.endswith("/") and name.startswith(entry)):
            return entry
    return None


def _citations(text: str) -> list[str]:
    return [
        f"line {text.count(chr(10), 0, match.start()) + 1}: {match.group(0)!r}"
        for match in OUTSIDE_CITATIONS.finditer(text)
    ]


def test_the_pattern_finds_each_kind_of_outside_citation():
    # the cited examples in pieces, so that this file does not cite them itself
    cited = [
        "".join(pieces)
        for pieces in (
            ("as mended in shared", "/paper/TABLES", ".md"),
            ("the formula of ../shared", "/CODES", ".md"),
            ("the developers' STYLE", ".md, practice 7"),
            ("Exudyn's behaviour (EXUDYN", "_NOTES)"),
            ("within 0.5 % (issue", " 12's target)"),
            ("Issue", " 12: displacement within 0.5 %"),
            ("the closing note of issues", " 2-6"),
            ("The iss", "ue's target: 1 %"),
            ("reported in the iss", "ue notes"),
            ("the bri", "ef's numbering"),
            ("measured in session", " 21"),
        )
    ]
    clean = [
        "the paper's Table 4, as stored in models/published/paper-table4.toml",
        "EN 1991-2:2003, 6.4.6.4 and Table 6.6",
        "a fixture of scope='session'; after installing one in a running session",
        "shared equally by the car's wheels; the shared bogies",
        "0.5 %: the accuracy required of the simple span's passage",
    ]
    assert [text for text in cited if not _citations(text)] == []
    assert [text for text in clean if _citations(text)] == []


def test_nothing_is_cited_outside_the_repository():
    files = _tracked_text_files()
    assert any(p.name == "test_packaging.py" for p in files)  # this file is searched too
    found, present, waiting = {}, set(), set()
    for path in files:
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:  # a figure or another binary file
            continue
        name = path.relative_to(ROOT).as_posix()
        citations = _citations(text)
        entry = _awaiting(name)
        if entry is None:
            if citations:
                found[name] = citations
            continue
        present.add(entry)
        if citations:
            waiting.add(entry)
    assert found == {}, "cite the paper, a standard or a file of the repository instead"
    # an entry whose files are all mended leaves the list
    assert waiting == present, sorted(present - waiting)


@pytest.mark.parametrize(
    "package",
    [
        "railbridge",
        "railbridge.assessment",
        "railbridge.bridge",
        "railbridge.codes",
        "railbridge.interaction",
        "railbridge.loads",
        "railbridge.parameters",
        "railbridge.study",
        "railbridge.track",
        "railbridge.vehicles",
        "railbridge.verification",
    ],
)
def test_every_public_name_of_a_package_resolves(package):
    """Each name a package's ``__all__`` lists (those loaded on first use too) is there, and is
    the object of the module that defines it (the package only gathers it)."""
    import importlib
    import types

    module = importlib.import_module(package)
    for name in module.__all__:
        value = getattr(module, name)
        home = getattr(value, "__module__", None)
        if isinstance(value, types.ModuleType) or not str(home).startswith("railbridge."):
            continue  # a module, or a constant (which carries no module of its own)
        assert getattr(importlib.import_module(home), name) is value, f"{package}.{name}"
