# Turbocharger, mean value (seed 002 §2.4 and its Fig. 8): compressor and turbine on one shaft,
# with a wastegate around the turbine. The seed gives the laws, not the maps: the numbers below are
# typical of a turbocharger for a 1.6–2.0 L, 150–170 kW gasoline engine (an assumption, not a
# measured map; replace them with a fit of yours).
# Compressor, seed 002's ellipse law in corrected flow and speed (T_ref 298.15 K, p_ref 101325 Pa):
#   (PR_c / a)^z + (W* / b)^z = 1,  PR_c = p_2 / p_0,  W* = W sqrt(T_0 / T_ref) / (p_0 / p_ref),
#   N* = w sqrt(T_ref / T_0);  a = 1 + (a_ref - 1) (N*/N_ref)^2 (the zero-flow pressure ratio: the
#   isentropic head grows as the blade speed squared), b = b_0 + (b_ref - b_0) N*/N_ref (the choke
#   flow grows with the blade speed; b_0 passes through the wheel at rest). The ellipse's slope is
#   infinite at zero flow: below W*/b = phi_lin it continues along its tangent to zero flow, and
#   beyond that (surge) the wheel passes nothing, W = 0 (the recirculation valve relieves it).
#   eta_c = max(eta_c_max (1 - ((W*/b - phi_opt) / phi_width)^2), eta_c_min)
#   P_c = W c_p T_0 (PR_c^((gamma - 1)/gamma) - 1) / eta_c [W],  T_2 = T_0 + P_c / (W c_p) [K]
# Turbine, Stodola's law (seed 002):  W_t sqrt(T_3) / p_3 = K_t sqrt(1 - PR_t^-2),  PR_t = p_3 / p_4,
#   and K_t p_3 / sqrt(T_3) sqrt(1 - PR_lin^-2) (PR_t - 1)/(PR_lin - 1) below PR_lin (the law's slope is
#   infinite at zero flow)
#   P_t = eta_t W_t c_pe T_3 (1 - PR_t^(-(gamma_e - 1)/gamma_e)) [W]
#   eta_t = max(eta_t_max (1 - ((BSR - BSR_opt) / BSR_opt)^2), 0),  BSR = w r_t / c_s,
#   c_s = sqrt(2 c_pe T_3 (1 - PR_t^(-(gamma_e - 1)/gamma_e)))  (the blade speed ratio)
# Recirculation (dump) valve: an orifice from the compressor's outlet back to its inlet, opened r
# (0..1), W_r = r C_d A_r p_2 / sqrt(R T_2) Psi(p_0 / p_2) (Psi for air); it relieves a surge when
# the throttle shuts on boost.
# Wastegate: an orifice around the turbine opened u (0..1):
#   W_wg = u C_d A_wg p_3 / sqrt(R_e T_3) Psi(PR_t)  (throttle_body.yaml's Psi, gamma_e; as Stodola's below PR_lin)
# Shaft: J_tc dw/dt = P_t / w - P_c / w - b_tc w (the bearings' loss b_tc w^2 [W]); the two
# wheels' torques divide by max(w, w_min).
# The air and exhaust paths are pseudo-bond graphs (effort pressure [Pa], flow mass flow [kg/s]);
# the shaft is a true bond graph (torque [N m], speed [rad/s]): P_t and P_c are its sources.
# Ports: compressor_outlet, turbine_inlet (gas). Signal inputs: exhaust_temperature T_3 [K],
# wastegate u (0..1), recirculation r (0..1). Outputs (signals): speed, the flows, powers,
# efficiencies, T_2.
name: turbocharger
parameters:
  p_0: 101325       # compressor inlet (ambient, after the air filter) [Pa]
  T_0: 298.15       # compressor inlet temperature [K]
  p_4: 104000       # turbine outlet: ambient plus the exhaust system's drop [Pa]
  T_ref: 298.15     # [K]
  p_ref: 101325     # [Pa]
  c_p: 1005         # air [J/(kg K)]
  gamma: 1.4
  N_ref: 20000      # reference corrected speed [rad/s] (191,000 rpm)
  a_ref: 2.6        # zero-flow pressure ratio at N_ref
  b_0: 0.03         # corrected choke flow of the wheel at rest [kg/s]
  b_ref: 0.30       # corrected choke flow at N_ref [kg/s]
  z: 2.5            # the ellipse's exponent
  phi_lin: 0.05     # below this W*/b the ellipse continues along its tangent to zero flow
  x_lin: (1 - phi_lin**z)**(1/z)                  # PR_c / a there
  slope_lin: x_lin**(z - 1)*phi_lin**(1 - z)      # -d(W*/b)/d(PR_c/a) there
  eta_c_max: 0.74   # best compressor efficiency
  phi_opt: 0.65     # W*/b of the best efficiency
  phi_width: 0.6    # W*/b off the best where the efficiency falls to zero (before eta_c_min)
  eta_c_min: 0.3    # the efficiency far off the map's island
  K_t: 4.0e-5       # Stodola's constant [kg/s sqrt(K)/Pa]
  c_pe: 1150        # exhaust gas [J/(kg K)]
  gamma_e: 1.33
  R_e: 287.0        # exhaust gas [J/(kg K)]
  R_air: 287.05     # air [J/(kg K)]
  eta_t_max: 0.70   # best turbine efficiency
  BSR_opt: 0.65     # blade speed ratio of the best efficiency
  r_t: 0.021        # turbine wheel tip radius [m]
  CdA_wg: 2.0e-4    # wastegate discharge coefficient x port area, fully open [m^2]
  CdA_r: 3.0e-4     # recirculation valve, fully open [m^2]
  PR_lin: 1.005     # below this pressure ratio the flows go as p_hi (PR - 1)
  J_tc: 2.5e-5      # shaft, both wheels [kg m^2]
  b_tc: 3.0e-7      # bearing friction [N m s/rad] (120 W at N_ref)
  w_min: 200        # the wheels' torques divide by max(w, w_min) [rad/s]
  w_start: 2000     # shaft speed at t = 0 [rad/s]
  pr_crit_air: (2/(gamma + 1))**(gamma/(gamma - 1))
  psi_choked_air: sqrt(gamma)*(2/(gamma + 1))**((gamma + 1)/(2*(gamma - 1)))
  psi_lin_air: sqrt(2*gamma/(gamma - 1)*(PR_lin**(-2/gamma) - PR_lin**(-(gamma + 1)/gamma)))/(PR_lin - 1)
  pr_crit: (2/(gamma_e + 1))**(gamma_e/(gamma_e - 1))
  psi_choked: sqrt(gamma_e)*(2/(gamma_e + 1))**((gamma_e + 1)/(2*(gamma_e - 1)))
  stodola_lin: sqrt(1 - PR_lin**-2)/(PR_lin - 1)
  psi_lin: sqrt(2*gamma_e/(gamma_e - 1)*(PR_lin**(-2/gamma_e) - PR_lin**(-(gamma_e + 1)/gamma_e)))/(PR_lin - 1)
signals:
  exhaust_temperature: 900
  wastegate: 0
  recirculation: 0
  speed: rotor.f                                                    # w [rad/s]
  corrected_speed: speed*sqrt(T_ref/T_0)                            # N* [rad/s]
  zero_flow_ratio: 1 + (a_ref - 1)*(corrected_speed/N_ref)**2       # a
  choke_flow: b_0 + (b_ref - b_0)*abs(corrected_speed)/N_ref        # b [kg/s]
  compressor_ratio: (p_0 - compressor.e)/p_0                        # PR_c = p_2/p_0
  recirculation_flow: recirculation_valve.f                         # W_r [kg/s]
  compressor_flow: compressor.f                                     # W [kg/s]
  flow_share: compressor_flow*sqrt(T_0/T_ref)/(p_0/p_ref)/choke_flow  # W*/b
  compressor_efficiency: max(eta_c_max*(1 - ((flow_share - phi_opt)/phi_width)**2), eta_c_min)
  compressor_head: c_p*T_0*(max(compressor_ratio, 1.0e-3)**((gamma - 1)/gamma) - 1)        # [J/kg]
  compressor_power: compressor_flow*compressor_head/compressor_efficiency                   # P_c [W]
  compressor_outlet_temperature: T_0 + compressor_head/compressor_efficiency/c_p            # T_2 [K]
  turbine_ratio: max((p_4 + turbine.e)/p_4, 1)                      # PR_t = p_3/p_4
  turbine_flow: turbine.f                                           # W_t [kg/s]
  wastegate_flow: wastegate_orifice.f                               # W_wg [kg/s]
  expansion: 1 - turbine_ratio**(-(gamma_e - 1)/gamma_e)
  blade_speed_ratio: speed*r_t/sqrt(max(2*c_pe*exhaust_temperature*expansion, 1.0e-6))
  turbine_efficiency: max(eta_t_max*(1 - ((blade_speed_ratio - BSR_opt)/BSR_opt)**2), 0)
  turbine_power: turbine_efficiency*turbine_flow*c_pe*exhaust_temperature*expansion        # P_t [W]
  bearing_loss: bearing.e*bearing.f                                 # [W]
elements:
  ambient_in:   {type: Se, effort: p_0}
  compressor_stage: {type: '1'}
  outlet:       {type: '0'}
  recirculation_path: {type: '1'}
  recirculation_valve:
    type: R
    flow: >-
      clamp(recirculation, 0, 1)*CdA_r*(p_0 + e)/sqrt(R_air*compressor_outlet_temperature)*(psi_lin_air*e/p_0 if (p_0 + e)/p_0 <= PR_lin
      else psi_choked_air if p_0/(p_0 + e) <= pr_crit_air
      else sqrt(2*gamma/(gamma - 1)*max((p_0/(p_0 + e))**(2/gamma) - (p_0/(p_0 + e))**((gamma + 1)/gamma), 0)))
  ambient_back: {type: Se, effort: p_0}
  compressor:
    type: R
    flow: >-
      choke_flow*(p_0/p_ref)*sqrt(T_ref/T_0)*((1 - max((p_0 - e)/p_0, 0)**z/zero_flow_ratio**z)**(1/z)
      if max((p_0 - e)/p_0, 0)/zero_flow_ratio <= x_lin
      else max(phi_lin - slope_lin*(max((p_0 - e)/p_0, 0)/zero_flow_ratio - x_lin), 0))
  exhaust_in:   {type: '0'}
  turbine_stage: {type: '1'}
  turbine:
    type: R
    flow: >-
      K_t*(p_4 + e)/sqrt(exhaust_temperature)*(sqrt(1 - ((p_4 + e)/p_4)**-2) if (p_4 + e)/p_4 > PR_lin
      else stodola_lin*e/p_4)
  bypass:       {type: '1'}
  wastegate_orifice:
    type: R
    flow: >-
      clamp(wastegate, 0, 1)*CdA_wg*(p_4 + e)/sqrt(R_e*exhaust_temperature)*(psi_lin*e/p_4 if (p_4 + e)/p_4 <= PR_lin
      else psi_choked if p_4/(p_4 + e) <= pr_crit
      else sqrt(2*gamma_e/(gamma_e - 1)*max((p_4/(p_4 + e))**(2/gamma_e) - (p_4/(p_4 + e))**((gamma_e + 1)/gamma_e), 0)))
  exhaust_out:  {type: '0'}
  tailpipe:     {type: Se, effort: p_4}
  rotor:        {type: '1'}
  shaft_inertia: {type: I, inertia: J_tc, p0: J_tc*w_start}
  turbine_wheel:   {type: MSe, effort: "turbine_power/max(rotor.f, w_min)"}      # [N m]
  compressor_wheel: {type: MSe, effort: "compressor_power/max(rotor.f, w_min)"}  # [N m], a load
  bearing:      {type: R, effort: b_tc*f}
bonds:
  - [ambient_in, compressor_stage]
  - [compressor_stage, compressor]
  - [compressor_stage, outlet]
  - [outlet, recirculation_path]
  - [recirculation_path, recirculation_valve]
  - [recirculation_path, ambient_back]
  - [exhaust_in, turbine_stage]
  - [turbine_stage, turbine]
  - [turbine_stage, exhaust_out]
  - [exhaust_in, bypass]
  - [bypass, wastegate_orifice]
  - [bypass, exhaust_out]
  - [exhaust_out, tailpipe]
  - [turbine_wheel, rotor]
  - [rotor, shaft_inertia]
  - [rotor, compressor_wheel]
  - [rotor, bearing]
ports:
  compressor_outlet: {element: outlet, domain: gas}
  turbine_inlet:     {element: exhaust_in, domain: gas}
simulation: {t_end: 1}
