# Figure: divesim run examples/mimo_state_feedback.yaml --plot (docs/img/mimo_state_feedback.png)
name: mimo_state_feedback
description: >
  Two masses coupled by a spring, each pushed by its own force: a 2-input,
  4-state plant as one state_space block with vector ports. State feedback
  u = -K x + N r (K from LQR with Q = diag(10, 1, 10, 1), R = I; N makes the
  steady-state positions follow r) with matrix gains; the references are
  muxed into one vector, the positions picked out of the state with a selector
  and split with a demux. Signals: plant.y is x (width 4), ctrl.y is u (width 2).
blocks:
  r1:    {type: step, t_step: 0.0, initial: 0.0, final: 1.0}
  r2:    {type: sine, amplitude: 0.5, frequency: 0.2}
  ref:   {type: mux, n: 2}                    # r = (r1, r2), width 2
  N:     {type: gain, k: [[3.838, -0.521], [-0.521, 3.838]]}
  K:     {type: gain, k: [[1.838, 1.709, 0.479, 0.217], [0.479, 0.217, 1.838, 1.709]]}
  ctrl:  {type: sum, signs: "+-"}             # u = N r - K x, element-wise
  plant:
    type: state_space
    vector_ports: true                        # u of width 2, y of width 4
    A: [[0, 1, 0, 0], [-2, -0.5, 1, 0], [0, 0, 0, 1], [1, 0, -2, -0.5]]
    B: [[0, 0], [1, 0], [0, 0], [0, 1]]
    C: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    D: [[0, 0], [0, 0], [0, 0], [0, 0]]
  pos:   {type: selector, indices: [1, 3]}    # positions x1, x3 (1-based)
  split: {type: demux, n: 2}
  scope: {type: scope, n: 2}
wires:
  - r1.y -> ref.u1
  - r2.y -> ref.u2
  - ref.y -> N.u
  - N.y -> ctrl.u1
  - plant.y -> K.u
  - K.y -> ctrl.u2
  - ctrl.y -> plant.u
  - plant.y -> pos.u
  - pos.y -> split.u
  - split.y1 -> scope.u1
  - split.y2 -> scope.u2
simulation: {t_end: 10, dt: 0.01, solver: rk4}
outputs:
  log: all
  final: [split.y1, split.y2]
  plot:
    - {title: "Positions and references", ylabel: m,
       signals: [{signal: r1.y, label: r1}, {signal: split.y1, label: x1},
                 {signal: r2.y, label: r2}, {signal: split.y2, label: x3}]}
    - {title: "Forces u = N r - K x", ylabel: N,
       signals: [{signal: "ctrl.y[1]", label: u1}, {signal: "ctrl.y[2]", label: u2}]}
