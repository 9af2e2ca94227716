# Vehicle body, longitudinal, with the road-load form of the EPA coast-down coefficients instead of
# drag and rolling resistance (use it with tyres whose C_rr is 0: the coefficients hold both):
#   m dv/dt = F_x - (A tanh(v / v_rr) + B v + C v|v|) - m g sin(atan(grade))
# A [N], B [N s/m], C [N s^2/m^2] as the EPA's test car list gives them (in lbf, lbf/mph and
# lbf/mph^2: multiply by 4.448, 9.950 and 22.26). Signal input: grade (rise/run). Signal out:
# front_load, the driven (front) axle's static normal force (1 - s_nd) m g [N].
name: body_roadload
parameters:
  m: 1300           # test mass [kg]
  J_nd: 1.6         # non-driven wheels [kg m^2]
  r_w: 0.305        # [m]
  A: 133.0          # [N]
  B: 1.2            # [N s/m]
  C: 0.40           # [N s^2/m^2]
  g: 9.81
  v_rr: 0.1         # [m/s]
  s_nd: 0.42        # share of the weight on the non-driven (rear) axle (for front_load)
  v_0: 0            # speed at t = 0 [m/s]
  m_eq: m + J_nd/r_w**2
signals:
  grade: 0
  distance: {der: chassis.f}
  front_load: (1 - s_nd)*m*g       # the front axle's normal force [N] (flat road, at rest)
elements:
  chassis:   {type: '1'}
  mass:      {type: I, inertia: m_eq, p0: m_eq*v_0}
  road_load: {type: R, effort: "A*tanh(f/v_rr) + B*f + C*f*abs(f)"}
  slope:     {type: MSe, effort: "m*g*sin(atan(grade))"}
bonds:
  - [chassis, mass]
  - [chassis, road_load]
  - [chassis, slope]
ports:
  drive: {element: chassis, domain: translational}
simulation: {t_end: 1}
