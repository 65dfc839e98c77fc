name: averaged_sine
description: A sine through the moving_average block of the divesim-example-blocks package.
blocks:
  wave: {type: sine, amplitude: 1.0, frequency: 0.5}
  avg: {type: moving_average, n: 5, period: 0.1}
wires:
  - wave.y -> avg.u
simulation: {t_end: 4, dt: 0.01, solver: rk4}
