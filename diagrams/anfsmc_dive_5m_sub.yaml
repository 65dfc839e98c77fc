name: anfsmc_dive_5m_sub
description: >
  diagrams/anfsmc_dive_5m.yaml with the controller and the stern-plane
  saturation as a subsystem (diagrams/subsystems/anfsmc_autopilot.yaml).
  Flattened when loaded: the same blocks, the same numbers bit for bit.
blocks:
  ref:   {type: step, t_step: 0.0, initial: 0.0, final: 5.0}
  auto:  {type: subsystem, file: subsystems/anfsmc_autopilot.yaml, params: {period: 0.01, limit: 25*deg}}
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
  plot:
    - {title: "Depth (m, positive down)", signals: [ref.y, plant.z], ylabel: m}
    - {title: "Pitch (deg)", signals: [plant.theta], ylabel: deg, scale: 57.29577951308232}
    - {title: "Pitch rate (deg/s)", signals: [plant.q], ylabel: deg/s, scale: 57.29577951308232}
    - {title: "Stern plane (deg)", signals: [auto.stern.y], ylabel: deg, scale: 57.29577951308232}
    - {title: "Sliding surface S", signals: [auto.ctrl.S]}
