"""ride: predicts how uncomfortable a car ride is, frequency by frequency.

The fast core of the `ride` toolkit (Rust) from Python: vehicle-occupant models, frequency
responses and modes, Stevens-law discomfort, ISO 2631 weightings, evaluation, health and shocks,
random roads with road holding and suspension travel, road profiles and the time domain, and the
wheel-input decomposition of eq. (10).

>>> import numpy as np, ride
>>> car = ride.Vehicle.load(ride.examples.path("full-vehicle.toml"))
>>> h = car.frf(np.linspace(0.5, 20, 400), input="heave", channels=["tyre_force_fl"])
>>> peak = h.magnitude("seat_bounce").max()
>>> h.units["tyre_force_fl"]
'N/m'

Every quantity is SI (docs/model.md); bad input raises `RideError`, a `ValueError`, and an
argument of the wrong type a `TypeError` naming it.
"""

from ._ride import RideError, __version__, decompose, fit_stevens
from ._vehicle import Vehicle, roughness
from . import examples, iso2631, profile
from .profile import Profile, read_crg
from .results import FrequencyResponse, RoadResult, SimulationChunks, to_frame
from .study import Study, StudyResult

__all__ = [
    "FrequencyResponse",
    "Profile",
    "RideError",
    "RoadResult",
    "SimulationChunks",
    "Study",
    "StudyResult",
    "Vehicle",
    "__version__",
    "decompose",
    "examples",
    "fit_stevens",
    "iso2631",
    "profile",
    "read_crg",
    "roughness",
    "to_frame",
]
