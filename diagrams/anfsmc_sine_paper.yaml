name: anfsmc_sine_paper
description: >
  ANFSMC, the paper's sinusoid z_d = 2 sin(pi t) AS PRINTED (Fig. 6). It asks for up to 2
  pi = 6.28 m/s of depth rate, 4.2x the |z'| <= u0 = 1.5 m/s the vehicle can do: it is
  infeasible and `divesim check` warns. It starts level at the surface (z = theta = q =
  0): the paper's "initial state = initial desired state" does not exist here, since z_d'(0)
  = 2 pi m/s exceeds u0 and no desired pitch -asin(z_d'/u0) exists. Stern plane limited to
  +-25 deg. The pair anfsmc_sine_paper.yaml / fsmc_sine_paper.yaml differ only
  in this text and the ctrl block; `divesim compare` runs both.
blocks:
  ref:   {type: sine, amplitude: 2.0, frequency: 0.5}     # 2 sin(pi t)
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
simulation: {t_end: 20, dt: 0.001, solver: rk4, log_every: 10, seed: 0}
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
