# The paper's form (ctrl preset: paper), as reproduced in docs/reproduction.md:
# `divesim compare --diagrams diagrams/paper` regenerates its Table 2 analogue.
name: anfsmc_sine_slow
description: >
  ANFSMC, feasible sinusoid z_d = 2 sin(0.1 pi t) (peak rate 0.63 m/s < u0), the trackable
  variant of Fig. 6. It starts level (z = theta = q = 0), as this reproduction's Table 2
  was measured; the shipped diagrams/*_sine_slow.yaml start in the desired state (theta0 =
  -asin(0.2 pi/1.5)), the paper's initial condition. Stern plane limited to +-25 deg. The
  pair anfsmc_sine_slow.yaml / fsmc_sine_slow.yaml differ only in this text and the ctrl
  block; `divesim compare` runs both.
blocks:
  ref:   {type: sine, amplitude: 2.0, frequency: 0.05}    # 2 sin(0.1 pi t)
  ctrl:  {type: anfsmc, preset: paper, period: 0.01}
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
simulation: {t_end: 40, dt: 0.001, solver: rk4, log_every: 10, seed: 0}
outputs:
  log: all
  final: [plant.z, plant.theta]
  metrics:                 # printed by divesim run and written into the JSON
    - {metric: ise, signal: plant.z, reference: ref.y}
    - {metric: iae, signal: plant.z, reference: ref.y}
    - {metric: max_abs, signal: stern.y, name: max_abs_delta}
  plot:
    - {title: "Depth (m, positive down)", ylabel: m, invert: true,
       signals: [{signal: ref.y, label: reference}, {signal: plant.z, label: depth}]}
    - {title: "Pitch (deg)", signals: [{signal: plant.theta, label: pitch}], ylabel: deg,
       scale: 57.29577951308232}
    - {title: "Pitch rate (deg/s)", signals: [{signal: plant.q, label: pitch rate}], ylabel: deg/s,
       scale: 57.29577951308232}
    - {title: "Stern plane (deg)", signals: [{signal: stern.y, label: stern plane}], ylabel: deg,
       scale: 57.29577951308232, limits: [-25, 25]}
    - {title: "Sliding surface S", signals: [{signal: ctrl.S, label: S}]}
