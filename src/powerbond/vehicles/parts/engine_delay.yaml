# The mean-value engine of engine.yaml with the combustion delay of seed 003 (cylinders_delay.yaml:
# the indicated torque delayed by one crank revolution, as four lags). Same port, signal input,
# parameters and outputs as engine.yaml, so it fills the sedan's engine slot
# (`--part engine=engine_delay`); docs/control-oriented.md, "Combustion delay". The delay costs
# engine.yaml's idle PI its phase margin (with its gains the idle speed limit-cycles between 73 and
# 94 rad/s in the sedan), so the idle gains are halved and quartered here: steady at 83.8 rad/s.
name: engine_delay
base: engine.yaml
parameters:
  k_idle: 1.0e-6    # [m^2 s/rad] (engine.yaml: 2e-6)
  k_idle_i: 1.0e-6  # [m^2/rad] (engine.yaml: 4e-6)
submodels:
  core: {file: cylinders_delay.yaml}
