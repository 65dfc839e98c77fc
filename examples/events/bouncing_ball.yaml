name: bouncing_ball
description: >
  A ball dropped from 10 m onto a floor (restitution 0.8). Each impact is a state event:
  rk45 with events on locates it inside the step (docs/events-and-solvers.md), so the
  bounce times equal the closed form t1 = sqrt(2 h0 / g), t(k+1) = t(k) + 2 e^k v1 / g.
blocks:
  ball: {type: bouncing_ball, h0: 10, g: 9.81, e: 0.8}
wires: []
simulation: {t_end: 9, dt: 0.01, solver: rk45, rtol: 1e-10, atol: 1e-12, events: true}
outputs:
  log: all
  final: [ball.h, ball.v]
  plot:
    - {title: "Height (m)", signals: [{signal: ball.h, label: height}], ylabel: m}
    - {title: "Velocity (m/s)", signals: [{signal: ball.v, label: velocity}], ylabel: m/s}
