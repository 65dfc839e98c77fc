name: anfsmc_staircase_shaped
description: >
  The staircase of diagrams/anfsmc_staircase.yaml (set points 2, 5, 3, 6 m every 20 s) driven
  through a reference_model prefilter, as a control engineer would shape set points that the
  vehicle cannot follow as steps. The shipped ANFSMC tracks the shaped trajectory ref.y with
  the rate feed-forward only: the prefilter's acceleration jumps at every switching instant,
  and fed forward (ref.y_ddot -> ctrl.z_d_ddot) that jump kicks the stern plane to its limit.
  The metrics give the error against the set points sp.y and against the shaped trajectory,
  and the stern plane's total variation; docs/reproduction.md ("Clean runs: total variation")
  measures the trade-off with --set ref.wn=... --set ref.accel_max=...
blocks:
  sp:    {type: staircase, times: [0, 20, 40, 60], values: [2, 5, 3, 6]}
  ref:   {type: reference_model, wn: 0.5, zeta: 1.0, rate_max: 1.06, accel_max: 0.15}
  ctrl:  {type: anfsmc, period: 0.01}
  stern: {type: saturation, lower: -25*deg, upper: 25*deg}
  dq:    {type: constant, value: 0.0}
  plant: {type: auv_plant, coefficients: printed}
wires:
  - sp.y -> ref.u
  - ref.y -> ctrl.z_d
  - ref.y_dot -> ctrl.z_d_dot       # rate feed-forward only (see the description)
  - plant.z -> ctrl.z
  - plant.theta -> ctrl.theta
  - plant.q -> ctrl.q
  - ctrl.u -> stern.u
  - stern.y -> plant.delta
  - dq.y -> plant.d_q
simulation: {t_end: 80, dt: 0.001, solver: rk4, log_every: 10, seed: 0}
outputs:
  log: all
  metrics:
    - {metric: ise, signal: plant.z, reference: sp.y, name: ise_setpoint}
    - {metric: iae, signal: plant.z, reference: sp.y, name: iae_setpoint}
    - {metric: ise, signal: plant.z, reference: ref.y, name: ise_shaped}
    - {metric: iae, signal: plant.z, reference: ref.y, name: iae_shaped}
    - {metric: total_variation, signal: stern.y, name: tv_delta}
    - {metric: max_abs, signal: stern.y, name: max_abs_delta}
  plot:
    - {title: "Depth (m, positive down)", ylabel: m, invert: true,
       signals: [{signal: sp.y, label: set point}, {signal: ref.y, label: shaped reference},
                 {signal: plant.z, label: depth}]}
    - {title: "Stern plane (deg)", signals: [{signal: stern.y, label: stern plane}], ylabel: deg,
       scale: 57.29577951308232, limits: [-25, 25]}
