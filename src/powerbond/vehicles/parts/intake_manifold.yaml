# Intake manifold (seed 000 eq. 3-3; seed 003 eqs. 1-3): the air mass m in the volume V_m, its
# pressure by the polytropic law, which with the ideal gas law gives the temperature:
#   p = p_ref (m R T_ref / (p_ref V_m))^n,   T = T_ref (p / p_ref)^((n-1)/n),   p V_m = m R T
# n = 1: isothermal at T_ref; n = gamma: adiabatic; between them, the polytropic manifold that
# exchanges heat with its walls. A C on a 0-junction (effort pressure [Pa], flow air mass flow [kg/s]).
name: intake_manifold
parameters:
  V_m: 0.0025       # volume [m^3]
  R_air: 287.05
  T_ref: 310        # air temperature at p_ref [K]
  p_ref: 101325     # [Pa]
  n_poly: 1.0       # polytropic index
  p_start: 40000    # pressure at t = 0 [Pa]
signals:
  pressure: plenum.e
  temperature: T_ref*abs(plenum.e/p_ref)**((n_poly - 1)/n_poly)    # [K]
elements:
  plenum: {type: '0'}
  air:                                      # q: the air mass [kg]; odd in q, smooth through empty
    type: C
    effort: p_ref*sign(q)*abs(q*R_air*T_ref/(p_ref*V_m))**n_poly
    q0: p_ref*V_m/(R_air*T_ref)*(p_start/p_ref)**(1/n_poly)
bonds:
  - [plenum, air]
ports:
  inlet:  {element: plenum, domain: gas}
  outlet: {element: plenum, domain: gas}
simulation: {t_end: 1}
