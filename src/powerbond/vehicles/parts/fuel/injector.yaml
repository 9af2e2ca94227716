# Port fuel injector (seed 000 §2.2.6, eqs. 2-10 to 2-15): a solenoid needle valve between the rail
# and the intake manifold, open while the crank angle is within theta_on/2 of the injector's base
# angle theta_B (modulo 720°: sequential injection, the pulse centred on the trigger point):
#   Q_inj = C_d A_v sqrt(2 (P_R - P_man) / rho)   when |((theta_c - theta_B + 1080) mod 720) - 360| <= theta_on/2
# The opening and closing are events on the crank angle (docs/events.md); below dp_t the orifice
# law turns linear, so its slope stays finite at zero pressure difference.
# Its mean over one engine cycle (720°) is the duty θ_on/720: averaged (docs/reduction.md, "Averaging a
# switched part"), the valve meters Q_inj θ_on/720 continuously, the rail's pressure still acting back.
# Signal inputs (given by the parent: submodels `signals:`): crank [deg], theta_on [deg], manifold
# (manifold pressure above atmosphere [Pa]); alone the injector fires at 800 rpm.
name: injector
parameters:
  theta_B: 180      # base crank angle [deg]
  CdA: 1.05e-7      # discharge coefficient x valve area [m^2]: 180 cm^3/min at 300 kPa
  rho: 745          # [kg/m^3]
  dp_t: 1000        # below this pressure difference the flow is laminar [Pa]
signals:
  crank: 4800*t     # crank angle [deg]
  theta_on: 16      # crank angle the injector stays open [deg]
  manifold: -66000  # manifold pressure above atmosphere [Pa]
discrete:
  open: {initial: 0, mean: "clamp(theta_on/720, 0, 1)"}   # open theta_on of every 720 degrees
events:
  opening: {when: "sin(pi*(crank - theta_B + theta_on/2)/360)", direction: rising, do: {open: 1}}
  closing: {when: "sin(pi*(crank - theta_B - theta_on/2)/360)", direction: rising, do: {open: 0}}
elements:
  nozzle:   {type: '1'}
  valve:
    type: R
    flow: "open*CdA*sqrt(2/rho)*(sign(e)*sqrt(abs(e)) if abs(e) >= dp_t else e/sqrt(dp_t))"
  intake:   {type: MSe, effort: manifold}       # the manifold takes the fuel
bonds:
  - [nozzle, valve]
  - [nozzle, intake]
ports:
  rail: {element: nozzle, domain: hydraulic}
simulation: {t_end: 0.1, method: lsoda}
