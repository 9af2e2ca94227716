# A transport delay y(t) = u(t - T) in its second-order Padé form (seed 003 §IV: the engine's
# combustion delay "or its Padé form for linear analysis"; a signal part: no bonds):
#   e^(-s T) ≈ (1 - s T/2 + s^2 T^2/12) / (1 + s T/2 + s^2 T^2/12) = 1 - 2 a1 s / (s^2 + a1 s + a0),
#   a1 = 6/T, a0 = 12/T^2:   z1' = z2,   z2' = u - a0 z1 - a1 z2,   y = u - 2 a1 z2.
# An all-pass: |H(j w)| = 1, phase -2 atan2(w T/2, 1 - w^2 T^2/12), which lags the delay's -w T by
# 0.075° at w T = 1, 0.71° at 1.6 and 5.2° at 2.5 (by hand). Its step response,
# y = 1 - (12/sqrt(3)) e^(-3t/T) sin(sqrt(3) t/T), passes the step at once and undershoots to -0.40:
# right in phase for a controller's design, wrong for simulating a torque after a tip-in (take
# lag_delay.yaml there). The states start in steady state with u (an event just after t = 0).
# tests/test_pade_delay.py checks the phase and the step response. Signal inputs: u, T [s] (> 0). Out: y.
name: pade_delay
parameters:
  T_min: 1.0e-4     # [s] the delay used below this (no zero division)
signals:
  u: 0
  T: 0.01
  a1: 6/max(T, T_min)
  a0: 12/max(T, T_min)**2
  z1: {der: z2}
  z2: {der: u - a0*z1 - a1*z2}
  y: u - 2*a1*z2
events:
  steady: {when: 1.0e-9 - t, direction: falling, do: {z1: u/a0, z2: 0}}
elements: {}
bonds: []
simulation: {t_end: 1, method: rk4, dt: 1.0e-4}
