"""acdef: aircraft flight-dynamics models as data.

Data flows one way: YAML -> validated model (:mod:`acdef.format.model`) -> expression IR
(:mod:`acdef.ir`) -> back ends (:mod:`acdef.backends.interp`, codegen) -> the 6-DOF engine
(:mod:`acdef.compile.eom`) -> trim / linearize / simulate.
"""

__version__ = "0.1.0"
FORMAT_VERSION = 1

from acdef.compile.build import load  # noqa: E402
from acdef.dynamics.inputs import mksqw  # noqa: E402
from acdef.dynamics.linearize import linearize, partitions  # noqa: E402
from acdef.dynamics.plant import Plant  # noqa: E402
from acdef.dynamics.simulate import simulate  # noqa: E402
from acdef.dynamics.trim import trim  # noqa: E402

__all__ = ["load", "Plant", "trim", "linearize", "partitions", "simulate", "mksqw", "__version__", "FORMAT_VERSION"]
