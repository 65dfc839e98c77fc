"""The AUV library: the diving plant and its controllers."""
from . import plant  # noqa: F401  (registers auv_plant)
from . import controllers  # noqa: F401  (registers anfsmc, fsmc)
from . import observer  # noqa: F401  (registers depth_observer)
from . import checks  # noqa: F401  (registers the gain sanity checks)
from . import metrics  # noqa: F401  (registers the metrics for outputs.metrics)
