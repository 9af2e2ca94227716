# Throttle between two volumes (a boosted engine's: the intercooler upstream, the intake manifold
# downstream): throttle_body.yaml's butterfly plate and compressible orifice, fed by the upstream
# volume's pressure p_u and temperature T_u instead of the ambient,
#   m_th = sign(p_u - p_d) C_d A(psi) p_hi / sqrt(R T_u) Psi(p_lo / p_hi)
# (Psi and A(psi) as throttle_body.yaml; p_hi, p_lo the higher and the lower of the two pressures),
# and Psi(1/PR_lin) (PR - 1)/(PR_lin - 1) below PR = p_hi / p_lo = PR_lin: Psi's slope is infinite at
# zero flow, which a wide-open throttle with boost sits next to. Signal inputs: throttle (0..1), bypass (idle air
# area [m^2]), upstream_pressure p_u [Pa], upstream_temperature T_u [K].
name: throttle_valve
parameters:
  D: 0.060          # bore [m]
  a: 0.13           # shaft diameter / bore
  psi_0: 0.122      # plate angle closed [rad] (7°)
  C_d: 0.8          # discharge coefficient
  A_leak: 2.0e-6    # leakage past the closed plate [m^2]
  R_air: 287.05     # [J/(kg K)]
  gamma: 1.4
  PR_lin: 1.005     # below this pressure ratio the flow goes as p_hi (PR - 1)
  psi_max: acos(a*cos(psi_0)) - 1.0e-6
  pr_crit: (2/(gamma + 1))**(gamma/(gamma - 1))
  psi_choked: sqrt(gamma)*(2/(gamma + 1))**((gamma + 1)/(2*(gamma - 1)))
  psi_lin: sqrt(2*gamma/(gamma - 1)*(PR_lin**(-2/gamma) - PR_lin**(-(gamma + 1)/gamma)))/(PR_lin - 1)
signals:
  throttle: 0
  bypass: 0
  upstream_pressure: 101325
  upstream_temperature: 298.15
  psi: psi_0 + clamp(throttle, 0, 1)*(psi_max - psi_0)
  plate_area: >-
    pi*D**2/4*(1 - cos(psi)/cos(psi_0)) + D**2/2*(a/cos(psi)*sqrt(max(cos(psi)**2 - a**2*cos(psi_0)**2, 0))
    + cos(psi)/cos(psi_0)*asin(min(a*cos(psi_0)/cos(psi), 1)) - a*sqrt(1 - a**2) - asin(a))
  area: plate_area + bypass + A_leak        # [m^2]
  high: max(upstream_pressure, upstream_pressure - plate.e)                  # p_hi [Pa]
  ratio: min(upstream_pressure, upstream_pressure - plate.e)/high            # p_lo / p_hi
elements:
  passage: {type: '1'}
  plate:
    type: R
    flow: >-
      C_d*area*max(upstream_pressure, upstream_pressure - e)/sqrt(R_air*upstream_temperature)*(psi_lin*e/min(upstream_pressure, upstream_pressure - e)
      if abs(e) <= (PR_lin - 1)*min(upstream_pressure, upstream_pressure - e)
      else sign(e)*(psi_choked if min(upstream_pressure, upstream_pressure - e)/max(upstream_pressure, upstream_pressure - e) <= pr_crit
      else sqrt(2*gamma/(gamma - 1)*max((min(upstream_pressure, upstream_pressure - e)/max(upstream_pressure, upstream_pressure - e))**(2/gamma)
      - (min(upstream_pressure, upstream_pressure - e)/max(upstream_pressure, upstream_pressure - e))**((gamma + 1)/gamma), 0))))
bonds:
  - [passage, plate]
ports:
  inlet:  {element: passage, domain: gas}
  outlet: {element: passage, domain: gas}
simulation: {t_end: 1}
