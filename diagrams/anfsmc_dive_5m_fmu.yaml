name: anfsmc_dive_5m_fmu
description: >
  The 5 m ANFSMC dive of anfsmc_dive_5m.yaml with the exported plant FMU
  (AUVDiving.fmu, FMI 2.0 Co-Simulation) in place of the native auv_plant
  block. Build the FMU first, from the repository root:
  divesim fmu build --out build. The FMU's internal RK4 step h_int equals
  the base step dt and its communication step is dt (the default), and the
  controller holds the stern plane between its 10 ms samples, so this loop
  reproduces the native one to rounding (about 1e-15 m). See fmu/README.md.
blocks:
  ref:   {type: step, t_step: 0.0, initial: 0.0, final: 5.0}
  ctrl:  {type: anfsmc, period: 0.01}
  stern: {type: saturation, lower: -25*deg, upper: 25*deg}
  dq:    {type: constant, value: 0.0}
  # a relative path is relative to this file's folder: <repo>/build/AUVDiving.fmu
  plant: {type: fmu, path: ../build/AUVDiving.fmu, start_values: {h_int: 0.001}}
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
