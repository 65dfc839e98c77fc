name: gain_schedule
description: >
  Gain scheduling from a 1-D lookup table. The process dy/dt = b(y) v, behind an
  actuator lag v = u/(0.5 s + 1), has a gain b(y) that falls sixteenfold over
  its operating range (the table gain_schedule_process.csv). A fixed gain tuned
  in the middle of the range rings at low y and crawls at high y; the scheduled
  gain k(y) = 1/b(y), read from a table over the same operating variable, keeps
  the loop gain k b near 1 and so the same damping at every set point.
blocks:
  ref:        {type: staircase, times: [0, 10, 20, 30], values: [1, 3, 5, 9]}
  # --- fixed gain, tuned for the middle of the range (b(5) = 1.15)
  f_err:      {type: sum, signs: "+-"}
  f_ctrl:     {type: gain, k: 0.87}
  f_act:      {type: transfer_fcn, num: [1], den: [0.5, 1]}
  f_b:        {type: lookup_1d, file: gain_schedule_process.csv}   # beside this file
  f_gain:     {type: product, n: 2}
  f_y:        {type: integrator}
  # --- gain scheduled on the measured operating variable y
  s_err:      {type: sum, signs: "+-"}
  s_k:        {type: lookup_1d, breakpoints: [0, 2, 4, 6, 8, 10],
               table: [0.25, 0.4, 0.667, 1.25, 2.5, 4.0]}
  s_ctrl:     {type: product, n: 2}
  s_act:      {type: transfer_fcn, num: [1], den: [0.5, 1]}
  s_b:        {type: lookup_1d, file: gain_schedule_process.csv}
  s_gain:     {type: product, n: 2}
  s_y:        {type: integrator}
  # --- loop gains k b(y), for the plot
  f_loop:     {type: gain, k: 0.87}
  s_loop:     {type: product, n: 2}
wires:
  - ref.y -> f_err.u1
  - f_y.y -> f_err.u2
  - f_err.y -> f_ctrl.u
  - f_ctrl.y -> f_act.u
  - f_y.y -> f_b.u
  - f_b.y -> f_gain.u1
  - f_act.y -> f_gain.u2
  - f_gain.y -> f_y.u
  - ref.y -> s_err.u1
  - s_y.y -> s_err.u2
  - s_y.y -> s_k.u
  - s_err.y -> s_ctrl.u1
  - s_k.y -> s_ctrl.u2
  - s_ctrl.y -> s_act.u
  - s_y.y -> s_b.u
  - s_b.y -> s_gain.u1
  - s_act.y -> s_gain.u2
  - s_gain.y -> s_y.u
  - f_b.y -> f_loop.u
  - s_k.y -> s_loop.u1
  - s_b.y -> s_loop.u2
simulation: {t_end: 40, dt: 0.01, solver: rk4}
outputs:
  log: all
  final: [f_y.y, s_y.y]
  metrics:
    - {metric: iae, signal: f_y.y, reference: ref.y, name: iae_fixed}
    - {metric: iae, signal: s_y.y, reference: ref.y, name: iae_scheduled}
  plot:
    - {title: "Operating variable y", ylabel: y,
       signals: [{signal: ref.y, label: set point}, {signal: f_y.y, label: fixed gain},
                 {signal: s_y.y, label: scheduled gain}]}
    - {title: "Loop gain k b(y)",
       signals: [{signal: f_loop.y, label: fixed gain}, {signal: s_loop.y, label: scheduled gain}]}
    - {title: "Tables over y",
       signals: [{signal: s_b.y, label: "process gain b(y)"}, {signal: s_k.y, label: "scheduled gain k(y)"}]}
