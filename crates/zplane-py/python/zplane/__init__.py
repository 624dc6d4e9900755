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
'0 < K < 2.8'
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
from ._convert import to_sympy
from . import _diagram, _stability, _tf
from ._diagram import *  # noqa: F401,F403
from ._stability import *  # noqa: F401,F403
from ._tf import *  # noqa: F401,F403

# The public names: the extension's types and errors, then each module's own
# list (each module names its public items once, in its ``__all__``).
__all__ = [
    "AlgebraicNumber",
    "InternalError",
    "LimitError",
    "ParseError",
    "Region",
    "ZplaneError",
    "to_sympy",
    *_stability.__all__,
    *_diagram.__all__,
    *_tf.__all__,
]
