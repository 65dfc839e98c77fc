name: stiff_actuator
description: >
  A stiff loop: a fast actuator (time constant 0.1 ms) drives a slow plant (10 s) under
  proportional control. An explicit solver must step below the actuator's 0.1 ms for the
  whole 100 s (RK4: a million steps); bdf takes a few hundred
  (docs/events-and-solvers.md, benchmarks/bench_events.py).
blocks:
  ref:   {type: step, t_step: 0.0, initial: 0.0, final: 1.0}
  err:   {type: sum, signs: "+-"}
  k:     {type: gain, k: 2.0}
  act:   {type: transfer_fcn, num: [1.0], den: [1e-4, 1.0]}
  plant: {type: transfer_fcn, num: [1.0], den: [10.0, 1.0]}
wires:
  - ref.y -> err.u1
  - plant.y -> err.u2
  - err.y -> k.u
  - k.y -> act.u
  - act.y -> plant.u
simulation: {t_end: 100, dt: 0.1, solver: bdf, rtol: 1e-8, atol: 1e-10}
outputs:
  log: all
  final: [plant.y, act.y]
  plot:
    - {title: "Plant output", signals: [{signal: plant.y, label: plant}, {signal: ref.y, label: reference}]}
    - {title: "Actuator output", signals: [{signal: act.y, label: actuator}]}
