"""Figures of a scenario run and of the modes (with :mod:`railbridge.output.study_figures`, the
only modules that import matplotlib).

Figures are drawn on ``matplotlib.figure.Figure`` objects, without pyplot, so nothing here
depends on or changes a global backend; each is saved atomically as PNG.
"""

from __future__ import annotations

import textwrap
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator, NullLocator

from ..io import atomic_path
from ..loads.condensation import CONDENSED_LOADS
from ..quantities import display_scale
from ..results import extreme_index

__all__ = [
    "plot_amplification",
    "plot_comparison",
    "plot_bridge_modes",
    "plot_envelopes",
    "plot_histories",
    "plot_vehicle_modes",
    "plot_vehicle_run",
    "panel_label",
    "save_figure",
    "write_mode_figures",
]

DPI = 120
"""Resolution of saved figures [dots per inch]."""


PNG_COMPRESSION = 1
"""zlib level of the PNG files [-]: the fastest. Level 6, zlib's default, spends a large share of
a figure's time in the encoder; the files are about 1.5 times larger at level 1."""


def save_figure(figure: Figure, path: str | Path) -> Path:
    """Save a figure as PNG, atomically; returns the path.

    Drawn by Agg at :data:`DPI` and written as RGB: the figures are opaque (a white face), and
    the alpha channel ``savefig`` writes is a quarter of the data the PNG encoder filters and
    compresses, for the same pixels."""
    from matplotlib import __version__ as matplotlib_version
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image, PngImagePlugin

    figure.set_dpi(DPI)
    canvas = FigureCanvasAgg(figure)
    canvas.draw()
    width, height = canvas.get_width_height()
    image = Image.frombuffer("RGBA", (width, height), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
    text = PngImagePlugin.PngInfo()
    text.add_text("Software", f"Matplotlib version{matplotlib_version}, https://matplotlib.org/")
    with atomic_path(path) as temporary:
        image.convert("RGB").save(
            temporary, format="png", compress_level=PNG_COMPRESSION, dpi=(DPI, DPI), pnginfo=text
        )
    return Path(path)


def fixed_margins(
    figure: Figure,
    *,
    left: float = 1.0,
    right: float = 0.25,
    top: float = 0.55,
    bottom: float = 0.55,
    hspace: float = 0.45,
    wspace: float = 0.6,
) -> None:
    """Fixed margins and gaps in inches (instead of a layout engine, which took a third of a
    figure's time): labels of two lines at the left, a title at the top."""
    width, height = figure.get_size_inches()
    rows, columns = figure.axes[0].get_subplotspec().get_gridspec().get_geometry()
    panel_height = (height - top - bottom - hspace * (rows - 1)) / rows
    panel_width = (width - left - right - wspace * (columns - 1)) / columns
    figure.subplots_adjust(
        left=left / width,
        right=1.0 - right / width,
        top=1.0 - top / height,
        bottom=bottom / height,
        hspace=hspace / panel_height,
        wspace=wspace / panel_width,
    )


PANEL_LABEL_WIDTH = 18
"""Characters a line of a stacked panel's y label holds: at 7 pt (about 6.5 px a character at
:data:`DPI`) 18 characters fit the 1.25 in of a history's panel with room to spare."""


LABELLED_LEFT = 1.4
"""The left margin of the stacked panels with wrapped labels [in]: up to four lines of a 7 pt
label beside tick labels of six characters ("-24000")."""


def panel_label(name: str, unit: str | None = None, width: int = PANEL_LABEL_WIDTH) -> str:
    """A y label wrapped to lines of at most ``width`` characters, the unit in brackets on a
    line of its own (a long label on one line runs out of its panel, up and down into its
    neighbours)."""
    lines = textwrap.wrap(name, width) or [name]
    return "\n".join([*lines, *([f"[{unit}]"] if unit is not None else [])])


def stacked_panels(figure: Figure, count: int) -> list[Any]:
    """``count`` panels one above the other on one x axis, ticks on the bottom one only.

    Not ``sharex``: shared axes share their tick locator, so every panel would build (and
    draw) the hidden ticks, most of a stacked figure's time; here the upper panels have no x
    ticks, the y axes at most five, and the x limits are set equal by :func:`align_x`."""
    axes = list(figure.subplots(count, 1, squeeze=False)[:, 0])
    for axis in axes:
        axis.yaxis.set_major_locator(MaxNLocator(nbins=4))
    for axis in axes[:-1]:
        axis.xaxis.set_major_locator(NullLocator())
    return axes


def align_x(axes: list[Any]) -> None:
    """The x limits of every panel set to those of all their data."""
    lows, highs = zip(*(axis.get_xlim() for axis in axes), strict=True)
    for axis in axes:
        axis.set_xlim(min(lows), max(highs))


def _body_extents(vehicle: Any) -> dict[str, tuple[float, float, float, float]]:
    """Longitudinal and lateral extent of each body, from the points its suspensions use [m]."""
    extents = {}
    for body in vehicle.bodies():
        points = [s.position for s in vehicle.suspensions() if body.name in (s.upper, s.lower)] or [
            body.position
        ]
        xs = [p[0] for p in points]
        ys = [p[1] for p in points]
        extents[body.name] = (min(xs), max(xs), min(ys), max(ys))
    return extents


def plot_vehicle_modes(vehicle: Any, modes: Any, path: str | Path, count: int = 6) -> Path:
    """Side view (x-z) and end view (y-z) of the lowest vehicle modes, one row per mode.

    Parameters
    ----------
    vehicle : VehicleType
        The vehicle whose modes these are.
    modes : VehicleModes
        From :func:`railbridge.vehicles.modal.vehicle_modes`.
    path : str or Path
        PNG file to write.
    count : int
        Number of modes to draw.
    """
    count = min(count, len(modes))
    extents = _body_extents(vehicle)
    index = {dof: i for i, dof in enumerate(modes.dofs)}
    figure = Figure(figsize=(9.0, 1.9 * count))
    axes = figure.subplots(count, 2, squeeze=False, width_ratios=[3, 1])
    for k in range(count):
        shape = modes.shapes[:, k]
        largest = np.max(np.abs(shape)) or 1.0
        scale = 0.4 / largest

        def value(body: str, dof: str, shape: np.ndarray = shape) -> float:
            i = index.get((body, dof))
            return 0.0 if i is None else float(shape[i])

        side, end = axes[k]
        for body in vehicle.bodies():
            x0, x1, y0, y1 = extents[body.name]
            cx, cy, cz = body.position
            xs = np.array([x0, x1]) if x1 > x0 else np.array([cx - 0.5, cx + 0.5])
            ys = np.array([y0, y1]) if y1 > y0 else np.array([cy - 0.5, cy + 0.5])
            side.plot(xs, [cz, cz], color="0.8", lw=3)
            dz_side = value(body.name, "z") - value(body.name, "ry") * (xs - cx)
            side.plot(xs, cz + scale * dz_side, lw=3, label=body.name)
            end.plot(ys, [cz, cz], color="0.8", lw=3)
            dz_end = value(body.name, "z") + value(body.name, "rx") * (ys - cy)
            dy_end = value(body.name, "y")
            end.plot(ys + scale * dy_end, cz + scale * dz_end, lw=3)
        for wheel in vehicle.wheels():
            side.plot(wheel.position[0], wheel.position[2], "ko", ms=3)
            end.plot(wheel.position[1], wheel.position[2], "ko", ms=3)
        side.set_title(
            f"mode {k + 1}: {modes.frequencies[k]:.3f} Hz, {modes.labels[k]}", fontsize=9
        )
        side.set_ylabel("z [m]")
        end.set_title("end view", fontsize=9)
        end.set_aspect("equal", adjustable="datalim")
    axes[-1][0].set_xlabel("x [m] (travel to the right)")
    axes[-1][1].set_xlabel("y [m]")
    axes[0][0].legend(fontsize=7, loc="upper right")
    fixed_margins(figure, left=0.7, top=0.35, hspace=0.55)
    return save_figure(figure, path)


def plot_bridge_modes(
    positions: np.ndarray,
    components: dict[str, np.ndarray],
    frequencies: np.ndarray,
    names: tuple[str, ...],
    path: str | Path,
) -> Path:
    """Mode shapes of the bridge along the span, one panel per mode.

    Parameters
    ----------
    positions : numpy.ndarray
        Node positions along the span [m].
    components : dict
        ``{"uy": array (nodes x modes), "uz": ..., "rx": ...}`` mode-shape components.
    frequencies : numpy.ndarray
        Frequencies of the modes [Hz].
    names : tuple of str
        Names of the modes.
    path : str or Path
        PNG file to write.
    """
    count = len(frequencies)
    figure = Figure(figsize=(7.0, 1.7 * count))
    axes = figure.subplots(count, 1, squeeze=False, sharex=True)[:, 0]
    labels = {"uz": "vertical", "uy": "lateral", "ux": "longitudinal", "rx": "torsion (scaled)"}
    for k, axis in enumerate(axes):
        largest = max(float(np.max(np.abs(c[:, k]))) for c in components.values()) or 1.0
        for key, values in components.items():
            axis.plot(positions, values[:, k] / largest, label=labels.get(key, key))
        axis.axhline(0.0, color="0.7", lw=0.8)
        axis.set_title(f"bridge mode {k + 1}: {frequencies[k]:.3f} Hz, {names[k]}", fontsize=9)
    axes[0].legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("x along the span [m]")
    fixed_margins(figure, left=0.6, top=0.35, hspace=0.45)
    return save_figure(figure, path)


def plot_vehicle_run(run: Any, path: str | Path, title: str = "") -> Path:
    """Wheel forces and the five condensed loads of a rigid-deck run against the car's position.

    Parameters
    ----------
    run : VehicleRun
        The run.
    path : str or Path
        PNG file to write.
    title : str
        Figure title.
    """
    loads = run.condensed_loads()
    units = ("kN", "kN", "kN m", "kN m", "kN m")
    figure = Figure(figsize=(9.0, 11.0))
    axes = stacked_panels(figure, 7)
    for i, name in enumerate(run.wheel_names):
        axes[0].plot(run.position, run.vertical_force[:, i] / 1e3, lw=0.8, label=name)
        axes[1].plot(run.position, run.lateral_force[:, i] / 1e3, lw=0.8)
    axes[0].set_ylabel("wheel vertical\nforce [kN]")
    axes[1].set_ylabel("wheel lateral\nforce [kN]")
    axes[0].legend(fontsize=6, ncol=4, loc="upper right")
    for k, (name, unit) in enumerate(zip(CONDENSED_LOADS, units, strict=True)):
        axes[k + 2].plot(run.position, loads[:, k] / 1e3, lw=0.8, color="C3")
        axes[k + 2].set_ylabel(f"{name}\n[{unit}]")
    axes[-1].set_xlabel("track position of the car's centre [m] (the bridge spans 0 to L)")
    align_x(axes)
    if title:
        figure.suptitle(title, fontsize=10)
    fixed_margins(figure, hspace=0.25)
    return save_figure(figure, path)


def plot_histories(
    time: np.ndarray,
    histories: dict[str, np.ndarray],
    units: dict[str, str],
    path: str | Path,
    title: str = "",
    references: dict[str, float] | None = None,
) -> Path:
    """Time histories, one panel each, in display units (the style of the paper's Figs. 9, 10).

    Parameters
    ----------
    time : numpy.ndarray
        Time [s].
    histories : dict
        The histories to draw, SI units.
    units : dict
        SI unit of each history.
    path : str or Path
        PNG file to write.
    title : str
        Figure title.
    references : dict, optional
        A published maximum per history (SI), drawn as a dashed line.
    """
    count = len(histories)
    figure = Figure(figsize=(9.0, 1.5 * count + 0.8))
    axes = stacked_panels(figure, count)
    for axis, (name, values) in zip(axes, histories.items(), strict=True):
        scale, unit = display_scale(units[name])
        axis.plot(time, values * scale, lw=0.8, color="C0")
        index = int(extreme_index(values))
        axis.plot(time[index], values[index] * scale, "o", color="C3", ms=4)
        if references and name in references:
            axis.axhline(references[name] * scale, color="C3", ls="--", lw=0.8, label="paper")
            if not any(other.get_legend() for other in axes):  # once: it names the line
                axis.legend(fontsize=7, loc="upper right")
        axis.set_ylabel(panel_label(name, unit), fontsize=7)
    axes[-1].set_xlabel("time [s]")
    align_x(axes)
    if title:
        figure.suptitle(title, fontsize=10)
    fixed_margins(figure, left=LABELLED_LEFT, hspace=0.25)
    return save_figure(figure, path)


def plot_comparison(
    curves: dict[str, tuple[np.ndarray, np.ndarray]],
    path: str | Path,
    *,
    xlabel: str,
    ylabel: str,
    title: str = "",
) -> Path:
    """Curves of railbridge beside their references on one panel (the verification manual's
    figures): each label to (x, y); railbridge's curves (labels starting with "railbridge" or
    "FE") solid, the references dashed, each pair in one colour.

    Parameters
    ----------
    curves : dict
        Label to (x, y), in the units of the labels.
    path : str or Path
        PNG file to write.
    xlabel, ylabel, title : str
    """
    figure = Figure(figsize=(8.0, 3.6))
    axis = figure.subplots()
    for index, (label, (x, y)) in enumerate(curves.items()):
        ours = label.startswith("railbridge") or label.startswith("FE")
        axis.plot(
            x,
            y,
            lw=1.0 if ours else 1.6,
            ls="-" if ours else "--",
            color=f"C{index // 2}",
            label=label,
        )
    axis.set_xlabel(xlabel)
    axis.set_ylabel(ylabel)
    axis.legend(fontsize=7, ncol=2)
    if title:
        axis.set_title(title, fontsize=10)
    fixed_margins(figure)
    return save_figure(figure, path)


def plot_envelopes(envelopes: dict[str, np.ndarray], path: str | Path, title: str = "") -> Path:
    """Maximum and minimum of each quantity along the span.

    Parameters
    ----------
    envelopes : dict
        ``"x"`` [m] and ``"<name> max"``, ``"<name> min"`` arrays (SI units).
    path : str or Path
        PNG file to write.
    title : str
        Figure title.
    """
    names = [k[: -len(" max")] for k in envelopes if k.endswith(" max")]
    figure = Figure(figsize=(8.0, 1.7 * len(names) + 0.8))
    axes = stacked_panels(figure, len(names))
    x = envelopes["x"]
    for axis, name in zip(axes, names, strict=True):
        axis.fill_between(x, envelopes[f"{name} min"], envelopes[f"{name} max"], alpha=0.4)
        axis.set_ylabel(panel_label(name), fontsize=7)
    axes[-1].set_xlabel("x along the span [m]")
    align_x(axes)
    if title:
        figure.suptitle(title, fontsize=10)
    fixed_margins(figure, left=LABELLED_LEFT, hspace=0.25)
    return save_figure(figure, path)


def plot_amplification(
    amplification: dict[str, float],
    coefficients: dict[str, float],
    path: str | Path,
    title: str = "",
) -> Path:
    """Dynamic amplification of each quantity as bars, each code's coefficient as a line.

    Parameters
    ----------
    amplification : dict
        Quantity name to amplification [-]; undefined (NaN or None) ones are left out.
    coefficients : dict
        Code name to coefficient [-].
    path : str or Path
        PNG file to write.
    title : str
        Figure title.
    """
    names = [n for n, v in amplification.items() if v is not None and np.isfinite(v)]
    values = [amplification[n] for n in names]
    figure = Figure(figsize=(9.0, 4.5))
    axis = figure.subplots()
    positions = np.arange(len(names))
    axis.bar(positions, values, color="C0", label="dynamic amplification")
    for k, (code, value) in enumerate(coefficients.items()):
        axis.axhline(value, color=f"C{k + 1}", ls="--", lw=1.0, label=f"{code}: {value:.3f}")
    axis.axhline(1.0, color="0.5", lw=0.8)
    axis.set_xticks(positions, [n.replace(" ", "\n", 2) for n in names], fontsize=7)
    axis.set_ylabel("max |dynamic - self weight| / max |static| [-]")
    axis.legend(fontsize=7, loc="lower right")
    if title:
        axis.set_title(title, fontsize=10)
    fixed_margins(figure, left=0.8, bottom=0.9, top=0.4)
    return save_figure(figure, path)


def write_mode_figures(
    vehicle: Any,
    vehicle_modes: Any,
    beam: Any,
    bridge_modes: Any,
    folder: str | Path,
    count: int = 6,
) -> list[Path]:
    """Draw the lowest vehicle and bridge mode shapes as ``vehicle_modes.png`` and
    ``bridge_modes.png`` in ``folder``; returns the two paths.

    Parameters
    ----------
    vehicle : VehicleType
    vehicle_modes : VehicleModes
    beam : BeamModel
    bridge_modes : BeamModes
    folder : str or Path
    count : int
        How many of the lowest modes of each [-].
    """
    folder = Path(folder)
    count = min(count, len(bridge_modes.frequencies))
    nodes = range(1, beam.number_of_nodes + 1)
    components = {
        dof: bridge_modes.shapes[[beam.dof(node, dof) for node in nodes], :count]
        for dof in ("uz", "uy", "ux", "rx")
    }
    return [
        plot_vehicle_modes(vehicle, vehicle_modes, folder / "vehicle_modes.png", count),
        plot_bridge_modes(
            beam.node_positions,
            components,
            bridge_modes.frequencies[:count],
            bridge_modes.names[:count],
            folder / "bridge_modes.png",
        ),
    ]


def plot_track_sample(sample: Any, spectrum: Any, path: str | Path) -> Path:
    """A random track's four components along the track, and each one's Welch estimate of its
    PSD against the spectrum's over the band (log-log)."""
    from ..track.spectra import COMPONENTS, estimated_psd

    figure = Figure(figsize=(10.0, 8.0))
    axes = figure.subplots(len(COMPONENTS), 2, gridspec_kw={"width_ratios": [2, 1]})
    shortest, longest = sample.band
    low, high = 2 * np.pi / longest, 2 * np.pi / shortest
    for row, component in enumerate(COMPONENTS):
        left, right = axes[row]
        left.plot(sample.x, 1e3 * sample.components[component], linewidth=0.6)
        left.set_ylabel(f"{component} [mm]")
        omega, density = estimated_psd(sample, component)
        band = (omega >= low) & (omega <= high)
        right.loglog(omega[band], density[band], linewidth=0.6, label="sample (Welch)")
        grid = np.geomspace(low, high, 200)
        right.loglog(grid, spectrum(component, grid), "k--", linewidth=1.0, label=spectrum.name)
        right.set_ylabel("S [m^2/(rad/m)]")
    axes[-1][0].set_xlabel("track position x [m]")
    axes[-1][1].set_xlabel("spatial frequency Omega [rad/m]")
    axes[0][1].legend(fontsize=7)
    figure.suptitle(
        f"{sample.spectrum}, wavelengths {shortest:g} to {longest:g} m, seed {sample.seed}"
    )
    figure.tight_layout()
    return save_figure(figure, path)
