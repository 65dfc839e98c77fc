name: pid_dive_5m
description: >
  5 m dive with a depth-pitch cascade: an outer depth loop commands pitch, an
  inner PD loop on pitch drives the stern plane through a +-25 deg limit.
blocks:
  ref:      {type: step, t_step: 0.0, initial: 0.0, final: 5.0}
  depth_err: {type: sum, signs: "+-"}
  # outer loop: pitch command (rad) from depth error (m); negative = nose down
  depth_ctrl: {type: gain, k: -0.25}
  pitch_limit: {type: saturation, lower: -30*deg, upper: 30*deg}
  pitch_err: {type: sum, signs: "+-"}
  # inner loop: stern plane from pitch error and pitch rate
  pitch_ctrl: {type: gain, k: -2.0}
  rate_fb:  {type: gain, k: 0.5}
  cmd:      {type: sum, signs: "++"}
  stern:    {type: saturation, lower: -25*deg, upper: 25*deg}
  dq:       {type: constant, value: 0.0}
  plant:    {type: auv_plant, coefficients: printed}
wires:
  - ref.y -> depth_err.u1
  - plant.z -> depth_err.u2
  - depth_err.y -> depth_ctrl.u
  - depth_ctrl.y -> pitch_limit.u
  - pitch_limit.y -> pitch_err.u1
  - plant.theta -> pitch_err.u2
  - pitch_err.y -> pitch_ctrl.u
  - plant.q -> rate_fb.u
  - pitch_ctrl.y -> cmd.u1
  - rate_fb.y -> cmd.u2
  - cmd.y -> stern.u
  - stern.y -> plant.delta
  - dq.y -> plant.d_q
simulation: {t_end: 40, dt: 0.001, solver: rk4, log_every: 10, seed: 0}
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
