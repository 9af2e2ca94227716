"""The numbers of docs/hatch-turbo-handling.md: the hatch-turbo on the handling chassis
(--vehicle hatch-turbo-handling, src/powerbond/vehicles/hatch_turbo_handling.yaml) launched straight and on the steady-state circle, RK4 at seed
002's 1.25 ms, against the longitudinal hatch-turbo (the same method and step).

    python examples/hatch_turbo_handling.py
"""


import numpy as np

import powerbond
from powerbond.vehicles.ledger import ledger
from powerbond.vehicles.run import vehicle_path
from powerbond.vehicles.slots import load_vehicle

DT = 1.25e-3


def zero_to_100(result) -> float:
    t, v = np.asarray(result["t"]), np.asarray(result["vehicle_speed"])
    i = int(np.flatnonzero(v >= 100 / 3.6)[0])
    return float(np.interp(100 / 3.6, v[i - 1:i + 1], t[i - 1:i + 1]))


def main() -> None:
    car = powerbond.load(vehicle_path("hatch-turbo-handling"))
    hatch = load_vehicle(vehicle_path("hatch-turbo"))
    launch = car.simulate(40.0, method="rk4", dt=DT, output_dt=DT, activity="energy")
    reference = hatch.simulate(40.0, method="rk4", dt=DT, output_dt=DT, activity="energy")
    a, b = zero_to_100(launch), zero_to_100(reference)
    print(f"launch, 40 s, rk4 at 1.25 ms: 0-100 km/h {a:.3f} s (hatch-turbo {b:.3f} s, {100 * (a / b - 1):+.2f} %), "
          f"speed at 40 s {3.6 * launch['vehicle_speed'][-1]:.2f} km/h (hatch-turbo "
          f"{3.6 * reference['vehicle_speed'][-1]:.2f}), shifts {np.count_nonzero(np.diff(launch['gear']))}")
    for name in ("lateral_speed", "yaw_rate", "roll_angle"):
        print(f"  straight: max |{name}| = {np.abs(np.asarray(launch[name])).max():.1e}")
    largest = max(np.abs(np.asarray(launch[f"{n}.power"])).max() for n in launch.element_names)
    print(f"  power balance: max |sum of powers| / largest power = {np.abs(launch.power_balance()).max() / largest:.1e} "
          f"(largest {largest / 1e3:.1f} kW)")
    print(f"  energy ledger closure: {ledger(car, launch).closure:.1e} (hatch-turbo {ledger(hatch, reference).closure:.1e})")
    t = np.asarray(launch["t"])
    for at in (3.0, 5.0):
        k = int(np.searchsorted(t, at))
        print(f"  t = {at:.0f} s: front loads {launch['load_fl'][k]:.0f} + {launch['load_fr'][k]:.0f} N "
              f"(hatch-turbo body.front_load {reference['body.front_load'][k]:.0f} N), "
              f"a_x {launch['longitudinal_acceleration'][k]:.2f} m/s^2")
    circle = car.simulate(12.0, method="rk4", dt=DT, output_dt=0.05, params={"steer_mode": 1})
    late = np.asarray(circle["t"]) >= 10.0
    u, r = np.asarray(circle["speed"])[late].mean(), np.asarray(circle["yaw_rate"])[late].mean()
    a_y, phi = np.asarray(circle["lateral_acceleration"])[late].mean(), np.asarray(circle["roll_angle"])[late].mean()
    delta = np.asarray(circle["delta"])[late].mean()
    print(f"circle (steer_mode 1), 10-12 s: u {u:.2f} m/s, r {r:.4f} rad/s, radius {u / r:.1f} m, a_y {a_y:.3f} m/s^2 "
          f"(u r {u * r:.3f}), roll {np.degrees(phi):.3f} deg, road-wheel angle {np.degrees(delta):.3f} deg, "
          f"gear {circle['gear'][-1]:.0f}; loads fl {circle['load_fl'][-1]:.0f} fr {circle['load_fr'][-1]:.0f} "
          f"rl {circle['load_rl'][-1]:.0f} rr {circle['load_rr'][-1]:.0f} N")


if __name__ == "__main__":
    main()
