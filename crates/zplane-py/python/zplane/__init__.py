"""zplane for Python: exact and symbolic transfer-function algebra for
digital control.

Names follow python-control: ``tf``, ``c2d``, ``feedback``, ``poles`` … and
add what python-control lacks: exact Jury, Raible and Routh tables
(``jury``, ``raible``, ``routh``), stability regions with exact ends
(``stability_region``), sampled block diagrams (``Diagram``) and the DC-motor
case study (``motor``). Exact numbers are ``fractions.Fraction``; numeric
arrays are numpy arrays when numpy is importable. Every error is a
``ZplaneError`` (a ``ValueError``); a parse error is a ``ParseError`` with
the position.

>>> import zplane
>>> str(zplane.stability_region("z^2 + (K - 1.4)z + 0.4", "K"))
'0 < K < 14/5'
"""

from ._zplane import (  # noqa: F401
    AlgebraicNumber,
    InternalError,
    LimitError,
    ParseError,
    Region,
    ZplaneError,
    __version__,
)
from ._convert import to_sympy  # noqa: F401
from ._stability import (  # noqa: F401
    Condition,
    Stability,
    StabilityTable,
    jury,
    raible,
    routh,
    stability,
    stability_region,
    verdict,
)
from ._diagram import Diagram, Motor, Reduction, motor  # noqa: F401
from ._tf import (  # noqa: F401
    Figure,
    bode_plot,
    inverse_z,
    pzmap,
    root_locus,
    step_plot,
    TransferFunction,
    bode,
    c2d,
    d2c,
    feedback,
    from_control,
    from_sympy,
    margins,
    parallel,
    poles,
    series,
    step,
    step_info,
    tf,
    to_control,
    to_sympy_tf,
    w_plane,
    zeros,
)

__all__ = [
    "AlgebraicNumber",
    "Condition",
    "Diagram",
    "Figure",
    "InternalError",
    "LimitError",
    "Motor",
    "ParseError",
    "Reduction",
    "Region",
    "Stability",
    "TransferFunction",
    "StabilityTable",
    "ZplaneError",
    "bode",
    "bode_plot",
    "inverse_z",
    "pzmap",
    "root_locus",
    "step_plot",
    "c2d",
    "d2c",
    "feedback",
    "from_control",
    "from_sympy",
    "margins",
    "parallel",
    "poles",
    "series",
    "step",
    "step_info",
    "tf",
    "to_control",
    "to_sympy_tf",
    "w_plane",
    "zeros",
    "jury",
    "motor",
    "raible",
    "routh",
    "stability",
    "stability_region",
    "to_sympy",
    "verdict",
]
