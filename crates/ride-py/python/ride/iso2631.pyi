from typing import Sequence, Union

import numpy as np
import numpy.typing as npt

def weighting(
    curve: str, freqs: Union[npt.NDArray[np.floating], Sequence[float]]
) -> npt.NDArray[np.complex128]: ...
