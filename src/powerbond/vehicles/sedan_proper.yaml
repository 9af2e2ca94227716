# The proper sedan: sedan-complete reduced by MORA under profile 3 to 0.9898 of its activity (threshold 0.98); averaged: engine.fuel.inj1.open, engine.fuel.inj2.open, engine.fuel.inj3.open, engine.fuel.inj4.open; removed: engine.fuel.rail4.resistance, engine.fuel.rail3.resistance, engine.fuel.rail2.resistance, engine.fuel.back.compliance, engine.fuel.supply.inertance, engine.fuel.regulator.mass, engine.fuel.supply.compliance, engine.fuel.rail2.compliance, engine.fuel.rail3.compliance, engine.fuel.supply.friction, engine.fuel.back.inertance, engine.fuel.rail4.compliance, engine.fuel.back.friction, engine.fuel.rail1.resistance, engine.fuel.rail1.compliance, final_drive.damping_right, final_drive.damping_left, final_drive.drag
# Written by powerbond.reduction.vehicle.proper_vehicle_text (examples/vehicle_reduction.py); removal and averaging rules: docs/conventions.md §7.
name: "sedan_proper"
description: "The proper sedan: sedan-complete reduced by MORA under profile 3 to 0.9898 of its activity (threshold 0.98); averaged: engine.fuel.inj1.open, engine.fuel.inj2.open, engine.fuel.inj3.open, engine.fuel.inj4.open; removed: engine.fuel.rail4.resistance, engine.fuel.rail3.resistance, engine.fuel.rail2.resistance, engine.fuel.back.compliance, engine.fuel.supply.inertance, engine.fuel.regulator.mass, engine.fuel.supply.compliance, engine.fuel.rail2.compliance, engine.fuel.rail3.compliance, engine.fuel.supply.friction, engine.fuel.back.inertance, engine.fuel.rail4.compliance, engine.fuel.back.friction, engine.fuel.rail1.resistance, engine.fuel.rail1.compliance, final_drive.damping_right, final_drive.damping_left, final_drive.drag"
parameters:
  engine.V_d: "0.001998"
  engine.eta_v: "0.95"
  engine.J_e: "0.18"
  engine.D_throttle: "0.06"
  engine.A_idle_max: "4e-05"
  engine.w_idle: "83.8"
  engine.k_idle: "2e-06"
  engine.k_idle_i: "4e-06"
  engine.k_idle_d: "4e-07"
  engine.p_atm: "101325"
  engine.p_start: "40000"
  engine.w_start: "83.8"
  engine.X: "0.25"
  engine.tau_f: "0.2"
  engine.theta_ind: "720"
  engine.w_min: "10"
  engine.fuel_start: "engine.eta_v * engine.p_start * engine.V_d * engine.w_start / (4 * pi * engine.core.R_air * engine.manifold.T_m) / engine.core.AFR"
  engine.throttle_body.D: "engine.D_throttle"
  engine.throttle_body.a: "0.13"
  engine.throttle_body.psi_0: "0.122"
  engine.throttle_body.C_d: "0.8"
  engine.throttle_body.A_leak: "2e-06"
  engine.throttle_body.p_0: "101325"
  engine.throttle_body.T_0: "298.15"
  engine.throttle_body.R_air: "287.05"
  engine.throttle_body.gamma: "1.4"
  engine.throttle_body.psi_max: "acos(engine.throttle_body.a * cos(engine.throttle_body.psi_0)) - 1e-06"
  engine.throttle_body.pr_crit: "(2 / (engine.throttle_body.gamma + 1))**(engine.throttle_body.gamma / (engine.throttle_body.gamma - 1))"
  engine.throttle_body.psi_choked: "sqrt(engine.throttle_body.gamma) * (2 / (engine.throttle_body.gamma + 1))**((engine.throttle_body.gamma + 1) / (2 * (engine.throttle_body.gamma - 1)))"
  engine.manifold.V_m: "0.0025"
  engine.manifold.R_air: "287.05"
  engine.manifold.T_m: "310"
  engine.manifold.p_start: "engine.p_start"
  engine.core.V_d: "engine.V_d"
  engine.core.R_air: "287.05"
  engine.core.eta_v: "engine.eta_v"
  engine.core.AFR: "14.7"
  engine.core.Q_LHV: "43400000"
  engine.core.J_e: "engine.J_e"
  engine.core.w_min: "10"
  engine.core.w_start: "engine.w_start"
  engine.fuel.AFR: "14.7"
  engine.fuel.n_s: "2"
  engine.fuel.rho: "745"
  engine.fuel.Q_static: "3e-06"
  engine.fuel.m_inj: "engine.fuel.rho * engine.fuel.Q_static"
  engine.fuel.crank_0: "90"
  engine.fuel.P_ref_0: "engine.p_start - engine.p_atm"
  engine.fuel.tank.P_T: "2000"
  engine.fuel.tank.V_0: "0.03"
  engine.fuel.pump.Q_PT: "3.33e-05"
  engine.fuel.pump.C_p: "2.1e-11"
  engine.fuel.supply.l: "4"
  engine.fuel.supply.D: "0.008"
  engine.fuel.supply.rho: "745"
  engine.fuel.supply.mu: "0.00045"
  engine.fuel.supply.beta: "160000000"
  engine.fuel.supply.Re_L: "2000"
  engine.fuel.supply.Re_T: "4000"
  engine.fuel.supply.A: "pi * engine.fuel.supply.D**2 / 4"
  engine.fuel.supply.Re_per_flow: "4 * engine.fuel.supply.rho / (pi * engine.fuel.supply.D * engine.fuel.supply.mu)"
  engine.fuel.supply.R_lam: "128 * engine.fuel.supply.mu * engine.fuel.supply.l / (pi * engine.fuel.supply.D**4)"
  engine.fuel.supply.K_t: "0.3164 * engine.fuel.supply.Re_per_flow**-0.25 * engine.fuel.supply.l / engine.fuel.supply.D * engine.fuel.supply.rho / (2 * engine.fuel.supply.A**2)"
  engine.fuel.supply.Q_L: "engine.fuel.supply.Re_L / engine.fuel.supply.Re_per_flow"
  engine.fuel.supply.Q_T: "engine.fuel.supply.Re_T / engine.fuel.supply.Re_per_flow"
  engine.fuel.supply.dP_L: "engine.fuel.supply.R_lam * engine.fuel.supply.Q_L"
  engine.fuel.supply.dP_T: "engine.fuel.supply.K_t * engine.fuel.supply.Q_T**1.75"
  engine.fuel.damper.D_D: "0.025"
  engine.fuel.damper.A_D: "pi * engine.fuel.damper.D_D**2 / 4"
  engine.fuel.damper.k_D: "20000"
  engine.fuel.damper.P_D0: "300000"
  engine.fuel.damper.F_D0: "engine.fuel.damper.P_D0 * engine.fuel.damper.A_D"
  engine.fuel.rail1.l: "0.09"
  engine.fuel.rail1.D: "0.012"
  engine.fuel.rail1.rho: "745"
  engine.fuel.rail1.mu: "0.00045"
  engine.fuel.rail1.beta: "1300000000"
  engine.fuel.rail1.Re_L: "2000"
  engine.fuel.rail1.Re_T: "4000"
  engine.fuel.rail1.A: "pi * engine.fuel.rail1.D**2 / 4"
  engine.fuel.rail1.Re_per_flow: "4 * engine.fuel.rail1.rho / (pi * engine.fuel.rail1.D * engine.fuel.rail1.mu)"
  engine.fuel.rail1.R_lam: "128 * engine.fuel.rail1.mu * engine.fuel.rail1.l / (pi * engine.fuel.rail1.D**4)"
  engine.fuel.rail1.K_t: "0.3164 * engine.fuel.rail1.Re_per_flow**-0.25 * engine.fuel.rail1.l / engine.fuel.rail1.D * engine.fuel.rail1.rho / (2 * engine.fuel.rail1.A**2)"
  engine.fuel.rail1.Q_L: "engine.fuel.rail1.Re_L / engine.fuel.rail1.Re_per_flow"
  engine.fuel.rail1.Q_T: "engine.fuel.rail1.Re_T / engine.fuel.rail1.Re_per_flow"
  engine.fuel.rail1.dP_L: "engine.fuel.rail1.R_lam * engine.fuel.rail1.Q_L"
  engine.fuel.rail1.dP_T: "engine.fuel.rail1.K_t * engine.fuel.rail1.Q_T**1.75"
  engine.fuel.rail2.l: "0.09"
  engine.fuel.rail2.D: "0.012"
  engine.fuel.rail2.rho: "745"
  engine.fuel.rail2.mu: "0.00045"
  engine.fuel.rail2.beta: "1300000000"
  engine.fuel.rail2.Re_L: "2000"
  engine.fuel.rail2.Re_T: "4000"
  engine.fuel.rail2.A: "pi * engine.fuel.rail2.D**2 / 4"
  engine.fuel.rail2.Re_per_flow: "4 * engine.fuel.rail2.rho / (pi * engine.fuel.rail2.D * engine.fuel.rail2.mu)"
  engine.fuel.rail2.R_lam: "128 * engine.fuel.rail2.mu * engine.fuel.rail2.l / (pi * engine.fuel.rail2.D**4)"
  engine.fuel.rail2.K_t: "0.3164 * engine.fuel.rail2.Re_per_flow**-0.25 * engine.fuel.rail2.l / engine.fuel.rail2.D * engine.fuel.rail2.rho / (2 * engine.fuel.rail2.A**2)"
  engine.fuel.rail2.Q_L: "engine.fuel.rail2.Re_L / engine.fuel.rail2.Re_per_flow"
  engine.fuel.rail2.Q_T: "engine.fuel.rail2.Re_T / engine.fuel.rail2.Re_per_flow"
  engine.fuel.rail2.dP_L: "engine.fuel.rail2.R_lam * engine.fuel.rail2.Q_L"
  engine.fuel.rail2.dP_T: "engine.fuel.rail2.K_t * engine.fuel.rail2.Q_T**1.75"
  engine.fuel.rail3.l: "0.09"
  engine.fuel.rail3.D: "0.012"
  engine.fuel.rail3.rho: "745"
  engine.fuel.rail3.mu: "0.00045"
  engine.fuel.rail3.beta: "1300000000"
  engine.fuel.rail3.Re_L: "2000"
  engine.fuel.rail3.Re_T: "4000"
  engine.fuel.rail3.A: "pi * engine.fuel.rail3.D**2 / 4"
  engine.fuel.rail3.Re_per_flow: "4 * engine.fuel.rail3.rho / (pi * engine.fuel.rail3.D * engine.fuel.rail3.mu)"
  engine.fuel.rail3.R_lam: "128 * engine.fuel.rail3.mu * engine.fuel.rail3.l / (pi * engine.fuel.rail3.D**4)"
  engine.fuel.rail3.K_t: "0.3164 * engine.fuel.rail3.Re_per_flow**-0.25 * engine.fuel.rail3.l / engine.fuel.rail3.D * engine.fuel.rail3.rho / (2 * engine.fuel.rail3.A**2)"
  engine.fuel.rail3.Q_L: "engine.fuel.rail3.Re_L / engine.fuel.rail3.Re_per_flow"
  engine.fuel.rail3.Q_T: "engine.fuel.rail3.Re_T / engine.fuel.rail3.Re_per_flow"
  engine.fuel.rail3.dP_L: "engine.fuel.rail3.R_lam * engine.fuel.rail3.Q_L"
  engine.fuel.rail3.dP_T: "engine.fuel.rail3.K_t * engine.fuel.rail3.Q_T**1.75"
  engine.fuel.rail4.l: "0.09"
  engine.fuel.rail4.D: "0.012"
  engine.fuel.rail4.rho: "745"
  engine.fuel.rail4.mu: "0.00045"
  engine.fuel.rail4.beta: "1300000000"
  engine.fuel.rail4.Re_L: "2000"
  engine.fuel.rail4.Re_T: "4000"
  engine.fuel.rail4.A: "pi * engine.fuel.rail4.D**2 / 4"
  engine.fuel.rail4.Re_per_flow: "4 * engine.fuel.rail4.rho / (pi * engine.fuel.rail4.D * engine.fuel.rail4.mu)"
  engine.fuel.rail4.R_lam: "128 * engine.fuel.rail4.mu * engine.fuel.rail4.l / (pi * engine.fuel.rail4.D**4)"
  engine.fuel.rail4.K_t: "0.3164 * engine.fuel.rail4.Re_per_flow**-0.25 * engine.fuel.rail4.l / engine.fuel.rail4.D * engine.fuel.rail4.rho / (2 * engine.fuel.rail4.A**2)"
  engine.fuel.rail4.Q_L: "engine.fuel.rail4.Re_L / engine.fuel.rail4.Re_per_flow"
  engine.fuel.rail4.Q_T: "engine.fuel.rail4.Re_T / engine.fuel.rail4.Re_per_flow"
  engine.fuel.rail4.dP_L: "engine.fuel.rail4.R_lam * engine.fuel.rail4.Q_L"
  engine.fuel.rail4.dP_T: "engine.fuel.rail4.K_t * engine.fuel.rail4.Q_T**1.75"
  engine.fuel.inj1.theta_B: "180"
  engine.fuel.inj1.CdA: "1.05e-07"
  engine.fuel.inj1.rho: "745"
  engine.fuel.inj1.dp_t: "1000"
  engine.fuel.inj2.theta_B: "720"
  engine.fuel.inj2.CdA: "1.05e-07"
  engine.fuel.inj2.rho: "745"
  engine.fuel.inj2.dp_t: "1000"
  engine.fuel.inj3.theta_B: "360"
  engine.fuel.inj3.CdA: "1.05e-07"
  engine.fuel.inj3.rho: "745"
  engine.fuel.inj3.dp_t: "1000"
  engine.fuel.inj4.theta_B: "540"
  engine.fuel.inj4.CdA: "1.05e-07"
  engine.fuel.inj4.rho: "745"
  engine.fuel.inj4.dp_t: "1000"
  engine.fuel.regulator.D_R: "0.03"
  engine.fuel.regulator.A_R: "pi * engine.fuel.regulator.D_R**2 / 4"
  engine.fuel.regulator.dP_set: "300000"
  engine.fuel.regulator.F_0: "engine.fuel.regulator.dP_set * engine.fuel.regulator.A_R"
  engine.fuel.regulator.k_R: "20000"
  engine.fuel.regulator.M_R: "0.01"
  engine.fuel.regulator.B_R: "10"
  engine.fuel.regulator.k_seat: "1000000"
  engine.fuel.regulator.d_s: "0.004"
  engine.fuel.regulator.C_d: "0.6"
  engine.fuel.regulator.rho: "745"
  engine.fuel.regulator.dp_t: "1000"
  engine.fuel.regulator.P_ref_0: "engine.fuel.P_ref_0"
  engine.fuel.regulator.x_0: "-(engine.fuel.regulator.F_0 + engine.fuel.regulator.A_R * engine.fuel.regulator.P_ref_0) / (engine.fuel.regulator.k_R + engine.fuel.regulator.k_seat)"
  engine.fuel.back.l: "4"
  engine.fuel.back.D: "0.006"
  engine.fuel.back.rho: "745"
  engine.fuel.back.mu: "0.00045"
  engine.fuel.back.beta: "160000000"
  engine.fuel.back.Re_L: "2000"
  engine.fuel.back.Re_T: "4000"
  engine.fuel.back.A: "pi * engine.fuel.back.D**2 / 4"
  engine.fuel.back.Re_per_flow: "4 * engine.fuel.back.rho / (pi * engine.fuel.back.D * engine.fuel.back.mu)"
  engine.fuel.back.R_lam: "128 * engine.fuel.back.mu * engine.fuel.back.l / (pi * engine.fuel.back.D**4)"
  engine.fuel.back.K_t: "0.3164 * engine.fuel.back.Re_per_flow**-0.25 * engine.fuel.back.l / engine.fuel.back.D * engine.fuel.back.rho / (2 * engine.fuel.back.A**2)"
  engine.fuel.back.Q_L: "engine.fuel.back.Re_L / engine.fuel.back.Re_per_flow"
  engine.fuel.back.Q_T: "engine.fuel.back.Re_T / engine.fuel.back.Re_per_flow"
  engine.fuel.back.dP_L: "engine.fuel.back.R_lam * engine.fuel.back.Q_L"
  engine.fuel.back.dP_T: "engine.fuel.back.K_t * engine.fuel.back.Q_T**1.75"
  converter.J_i: "0.05"
  converter.J_t: "0.04"
  converter.w_eps: "1"
  converter.T_lu: "300"
  gearbox.r1: "2.719"
  gearbox.r2: "1.487"
  gearbox.r3: "1"
  gearbox.r4: "0.717"
  gearbox.J_out: "0.02"
  gearbox.v_lockup: "16"
  gearbox.t_hold: "1"
  gearbox.tau_pedal: "1.5"
  gearbox.t_shift: "0.3"
  gearbox.T_0: "1.5"
  gearbox.c_drag: "0.005"
  final_drive.R_FD: "3.945"
  final_drive.k_s: "6000"
  final_drive.c_s: "30"
  final_drive.T_0: "1"
  final_drive.c_drag: "0.003"
  final_drive.eta: "1"
  wheel_left.r_w: "0.305"
  wheel_left.J_w: "0.9"
  wheel_left.T_b_max: "1250"
  wheel_right.r_w: "0.305"
  wheel_right.J_w: "0.9"
  wheel_right.T_b_max: "1250"
  tyre_left.F_z: "3700"
  tyre_left.B: "10"
  tyre_left.C: "1.9"
  tyre_left.D: "1"
  tyre_left.E: "0.97"
  tyre_left.sigma: "0.3"
  tyre_left.C_rr: "0.01"
  tyre_left.v_rr: "0.1"
  tyre_right.F_z: "3700"
  tyre_right.B: "10"
  tyre_right.C: "1.9"
  tyre_right.D: "1"
  tyre_right.E: "0.97"
  tyre_right.sigma: "0.3"
  tyre_right.C_rr: "0.01"
  tyre_right.v_rr: "0.1"
  body.m: "1300"
  body.J_nd: "1.6"
  body.r_w: "0.305"
  body.C_d: "0.33"
  body.A_f: "2.1"
  body.rho_a: "1.2"
  body.C_rr: "0.01"
  body.rr_front: "0"
  body.rr_rear: "1"
  body.s_nd: "0.42"
  body.g: "9.81"
  body.v_rr: "0.1"
  body.v_0: "0"
  body.m_eq: "body.m + body.J_nd / body.r_w**2"
  body.F_0: "body.C_rr * body.m * body.g"
  body.F_1: "0"
  body.F_2: "0.5 * body.rho_a * body.C_d * body.A_f"
  body.L: "2.6"
  body.a: "body.s_nd * body.L"
  body.b: "body.L - body.a"
  body.h: "0.55"
  body.J_y: "1800"
  body.k_f: "43000"
  body.k_r: "42000"
  body.c_f: "3400"
  body.c_r: "2900"
  body.z_0: "0"
  body.theta_0: "0"
  body.q_f0: "body.m * body.g * body.b / (body.L * body.k_f)"
  body.q_r0: "body.m * body.g * body.a / (body.L * body.k_r)"
  driver.K_p: "3"
  driver.K_i: "1"
  driver.T_est: "150"
  driver.TR_est: "1.2"
  driver.hold: "0.5"
  driver.m_eq: "body.m_eq"
  driver.F_0: "body.F_0"
  driver.F_1: "body.F_1"
  driver.F_2: "body.F_2"
  driver.R_FD: "final_drive.R_FD"
  driver.r_w: "wheel_left.r_w"
  driver.F_brake_max: "2 * wheel_left.T_b_max / wheel_left.r_w"
tables:
  road_grade: {x: [0.0, 1000000.0], values: [0.0, 0.0]}
  converter.capacity: {x: [0.0, 0.5, 0.8, 0.9, 0.95, 1.0, 1.05, 1.2, 2.0], values: [0.004, 0.0038, 0.003, 0.002, 0.0011, 0.0, -0.0011, -0.003, -0.004]}
  converter.torque_ratio: {x: [0.0, 0.5, 0.8, 0.85, 2.0], values: [2.0, 1.55, 1.1, 1.0, 1.0]}
  gearbox.up: {x: [1.0, 2.0, 3.0], y: [0.0, 0.5, 1.0], values: [[4.5, 7.0, 16.0], [9.0, 14.0, 29.0], [14.0, 21.0, 42.0]]}
  gearbox.down: {x: [2.0, 3.0, 4.0], y: [0.0, 0.5, 1.0], values: [[3.0, 4.5, 7.0], [6.5, 9.0, 22.0], [11.0, 15.0, 34.0]]}
inputs:
  v_ref: {t: [0.0, 5.0, 15.0, 25.0, 30.0], values: [0.0, 0.0, 10.0, 10.0, 0.0]}
  a_ref: {t: [0.0, 5.0, 5.01, 15.0, 15.01, 25.0, 25.01, 30.0], values: [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, -2.0, -2.0]}
signals:
  vehicle_speed: "body.chassis.f"
  engine_speed: "engine.w"
  gear: "gearbox.gear"
  fuel_rate: "engine.fuel_rate"
  fuel_used: "engine.fuel_used"
  distance: "body.distance"
  manifold_pressure: "engine.manifold_pressure"
  throttle: "driver.throttle"
  brake: "driver.brake"
  engine.throttle: "driver.throttle"
  engine.w: "engine.core.w"
  engine.manifold_pressure: "engine.manifold.pressure"
  engine.air_rate: "engine.core.air_rate"
  engine.fuel_rate: "engine.core.fuel_rate"
  engine.fuel_used: "engine.core.fuel_used"
  engine.injected_rate: "engine.fuel.injected_mass_rate"
  engine.rail_dp: "engine.fuel.rail_dp"
  engine.demand: "engine.air_rate / engine.core.AFR"
  engine.tau_c: "engine.theta_ind * pi / 180 / max(engine.w, engine.w_min)"
  engine.film: {der: "engine.X * engine.injected_rate - engine.film / engine.tau_f", initial: "engine.X * engine.tau_f * engine.fuel_start"}
  engine.port: {der: "(1 - engine.X) * engine.injected_rate + engine.film / engine.tau_f - engine.port / engine.tau_c", initial: "engine.theta_ind * pi / 180 / engine.w_start * engine.fuel_start"}
  engine.bypass_demand: "engine.k_idle * (engine.w_idle - engine.w) + engine.k_idle_i * engine.idle_error - engine.k_idle_d * engine.core.inertia.e / engine.J_e + 0.5 * engine.A_idle_max"
  engine.idle_error: {der: "0 if engine.bypass_demand >= engine.A_idle_max and engine.w < engine.w_idle or engine.bypass_demand <= 0 and engine.w > engine.w_idle else engine.w_idle - engine.w", initial: "0"}
  engine.throttle_body.throttle: "engine.throttle"
  engine.throttle_body.bypass: "clamp(engine.bypass_demand, 0, engine.A_idle_max)"
  engine.throttle_body.psi: "engine.throttle_body.psi_0 + clamp(engine.throttle_body.throttle, 0, 1) * (engine.throttle_body.psi_max - engine.throttle_body.psi_0)"
  engine.throttle_body.plate_area: "pi * engine.throttle_body.D**2 / 4 * (1 - cos(engine.throttle_body.psi) / cos(engine.throttle_body.psi_0)) + engine.throttle_body.D**2 / 2 * (engine.throttle_body.a / cos(engine.throttle_body.psi) * sqrt(max(cos(engine.throttle_body.psi)**2 - engine.throttle_body.a**2 * cos(engine.throttle_body.psi_0)**2, 0)) + cos(engine.throttle_body.psi) / cos(engine.throttle_body.psi_0) * asin(min(engine.throttle_body.a * cos(engine.throttle_body.psi_0) / cos(engine.throttle_body.psi), 1)) - engine.throttle_body.a * sqrt(1 - engine.throttle_body.a**2) - asin(engine.throttle_body.a))"
  engine.throttle_body.area: "engine.throttle_body.plate_area + engine.throttle_body.bypass + engine.throttle_body.A_leak"
  engine.manifold.pressure: "engine.manifold.plenum.e"
  engine.manifold.temperature: "engine.manifold.T_m"
  engine.core.manifold_temperature: "engine.manifold.temperature"
  engine.core.w: "engine.core.crank.f"
  engine.core.air_rate: "engine.core.filling_valves.f"
  engine.core.fuel_supply: "engine.port / engine.tau_c"
  engine.core.fuel_rate: "engine.core.fuel_supply"
  engine.core.fuel_used: {der: "engine.core.fuel_rate", initial: "0"}
  engine.core.eta_i: "0.558 * (1 - 2.092 * max(engine.core.w, engine.core.w_min)**-0.36) - 0.015"
  engine.fuel.air_rate: "engine.core.air_rate"
  engine.fuel.manifold: "engine.manifold.pressure - engine.p_atm"
  engine.fuel.theta_on: "360 * engine.fuel.air_rate / (engine.fuel.n_s * engine.fuel.AFR * engine.fuel.m_inj)"
  engine.fuel.rail_dp: "engine.fuel.regulator.chamber.e - engine.fuel.manifold"
  engine.fuel.supply_flow: "engine.fuel.supply.column.f"
  engine.fuel.return_flow: "engine.fuel.regulator.outflow.f"
  engine.fuel.injected: "engine.fuel.inj1.valve.f + engine.fuel.inj2.valve.f + engine.fuel.inj3.valve.f + engine.fuel.inj4.valve.f"
  engine.fuel.injected_mass_rate: "engine.fuel.rho * engine.fuel.injected"
  engine.fuel.injected_mass: {der: "engine.fuel.injected_mass_rate", initial: "0"}
  engine.fuel.tank.volume: {der: "-engine.fuel.tank.pressure.f", initial: "engine.fuel.tank.V_0"}
  engine.fuel.inj1.theta_on: "engine.fuel.theta_on"
  engine.fuel.inj1.manifold: "engine.fuel.manifold"
  engine.fuel.inj2.theta_on: "engine.fuel.theta_on"
  engine.fuel.inj2.manifold: "engine.fuel.manifold"
  engine.fuel.inj3.theta_on: "engine.fuel.theta_on"
  engine.fuel.inj3.manifold: "engine.fuel.manifold"
  engine.fuel.inj4.theta_on: "engine.fuel.theta_on"
  engine.fuel.inj4.manifold: "engine.fuel.manifold"
  engine.fuel.regulator.reference: "engine.fuel.manifold"
  engine.fuel.regulator.lift: {der: "engine.fuel.regulator.diaphragm.f", initial: "engine.fuel.regulator.x_0"}
  converter.lockup: "gearbox.lockup"
  converter.speed_ratio: "converter.turbine.f / max(converter.impeller.f, converter.w_eps)"
  converter.pump_torque: "converter.capacity(converter.speed_ratio) * converter.impeller.f * abs(converter.impeller.f)"
  gearbox.vehicle_speed: "vehicle_speed"
  gearbox.throttle: "driver.throttle"
  gearbox.pedal_memory: {der: "(gearbox.throttle - gearbox.pedal_memory) / gearbox.tau_pedal", initial: "0"}
  gearbox.shift_pedal: "max(gearbox.throttle, gearbox.pedal_memory)"
  gearbox.ratio: "gearbox.ratio_from + (gearbox.ratio_to - gearbox.ratio_from) * clamp((t - gearbox.last_shift) / gearbox.t_shift, 0, 1)"
  gearbox.lockup: "gearbox.locking"
  final_drive.input_torque: "0"
  final_drive.axle_torque: "final_drive.shaft_left.e + final_drive.shaft_right.e"
  wheel_left.brake: "driver.brake"
  wheel_right.brake: "driver.brake"
  tyre_left.vehicle_speed: "vehicle_speed"
  tyre_left.normal_load: "body.front_load / 2"
  tyre_left.slip: "tyre_left.deflection.q / tyre_left.sigma"
  tyre_right.vehicle_speed: "vehicle_speed"
  tyre_right.normal_load: "body.front_load / 2"
  tyre_right.slip: "tyre_right.deflection.q / tyre_right.sigma"
  body.grade: "road_grade(body.distance)"
  body.distance: {der: "body.chassis.f", initial: "0"}
  body.front_load: "body.mount_f.e"
  body.rear_load: "body.mount_r.e"
  body.pitch: "(body.q_f0 - body.spring_f.q - (body.q_r0 - body.spring_r.q)) / body.L"
  body.heave: "(body.b * (body.q_f0 - body.spring_f.q) + body.a * (body.q_r0 - body.spring_r.q)) / body.L"
  driver.v_ref: "v_ref"
  driver.a_ref: "a_ref"
  driver.vehicle_speed: "vehicle_speed"
  driver.ratio: "gearbox.ratio"
  driver.speed_error: "driver.v_ref - driver.vehicle_speed"
  driver.error_integral: {der: "0 if driver.throttle >= 1 and driver.speed_error > 0 or driver.brake >= 1 and driver.speed_error < 0 else driver.speed_error", initial: "0"}
  driver.force_demand: "driver.m_eq * (driver.a_ref + driver.K_p * driver.speed_error + driver.K_i * driver.error_integral) + driver.F_0 * tanh(driver.v_ref / 0.1) + driver.F_1 * driver.v_ref + driver.F_2 * driver.v_ref * abs(driver.v_ref)"
  driver.throttle: "clamp(driver.force_demand / (driver.T_est * driver.TR_est * driver.ratio * driver.R_FD / driver.r_w), 0, 1)"
  driver.brake: "max(clamp(-driver.force_demand / driver.F_brake_max, 0, 1), driver.hold if driver.v_ref < 0.01 and driver.a_ref <= 0 else 0)"
  engine.fuel.inj1.open: "clamp(engine.fuel.inj1.theta_on / 720, 0, 1)"
  engine.fuel.inj2.open: "clamp(engine.fuel.inj2.theta_on / 720, 0, 1)"
  engine.fuel.inj3.open: "clamp(engine.fuel.inj3.theta_on / 720, 0, 1)"
  engine.fuel.inj4.open: "clamp(engine.fuel.inj4.theta_on / 720, 0, 1)"
discrete:
  gearbox.gear: "1"
  gearbox.gear_from: "1"
  gearbox.ratio_from: "gearbox.r1"
  gearbox.ratio_to: "gearbox.r1"
  gearbox.last_shift: "-10"
  gearbox.locking: "0"
elements:
  front_axle: {type: "1"}
  engine.throttle_body.ambient: {type: "Se", effort: "engine.throttle_body.p_0"}
  engine.throttle_body.bore: {type: "1"}
  engine.throttle_body.plate: {type: "R", flow: "sign(e) * engine.throttle_body.C_d * engine.throttle_body.area * engine.throttle_body.p_0 / sqrt(engine.throttle_body.R_air * engine.throttle_body.T_0) * (engine.throttle_body.psi_choked if (engine.throttle_body.p_0 - abs(e)) / engine.throttle_body.p_0 <= engine.throttle_body.pr_crit else sqrt(2 * engine.throttle_body.gamma / (engine.throttle_body.gamma - 1) * max(((engine.throttle_body.p_0 - abs(e)) / engine.throttle_body.p_0)**(2 / engine.throttle_body.gamma) - ((engine.throttle_body.p_0 - abs(e)) / engine.throttle_body.p_0)**((engine.throttle_body.gamma + 1) / engine.throttle_body.gamma), 0)))"}
  engine.manifold.plenum: {type: "0"}
  engine.manifold.air: {type: "C", stiffness: "engine.manifold.R_air * engine.manifold.T_m / engine.manifold.V_m", q0: "engine.manifold.p_start * engine.manifold.V_m / (engine.manifold.R_air * engine.manifold.T_m)"}
  engine.core.filling_valves: {type: "R", flow: "engine.core.eta_v * e * engine.core.V_d * max(engine.core.w, 0) / (4 * pi * engine.core.R_air * engine.core.manifold_temperature)"}
  engine.core.crank: {type: "1"}
  engine.core.inertia: {type: "I", inertia: "engine.core.J_e", p0: "engine.core.J_e * engine.core.w_start"}
  engine.core.combustion: {type: "MSe", effort: "engine.core.eta_i * engine.core.Q_LHV * engine.core.fuel_rate / max(engine.core.w, engine.core.w_min)"}
  engine.core.friction: {type: "R", effort: "engine.core.V_d / (4 * pi) * (0.456 * f * abs(f) + 143.24 * f + 97000 * tanh(f / 1))"}
  engine.fuel.tank.pressure: {type: "Se", effort: "engine.fuel.tank.P_T"}
  engine.fuel.tank.fuel: {type: "0"}
  engine.fuel.pump.displacement: {type: "Sf", flow: "engine.fuel.pump.Q_PT"}
  engine.fuel.pump.suction: {type: "0"}
  engine.fuel.pump.drive: {type: "1"}
  engine.fuel.pump.delivery: {type: "0"}
  engine.fuel.pump.leak_path: {type: "1"}
  engine.fuel.pump.leakage: {type: "R", flow: "engine.fuel.pump.C_p * e"}
  engine.fuel.supply.column: {type: "1"}
  engine.fuel.damper.chamber: {type: "0"}
  engine.fuel.damper.membrane: {type: "TF", ratio: "1 / engine.fuel.damper.A_D"}
  engine.fuel.damper.diaphragm: {type: "1"}
  engine.fuel.damper.spring: {type: "C", stiffness: "engine.fuel.damper.k_D"}
  engine.fuel.damper.preload: {type: "Se", effort: "engine.fuel.damper.F_D0"}
  engine.fuel.rail1.node: {type: "0"}
  engine.fuel.rail2.node: {type: "0"}
  engine.fuel.rail3.node: {type: "0"}
  engine.fuel.rail4.node: {type: "0"}
  engine.fuel.inj1.nozzle: {type: "1"}
  engine.fuel.inj1.valve: {type: "R", flow: "engine.fuel.inj1.open * engine.fuel.inj1.CdA * sqrt(2 / engine.fuel.inj1.rho) * (sign(e) * sqrt(abs(e)) if abs(e) >= engine.fuel.inj1.dp_t else e / sqrt(engine.fuel.inj1.dp_t))"}
  engine.fuel.inj1.intake: {type: "MSe", effort: "engine.fuel.inj1.manifold"}
  engine.fuel.inj2.nozzle: {type: "1"}
  engine.fuel.inj2.valve: {type: "R", flow: "engine.fuel.inj2.open * engine.fuel.inj2.CdA * sqrt(2 / engine.fuel.inj2.rho) * (sign(e) * sqrt(abs(e)) if abs(e) >= engine.fuel.inj2.dp_t else e / sqrt(engine.fuel.inj2.dp_t))"}
  engine.fuel.inj2.intake: {type: "MSe", effort: "engine.fuel.inj2.manifold"}
  engine.fuel.inj3.nozzle: {type: "1"}
  engine.fuel.inj3.valve: {type: "R", flow: "engine.fuel.inj3.open * engine.fuel.inj3.CdA * sqrt(2 / engine.fuel.inj3.rho) * (sign(e) * sqrt(abs(e)) if abs(e) >= engine.fuel.inj3.dp_t else e / sqrt(engine.fuel.inj3.dp_t))"}
  engine.fuel.inj3.intake: {type: "MSe", effort: "engine.fuel.inj3.manifold"}
  engine.fuel.inj4.nozzle: {type: "1"}
  engine.fuel.inj4.valve: {type: "R", flow: "engine.fuel.inj4.open * engine.fuel.inj4.CdA * sqrt(2 / engine.fuel.inj4.rho) * (sign(e) * sqrt(abs(e)) if abs(e) >= engine.fuel.inj4.dp_t else e / sqrt(engine.fuel.inj4.dp_t))"}
  engine.fuel.inj4.intake: {type: "MSe", effort: "engine.fuel.inj4.manifold"}
  engine.fuel.regulator.chamber: {type: "0"}
  engine.fuel.regulator.membrane: {type: "TF", ratio: "1 / engine.fuel.regulator.A_R"}
  engine.fuel.regulator.diaphragm: {type: "1"}
  engine.fuel.regulator.damping: {type: "R", resistance: "engine.fuel.regulator.B_R"}
  engine.fuel.regulator.spring: {type: "C", stiffness: "engine.fuel.regulator.k_R", q0: "engine.fuel.regulator.x_0"}
  engine.fuel.regulator.seat: {type: "C", effort: "engine.fuel.regulator.k_seat * min(q, 0)", q0: "engine.fuel.regulator.x_0"}
  engine.fuel.regulator.preload: {type: "Se", effort: "engine.fuel.regulator.F_0"}
  engine.fuel.regulator.vacuum: {type: "MSe", effort: "engine.fuel.regulator.A_R * engine.fuel.regulator.reference"}
  engine.fuel.regulator.outflow: {type: "1"}
  engine.fuel.regulator.valve: {type: "R", flow: "engine.fuel.regulator.C_d * pi * engine.fuel.regulator.d_s * clamp(engine.fuel.regulator.lift, 0, engine.fuel.regulator.d_s / 4) * sqrt(2 / engine.fuel.regulator.rho) * (sign(e) * sqrt(abs(e)) if abs(e) >= engine.fuel.regulator.dp_t else e / sqrt(engine.fuel.regulator.dp_t))"}
  converter.impeller: {type: "1"}
  converter.impeller_inertia: {type: "I", inertia: "converter.J_i"}
  converter.pump: {type: "MSe", effort: "converter.pump_torque"}
  converter.turbine: {type: "1"}
  converter.turbine_inertia: {type: "I", inertia: "converter.J_t"}
  converter.stator: {type: "MSe", effort: "converter.torque_ratio(converter.speed_ratio) * converter.pump_torque"}
  converter.clutch_in: {type: "0"}
  converter.clutch: {type: "R", friction: "converter.T_lu * clamp(converter.lockup, 0, 1)"}
  gearbox.input_shaft: {type: "1"}
  gearbox.gears: {type: "MTF", ratio: "1 / gearbox.ratio"}
  gearbox.output_shaft: {type: "1"}
  gearbox.output_inertia: {type: "I", inertia: "gearbox.J_out"}
  gearbox.drag: {type: "R", effort: "gearbox.T_0 * tanh(f / 1) + gearbox.c_drag * f"}
  final_drive.ring: {type: "TF", ratio: "1 / final_drive.R_FD"}
  final_drive.split: {type: "TF", ratio: "2"}
  final_drive.gears: {type: "0"}
  final_drive.hub_left: {type: "0"}
  final_drive.hub_right: {type: "0"}
  final_drive.shaft_left: {type: "C", stiffness: "final_drive.k_s"}
  final_drive.shaft_right: {type: "C", stiffness: "final_drive.k_s"}
  wheel_left.hub: {type: "1"}
  wheel_left.inertia: {type: "I", inertia: "wheel_left.J_w"}
  wheel_left.brakes: {type: "R", friction: "wheel_left.T_b_max * clamp(wheel_left.brake, 0, 1)"}
  wheel_left.radius: {type: "TF", ratio: "wheel_left.r_w"}
  wheel_right.hub: {type: "1"}
  wheel_right.inertia: {type: "I", inertia: "wheel_right.J_w"}
  wheel_right.brakes: {type: "R", friction: "wheel_right.T_b_max * clamp(wheel_right.brake, 0, 1)"}
  wheel_right.radius: {type: "TF", ratio: "wheel_right.r_w"}
  tyre_left.rim_side: {type: "0"}
  tyre_left.tread: {type: "0"}
  tyre_left.deflection: {type: "C", effort: "tyre_left.normal_load * tyre_left.D * sin(tyre_left.C * atan(tyre_left.B * q / tyre_left.sigma - tyre_left.E * (tyre_left.B * q / tyre_left.sigma - atan(tyre_left.B * q / tyre_left.sigma))))"}
  tyre_left.sliding: {type: "R", flow: "abs(tyre_left.vehicle_speed) * tyre_left.deflection.q / tyre_left.sigma"}
  tyre_left.rolling: {type: "1"}
  tyre_left.rolling_resistance: {type: "R", effort: "tyre_left.C_rr * tyre_left.normal_load * tanh(f / tyre_left.v_rr)"}
  tyre_right.rim_side: {type: "0"}
  tyre_right.tread: {type: "0"}
  tyre_right.deflection: {type: "C", effort: "tyre_right.normal_load * tyre_right.D * sin(tyre_right.C * atan(tyre_right.B * q / tyre_right.sigma - tyre_right.E * (tyre_right.B * q / tyre_right.sigma - atan(tyre_right.B * q / tyre_right.sigma))))"}
  tyre_right.sliding: {type: "R", flow: "abs(tyre_right.vehicle_speed) * tyre_right.deflection.q / tyre_right.sigma"}
  tyre_right.rolling: {type: "1"}
  tyre_right.rolling_resistance: {type: "R", effort: "tyre_right.C_rr * tyre_right.normal_load * tanh(f / tyre_right.v_rr)"}
  body.contact: {type: "1"}
  body.rolling_resistance: {type: "R", effort: "body.C_rr * (body.rr_front * body.front_load + body.rr_rear * body.rear_load) * tanh(f / body.v_rr)"}
  body.ground: {type: "0"}
  body.arm: {type: "TF", ratio: "1 / body.h"}
  body.chassis: {type: "1"}
  body.mass: {type: "I", inertia: "body.m_eq", p0: "body.m_eq * body.v_0"}
  body.drag: {type: "R", effort: "0.5 * body.rho_a * body.C_d * body.A_f * f * abs(f)"}
  body.slope: {type: "MSe", effort: "body.m * body.g * sin(atan(body.grade))"}
  body.heaving: {type: "1"}
  body.body_mass: {type: "I", inertia: "body.m"}
  body.weight: {type: "Se", effort: "body.m * body.g * cos(atan(body.grade))"}
  body.pitching: {type: "1"}
  body.pitch_inertia: {type: "I", inertia: "body.J_y"}
  body.mount_f: {type: "0"}
  body.strut_f: {type: "1"}
  body.spring_f: {type: "C", stiffness: "body.k_f", q0: "body.q_f0 - (body.z_0 + body.a * body.theta_0)"}
  body.damper_f: {type: "R", resistance: "body.c_f"}
  body.lever_f: {type: "TF", ratio: "1 / body.a"}
  body.mount_r: {type: "0"}
  body.strut_r: {type: "1"}
  body.spring_r: {type: "C", stiffness: "body.k_r", q0: "body.q_r0 - (body.z_0 - body.b * body.theta_0)"}
  body.damper_r: {type: "R", resistance: "body.c_r"}
  body.lever_r: {type: "TF", ratio: "-1 / body.b"}
bonds:
  - [engine.core.crank, converter.impeller]
  - [converter.turbine, gearbox.input_shaft]
  - [tyre_left.rolling, front_axle]
  - [tyre_right.rolling, front_axle]
  - [front_axle, body.contact]
  - [engine.throttle_body.bore, engine.manifold.plenum]
  - [engine.throttle_body.ambient, engine.throttle_body.bore]
  - [engine.throttle_body.bore, engine.throttle_body.plate]
  - [engine.manifold.plenum, engine.manifold.air]
  - [engine.core.combustion, engine.core.crank]
  - [engine.core.crank, engine.core.inertia]
  - [engine.core.crank, engine.core.friction]
  - [engine.fuel.supply.column, engine.fuel.damper.chamber]
  - [engine.fuel.rail1.node, engine.fuel.inj1.nozzle]
  - [engine.fuel.rail2.node, engine.fuel.inj2.nozzle]
  - [engine.fuel.rail3.node, engine.fuel.inj3.nozzle]
  - [engine.fuel.rail4.node, engine.fuel.inj4.nozzle]
  - [engine.fuel.tank.pressure, engine.fuel.tank.fuel]
  - [engine.fuel.pump.suction, engine.fuel.pump.drive]
  - [engine.fuel.pump.displacement, engine.fuel.pump.drive]
  - [engine.fuel.pump.drive, engine.fuel.pump.delivery]
  - [engine.fuel.pump.delivery, engine.fuel.pump.leak_path]
  - [engine.fuel.pump.leak_path, engine.fuel.pump.leakage]
  - [engine.fuel.pump.leak_path, engine.fuel.pump.suction]
  - [engine.fuel.damper.chamber, engine.fuel.damper.membrane]
  - [engine.fuel.damper.membrane, engine.fuel.damper.diaphragm]
  - [engine.fuel.damper.diaphragm, engine.fuel.damper.spring]
  - [engine.fuel.damper.diaphragm, engine.fuel.damper.preload]
  - [engine.fuel.inj1.nozzle, engine.fuel.inj1.valve]
  - [engine.fuel.inj1.nozzle, engine.fuel.inj1.intake]
  - [engine.fuel.inj2.nozzle, engine.fuel.inj2.valve]
  - [engine.fuel.inj2.nozzle, engine.fuel.inj2.intake]
  - [engine.fuel.inj3.nozzle, engine.fuel.inj3.valve]
  - [engine.fuel.inj3.nozzle, engine.fuel.inj3.intake]
  - [engine.fuel.inj4.nozzle, engine.fuel.inj4.valve]
  - [engine.fuel.inj4.nozzle, engine.fuel.inj4.intake]
  - [engine.fuel.regulator.chamber, engine.fuel.regulator.membrane]
  - [engine.fuel.regulator.membrane, engine.fuel.regulator.diaphragm]
  - [engine.fuel.regulator.diaphragm, engine.fuel.regulator.damping]
  - [engine.fuel.regulator.diaphragm, engine.fuel.regulator.spring]
  - [engine.fuel.regulator.diaphragm, engine.fuel.regulator.seat]
  - [engine.fuel.regulator.diaphragm, engine.fuel.regulator.preload]
  - [engine.fuel.regulator.diaphragm, engine.fuel.regulator.vacuum]
  - [engine.fuel.regulator.chamber, engine.fuel.regulator.outflow]
  - [engine.fuel.regulator.outflow, engine.fuel.regulator.valve]
  - [converter.impeller, converter.impeller_inertia]
  - [converter.impeller, converter.pump]
  - [converter.stator, converter.turbine]
  - [converter.turbine, converter.turbine_inertia]
  - [converter.impeller, converter.clutch_in]
  - [gearbox.input_shaft, gearbox.drag]
  - [gearbox.input_shaft, gearbox.gears]
  - [gearbox.gears, gearbox.output_shaft]
  - [gearbox.output_shaft, gearbox.output_inertia]
  - [final_drive.split, final_drive.gears]
  - [wheel_left.hub, wheel_left.inertia]
  - [wheel_left.hub, wheel_left.brakes]
  - [wheel_left.hub, wheel_left.radius]
  - [wheel_right.hub, wheel_right.inertia]
  - [wheel_right.hub, wheel_right.brakes]
  - [wheel_right.hub, wheel_right.radius]
  - [tyre_left.tread, tyre_left.deflection]
  - [tyre_left.tread, tyre_left.sliding]
  - [tyre_left.rolling, tyre_left.rolling_resistance]
  - [tyre_right.tread, tyre_right.deflection]
  - [tyre_right.tread, tyre_right.sliding]
  - [tyre_right.rolling, tyre_right.rolling_resistance]
  - [body.contact, body.rolling_resistance]
  - [body.contact, body.ground]
  - [body.ground, body.chassis]
  - [body.ground, body.arm]
  - [body.arm, body.pitching]
  - [body.chassis, body.mass]
  - [body.chassis, body.drag]
  - [body.chassis, body.slope]
  - [body.mount_f, body.strut_f]
  - [body.strut_f, body.spring_f]
  - [body.strut_f, body.damper_f]
  - [body.mount_f, body.heaving]
  - [body.mount_f, body.lever_f]
  - [body.lever_f, body.pitching]
  - [body.mount_r, body.strut_r]
  - [body.strut_r, body.spring_r]
  - [body.strut_r, body.damper_r]
  - [body.mount_r, body.heaving]
  - [body.mount_r, body.lever_r]
  - [body.lever_r, body.pitching]
  - [body.heaving, body.body_mass]
  - [body.heaving, body.weight]
  - [body.pitching, body.pitch_inertia]
  - [engine.fuel.tank.fuel, engine.fuel.pump.suction]
  - [engine.fuel.pump.delivery, engine.fuel.supply.column]
  - [engine.fuel.damper.chamber, engine.fuel.rail1.node]
  - [engine.fuel.rail1.node, engine.fuel.rail2.node]
  - [engine.fuel.rail2.node, engine.fuel.rail3.node]
  - [engine.fuel.rail3.node, engine.fuel.rail4.node]
  - [engine.fuel.rail4.node, engine.fuel.regulator.chamber]
  - [engine.fuel.regulator.outflow, engine.fuel.tank.fuel]
  - [converter.clutch_in, converter.turbine]
  - [converter.clutch_in, converter.clutch]
  - [gearbox.output_shaft, final_drive.ring]
  - [final_drive.ring, final_drive.split]
  - [final_drive.gears, final_drive.hub_left]
  - [final_drive.gears, final_drive.hub_right]
  - [final_drive.hub_left, final_drive.shaft_left]
  - [final_drive.hub_right, final_drive.shaft_right]
  - [final_drive.hub_left, wheel_left.hub]
  - [final_drive.hub_right, wheel_right.hub]
  - [wheel_left.radius, tyre_left.rim_side]
  - [wheel_right.radius, tyre_right.rim_side]
  - [tyre_left.rim_side, tyre_left.rolling]
  - [tyre_left.rim_side, tyre_left.tread]
  - [tyre_right.rim_side, tyre_right.rolling]
  - [tyre_right.rim_side, tyre_right.tread]
  - [engine.manifold.plenum, engine.core.filling_valves]
events:
  gearbox.upshift: {when: "min(gearbox.vehicle_speed - gearbox.up(gearbox.gear, gearbox.shift_pedal), t - gearbox.last_shift - gearbox.t_hold) > 0", if: "gearbox.gear < 4", do: {gearbox.locking: "0", gearbox.gear_from: "gearbox.gear", gearbox.gear: "gearbox.gear + 1", gearbox.ratio_from: "gearbox.ratio", gearbox.ratio_to: "gearbox.r2 if gearbox.gear == 1 else gearbox.r3 if gearbox.gear == 2 else gearbox.r4", gearbox.last_shift: "t"}}
  gearbox.downshift: {when: "min(gearbox.down(gearbox.gear, gearbox.shift_pedal) - gearbox.vehicle_speed, t - gearbox.last_shift - gearbox.t_hold) > 0", if: "gearbox.gear > 1", do: {gearbox.locking: "0", gearbox.gear_from: "gearbox.gear", gearbox.gear: "gearbox.gear - 1", gearbox.ratio_from: "gearbox.ratio", gearbox.ratio_to: "gearbox.r1 if gearbox.gear == 2 else gearbox.r2 if gearbox.gear == 3 else gearbox.r3", gearbox.last_shift: "t"}}
  gearbox.lockup_apply: {when: "min(gearbox.gear - 2.5, gearbox.vehicle_speed - gearbox.v_lockup, 0.6 - gearbox.throttle, t - gearbox.last_shift - gearbox.t_shift) > 0", if: "gearbox.locking < 0.5", do: {gearbox.locking: "1"}}
  gearbox.lockup_release: {when: "max(2.5 - gearbox.gear, gearbox.v_lockup - gearbox.vehicle_speed, gearbox.throttle - 0.6) > 0", if: "gearbox.locking > 0.5", do: {gearbox.locking: "0"}}
simulation: {t_end: 30.0, dt: 0.01, method: "ros2", output_dt: 0.1}
