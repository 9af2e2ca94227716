# Electric fuel pump (seed 000 §2.2.2): a positive-displacement flow Q_PT with an internal leakage
# proportional to the pressure across the pump, Q_p = Q_PT - C_p P_p [m^3/s].
name: pump
parameters:
  Q_PT: 3.33e-5     # displacement flow [m^3/s] (120 L/h at the pump's rated voltage)
  C_p: 2.1e-11      # leakage coefficient [m^3/(s Pa)]: 25 L/h lost at 330 kPa
elements:
  displacement: {type: Sf, flow: Q_PT}   # its effort is the pump's pressure rise P_p
  intake:   {type: '1'}                  # the inlet port (alone: at zero gauge pressure)
  suction:  {type: '0'}                  # inlet pressure P_in
  drive:    {type: '1'}                  # P_out = P_in + P_p, common flow Q_PT
  delivery: {type: '0'}                  # outlet pressure P_out
  leak_path: {type: '1'}                 # back through the pump: pressure P_p, flow C_p P_p
  leakage:  {type: R, flow: C_p*e}       # Q_leak = C_p (P_out - P_in); loss C_p P_p^2 [W]
bonds:
  - [intake, suction]
  - [suction, drive]
  - [displacement, drive]
  - [drive, delivery]
  - [delivery, leak_path]
  - [leak_path, leakage]
  - [leak_path, suction]
ports:
  inlet:  {element: intake, domain: hydraulic}
  outlet: {element: delivery, domain: hydraulic}
simulation: {t_end: 1}
