# A capacitor charged through a switch that a pulse-width modulator opens for a share D of every
# period T (a chopper): the smallest switched part, for mean-value averaging (docs/reduction.md,
# "Averaging a switched part"; tests/test_averaging.py).
#   source   e = V_s
#   switch   f = open e / R_sw, open = 1 from k T to (k + D) T, else 0 (two events on t)
#   capacitor e = q / C
# Averaged (open -> D): dv/dt = D (V_s - v) / (R_sw C), v = V_s (1 - exp(-D t / (R_sw C))); the
# switched circuit holds its charge while open = 0, so at every t = k T it is on that curve exactly.
name: pwm_charger
parameters:
  V_s: 12        # supply [V]
  R_sw: 1.0      # switch resistance closed [ohm]
  C: 0.01        # capacitance [F]
  T: 1.0e-3      # modulation period [s]
  D: 0.25        # duty: the share of each period the switch is closed
discrete:
  open: {initial: 1, mean: D}   # the switch; over one period it is closed D of the time
events:
  switch_on:  {when: "sin(2*pi*t/T)", direction: rising, do: {open: 1}}
  switch_off: {when: "sin(2*pi*(t/T - D))", direction: rising, do: {open: 0}}
elements:
  supply:    {type: Se, effort: V_s}
  loop:      {type: '1'}
  switch:    {type: R, flow: "open*e/R_sw"}
  capacitor: {type: C, compliance: C}
bonds:
  - [supply, loop]
  - [loop, switch]
  - [loop, capacitor]
simulation: {t_end: 0.2, method: rk4, dt: 1.0e-6, output_dt: 1.0e-3}
