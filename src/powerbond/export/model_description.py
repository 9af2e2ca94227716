"""``modelDescription.xml`` of an exported FMU (FMI 2.0 Co-Simulation; docs/export.md).

Variables (value references 0, 1, … in this order, unique): the tunable parameters
(``causality="parameter" variability="tunable" initial="exact"`` with their start values), the
inputs (``causality="input"`` with the value held before the host sets one), the outputs (the
model's named signals and every one-port's e and f, as the CSV columns: ``causality="output"``; an
output named as an input is left out: the input is that value), with ``powers`` every one-port's
``NAME.power`` (e·f oriented into the element, as the results' column: an output the wrapper
computes from the two), the states (``local``) and the discrete variables (``local``,
``variability="discrete"``, the events set them).
"""

from __future__ import annotations

import hashlib
import uuid
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr


@dataclass(frozen=True)
class Variable:
    name: str
    kind: str          # parameter | input | output | state | discrete | derivative | power (fmi2.KIND_CODES)
    index: int         # into p (parameter, discrete), u (input), y (output, a power's e), x (state)
    start: float | None = None
    description: str = ""
    discrete: bool = False   # an output that is a discrete variable (changes only at events)
    derivative: int | None = None   # Model Exchange: a state's derivative, the 1-based index of that state's variable
    pair: int = 0      # a power: ±(1 + the index of its f in y), the sign orienting e·f into the element
    unit: str = ""     # a parameter's declared unit (the model file's {value, unit, description})

    @property
    def attributes(self) -> dict[str, str]:
        if self.kind == "output" and self.discrete:
            return {"causality": "output", "variability": "discrete", "initial": "calculated"}
        return {
            "parameter": {"causality": "parameter", "variability": "tunable", "initial": "exact"},
            "input": {"causality": "input", "variability": "continuous"},
            "output": {"causality": "output", "variability": "continuous", "initial": "calculated"},
            "power": {"causality": "output", "variability": "continuous", "initial": "calculated"},
            "state": {"causality": "local", "variability": "continuous", "initial": "calculated"},
            "discrete": {"causality": "local", "variability": "discrete", "initial": "calculated"},
            "derivative": {"causality": "local", "variability": "continuous", "initial": "calculated"},
            "indicator": {"causality": "local", "variability": "continuous", "initial": "calculated"},
        }[self.kind]


def variable_attributes(var: Variable, value_reference: int) -> dict[str, str]:
    """A variable's XML attributes (FMI 2.0 and 3.0 alike): name, valueReference, description, and
    its causality, variability and initial."""
    attrs = {"name": var.name, "valueReference": str(value_reference)}
    if var.description:
        attrs["description"] = var.description
    attrs.update(var.attributes)
    return attrs


def unit_definitions(variables) -> list[str]:
    """``<UnitDefinitions>`` naming every unit a variable declares (FMI 2.0 and 3.0 alike), or nothing."""
    units = sorted({var.unit for var in variables if var.unit})
    if not units:
        return []
    return ["  <UnitDefinitions>", *(f"    <Unit name={quoteattr(unit)}/>" for unit in units), "  </UnitDefinitions>"]


def _real(value: float) -> str:
    return repr(float(value))


def model_description(*, model_name: str, identifier: str, variables: list[Variable], description: str,
                      version: str, step_size: float, t_end: float | None, source_files: list[str],
                      guid: str | None = None, kind: str = "cs", n_event_indicators: int = 0) -> str:
    """The XML text (``kind`` ``cs``, ``me`` or ``both``: the CoSimulation and / or ModelExchange
    elements; with Model Exchange the states' derivatives under ``ModelStructure/Derivatives`` and the
    states and derivatives among the ``InitialUnknowns``); ``guid`` default: a name-based UUID of the rest of the description (the same
    model and options give the same GUID)."""
    rows = []
    for vr, var in enumerate(variables):
        attrs = variable_attributes(var, vr)
        text = " ".join(f"{key}={quoteattr(value)}" for key, value in attrs.items())
        start = f" start={quoteattr(_real(var.start))}" if var.start is not None else ""
        if var.unit:
            start = f" unit={quoteattr(var.unit)}" + start
        if var.derivative is not None:
            start += f" derivative={quoteattr(str(var.derivative))}"
        rows.append(f"    <ScalarVariable {text}>\n      <Real{start}/>\n    </ScalarVariable>")
    outputs = [i + 1 for i, var in enumerate(variables) if var.kind in ("output", "power")]
    structure = ["  <ModelStructure>"]
    if kind != "cs":
        derivatives = [i + 1 for i, var in enumerate(variables) if var.kind == "derivative"]
        states = [i + 1 for i, var in enumerate(variables) if var.kind == "state"]
        unknowns = sorted(outputs + derivatives + states)
        if outputs:
            structure.append("    <Outputs>")
            structure += [f'      <Unknown index="{i}"/>' for i in outputs]
            structure.append("    </Outputs>")
        if derivatives:
            structure.append("    <Derivatives>")
            structure += [f'      <Unknown index="{i}"/>' for i in derivatives]
            structure.append("    </Derivatives>")
        if unknowns:
            structure.append("    <InitialUnknowns>")
            structure += [f'      <Unknown index="{i}"/>' for i in unknowns]
            structure.append("    </InitialUnknowns>")
        outputs = []
    if outputs:
        structure.append("    <Outputs>")
        structure += [f'      <Unknown index="{i}"/>' for i in outputs]
        structure.append("    </Outputs>")
        structure.append("    <InitialUnknowns>")
        structure += [f'      <Unknown index="{i}"/>' for i in outputs]
        structure.append("    </InitialUnknowns>")
    structure.append("  </ModelStructure>")
    files = "\n".join(f"      <File name={quoteattr(name)}/>" for name in source_files)
    experiment = 'startTime="0.0"' + (f" stopTime={quoteattr(_real(t_end))}" if t_end else "") + \
        f" stepSize={quoteattr(_real(step_size))}"

    me_element = [
        f"  <ModelExchange modelIdentifier={quoteattr(identifier)} needsExecutionTool=\"false\""
        ' completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false"'
        ' canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"'
        ' providesDirectionalDerivative="false">',
        "    <SourceFiles>",
        files,
        "    </SourceFiles>",
        "  </ModelExchange>",
    ] if kind in ("me", "both") else []
    cs_element = [
        f"  <CoSimulation modelIdentifier={quoteattr(identifier)} canHandleVariableCommunicationStepSize=\"true\""
        ' canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"'
        ' canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"'
        ' canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false">',
        "    <SourceFiles>",
        files,
        "    </SourceFiles>",
        "  </CoSimulation>",
    ] if kind in ("cs", "both") else []

    def text(guid_value: str) -> str:
        return "\n".join([
            '<?xml version="1.0" encoding="UTF-8"?>',
            "<fmiModelDescription",
            '  fmiVersion="2.0"',
            f"  modelName={quoteattr(model_name)}",
            f"  guid={quoteattr(guid_value)}",
            f"  description={quoteattr(description)}",
            f"  generationTool={quoteattr('powerbond ' + version)}",
            '  variableNamingConvention="flat"',
            f'  numberOfEventIndicators="{int(n_event_indicators)}">',
            *me_element,
            *cs_element,
            *unit_definitions(variables),
            "  <LogCategories>",
            '    <Category name="logStatusError" description="errors: a failed step, a bad call"/>',
            '    <Category name="logAll" description="every message"/>',
            "  </LogCategories>",
            f"  <DefaultExperiment {experiment}/>",
            "  <ModelVariables>",
            *rows,
            "  </ModelVariables>",
            *structure,
            "</fmiModelDescription>",
            "",
        ])

    if guid is None:
        digest = hashlib.sha256(text("").encode("utf-8")).hexdigest()
        guid = "{" + str(uuid.UUID(digest[:32])) + "}"
    return text(guid)


def guid_of(xml: str) -> str:
    import re

    return re.search(r'guid="([^"]*)"', xml).group(1)
