name: anfsmc_autopilot
description: >
  The ANFSMC depth autopilot with its stern-plane limit, as a subsystem:
  depth demand and the measured depth, pitch and pitch rate in, the limited
  stern-plane angle out. Used by diagrams/anfsmc_dive_5m_sub.yaml.
inports: [z_d, z, theta, q]
outports: {delta: stern.y, S: ctrl.S}
parameters:
  period: 0.01        # s, the controller's sample period
  limit: 25*deg       # the stern plane's travel
blocks:
  ctrl:  {type: anfsmc, period: period}
  stern: {type: saturation, lower: -limit, upper: limit}
wires:
  - in.z_d -> ctrl.z_d
  - in.z -> ctrl.z
  - in.theta -> ctrl.theta
  - in.q -> ctrl.q
  - ctrl.u -> stern.u
