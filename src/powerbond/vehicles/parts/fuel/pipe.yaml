# A fuel pipe (seed 000 §2.2.3, eqs. 2-3 to 2-9): the compliance of its volume of fuel (bulk
# modulus), the inertance of the fuel column and a friction loss laminar, transitional or turbulent
# by Reynolds number. Used for the supply pipe and the return pipe.
#   C = A l / beta [m^3/Pa]    I = rho l / A [kg/m^4]    Re = rho |v| D / mu = 4 rho |Q| / (pi D mu)
#   laminar (Re <= Re_L): dP = R_lam Q, R_lam = 128 mu l / (pi D^4) (Hagen–Poiseuille)
#   turbulent (Re >= Re_T): dP = K_t |Q|^1.75 sign(Q), Blasius f_D = 0.3164 Re^-0.25 in
#                           dP = f_D (l/D) rho v|v| / 2
#   transitional: dP linear in |Q| between the laminar end (Q_L, dP_L) and the turbulent start (Q_T, dP_T)
name: pipe
parameters:
  l: 4.0            # length [m]
  D: 0.008          # inner diameter [m] (5/16 in line)
  rho: 745          # gasoline density [kg/m^3]
  mu: 4.5e-4        # gasoline dynamic viscosity [Pa s] (0.6 mm^2/s at 20 °C)
  beta: 1.6e8       # effective bulk modulus of fuel in a nylon line [Pa]
  Re_L: 2000        # largest laminar Reynolds number
  Re_T: 4000        # smallest turbulent Reynolds number
  A: pi*D**2/4                      # cross-section [m^2]
  Re_per_flow: 4*rho/(pi*D*mu)      # Re per unit of volume flow [s/m^3]
  R_lam: 128*mu*l/(pi*D**4)         # laminar resistance [Pa s/m^3]
  K_t: 0.3164*Re_per_flow**-0.25*l/D*rho/(2*A**2)   # turbulent dP = K_t Q^1.75 [Pa (s/m^3)^1.75]
  Q_L: Re_L/Re_per_flow             # end of laminar flow [m^3/s]
  Q_T: Re_T/Re_per_flow             # start of turbulent flow [m^3/s]
  dP_L: R_lam*Q_L                   # [Pa]
  dP_T: K_t*Q_T**1.75               # [Pa]
elements:
  entry:      {type: '0'}                      # pressure at the inlet
  compliance: {type: C, compliance: A*l/beta}  # P = q / C
  column:     {type: '1'}                      # the flow through the pipe
  inertance:  {type: I, inertia: rho*l/A}
  friction:                                    # dP(Q); its loss dP Q [W]
    type: R
    effort: >-
      R_lam*f if abs(f) <= Q_L
      else sign(f)*(K_t*abs(f)**1.75 if abs(f) >= Q_T else dP_L + (dP_T - dP_L)*(abs(f) - Q_L)/(Q_T - Q_L))
bonds:
  - [entry, compliance]
  - [entry, column]
  - [column, inertance]
  - [column, friction]
ports:
  inlet:  {element: entry, domain: hydraulic}
  outlet: {element: column, domain: hydraulic}
simulation: {t_end: 1}
