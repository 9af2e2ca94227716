# Pulsation damper (seed 000 §2.2.4): an accumulator whose spring-loaded diaphragm takes up fuel
# when the pressure rises, P - P_atm = (k_D / A_D^2) ∫ Q_A dt, around its preload. The diaphragm is
# massless; its displacement x_D is the spring's q.
#   F = P A_D = F_D0 + k_D x_D,  Q_A = A_D dx_D/dt     (P gauge [Pa], F [N], x_D [m])
name: damper
parameters:
  D_D: 0.025        # diaphragm diameter [m]
  A_D: pi*D_D**2/4  # its effective area [m^2]
  k_D: 20000        # spring stiffness [N/m]
  P_D0: 300000      # pressure the preload balances [Pa]
  F_D0: P_D0*A_D    # preload [N], a source of its own
elements:
  chamber:   {type: '0'}                      # the fuel at the damper
  membrane:  {type: TF, ratio: 1/A_D}         # P = F / A_D, dx_D/dt = Q_A / A_D
  diaphragm: {type: '1'}                      # the diaphragm's velocity
  spring:    {type: C, stiffness: k_D}        # k_D x_D
  preload:   {type: Se, effort: F_D0}
bonds:
  - [chamber, membrane]
  - [membrane, diaphragm]
  - [diaphragm, spring]
  - [diaphragm, preload]
ports:
  inlet:  {element: chamber, domain: hydraulic}
  outlet: {element: chamber, domain: hydraulic}
simulation: {t_end: 1}
