name: anfsmc_autopilot_delayed
description: >
  diagrams/subsystems/anfsmc_autopilot.yaml with a one-sample computation
  delay: the stern-plane command computed from the measurements at sample k
  is applied at sample k+1, as a digital autopilot that reads its sensors,
  computes for one period and then writes its actuator does. No output
  depends on an input at the same instant (no algebraic feedthrough), so a
  co-simulation master that exchanges values once per period (Jacobi, as
  libcosim's and fmpy's) computes what divesim computes (docs/ssp.md).
inports: [z_d, z, theta, q]
outports: {delta: stern.y, S: ctrl.S}
parameters:
  period: 0.01        # s, the controller's sample period and the delay
  limit: 25*deg       # the stern plane's travel
blocks:
  ctrl:  {type: anfsmc, period: period}
  hold:  {type: unit_delay, period: period}
  stern: {type: saturation, lower: -limit, upper: limit}
wires:
  - in.z_d -> ctrl.z_d
  - in.z -> ctrl.z
  - in.theta -> ctrl.theta
  - in.q -> ctrl.q
  - ctrl.u -> hold.u
  - hold.y -> stern.u
