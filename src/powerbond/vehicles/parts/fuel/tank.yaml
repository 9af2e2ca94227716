# Fuel tank (seed 000 §2.2.1): fuel stored at a slight pressure P_T above the atmosphere; the
# q-sensor integrates the net flow out of the tank into its volume. Pressures are gauge [Pa],
# flows volume flows [m^3/s] (docs/fuel-system.md).
name: tank
parameters:
  P_T: 2000         # tank pressure above atmosphere [Pa]: EVAP systems vent at a few kPa
  V_0: 0.030        # fuel in the tank at t = 0 [m^3] (30 L)
signals:
  volume: {der: -pressure.f, initial: V_0}   # V(t) = V_0 - ∫ (pump draw - return) dt [m^3]
elements:
  pressure: {type: Se, effort: P_T}
  fuel:     {type: '0'}                      # the tank's fuel at P_T
bonds:
  - [pressure, fuel]
ports:
  outlet: {element: fuel, domain: hydraulic}   # to the pump's suction
  inlet:  {element: fuel, domain: hydraulic}   # from the return pipe
simulation: {t_end: 1}
