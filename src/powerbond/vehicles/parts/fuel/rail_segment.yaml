# One segment of the fuel rail (seed 000 §2.2.5): the passage from the previous injector (or the
# rail inlet) with its friction resistance, then the fuel volume at the next injector with its
# compliance. The friction is the pipe's law (pipe.yaml) written for the flow, Q = Psi(dP):
#   laminar |dP| <= dP_L: Q = dP / R_lam;  turbulent |dP| >= dP_T: Q = sign(dP) (|dP| / K_t)^(1/1.75);
#   transitional: Q linear in |dP| between (dP_L, Q_L) and (dP_T, Q_T).
name: rail_segment
parameters:
  l: 0.09           # injector spacing [m] (bore pitch of a 2.0 L four)
  D: 0.012          # rail bore [m]
  rho: 745          # [kg/m^3]
  mu: 4.5e-4        # [Pa s]
  beta: 1.3e9       # bulk modulus of gasoline in a rigid (steel) rail [Pa]
  Re_L: 2000
  Re_T: 4000
  A: pi*D**2/4
  Re_per_flow: 4*rho/(pi*D*mu)
  R_lam: 128*mu*l/(pi*D**4)
  K_t: 0.3164*Re_per_flow**-0.25*l/D*rho/(2*A**2)
  Q_L: Re_L/Re_per_flow
  Q_T: Re_T/Re_per_flow
  dP_L: R_lam*Q_L
  dP_T: K_t*Q_T**1.75
elements:
  passage:    {type: '1'}                     # flow from the previous node to this one
  resistance:
    type: R
    flow: >-
      e/R_lam if abs(e) <= dP_L
      else sign(e)*((abs(e)/K_t)**(1/1.75) if abs(e) >= dP_T else Q_L + (Q_T - Q_L)*(abs(e) - dP_L)/(dP_T - dP_L))
  node:       {type: '0'}                     # rail pressure at this injector
  compliance: {type: C, compliance: A*l/beta}
bonds:
  - [passage, resistance]
  - [passage, node]
  - [node, compliance]
ports:
  inlet:    {element: passage, domain: hydraulic}
  injector: {element: node, domain: hydraulic}
  outlet:   {element: node, domain: hydraulic}
simulation: {t_end: 1}
