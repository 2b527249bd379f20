from typing import Sequence, Union

import numpy as np
import numpy.typing as npt

def weighting(
    curve: str, freqs: Union[npt.NDArray[np.floating], Sequence[float]]
) -> npt.NDArray[np.complex128]: ...
def evaluate(
    t: Union[npt.NDArray[np.floating], Sequence[float]],
    a: Union[npt.NDArray[np.floating], Sequence[float]],
    curve: str = "Wk",
    tau: float = 1.0,
) -> dict[str, object]: ...
