name: fsmc_sine_disturbed
description: >
  FSMC, feasible sinusoid z_d = 2 sin(0.1 pi t) with the disturbance moment d(t) = 0.5
  sin(pi t) N.m into plant.d_q and a -/+20 % parameter variation (Fig. 7): the corner
  k_Mds = 0.8 (less stern-plane authority), k_Mq = 1.2 (more pitch damping), k_Iy =
  k_Mqdot = 1.2 (more inertia), k_B = 0.8 (less restoring moment) is the worst of the 32
  corners for both controllers by IAE (see docs/reproduction.md); the controllers keep
  their nominal parameters. Initial state = initial desired state, as in sine_slow: z =
  0, theta = -asin(z_d'(0)/u0) = -24.76 deg, q = 0 (u0 is not varied). Stern plane
  limited to +-25 deg. The pair anfsmc_sine_disturbed.yaml / fsmc_sine_disturbed.yaml
  differ only in this text and the ctrl block; `divesim compare` runs both.
blocks:
  ref:   {type: sine, amplitude: 2.0, frequency: 0.05}    # 2 sin(0.1 pi t)
  ctrl:  {type: fsmc, period: 0.01}
  stern: {type: saturation, lower: -25*deg, upper: 25*deg}
  dq:    {type: sine, amplitude: 0.5, frequency: 0.5}     # d(t) = 0.5 sin(pi t) N.m
  # theta0 = the desired pitch at t = 0, -asin(z_d'(0)/u0) with z_d'(0) = 0.2 pi m/s: the
  # paper's "initial state coincides with the initial desired state" (Sect. 6.2)
  plant: {type: auv_plant, coefficients: printed,
          k_Mds: 0.8, k_Mq: 1.2, k_Iy: 1.2, k_Mqdot: 1.2, k_B: 0.8,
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
    - {title: "Disturbance moment d_q (N.m)", signals: [{signal: dq.y, label: d_q}], ylabel: N.m}
