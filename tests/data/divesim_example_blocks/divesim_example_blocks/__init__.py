"""An example divesim block package: a moving average with discrete state."""
from blocks import Block, Param, register


@register
class MovingAverage(Block):
    """y = mean of the last n samples of u, sampled every period seconds."""
    type_name = "moving_average"
    params = {"n": Param(4, "number of samples averaged", kind="int", min=1, max=10_000),
              "period": Param(0.1, "sample period", unit="s", min=0.0, open_min=True)}

    def setup(self):
        self.declare_input("u")
        self.declare_output("y", feedthrough=True)
        # the state: the n - 1 samples before the current one, newest first
        self.declare_discrete_state([0.0] * (self.n - 1), self.period,
                                    names=[f"u_{i + 1}" for i in range(self.n - 1)])

    def output(self, t, x, u):
        # at a sample hit: the current sample and the n - 1 before it
        total = u[0]
        for v in x:
            total = total + v
        return (total / self.n,)

    def update(self, t, x, u):
        return ((u[0],) + tuple(x[:-1])) if x else ()
