"""A DC motor speed loop shared by tests: J w' = K i - b w, L i' = V - R i - K w
(J = 0.01, b = 0.1, K = 0.01, R = 1, L = 0.5), a PID on the speed error, the voltage
limited to +-24 V, a unit step of the speed at 0.5 s."""

LOOP = """
blocks:
  ref:   {type: step, t_step: 0.5, initial: 0.0, final: 1.0}
  err:   {type: sum, signs: "+-"}
  pid:   {type: pid, kp: 100.0, ki: 200.0, kd: 10.0}
  sat:   {type: saturation, lower: -24.0, upper: 24.0}
  motor: {type: state_space, A: [[-10.0, 1.0], [-0.02, -2.0]], B: [[0.0], [2.0]],
          C: [[1.0, 0.0]], D: [[0.0]]}
wires:
  - ref.y -> err.u1
  - motor.y -> err.u2
  - err.y -> pid.e
  - pid.y -> sat.u
  - sat.y -> motor.u
"""


def motor_yaml(name: str, simulation: str, rest: str = "") -> str:
    """The loop as a diagram named ``name`` with a ``simulation:`` mapping and more sections."""
    return f"\nname: {name}{LOOP}simulation: {simulation}\n{rest}"
