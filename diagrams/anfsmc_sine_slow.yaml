name: anfsmc_sine_slow
description: >
  ANFSMC, feasible sinusoid z_d = 2 sin(0.1 pi t) (peak rate 0.63 m/s < u0), the trackable
  variant of Fig. 6. Initial state = initial desired state (the paper's Sect. 6.2): z =
  z_d(0) = 0, theta = -asin(z_d'(0)/u0) = -24.76 deg, q = q_d(0) = 0. Stern plane limited
  to +-25 deg. The pair anfsmc_sine_slow.yaml / fsmc_sine_slow.yaml differ only in this
  text and the ctrl block; `divesim compare` runs both.
blocks:
  ref:   {type: sine, amplitude: 2.0, frequency: 0.05}    # 2 sin(0.1 pi t)
  ctrl:  {type: anfsmc, period: 0.01}
  stern: {type: saturation, lower: -25*deg, upper: 25*deg}
  dq:    {type: constant, value: 0.0}
  # theta0 = the desired pitch at t = 0, -asin(z_d'(0)/u0) with z_d'(0) = 0.2 pi m/s: the
  # paper's "initial state coincides with the initial desired state" (Sect. 6.2)
  plant: {type: auv_plant, coefficients: printed,
          theta0: -asin(0.2*pi/1.5)}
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
