"""The cached path stays light (issue 17): a model compiled before reloads and runs a fixed-step
simulation without importing sympy, scipy or pandas (a scipy method or a DataFrame asks for them),
nor cffi's parser (the library's signatures come parsed from the cache: codegen/ffi.py)."""

import os
import subprocess
import sys
from pathlib import Path

import powerbond

HALF_CAR = Path(__file__).parent.parent / "examples" / "half_car.yaml"

PROBE = f"""
import sys
import powerbond
model = powerbond.load({str(HALF_CAR)!r})
result = model.simulate(0.01, method="rk4", dt=0.001)
assert result.t[-1] == 0.01
print(",".join(name for name in ("sympy", "scipy", "pandas", "cffi", "pycparser") if name in sys.modules))
"""


def test_a_cached_model_runs_without_sympy_scipy_pandas_or_the_cffi_parser():
    powerbond.load(HALF_CAR).compiled()  # the first compilation, in this process (it needs sympy)
    outcome = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, env=dict(os.environ),
                             timeout=120)
    assert outcome.returncode == 0, outcome.stderr
    assert outcome.stdout.strip() == ""
