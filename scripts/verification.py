"""Writes the verification manual: every check of railbridge against an independent reference.

Runs the checks of :mod:`railbridge.verification` (closed forms, Frýba's series, the paper's
Tables 3 and 4, the car's frequency response, Newmark's convergence order, the second methods of
the chain) and writes ``docs/VERIFICATION.md`` with each number, its tolerance and whether it
passes, and its figures in ``docs/verification/`` (the folder written whole, atomically). About
two minutes on a 2-core machine. With ``--json`` the last line is one JSON object::

    {"checks": 66, "passed": 65, "known_differences": ["..."], "failed": [],
     "manual": "docs/VERIFICATION.md"}

Exit status 1 when a check fails that is not a known difference (the manual is written all the
same, saying which).
"""

from __future__ import annotations

import argparse
import json
import logging
import platform
import sys
import time
import unicodedata
from pathlib import Path
from typing import Any

from railbridge.io import atomic_folder, atomic_path
from railbridge.output.figures import plot_comparison
from railbridge.verification import SECTIONS, Check, run_sections
from railbridge.version import __version__

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
FIGURES = "verification"
"""The figures' folder, beside the manual."""


def _number(value: float) -> str:
    return f"{value:.6g}"


def _error(check: Check) -> str:
    if check.measure == "order":
        return f"{check.error:.3f}"
    if check.measure == "absolute":
        return f"{check.error:.3g} {check.unit}"
    return f"{100 * check.error:.3g} %"


def _tolerance(check: Check) -> str:
    if check.measure == "order":
        return f"{check.tolerance:g}"
    if check.measure == "absolute":
        return f"{check.tolerance:g} {check.unit}"
    return f"{100 * check.tolerance:g} %"


def _slug(title: str) -> str:
    ascii_title = unicodedata.normalize("NFKD", title.lower()).encode("ascii", "ignore").decode()
    words = "".join(c if c.isalnum() else " " for c in ascii_title).split()
    return "-".join(words)


def manual(
    results: list[tuple[Any, list[Check], dict]], figures: dict[str, str], seconds: float
) -> str:
    """The manual's Markdown."""
    checks = [c for _, section_checks, _ in results for c in section_checks]
    failed = [c for c in checks if c.status == "FAIL"]
    known = [c for c in checks if c.status == "known difference"]
    lines = [
        "# railbridge verification manual",
        "",
        "Every comparison of railbridge against a reference it does not compute itself: closed",
        "forms, Frýba's series, the paper's Tables 3 and 4, an independent linear model of the",
        "car, the convergence order of the time stepping, and the second methods of the chain.",
        "Regenerated from the code by `python scripts/verification.py` (this file is its output;",
        "do not edit it by hand). The tests in `tests/` assert the same comparisons.",
        "",
        f"railbridge {__version__}, Python {platform.python_version()}, "
        f"{platform.system()} {platform.machine()}; {len(checks)} checks: "
        f"{sum(c.passed for c in checks)} pass, {len(known)} known difference(s), "
        f"{len(failed)} fail; {seconds:.0f} s.",
        "",
        "Errors: *relative* is |railbridge - reference| / |reference|; *of peak* is the largest",
        "difference over the whole history divided by the reference's peak (the table shows both",
        "at the reference's peak); *order* is |observed order - 2|; *absolute* the largest",
        "difference in the check's unit.",
        "",
    ]
    if failed:
        lines += ["**Failing checks:**", ""]
        lines += [f"- {c.name}: {_error(c)} > {_tolerance(c)}" for c in failed]
        lines.append("")
    if known:
        lines += ["**Known differences** (outside their tolerance, explained, kept):", ""]
        lines += [f"- {c.name}: {_error(c)} > {_tolerance(c)}: {c.known}." for c in known]
        lines.append("")
    for section, section_checks, _ in results:
        lines += [
            f"## {section.title}",
            "",
            f"Reference: {section.reference}",
            "",
            f"Tolerance: {section.tolerance_note}.",
            "",
            "| check | railbridge | reference | unit | error | tolerance | result |",
            "|---|---:|---:|---|---:|---:|---|",
        ]
        for check in section_checks:
            lines.append(
                f"| {check.name} | {_number(check.measured)} | {_number(check.expected)} | "
                f"{check.unit} | {_error(check)} ({check.measure}) | {_tolerance(check)} | "
                f"{check.status if check.status != 'FAIL' else '**FAIL**'} |"
            )
        lines.append("")
        if section.title in figures:
            lines += [f"![{section.title}]({figures[section.title]})", ""]
    return "\n".join(lines)


def run(output: Path = DOCS) -> dict[str, Any]:
    """Run the checks and write the manual and its figures into ``output``."""
    logging.basicConfig(level=logging.WARNING)
    started = time.perf_counter()
    results = run_sections(
        SECTIONS, progress=lambda title: print(f"  {title} ...", file=sys.stderr)
    )
    seconds = time.perf_counter() - started
    output.mkdir(parents=True, exist_ok=True)
    figures = {}
    with atomic_folder(output / FIGURES) as folder:
        for section, _, curves in results:
            if curves and section.figure:
                xlabel, ylabel = section.figure.split("|")
                name = f"{_slug(section.title)}.png"
                plot_comparison(curves, folder / name, xlabel=xlabel, ylabel=ylabel)
                figures[section.title] = f"{FIGURES}/{name}"
    path = output / "VERIFICATION.md"
    with atomic_path(path) as temporary:
        temporary.write_text(manual(results, figures, seconds) + "\n", encoding="utf-8")
    checks = [c for _, section_checks, _ in results for c in section_checks]
    return {
        "checks": len(checks),
        "passed": sum(c.passed for c in checks),
        "known_differences": [c.name for c in checks if c.status == "known difference"],
        "failed": [c.name for c in checks if c.status == "FAIL"],
        "manual": str(path.relative_to(ROOT) if path.is_relative_to(ROOT) else path),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=DOCS, help="folder of the manual")
    parser.add_argument("--json", action="store_true", help="print one JSON object last")
    args = parser.parse_args(argv)
    summary = run(args.output)
    print(f"{summary['passed']} of {summary['checks']} checks pass; written {summary['manual']}")
    for name in summary["failed"]:
        print(f"  FAIL: {name}")
    if args.json:
        print(json.dumps(summary))
    return 1 if summary["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
