"""ride: predicts how uncomfortable a car ride is, frequency by frequency.

The fast core of the `ride` toolkit (Rust) from Python: vehicle-occupant models, frequency
responses and modes, Stevens-law discomfort, ISO 2631-1 weightings, random roads with road
holding and suspension travel, and the wheel-input decomposition of eq. (10).

>>> import numpy as np, ride
>>> car = ride.Vehicle.load("fixtures/vehicles/full-vehicle.toml")
>>> h = car.frf(np.linspace(0.5, 20, 400), input="heave", channels=["tyre_force_fl"])
>>> abs(h["seat_bounce"]).max()  # doctest: +SKIP

Every quantity is SI (docs/model.md); bad input raises `RideError`, a `ValueError`.
"""

from ._ride import RideError, Vehicle, decompose, fit_stevens
from . import iso2631

__all__ = ["RideError", "Vehicle", "decompose", "fit_stevens", "iso2631"]
