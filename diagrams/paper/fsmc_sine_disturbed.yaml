# The paper's form (ctrl preset: paper), as reproduced in docs/reproduction.md:
# `divesim compare --diagrams diagrams/paper` regenerates its Table 2 analogue.
name: fsmc_sine_disturbed
description: >
  FSMC, feasible sinusoid z_d = 2 sin(0.1 pi t) with the disturbance moment d(t) = 0.5
  sin(pi t) N.m into plant.d_q and a -/+20 % parameter variation (Fig. 7): the corner
  k_Mds = 0.8 (less stern-plane authority), k_Mq = 1.2 (more pitch damping), k_Iy =
  k_Mqdot = 1.2 (more inertia), k_B = 0.8 (less restoring moment) is the worst of the 32
  corners for both controllers by IAE (see docs/reproduction.md); the controllers keep
  their nominal parameters. Stern plane limited to +-25 deg. The pair
  anfsmc_sine_disturbed.yaml / fsmc_sine_disturbed.yaml differ only in this text and the
  ctrl block; `divesim compare` runs both.
blocks:
  ref:   {type: sine, amplitude: 2.0, frequency: 0.05}    # 2 sin(0.1 pi t)
  ctrl:  {type: fsmc, preset: paper, period: 0.01}
  stern: {type: saturation, lower: -25*deg, upper: 25*deg}
  dq:    {type: sine, amplitude: 0.5, frequency: 0.5}     # d(t) = 0.5 sin(pi t) N.m
  plant: {type: auv_plant, coefficients: printed,
          k_Mds: 0.8, k_Mq: 1.2, k_Iy: 1.2, k_Mqdot: 1.2, k_B: 0.8}
wires:
  - ref.y -> ctrl.z_d
  - plant.z -> ctrl.z
  - plant.theta -> ctrl.theta
  - plant.q -> ctrl.q
  - ctrl.u -> stern.u
  - stern.y -> plant.delta
  - dq.y -> plant.d_q
simulation: {t_end: 40, dt: 0.001, solver: rk4, log_every: 10, seed: 0}
outputs:
  log: all
  plot:
    - {title: "Depth (m, positive down)", signals: [ref.y, plant.z], ylabel: m}
    - {title: "Pitch (deg)", signals: [plant.theta], ylabel: deg, scale: 57.29577951308232}
    - {title: "Pitch rate (deg/s)", signals: [plant.q], ylabel: deg/s, scale: 57.29577951308232}
    - {title: "Stern plane (deg)", signals: [stern.y], ylabel: deg, scale: 57.29577951308232}
    - {title: "Sliding surface S", signals: [ctrl.S]}
    - {title: "Disturbance moment d_q (N.m)", signals: [dq.y], ylabel: N.m}
