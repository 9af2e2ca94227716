"""The benchmark models in BondGraphTools, timed: run with the Python of the BondGraphTools venv.

``python bgt_models.py MODEL`` with MODEL ``half_car`` or ``chainN`` (e.g. ``chain20``) builds the
model, derives its equations (``model.constitutive_relations``) and, when ``scikits.odes`` can be
imported, simulates it; prints one line ``BENCH-RESULT {json}`` like ``tasks.py``. The models are
the ones of ``models.py`` (same structure and parameter values); the road inputs of the half car
and the force on the chain are BondGraphTools control variables (sources without a value).
This file must not import powerbond (it runs in another environment).
"""

from __future__ import annotations

import json
import resource
import sys
import time

MARKER = "BENCH-RESULT "
HALF_CAR = {"m": 1080.0, "J": 250.0, "a": 1.1, "b": 0.9, "k_f": 20000.0, "c_f": 100.0,
            "k_r": 20000.0, "c_r": 100.0}
CHAIN = {"m": 1.0, "k": 1000.0, "c": 0.5}


def half_car(bgt):
    """The half car of examples/half_car.yaml (road flows as control variables)."""
    p = HALF_CAR
    model = bgt.new(name="half_car")
    parts = {
        "road_f": bgt.new("Sf", name="road_f"), "road_r": bgt.new("Sf", name="road_r"),
        "front": bgt.new("0", name="front"), "rear": bgt.new("0", name="rear"),
        "strut_f": bgt.new("1", name="strut_f"), "strut_r": bgt.new("1", name="strut_r"),
        "spring_f": bgt.new("C", name="spring_f", value=1.0 / p["k_f"]),
        "damper_f": bgt.new("R", name="damper_f", value=p["c_f"]),
        "spring_r": bgt.new("C", name="spring_r", value=1.0 / p["k_r"]),
        "damper_r": bgt.new("R", name="damper_r", value=p["c_r"]),
        # BondGraphTools' TF is e_1 = r e_0 (powerbond's e_in = n e_out): the inverse ratios.
        "lever_f": bgt.new("TF", name="lever_f", value=p["b"]),
        "lever_r": bgt.new("TF", name="lever_r", value=-p["a"]),
        "heave": bgt.new("1", name="heave"), "pitch": bgt.new("1", name="pitch"),
        "body": bgt.new("I", name="body", value=p["m"]),
        "body_J": bgt.new("I", name="body_J", value=p["J"]),
    }
    bgt.add(model, *parts.values())
    c = parts
    for tail, head in [("road_f", "front"), ("front", "strut_f"), ("strut_f", "spring_f"), ("strut_f", "damper_f"),
                       ("front", "heave"), ("road_r", "rear"), ("rear", "strut_r"), ("strut_r", "spring_r"),
                       ("strut_r", "damper_r"), ("rear", "heave"), ("heave", "body"), ("pitch", "body_J")]:
        bgt.connect(c[tail], c[head])
    for side, junction in (("f", "front"), ("r", "rear")):
        lever = c[f"lever_{side}"]
        bgt.connect(c[junction], (lever, 0))
        bgt.connect((lever, 1), c["pitch"])
    return model


def chain(bgt, n_cells: int):
    """The mass–spring–damper chain of models.py (force as a control variable)."""
    p = CHAIN
    model = bgt.new(name=f"chain{n_cells}")
    force = bgt.new("Se", name="force")
    bgt.add(model, force)
    left = force
    for i in range(1, n_cells + 1):
        one = bgt.new("1", name=f"v{i}")
        mass = bgt.new("I", name=f"mass{i}", value=p["m"])
        damper = bgt.new("R", name=f"damper{i}", value=p["c"])
        spring = bgt.new("C", name=f"spring{i}", value=1.0 / p["k"])
        bgt.add(model, one, mass, damper, spring)
        bgt.connect(left, one)
        bgt.connect(one, mass)
        bgt.connect(one, damper)
        if i < n_cells:
            left = bgt.new("0", name=f"s{i}")
            bgt.add(model, left)
            bgt.connect(one, left)
            bgt.connect(left, spring)
        else:
            bgt.connect(one, spring)
    return model


def peak_rss_kb() -> int:
    """This process's own peak resident set [KiB] (``VmHWM``; ``ru_maxrss`` includes the parent's)."""
    try:
        for line in open("/proc/self/status"):
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
    except (OSError, ValueError, IndexError):
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


def main(argv: list[str]) -> int:
    name = argv[0]
    t0 = time.perf_counter()
    import BondGraphTools as bgt
    t1 = time.perf_counter()
    model = half_car(bgt) if name == "half_car" else chain(bgt, int(name.removeprefix("chain")))
    t2 = time.perf_counter()
    relations = model.constitutive_relations
    t3 = time.perf_counter()
    result = {"import_s": t1 - t0, "build_s": t2 - t1, "derive_s": t3 - t2, "n_states": len(model.state_vars),
              "n_relations": len(relations), "n_controls": len(model.control_vars)}
    try:
        import scikits.odes  # noqa: F401
    except ImportError as error:
        result["simulate"] = f"skipped: scikits.odes (SUNDIALS) cannot be imported ({error})"
    else:
        from BondGraphTools import simulate

        controls = [0.0] * len(model.control_vars)
        t4 = time.perf_counter()
        try:
            simulate(model, timespan=[0.0, 10.0], x0=[0.0] * len(model.state_vars), dt=0.01, control_vars=controls)
            result["simulate_10s_s"] = time.perf_counter() - t4
        except Exception as error:  # noqa: BLE001 - report whatever the other tool raises
            result["simulate"] = f"failed: {type(error).__name__}: {error}"[:200]
    usage = resource.getrusage(resource.RUSAGE_SELF)
    result.update({"rss_kb": peak_rss_kb(), "cpu_s": usage.ru_utime + usage.ru_stime})
    print(MARKER + json.dumps(result), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
