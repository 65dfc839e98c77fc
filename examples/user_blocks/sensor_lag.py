"""A first-order sensor lag for divesim, written as expressions."""
from blocks import Block, Param, register


@register
class SensorLag(Block):
    """First-order sensor lag: tau y' = u - y, y(0) = y0."""
    type_name = "sensor_lag"
    params = {"tau": Param(0.5, "time constant", unit="s", min=0.0, open_min=True),
              "y0": Param(0.0, "initial output")}

    def setup(self):
        self.declare_input("u", doc="the true value")
        self.declare_output("y", doc="the measured value", feedthrough=False)
        self.declare_continuous_state(["y"], [self.y0])
        # the math, as expressions over inputs, states and parameters
        self.output_expr = {"y": "y"}
        self.derivative_expr = {"y": "(u - y) / tau"}
