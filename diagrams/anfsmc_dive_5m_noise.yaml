name: anfsmc_dive_5m_noise
description: >
  ANFSMC, 5 m set-point dive with sampled Gaussian measurement noise on the depth fed to
  the controller (Fig. 10, Table 2 case II): std 0.1 m, a new sample every 0.1 s (a 10 Hz
  depth sensor), held between samples, seeded by simulation.seed. The plant's true depth
  is plant.z; a depth observer (obs: complementary, tau = 30 s) fuses zmeas.y with
  -u0 sin(theta), and the controller sees obs.z_hat. Stern plane limited to +-25 deg. The pair
  anfsmc_dive_5m_noise.yaml / fsmc_dive_5m_noise.yaml differ only in this text and the
  ctrl block; `divesim compare` runs both.
blocks:
  ref:   {type: step, t_step: 0.0, initial: 0.0, final: 5.0}
  ctrl:  {type: anfsmc, period: 0.01}
  stern: {type: saturation, lower: -25*deg, upper: 25*deg}
  dq:    {type: constant, value: 0.0}
  noise: {type: noise, mean: 0.0, std: 0.1, period: 0.1}
  zmeas: {type: sum, signs: "++"}          # measured depth = z + noise
  obs:   {type: depth_observer, method: complementary, tau: 30.0}  # z_hat for the controller
  plant: {type: auv_plant, coefficients: printed}
wires:
  - ref.y -> ctrl.z_d
  - ref.y_dot -> ctrl.z_d_dot       # reference feed-forward (docs/controllers.md)
  - ref.y_ddot -> ctrl.z_d_ddot
  - plant.z -> zmeas.u1
  - noise.y -> zmeas.u2
  - zmeas.y -> obs.z_meas
  - plant.theta -> obs.theta
  - obs.z_hat -> ctrl.z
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
    - {title: "Measured depth, its estimate fed to the controller, depth (m)", ylabel: m, invert: true,
       signals: [{signal: zmeas.y, label: measured depth},
                 {signal: obs.z_hat, label: estimate fed to the controller},
                 {signal: plant.z, label: depth}]}
