# A transport delay y(t) ≈ u(t - T) as four equal first-order lags (an Erlang delay; a signal part):
#   z1' = (u - z1)/(T/4),  z_k' = (z_(k-1) - z_k)/(T/4) (k = 2..4),  y = z4;  H(s) = 1/(1 + s T/4)^4.
# Unit static gain and a mean delay of exactly T (∫(u - y) dt = T Δu after a step), and no
# overshoot or undershoot: the step response y = 1 - e^(-4t/T) (1 + x + x^2/2 + x^3/6), x = 4t/T,
# rises monotonically (a pure delay's step smeared over about T). Phase -4 atan(w T/4): -0.98 rad
# against the delay's -1 at w T = 1, magnitude 0.886 there. For simulation where the Padé form's
# instant pass-through and undershoot are wrong (pade_delay.yaml). The states start in steady state
# with u (an event just after t = 0). Signal inputs: u, T [s] (> 0). Out: y.
name: lag_delay
parameters:
  T_min: 1.0e-4     # [s] the delay used below this
signals:
  u: 0
  T: 0.01
  rate: 4/max(T, T_min)
  z1: {der: rate*(u - z1)}
  z2: {der: rate*(z1 - z2)}
  z3: {der: rate*(z2 - z3)}
  z4: {der: rate*(z3 - z4)}
  y: z4
events:
  steady: {when: 1.0e-9 - t, direction: falling, do: {z1: u, z2: u, z3: u, z4: u}}
elements: {}
bonds: []
simulation: {t_end: 1, method: rk4, dt: 1.0e-4}
