"""How a vehicle runs on the rigid deck: the options of a run and its time step (pure Python).

:class:`RunOptions` is the ``[vehicle_run]`` table of a scenario file, handed as it is to
:func:`railbridge.vehicles.rigid_deck.run_on_rigid_deck`; :func:`choose_time_step` picks the
step from what the run must resolve.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

from ..arguments import number
from ..errors import RailbridgeWarning
from ..parameters.schema import Parameters, choice_field, quantity_field

__all__ = [
    "INITIAL_STATES",
    "RAIL_INPUTS",
    "SAMPLINGS",
    "STEPPINGS",
    "WHEEL_MODELS",
    "RunOptions",
    "choose_time_step",
]

SAMPLINGS = ("wheel", "car")
"""How the wheels read the rail: each at its own position, or all at the car's."""
INITIAL_STATES = ("steady", "rest")
"""How a run starts: in the linear steady state on the undulations, or at rest."""
STEPPINGS = ("variable", "fixed")
"""How a run steps: the notch's fine step only around each impact, or everywhere."""
RAIL_INPUTS = ("symbolic", "table")
"""How the rail undulations reach Exudyn: closed-form functions it evaluates, or values set
each step."""
WHEEL_MODELS = ("prescribed", "constrained")
"""How the wheels are modelled: no Exudyn nodes, their motion in the springs' force law; or
point nodes held on the rail by constraints."""
POINTS_PER_WAVELENGTH = 40
"""Default resolution of the shortest rail wavelength [steps per wavelength]."""
STEPS_PER_NOTCH = 10
"""Default resolution of the shortest notch [steps per notch length]. On the paper's car and 50 mm
notch at 20 m/s the wheel's peak force is 93.27 kN with 10 steps, 94.08 kN with 20 and 93.69 kN
with 40: it depends on where the steps fall on the pulse. Five steps give nonsense (152 kN and a
negative force), hence the warning below 10."""
MINIMUM_STEPS_PER_NOTCH = 10
"""Fewer steps per notch than this in a user's step triggers a warning."""
STEPS_PER_PERIOD = 20
"""Default resolution of the highest mode of interest [steps per period]."""
MINIMUM_STEPS_PER_PERIOD = 10
"""Fewer steps per period of the highest mode than this in a user's step triggers a warning."""


def choose_time_step(
    speed: float,
    *,
    highest_frequency: float,
    shortest_wavelength: float | None = None,
    shortest_notch: float | None = None,
    time_step: float | None = None,
) -> float:
    """The time step of a run: chosen from what must be resolved, or the user's, checked.

    Parameters
    ----------
    speed : float
        Vehicle speed [m/s].
    highest_frequency : float
        Highest frequency of interest (the vehicle's highest mode, or the bridge's) [Hz].
    shortest_wavelength : float, optional
        Shortest rail irregularity wavelength [m].
    shortest_notch : float, optional
        Shortest wheel notch length [m].
    time_step : float, optional
        The user's step [s]; checked, not changed.

    Returns
    -------
    float
        The step [s]: the smallest of 1 / (20 f), lambda / (40 V) and b / (10 V) unless given.

    Warns
    -----
    RailbridgeWarning
        When a given step puts fewer than ten steps on a notch (b / V) or on a period of the
        highest frequency.
    """
    speed = number("speed", speed, "m/s", "positive")
    highest_frequency = number("highest_frequency", highest_frequency, "Hz", "positive")
    if time_step is not None:
        return _checked_step(time_step, speed, highest_frequency, shortest_notch)
    candidates = [1.0 / (STEPS_PER_PERIOD * highest_frequency)]
    if shortest_wavelength is not None:
        candidates.append(shortest_wavelength / (POINTS_PER_WAVELENGTH * speed))
    if shortest_notch is not None:
        candidates.append(shortest_notch / (STEPS_PER_NOTCH * speed))
    return min(candidates)


def _checked_step(
    time_step: float, speed: float, highest_frequency: float, shortest_notch: float | None
) -> float:
    """A user's step [s], checked: warned about when it puts fewer than ten steps on a notch
    or on a period of the highest frequency [Hz]."""
    time_step = number("time_step", time_step, "s", "positive")
    if shortest_notch is not None and shortest_notch / speed < MINIMUM_STEPS_PER_NOTCH * time_step:
        warnings.warn(
            f"time step {time_step:g} s puts {shortest_notch / speed / time_step:.1f} steps on "
            f"the shortest notch (b / V = {shortest_notch / speed:g} s); at least "
            f"{MINIMUM_STEPS_PER_NOTCH} are needed to resolve it",
            RailbridgeWarning,
            stacklevel=3,
        )
    if 1.0 / highest_frequency < MINIMUM_STEPS_PER_PERIOD * time_step:
        warnings.warn(
            f"time step {time_step:g} s puts {1 / highest_frequency / time_step:.1f} steps "
            f"on a period of the highest mode ({highest_frequency:g} Hz); at least "
            f"{MINIMUM_STEPS_PER_PERIOD} are needed",
            RailbridgeWarning,
            stacklevel=3,
        )
    return float(time_step)


@dataclass(frozen=True, slots=True)
class RunOptions(Parameters):
    """How a vehicle runs on the rigid deck: the ``[vehicle_run]`` table of a scenario file.

    Parameters
    ----------
    sampling : {"wheel", "car"}, default "wheel"
        Where each wheel reads the rail: its own position (physically right) or the car's.
    gravity_stiffness : bool, default False
        Run preloaded under gravity; False: the paper's linear model.
    initial_state : {"steady", "rest"}, default "steady"
        Start in the linear steady state on the undulations (the paper's; notches excepted) or
        at rest.
    run_in : float, default 0
        Distance run unrecorded, for a start transient to die out [m].
    time_step : float or None, default None
        Finest step, used on the notches [s]; None: :func:`choose_time_step`.
    highest_frequency : float or None, default None
        Highest frequency of interest [Hz]; None: the vehicle's highest mode.
    stepping : {"variable", "fixed"}, default "variable"
        The fine step only around notch impacts (the fast default) or everywhere (the reference).
    rail_input : {"symbolic", "table"}, default "symbolic"
        Undulations as Exudyn symbolic functions of time or a table (the same to round-off);
        the preloaded reading uses "table".
    wheels : {"prescribed", "constrained"}, default "prescribed"
        No wheel nodes, the rail's motion in the springs' force law (the fast default), or a node
        per wheel held on the rail (the reference), which tabulated rails, the preloaded reading
        and the coupled run always use.
    """

    sampling: str = choice_field(SAMPLINGS, default="wheel")
    gravity_stiffness: bool = False
    initial_state: str = choice_field(INITIAL_STATES, default="steady")
    run_in: float = quantity_field(
        "m", "non_negative", default=0.0, bounds=(0.0, 1e5), usual=(0.0, 5000.0)
    )
    time_step: float | None = quantity_field(
        "s", default=None, bounds=(1e-7, 0.1), usual=(1e-6, 0.01)
    )
    highest_frequency: float | None = quantity_field(
        "Hz", default=None, bounds=(1e-3, 1e5), usual=(1.0, 1000.0)
    )
    stepping: str = choice_field(STEPPINGS, default="variable")
    rail_input: str = choice_field(RAIL_INPUTS, default="symbolic")
    wheels: str = choice_field(WHEEL_MODELS, default="prescribed")
