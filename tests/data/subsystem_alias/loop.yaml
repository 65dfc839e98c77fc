inports: [r, y]
outports: {u: sat.y}
blocks:
  err: {type: sum, signs: "+-"}
  pid: {type: pid, kp: 2.0, ki: 1.0}
  sat: {type: saturation, lower: -24, upper: 24}
wires:
  - in.r -> err.u1
  - in.y -> err.u2
  - err.y -> pid.e
  - pid.y -> sat.u
