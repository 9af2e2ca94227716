# Throttle body (seed 000 §3.2.2 and eqs. 4-3, 4-4): compressible flow through the area the
# butterfly plate leaves open, choked below the critical pressure ratio, plus idle bypass air.
#   m_th = C_d A p_0 / sqrt(R T_0) Psi(p_m / p_0),  Psi = sqrt(gamma) (2/(gamma+1))^((gamma+1)/(2(gamma-1)))
#          when p_m/p_0 <= (2/(gamma+1))^(gamma/(gamma-1)) (= 0.528, choked), else
#          Psi = sqrt(2 gamma/(gamma-1) ((p_m/p_0)^(2/gamma) - (p_m/p_0)^((gamma+1)/gamma)))
#   A(psi) = (pi D^2/4)(1 - cos psi / cos psi_0) + (D^2/2)[(a / cos psi) sqrt(cos^2 psi - a^2 cos^2 psi_0)
#            + (cos psi / cos psi_0) asin(a cos psi_0 / cos psi) - a sqrt(1 - a^2) - asin a]
#          (Heywood's plate area, a = d/D the shaft's share of the bore; psi from psi_0 closed to
#          acos(a cos psi_0) open: the plate edge-on), plus the leakage past the closed plate
# A pseudo-bond graph: effort pressure [Pa], flow air mass flow [kg/s]. Signal inputs: throttle
# (0..1), bypass (idle air area [m^2]).
name: throttle_body
parameters:
  D: 0.060          # bore [m]
  a: 0.13           # shaft diameter / bore
  psi_0: 0.122      # plate angle closed [rad] (7°)
  C_d: 0.8          # discharge coefficient
  A_leak: 2.0e-6    # leakage past the closed plate [m^2] (a few hundredths of a mm of clearance round the bore)
  p_0: 101325       # ambient pressure [Pa]
  T_0: 298.15       # ambient temperature [K]
  R_air: 287.05     # [J/(kg K)]
  gamma: 1.4
  psi_max: acos(a*cos(psi_0)) - 1.0e-6      # plate edge-on [rad]
  pr_crit: (2/(gamma + 1))**(gamma/(gamma - 1))
  psi_choked: sqrt(gamma)*(2/(gamma + 1))**((gamma + 1)/(2*(gamma - 1)))
signals:
  throttle: 0
  bypass: 0
  psi: psi_0 + clamp(throttle, 0, 1)*(psi_max - psi_0)
  plate_area: >-
    pi*D**2/4*(1 - cos(psi)/cos(psi_0)) + D**2/2*(a/cos(psi)*sqrt(max(cos(psi)**2 - a**2*cos(psi_0)**2, 0))
    + cos(psi)/cos(psi_0)*asin(min(a*cos(psi_0)/cos(psi), 1)) - a*sqrt(1 - a**2) - asin(a))
  area: plate_area + bypass + A_leak        # [m^2]
elements:
  ambient: {type: Se, effort: p_0}
  bore:    {type: '1'}
  plate:
    type: R
    flow: >-
      sign(e)*C_d*area*p_0/sqrt(R_air*T_0)*(psi_choked if (p_0 - abs(e))/p_0 <= pr_crit
      else sqrt(2*gamma/(gamma - 1)*max(((p_0 - abs(e))/p_0)**(2/gamma) - ((p_0 - abs(e))/p_0)**((gamma + 1)/gamma), 0)))
bonds:
  - [ambient, bore]
  - [bore, plate]
ports:
  outlet: {element: bore, domain: gas}
simulation: {t_end: 1}
