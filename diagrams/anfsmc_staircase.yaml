name: anfsmc_staircase
description: >
  ANFSMC, piecewise-constant set points 2, 5, 3, 6 m, switching every 20 s (Fig. 9), shaped by a
  reference model (shape: a second-order prefilter with rate and acceleration limits) into a
  trajectory the vehicle can follow with the stern plane away from its limits; the
  controller tracks shape.y with its rate fed forward. Stern plane limited to +-25 deg. The
  metrics measure the depth against the set points ref.y (and against shape.y); the
  unshaped staircase of the paper is diagrams/paper/anfsmc_staircase.yaml, and
  docs/reproduction.md ("Clean runs: total variation") measures the trade-off. The pair
  anfsmc_staircase.yaml / fsmc_staircase.yaml differ only in this text and the ctrl block;
  `divesim compare` runs both.
blocks:
  ref:   {type: staircase, times: [0, 20, 40, 60], values: [2, 5, 3, 6]}
  shape: {type: reference_model, wn: 0.6, zeta: 1.0, rate_max: 1.06, accel_max: 0.10}
  ctrl:  {type: anfsmc, period: 0.01}
  stern: {type: saturation, lower: -25*deg, upper: 25*deg}
  dq:    {type: constant, value: 0.0}
  plant: {type: auv_plant, coefficients: printed}
wires:
  - ref.y -> shape.u
  - shape.y -> ctrl.z_d
  - shape.y_dot -> ctrl.z_d_dot     # rate feed-forward only: the prefilter's acceleration
                                    # jumps at each switching instant (docs/reproduction.md)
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
    - {metric: ise, signal: plant.z, reference: ref.y, name: ise}
    - {metric: iae, signal: plant.z, reference: ref.y}
    - {metric: ise, signal: plant.z, reference: shape.y, name: ise_shaped}
    - {metric: total_variation, signal: stern.y, name: tv_delta}
    - {metric: max_abs, signal: stern.y, name: max_abs_delta}
  plot:
    - {title: "Depth (m, positive down)", ylabel: m, invert: true,
       signals: [{signal: ref.y, label: set point}, {signal: shape.y, label: shaped reference},
                 {signal: plant.z, label: depth}]}
    - {title: "Pitch (deg)", signals: [{signal: plant.theta, label: pitch}], ylabel: deg,
       scale: 57.29577951308232}
    - {title: "Pitch rate (deg/s)", signals: [{signal: plant.q, label: pitch rate}], ylabel: deg/s,
       scale: 57.29577951308232}
    - {title: "Stern plane (deg)", signals: [{signal: stern.y, label: stern plane}], ylabel: deg,
       scale: 57.29577951308232, limits: [-25, 25]}
    - {title: "Sliding surface S", signals: [{signal: ctrl.S, label: S}]}
