"""FMU export: ``powerbond export fmu MODEL --out MODEL.fmu [--fmi 2|3]`` (Co-Simulation; docs/export.md).

FMI 3.0 (``fmi=3``): the same variables and stepping on the FMI 3.0 API (export/fmi3.py),
``sources/buildDescription.xml``, ``binaries/x86_64-linux/``, compiled against the standard's headers
only. Below, the FMI 2.0 layout.

``export_fmu(model, path, dt=…, method=…, substeps=…, kind="cs"|"me"|"both")`` writes the zip (Model Exchange,
FMI 2.0 only: export/fmi2_me.py; friction refused):

* ``modelDescription.xml`` (export/model_description.py): FMI 2.0, a ``CoSimulation`` element
  (``canHandleVariableCommunicationStepSize="true"``), the tunable parameters, the inputs, the
  outputs, the states and discrete variables as locals, ``ModelStructure`` listing the outputs;
* ``sources/NAME.c`` and ``NAME.h``: the standalone C export (export/c.py, as ``powerbond export c``
  writes them), ``sources/NAME_fmi2.c``: the FMI 2.0 functions (export/fmi2.py), which includes
  ``NAME.c`` — the one source file to compile (``SourceFiles`` lists it alone);
* ``binaries/linux64/NAME.so``: built here with ``cc -shared -fPIC -O2 -std=c99 -fvisibility=hidden``
  (only the fmi2 functions exported; no Python linked), against the FMI 2.0 headers fmpy installs when
  it is installed (``-DPB_FMI2_STANDARD_HEADERS -I…/fmpy/c-code``), else against the wrapper's own
  compatible typedefs. The headers are not copied into the FMU.

A communication step ``h`` is integrated as ``model.simulate(dt=dt, output_dt=h)`` integrates one
output interval: ``h/dt`` steps of ``dt`` when ``h`` is a multiple, else ``ceil(h/dt)`` equal
steps of ``h/ceil(h/dt)`` (below ``dt``), the model's breakpoints splitting the step as they split
an output interval.
"""

from __future__ import annotations

import importlib.util
import os
import platform
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

from powerbond.errors import ModelError, Problem

from .c import c_identifier, export_c, step_settings
from . import fmi3
from .fmi2 import wrapper_source
from .fmi2_me import check_model_exchange, me_source
from .model_description import Variable, guid_of, model_description

FMI_VERSIONS = ("2", "3")
KINDS = ("cs", "me", "both")
ZIP_TIME = (2026, 1, 1, 0, 0, 0)


def fmi2_header_folder() -> Path | None:
    """The folder of the FMI 2.0 headers fmpy installs (``fmpy/c-code``), or None (not importing fmpy)."""
    spec = importlib.util.find_spec("fmpy")
    if spec is None or not spec.submodule_search_locations:
        return None
    folder = Path(list(spec.submodule_search_locations)[0]) / "c-code"
    return folder if (folder / "fmi2Functions.h").is_file() else None


def platform_folder() -> tuple[str, str]:
    """The FMI 2.0 binaries folder and shared-library suffix of this machine."""
    bits = "64" if sys.maxsize > 2**32 else "32"
    if sys.platform.startswith("linux"):
        return "linux" + bits, ".so"
    if sys.platform == "darwin":
        return "darwin" + bits, ".dylib"
    if sys.platform == "win32":
        return "win" + bits, ".dll"
    raise ModelError(Problem(f"no FMI 2.0 platform folder for {sys.platform} ({platform.machine()})", "export fmu"))


def platform_folder3() -> tuple[str, str]:
    """The FMI 3.0 platform tuple folder (``x86_64-linux``) and shared-library suffix."""
    machine = {"amd64": "x86_64", "x86_64": "x86_64", "arm64": "aarch64", "aarch64": "aarch64"}.get(
        platform.machine().lower(), platform.machine().lower())
    folder, suffix = platform_folder()
    system = {"linux": "linux", "darwin": "darwin", "win": "windows"}[folder.rstrip("0123456789")]
    return f"{machine}-{system}", suffix


def fmu_variables(model, *, params=None, derivatives: bool = False, powers: bool = False,
                  indicators: bool = False) -> list[Variable]:
    """The FMU's variables in value-reference order (model_description.Variable); ``powers``: every
    one-port's ``NAME.power`` after the outputs (e·f oriented into the element, docs/conventions.md
    §1); ``derivatives`` (Model Exchange): each state's ``der(NAME)`` after the rest; ``indicators``
    (FMI 3.0 Model Exchange): each event's ``NAME.indicator`` after those."""
    from powerbond.simulation.stepper import default_inputs, held_parameters

    system = model.compiled()
    values = model.parameter_values(params)
    p, _, _ = held_parameters(model, system, values)
    u0 = default_inputs(model)
    names = system.parameter_names
    discrete = set(system.discrete_names)
    variables: list[Variable] = []
    seen: set[str] = set()

    def add(var: Variable) -> None:
        if var.name not in seen:
            seen.add(var.name)
            variables.append(var)

    notes = model.graph.parameter_notes
    for i, name in enumerate(names[:system.n_parameters]):
        if name.startswith(("input:", "table:")) or name in discrete:
            continue
        unit, text = notes.get(name, ("", ""))
        add(Variable(name, "parameter", i, float(p[i]), text or "parameter", unit=unit))
    for i, name in enumerate(model.graph.inputs):
        add(Variable(name, "input", i, float(u0[i]), "input, held over a communication step"))
    for i, name in enumerate(system.output_names):
        add(Variable(name, "output", i, None, "discrete variable (set by the events)" if name in discrete else "",
                     discrete=name in discrete))
    if powers:
        where = {name: i for i, name in enumerate(system.output_names)}
        for name, element in model.graph.elements.items():
            if element.kind.is_one_port and f"{name}.e" in where and f"{name}.f" in where:
                sign = model.graph.one_port_bond(name).sign_at(name)
                add(Variable(f"{name}.power", "power", where[f"{name}.e"], None, "power into the element, e*f [W]",
                             pair=(1 if sign > 0 else -1) * (where[f"{name}.f"] + 1)))
    for i, name in enumerate(system.state_names):
        add(Variable(name, "state", i, None, "state"))
    for name in system.discrete_names:
        if name in names:
            add(Variable(name, "discrete", names.index(name), None, "discrete variable (set by the events)"))
    if derivatives:
        state_vr = {var.index: vr for vr, var in enumerate(variables) if var.kind == "state"}
        for i, name in enumerate(system.state_names):
            if i not in state_vr:
                raise ModelError(Problem(f"Model Exchange: the state {name!r} is also an input or output name",
                                         "--kind"))
            add(Variable(f"der({name})", "derivative", i, None, f"time derivative of {name}",
                         derivative=state_vr[i] + 1))
    if indicators:
        for k, name in enumerate(system.event_names):
            add(Variable(f"{name}.indicator", "indicator", k, None, f"event indicator: the condition of event {name}"))
    return variables


def export_fmu(model, path, *, fmi: str | int = 2, kind: str = "cs", dt: float | None = None,
               method: str | None = None, substeps: int = 1, params: dict[str, float] | None = None,
               name: str | None = None, headers: str = "auto", powers: bool = False) -> Path:
    """Write the FMU ``path`` (a zip; its folder created); returns the path. ``dt`` [s] the fixed
    integration step (default the model's fixed step, else 1 ms), ``method`` ``rk4``, ``euler-si``, ``ros2`` or ``mixed``,
    ``substeps`` the DefaultExperiment's step in steps of ``dt``; ``headers``: ``"auto"`` (fmpy's FMI
    headers when installed), ``"standard"`` (required) or ``"own"`` (the wrapper's typedefs);
    ``kind`` ``"cs"``, ``"me"`` (Model Exchange, FMI 2.0 or 3.0, ``dt`` then only the DefaultExperiment's step)
    or ``"both"``; ``powers``: every one-port's power an output (``NAME.power``). Bad input is a
    ModelError (Model Exchange of a model with stick–slip friction too)."""
    from powerbond import __version__
    from powerbond.codegen.compile import _no_compiler_reason, find_compiler
    if str(fmi) not in FMI_VERSIONS:
        raise ModelError(Problem(f"FMI {fmi} is not implemented (FMI 2.0 and 3.0)", "--fmi"))
    fmi = str(fmi)
    kind = str(kind).lower()
    if kind not in KINDS:
        raise ModelError(Problem(f"{kind!r}: not a kind of FMU (cs, me or both)", "--kind"))
    if kind != "cs":
        check_model_exchange(model, model.compiled())
    dt, method, substeps = step_settings(model, dt=dt, method=method, substeps=substeps)
    compiler = find_compiler()
    if compiler is None:
        raise ModelError(Problem(_no_compiler_reason(), "export fmu"))
    header_folder = fmi2_header_folder() if headers in ("auto", "standard") or fmi == "3" else None
    if (headers == "standard" or fmi == "3") and header_folder is None:
        raise ModelError(Problem(f"the FMI {fmi}.0 headers (fmpy's c-code) are not installed: pip install fmpy",
                                 "--fmi"))
    prefix = c_identifier(name or model.name)
    target = Path(path)
    binaries, suffix = platform_folder() if fmi == "2" else platform_folder3()

    with tempfile.TemporaryDirectory(prefix="powerbond-fmu-") as tmp:
        sources = Path(tmp) / "sources"
        written = export_c(model, sources, dt=dt, method=method, substeps=substeps, params=params, name=prefix)
        for extra in written:
            if extra.name in ("main.c", "Makefile"):
                extra.unlink()
        variables = fmu_variables(model, params=params, derivatives=kind != "cs", powers=powers,
                                  indicators=kind != "cs" and fmi == "3")
        description = (f"powerbond model {model.name}: FMI {fmi}.0 Co-Simulation, {method} at a fixed step of "
                       f"{dt!r} s (a communication step: its steps of at most that)")
        if kind == "me":
            description = f"powerbond model {model.name}: FMI {fmi}.0 Model Exchange"
        elif kind == "both":
            description = description.replace("Co-Simulation", "Model Exchange and Co-Simulation", 1)
        if fmi == "2":
            wrapper_name = f"{prefix}_fmi2.c"
            xml = model_description(model_name=model.name, identifier=prefix, variables=variables,
                                    description=description, version=__version__,
                                    step_size=dt if kind == "me" else dt * substeps,
                                    t_end=model.settings.t_end, source_files=[wrapper_name], kind=kind,
                                    n_event_indicators=0 if kind == "cs" else len(model.compiled().event_names))
            wrapper = wrapper_source(prefix, variables, guid_of(xml))
            if kind != "cs":
                wrapper = me_source(wrapper, prefix, allow_cs=kind == "both")
        else:
            wrapper_name = f"{prefix}_fmi3.c"
            xml, token = fmi3.model_description3(model_name=model.name, identifier=prefix, variables=variables,
                                                 description=description, version=__version__,
                                                 step_size=dt if kind == "me" else dt * substeps,
                                                 t_end=model.settings.t_end, kind=kind)
            wrapper = fmi3.wrapper_source(prefix, variables, token, header_folder, kind=kind)
            (sources / "buildDescription.xml").write_text(fmi3.build_description(prefix, wrapper_name), encoding="utf-8")
        (sources / wrapper_name).write_text(wrapper, encoding="utf-8")
        library = Path(tmp) / "binaries" / binaries / (prefix + suffix)
        library.parent.mkdir(parents=True)
        command = [*compiler, "-shared", "-fPIC", "-O2", "-std=c99", "-fvisibility=hidden"]
        if header_folder is not None:
            command += ["-DPB_FMI2_STANDARD_HEADERS", "-I", str(header_folder)] if fmi == "2" else ["-I", str(header_folder)]
        command += ["-o", str(library), str(sources / wrapper_name), "-lm"]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"building the FMU's binary failed ({' '.join(command)}):\n{done.stderr[-4000:]}")
        try:
            target.absolute().parent.mkdir(parents=True, exist_ok=True)
            with zipfile.ZipFile(target, "w", compression=zipfile.ZIP_DEFLATED) as fmu:
                def put(arcname: str, data: bytes, mode: int = 0o644) -> None:
                    info = zipfile.ZipInfo(arcname, ZIP_TIME)
                    info.compress_type = zipfile.ZIP_DEFLATED
                    info.external_attr = mode << 16
                    fmu.writestr(info, data)

                put("modelDescription.xml", xml.encode("utf-8"))
                for file in sorted(sources.iterdir()):
                    put(f"sources/{file.name}", file.read_bytes())
                put(f"binaries/{binaries}/{library.name}", library.read_bytes(), 0o755)
        except OSError as error:
            raise ModelError(Problem(f"cannot write the FMU: {error.strerror or error}", f"--out {os.fspath(target)}")) from None
    return target
