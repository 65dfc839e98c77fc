name: lagged_step
description: A unit step seen through the sensor_lag block of sensor_lag.py.
imports: [sensor_lag.py]          # relative to this file
parameters: {tau: 0.5}
blocks:
  ref: {type: step, t_step: 1.0, final: 1.0}
  lag: {type: sensor_lag, tau: tau}
wires:
  - ref.y -> lag.u
simulation: {t_end: 5, dt: 0.001, solver: rk4, log_every: 10}
outputs:
  plot:
    - {title: "Step and lagged measurement", signals: [ref.y, lag.y]}
