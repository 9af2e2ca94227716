# Vehicle body, longitudinal (seed 000 eq. 3-12): Newton's law with aerodynamic drag, rolling
# resistance and grade,
#   m dv/dt = F_x - 1/2 rho_a C_d A v|v| - C_rr s_nd m g tanh(v / v_rr) - m g sin(atan(grade))
# with the rolling resistance of the non-driven wheels (a share s_nd of the weight; the driven
# tyres have their own) and their inertia J_nd / r^2 in the mass. Signal input: grade (rise/run).
# Signal out: front_load, the driven (front) axle's static normal force (1 - s_nd) m g
# [N], for the tyres (body_pitch.yaml has the same signal following pitch and acceleration).
name: body
parameters:
  m: 1300           # curb mass plus driver [kg]
  J_nd: 1.6         # non-driven wheels [kg m^2]
  r_w: 0.305        # [m]
  C_d: 0.33         # drag coefficient
  A_f: 2.1          # frontal area [m^2]
  rho_a: 1.2        # air density [kg/m^3]
  C_rr: 0.010       # rolling resistance coefficient of the non-driven tyres
  s_nd: 0.42        # share of the weight on the non-driven axle
  g: 9.81
  v_rr: 0.1         # speed over which rolling resistance builds up [m/s]
  v_0: 0            # speed at t = 0 [m/s]
  m_eq: m + J_nd/r_w**2     # translating plus rotating mass [kg]
signals:
  grade: 0
  distance: {der: chassis.f}       # ∫ v dt [m]
  front_load: (1 - s_nd)*m*g       # the front axle's normal force [N] (flat road, at rest)
elements:
  chassis:  {type: '1'}                  # vehicle speed v [m/s]
  mass:     {type: I, inertia: m_eq, p0: m_eq*v_0}
  drag:     {type: R, effort: "0.5*rho_a*C_d*A_f*f*abs(f)"}
  rolling_resistance: {type: R, effort: "C_rr*s_nd*m*g*tanh(f/v_rr)"}
  slope:    {type: MSe, effort: "m*g*sin(atan(grade))"}
bonds:
  - [chassis, mass]
  - [chassis, drag]
  - [chassis, rolling_resistance]
  - [chassis, slope]
ports:
  drive: {element: chassis, domain: translational}
simulation: {t_end: 1}
