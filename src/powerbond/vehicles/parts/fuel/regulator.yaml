# Diaphragm fuel pressure regulator (seed 000 §2.2.7, eqs. 2-16 to 2-18): rail pressure on a
# diaphragm of effective area A_R, held by a preloaded spring and the manifold pressure on its
# other side, lifts a ball valve that lets the surplus fuel back to the tank. It keeps the pressure
# across the injectors at F_0 / A_R.
#   M_R x'' + B_R x' + k_R x + F_seat(x) = A_R (P_R - P_man) - F_0       [N]
#   Q_out = Q_R - A_R x'                                                  [m^3/s]
#   Q_valve = C_d pi d_s clamp(x, 0, d_s/4) sqrt(2 dP / rho)             (linear below dp_t)
# The preload F_0 is an effort source of its own (so removing the spring k_R keeps it); the seat
# is a stiff one-sided spring that holds the closed valve. The valve lift x is the signal `lift`.
name: regulator
parameters:
  D_R: 0.030        # diaphragm diameter [m]
  A_R: pi*D_R**2/4  # effective area [m^2]
  dP_set: 300000    # regulated pressure across the injectors [Pa]
  F_0: dP_set*A_R   # spring preload [N]
  k_R: 20000        # spring stiffness [N/m]
  M_R: 0.010        # diaphragm, valve plate and a third of the spring [kg]
  B_R: 10           # viscous damping of the fuel in the regulator [N s/m]
  k_seat: 1.0e6     # seat contact stiffness [N/m]
  d_s: 0.004        # valve seat diameter [m]
  C_d: 0.6          # valve discharge coefficient
  rho: 745          # [kg/m^3]
  dp_t: 1000        # [Pa]
  P_ref_0: -66000   # manifold pressure at t = 0 [Pa above atmosphere]
  x_0: -(F_0 + A_R*P_ref_0)/(k_R + k_seat)   # lift at rest with no fuel pressure [m]
signals:
  reference: -66000                          # manifold pressure on the spring side [Pa above atmosphere]
  lift: {der: diaphragm.f, initial: x_0}     # valve lift x [m]
elements:
  intake:    {type: '1'}                      # the inlet port (alone: at zero gauge pressure)
  chamber:   {type: '0'}                      # rail pressure at the regulator, P_R
  membrane:  {type: TF, ratio: 1/A_R}         # P = F / A_R
  diaphragm: {type: '1'}                      # x'
  mass:      {type: I, inertia: M_R}
  damping:   {type: R, resistance: B_R}
  spring:    {type: C, stiffness: k_R, q0: x_0}
  seat:      {type: C, effort: "k_seat*min(q, 0)", q0: x_0}
  preload:   {type: Se, effort: F_0}
  vacuum:    {type: MSe, effort: A_R*reference}
  outflow:   {type: '1'}                      # through the valve to the return pipe
  valve:
    type: R
    flow: "C_d*pi*d_s*clamp(lift, 0, d_s/4)*sqrt(2/rho)*(sign(e)*sqrt(abs(e)) if abs(e) >= dp_t else e/sqrt(dp_t))"
bonds:
  - [intake, chamber]
  - [chamber, membrane]
  - [membrane, diaphragm]
  - [diaphragm, mass]
  - [diaphragm, damping]
  - [diaphragm, spring]
  - [diaphragm, seat]
  - [diaphragm, preload]
  - [diaphragm, vacuum]
  - [chamber, outflow]
  - [outflow, valve]
ports:
  inlet:  {element: intake, domain: hydraulic}
  outlet: {element: outflow, domain: hydraulic}
simulation: {t_end: 0.1, method: lsoda}
