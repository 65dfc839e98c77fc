name: anfsmc_dive_8m
description: >
  8 m set-point dive of the paper's AUV with the ANFSMC (sampled every 10 ms),
  stern plane limited to +-25 deg. See docs/controllers.md for every choice.
blocks:
  ref:   {type: step, t_step: 0.0, initial: 0.0, final: 8}
  ctrl:  {type: anfsmc, period: 0.01}
  stern: {type: saturation, lower: -25*deg, upper: 25*deg}
  dq:    {type: constant, value: 0.0}
  plant: {type: auv_plant, coefficients: printed}
wires:
  - ref.y -> ctrl.z_d
  - ref.y_dot -> ctrl.z_d_dot       # reference feed-forward (docs/controllers.md)
  - ref.y_ddot -> ctrl.z_d_ddot
  - plant.z -> ctrl.z
  - plant.theta -> ctrl.theta
  - plant.q -> ctrl.q
  - ctrl.u -> stern.u
  - stern.y -> plant.delta
  - dq.y -> plant.d_q
simulation: {t_end: 30, dt: 0.001, solver: rk4, log_every: 10, seed: 0}
outputs:
  log: all
  final: [plant.z, plant.theta]
  metrics:                 # printed by divesim run and written into the JSON
    - {metric: ise, signal: plant.z, reference: ref.y}
    - {metric: iae, signal: plant.z, reference: ref.y}
    - {metric: overshoot, signal: plant.z, reference: ref.y}
    - {metric: settling_time, signal: plant.z, reference: ref.y}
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
