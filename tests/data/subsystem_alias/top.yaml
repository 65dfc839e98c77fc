name: top
blocks:
  ref: {type: step, t_step: 0.0, initial: 0.0, final: 1.0}
  speed: {type: subsystem, file: loop.yaml}
  motor: {type: transfer_fcn, num: [1.0], den: [0.5, 1.0]}
wires:
  - ref.y -> speed.r
  - motor.y -> speed.y
  - speed.u -> motor.u
simulation: {t_end: 2, dt: 0.01}
outputs:
  log: [motor.y]
  final: [speed.u, motor.y]
  metrics:
    - {metric: max_abs, signal: speed.u}
  plot:
    - {title: u, signals: [speed.u, speed.r]}
