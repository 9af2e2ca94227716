# The cylinders of cylinders.yaml with the combustion delay of seed 003's mean-value engine (§IV,
# Fig. 4: T_d between the charge entering the cylinder and its torque at the crank):
#   M(t) = T_i(t - T_d),  T_i = eta_i Q_LHV m_f / w,  T_d = n_d 2 pi / w
# with the delay as four equal lags (lag_delay.yaml: mean delay exactly T_d, no undershoot; the Padé
# form, pade_delay.yaml, would pass a tip-in's torque step at once and dip). n_d = 1 revolution is a typical
# intake-to-torque delay of a four-stroke engine (an assumption: the seed gives no number), 16 ms at
# 3800 rpm, 75 ms at idle. The filling, fuel and friction are cylinders.yaml's; the energy ledger
# books the delayed torque's work as the indicated work (the fuel burns when it enters).
# Signal inputs and outputs as cylinders.yaml; also indicated [N m] (undelayed) and delay_s [s].
name: cylinders_delay
base: cylinders.yaml
parameters:
  n_delay: 1.0      # the combustion delay in crank revolutions (typical value, an assumption)
signals:
  indicated: eta_i*Q_LHV*fuel_rate/max(w, w_min)
  delay_s: n_delay*2*pi/max(w, w_min)
submodels:
  delay: {file: lag_delay.yaml, signals: {u: indicated, T: delay_s}}
elements:
  combustion: {type: MSe, effort: delay.y}
