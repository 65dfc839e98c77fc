name: thermostat
description: >
  A room heated by a relay thermostat with hysteresis. x is the room's temperature above
  ambient: 100 s time constant, 20 K with the heater on. The relay switches the heater on
  below 9.5 K and off above 10.5 K; with events on it switches where the temperature
  crosses, so the switching times equal the closed form 100 ln(20/9.5) s, then every
  100 ln(10.5/9.5) s (docs/events-and-solvers.md).
blocks:
  set:   {type: constant, value: 10.0}
  err:   {type: sum, signs: "+-"}
  relay: {type: relay, on_point: 0.5, off_point: -0.5, on_value: 1.0, off_value: 0.0}
  room:  {type: transfer_fcn, num: [20.0], den: [100.0, 1.0]}
wires:
  - set.y -> err.u1
  - room.y -> err.u2
  - err.y -> relay.u
  - relay.y -> room.u
simulation: {t_end: 200, dt: 0.1, solver: rk45, rtol: 1e-10, atol: 1e-12, event_tol: 1e-9}
outputs:
  log: all
  final: [room.y]
  plot:
    - {title: "Room above ambient (K)", signals: [{signal: room.y, label: temperature},
                                                  {signal: set.y, label: set point}], ylabel: K}
    - {title: "Heater", signals: [{signal: relay.y, label: "heater on"}]}
