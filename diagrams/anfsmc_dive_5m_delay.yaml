name: anfsmc_dive_5m_delay
description: >
  diagrams/anfsmc_dive_5m_sub.yaml with the autopilot's command applied one
  sample (10 ms) after the measurements it was computed from
  (diagrams/subsystems/anfsmc_autopilot_delayed.yaml): a digital
  implementation with no algebraic feedthrough from depth to stern plane.
  Its SSP (divesim ssp, parts 'auto' and 'rest') runs in libcosim and fmpy
  exactly as divesim runs it (docs/ssp.md).
blocks:
  ref:   {type: step, t_step: 0.0, initial: 0.0, final: 5.0}
  auto:  {type: subsystem, file: subsystems/anfsmc_autopilot_delayed.yaml, params: {period: 0.01, limit: 25*deg}}
  dq:    {type: constant, value: 0.0}
  plant: {type: auv_plant, coefficients: printed}
wires:
  - ref.y -> auto.z_d
  - plant.z -> auto.z
  - plant.theta -> auto.theta
  - plant.q -> auto.q
  - auto.delta -> plant.delta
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
    - {metric: max_abs, signal: auto.stern.y, name: max_abs_delta}
  plot:
    - {title: "Depth (m, positive down)", ylabel: m, invert: true,
       signals: [{signal: ref.y, label: reference}, {signal: plant.z, label: depth}]}
    - {title: "Pitch (deg)", signals: [{signal: plant.theta, label: pitch}], ylabel: deg,
       scale: 57.29577951308232}
    - {title: "Pitch rate (deg/s)", signals: [{signal: plant.q, label: pitch rate}], ylabel: deg/s,
       scale: 57.29577951308232}
    - {title: "Stern plane (deg)", signals: [{signal: auto.stern.y, label: stern plane}], ylabel: deg,
       scale: 57.29577951308232, limits: [-25, 25]}
    - {title: "Sliding surface S", signals: [{signal: auto.ctrl.S, label: S}]}
