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
"""Default resolution of the shortest notch [steps per notch length]. Measured on the paper's car
and 50 mm notch at 20 m/s: the wheel's peak force is 93.27 kN with 10 steps, 94.08 kN with 20,
93.69 kN with 40 (the peak depends on where the steps fall on the pulse, not monotonically);
5 steps give nonsense (152 kN and a negative force), hence the warning below 10."""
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
    sampling : {"wheel", "car"}
        How the wheels sample the rail irregularity (:mod:`railbridge.vehicles.rigid_deck`):
        each at its own position (default, physically right) or every wheel at the car's.
    gravity_stiffness : bool
        The preloaded reading of gravity (:mod:`railbridge.vehicles.rigid_deck`); False: the
        paper's linear model about static equilibrium.
    initial_state : {"steady", "rest"}
        "steady" (default): the vehicle starts in the steady state of its linear model under the
        rail undulations it is already on (it has run over them for long: the paper's
        assumption), so no start transient needs a run-in; "rest": it starts at rest in static
        equilibrium, and ``run_in`` must let the transient die out. Notches are not part of the
        steady state: their impacts start at their first impact B.
    run_in : float
        Distance run before the recorded part, not recorded, so that a start transient dies out
        [m].
    time_step : float or None
        The run's finest step [s], on the notches (everywhere with ``stepping = "fixed"``); chosen
        by :func:`choose_time_step` when None.
    highest_frequency : float or None
        Highest frequency of interest [Hz]; the vehicle's highest mode when None.
    stepping : {"variable", "fixed"}
        "variable" (default): the fine step of the notches only in a window around each notch
        impact, elsewhere the step the undulations and the vehicle's modes need (a whole multiple
        of the fine one, so that every step lands on the fine step's grid), the whole history
        then given on the fine grid; "fixed": the fine step everywhere (the reference).
        Without notches both are the same run.
    rail_input : {"symbolic", "table"}
        How the rail undulations reach Exudyn. "symbolic" (default): each wheel constraint's
        offset is an Exudyn symbolic function of time (the sum of the harmonic undulations at the
        wheel), evaluated in C++ with no Python per step; "table": a pre-step function sets each
        offset to the tabulated profile before every step. The notches are set where they act,
        in either case. The same numbers to round-off (tests/test_rigid_deck.py); "table" is the
        way of any profile that is not a sum of harmonics, and the preloaded reading always takes
        it (Exudyn's static settling would evaluate the functions at a pseudo-time 0 ... 1 s).
    wheels : {"prescribed", "constrained"}
        How the massless wheels reach Exudyn with ``rail_input = "symbolic"`` in the linear
        reading. "prescribed" (default): no wheel nodes; each spring's wheel end moves with the
        rail in the spring's own force law, k (dp + r) + d (dv + r'), the undulations as
        symbolic functions of time and their exact rates, the notches through the spring's
        offset with the rate Newmark's method gives a held wheel over each pulse (18
        coordinates and 3 constraints against 42 and 27 for the paper's car: about a quarter
        less time per step). "constrained": each wheel a point node held on the rail by
        coordinate constraints (the reference; what tabulated rails (random tracks, measured
        profiles, ``rail_input = "table"``), the preloaded reading and the coupled run always
        use, and the run's choice when a wheel has no spring or a spring at a wheel no vertical
        stiffness). The two agree to the discretisation of the wheel's rate
        (tests/test_fast_car_run.py).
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
