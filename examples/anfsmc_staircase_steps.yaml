name: anfsmc_staircase_steps
description: >
  The shipped ANFSMC on the staircase set points 2, 5, 3, 6 m (every 20 s, Fig. 9) fed to it
  as steps, without the reference model of diagrams/anfsmc_staircase.yaml: every switch is a
  near-optimal step with the stern plane at its limits, about 1.4 rad of stern-plane travel
  per step (docs/reproduction.md, "Clean runs: total variation"). Stern plane limited to
  +-25 deg.
blocks:
  ref:   {type: staircase, times: [0, 20, 40, 60], values: [2, 5, 3, 6]}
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
simulation: {t_end: 80, dt: 0.001, solver: rk4, log_every: 10, seed: 0}
outputs:
  log: all
  final: [plant.z, plant.theta]
  metrics:                 # printed by divesim run and written into the JSON
    - {metric: ise, signal: plant.z, reference: ref.y}
    - {metric: iae, signal: plant.z, reference: ref.y}
    - {metric: total_variation, signal: stern.y, name: tv_delta}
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
