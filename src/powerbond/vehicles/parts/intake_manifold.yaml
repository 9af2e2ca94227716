# Intake manifold, isothermal (seed 000 eq. 3-3): the air mass m in the volume V_m at the constant
# temperature T_m, p V_m = m R T_m: a C on a 0-junction whose q is the air mass (effort pressure
# [Pa], flow air mass flow [kg/s]). The polytropic manifold of seed 003 is intake_manifold_polytropic.yaml.
name: intake_manifold
parameters:
  V_m: 0.0025       # volume [m^3]
  R_air: 287.05     # [J/(kg K)]
  T_m: 310          # air temperature [K]
  p_start: 40000    # pressure at t = 0 [Pa]
signals:
  pressure: plenum.e
  temperature: T_m                 # [K]
elements:
  plenum: {type: '0'}
  air:    {type: C, stiffness: R_air*T_m/V_m, q0: p_start*V_m/(R_air*T_m)}
bonds:
  - [plenum, air]
ports:
  inlet:  {element: plenum, domain: gas}
  outlet: {element: plenum, domain: gas}
simulation: {t_end: 1}
