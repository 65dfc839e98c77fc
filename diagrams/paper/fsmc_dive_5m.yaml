# The paper's form (ctrl preset: paper), as reproduced in docs/reproduction.md:
# `divesim compare --diagrams diagrams/paper` regenerates its Table 2 analogue.
name: fsmc_dive_5m
description: >
  5 m set-point dive of the paper's AUV with the FSMC (sampled every 10 ms),
  stern plane limited to +-25 deg. See docs/controllers.md for every choice.
blocks:
  ref:   {type: step, t_step: 0.0, initial: 0.0, final: 5.0}
  ctrl:  {type: fsmc, preset: paper, period: 0.01}
  stern: {type: saturation, lower: -25*deg, upper: 25*deg}
  dq:    {type: constant, value: 0.0}
  plant: {type: auv_plant, coefficients: printed}
wires:
  - ref.y -> ctrl.z_d
  - plant.z -> ctrl.z
  - plant.theta -> ctrl.theta
  - plant.q -> ctrl.q
  - ctrl.u -> stern.u
  - stern.y -> plant.delta
  - dq.y -> plant.d_q
simulation: {t_end: 30, dt: 0.001, solver: rk4, log_every: 10, seed: 0}
outputs:
  log: all
  plot:
    - {title: "Depth (m, positive down)", signals: [ref.y, plant.z], ylabel: m}
    - {title: "Pitch (deg)", signals: [plant.theta], ylabel: deg, scale: 57.29577951308232}
    - {title: "Pitch rate (deg/s)", signals: [plant.q], ylabel: deg/s, scale: 57.29577951308232}
    - {title: "Stern plane (deg)", signals: [stern.y], ylabel: deg, scale: 57.29577951308232}
    - {title: "Sliding surface S", signals: [ctrl.S]}
