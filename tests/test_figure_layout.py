"""Every text of the figures the commands write lies inside its figure, every y label beside its
own panel.

Oracle: matplotlib's own layout, measured after the draw the figures are saved with
(``Text.get_window_extent``): the extent of every text matplotlib draws (tick labels only at the
ticks within the view) inside the figure's box, and each panel's y label within the panel's
height (a label taller than its panel runs into its neighbours: the histories' longest did).
"""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from matplotlib.text import Text

from railbridge.analysis import run_scenario
from railbridge.bridge import load_bridge
from railbridge.cli import main
from railbridge.codes.dynamic_check import check_bridge
from railbridge.loads.axle_trains import hslm_a
from railbridge.output import figures, study_figures
from railbridge.output.report import write_check, write_results
from railbridge.scenario import load_scenario

QUICK = Path(__file__).parent / "data" / "study" / "scenarios" / "quick.toml"
SLACK = 0.5
"""Pixels of rounding allowed at an edge."""


@pytest.fixture
def saved(monkeypatch):
    """Every figure the output modules save, by file name."""
    drawn: dict[str, object] = {}
    original = figures.save_figure

    def recording(figure, path):
        result = original(figure, path)
        drawn[Path(path).name] = figure
        return result

    monkeypatch.setattr(figures, "save_figure", recording)
    monkeypatch.setattr(study_figures, "save_figure", recording)
    return drawn


def _drawn_texts(figure) -> list[Text]:
    """The texts matplotlib draws: visible and not empty; tick labels at ticks in the view."""
    hidden = set()
    for axes in figure.axes:
        for axis in (axes.xaxis, axes.yaxis):
            low, high = sorted(axis.get_view_interval())
            margin = 1e-9 * (high - low)
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                if not low - margin <= tick.get_loc() <= high + margin:
                    hidden.update({id(tick.label1), id(tick.label2)})
    return [
        text
        for text in figure.findobj(Text)
        if text.get_visible() and text.get_text().strip() and id(text) not in hidden
    ]


def _layout_faults(name: str, figure) -> list[str]:
    renderer = figure.canvas.get_renderer()
    box = figure.bbox
    faults = []
    for text in _drawn_texts(figure):
        extent = text.get_window_extent(renderer)
        if (
            extent.x0 < box.x0 - SLACK
            or extent.y0 < box.y0 - SLACK
            or extent.x1 > box.x1 + SLACK
            or extent.y1 > box.y1 + SLACK
        ):
            faults.append(f"{name}: {text.get_text()!r} outside the figure")
    for axes in figure.axes:
        label = axes.yaxis.label
        if not label.get_text():
            continue
        extent, panel = label.get_window_extent(renderer), axes.get_window_extent(renderer)
        if extent.y0 < panel.y0 - SLACK or extent.y1 > panel.y1 + SLACK:
            faults.append(f"{name}: y label {label.get_text()!r} beyond its panel")
    return faults


def _assert_laid_out(saved: dict[str, object], names: set[str]) -> None:
    assert names <= set(saved), set(saved)
    faults = [fault for name in sorted(saved) for fault in _layout_faults(name, saved[name])]
    assert not faults, faults


def test_the_figures_of_a_run(saved, tmp_path):
    # the paper's quantities on the quick scenario's deck; the histories' labels are the
    # longest of any figure ("horizontal bending moment midspan [kN m]")
    run = run_scenario(load_scenario(QUICK))
    write_results(run, tmp_path / "run")
    _assert_laid_out(
        saved, {"table4_histories.png", "envelopes.png", "car_loads.png", "amplification.png"}
    )


def test_the_figures_of_modes_and_of_a_check(saved, tmp_path):
    assert main(["--quiet", "modes", "--output", str(tmp_path / "modes")]) == 0
    bridge = load_bridge("box-girder-18m")
    trains = [hslm_a(k) for k in range(1, 11)]  # the legend of ten trains
    check = check_bridge(
        bridge, 200 / 3.6, trains=trains, speed_step=60 / 3.6, damping_ratio="file", processes=1
    )
    write_check(check, tmp_path / "check")
    _assert_laid_out(saved, {"vehicle_modes.png", "bridge_modes.png", "check.png"})


def test_the_figure_of_a_monte_carlo_study(saved, tmp_path):
    names = study_figures.MONTE_CARLO_COLUMNS
    rng = np.random.default_rng(1)
    rows = [
        {
            "status": "done",
            **{name: float(value) for name, value in zip(names, rng.random(4), strict=True)},
        }
        for _ in range(6)
    ]
    units = dict(zip(names, ("N m", "m", "m/s^2", "m/s^2"), strict=True))
    table = SimpleNamespace(rows=rows, columns=list(names), units=units)
    study_figures.plot_monte_carlo(table, tmp_path / "monte_carlo.png", title="a study")
    _assert_laid_out(saved, {"monte_carlo.png"})
