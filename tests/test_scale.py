"""Large diagrams compile and run (the scale benchmark's chain, smaller)."""
import numpy as np
import pytest

from blocks.core import Diagram, Simulator
from blocks.std.math import Gain
from blocks.std.sources import Step


@pytest.mark.parametrize("n", [150, 400])
def test_a_long_chain_of_gains_compiles_and_gives_the_sequential_product(n):
    d = Diagram("chain")
    d.add(Step("src", final=1.0))
    prev = "src"
    for i in range(n):
        d.add(Gain(f"g{i}", k=1.0001))
        d.connect(f"{prev}.y", f"g{i}.u")
        prev = f"g{i}"
    res = Simulator(d, 0.01, 0.05, "rk4", log=[f"{prev}.y"]).run()
    want = 1.0
    for _ in range(n):
        want = 1.0001 * want
    assert np.all(res[f"{prev}.y"] == want)
