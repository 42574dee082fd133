"""The closed loop as system descriptions: HypersonicVehicle (sas_enabled = false) with
HypersonicAutopilot closing the pitch, altitude and airspeed loops, commanded to climb 100 ft.

* dist/HypersonicClosedLoop.ssp: SSP 1.0 (SystemStructure.ssd with the components, their
  connectors, the connections and the parameter values; the two FMUs under resources/), with
  OpenModelica's vendor annotation naming the system's master (see `omsimulator_annotation`);
* dist/OspSystemStructure.xml: the OSP system structure libcosim reads, beside the two FMUs.

The autopilot's reference values are the vehicle's trim at its default condition, read from the
vehicle FMU (trim_alpha, trim_velocity, and the parameter trim_altitude).
"""

import os
import pathlib
import shutil
import zipfile
from xml.sax.saxutils import quoteattr

CLIMB_M = 100 * 0.3048  # the 100 ft altitude command
STEP_S = 0.01  # communication step of both FMUs
STOP_S = 60.0
#: Name of the SSP parameter set of both components (ecos applies a parameter set by name).
PARAMETER_SET = "closed_loop"

#: (vehicle output, autopilot input) and (autopilot output, vehicle input), same names.
MEASURED = ["alpha", "pitch_rate", "flight_path_angle", "altitude", "velocity"]
CONTROLS = ["delta_elevator", "delta_equivalence_ratio"]
#: The vehicle's trim as the autopilot's references: alpha (rad), velocity (m/s), altitude (m).
Trim = dict[str, float]
#: A setting's value: a Real or a Boolean start value.
Setting = float | bool


def vehicle_trim(vehicle_fmu: str | os.PathLike[str]) -> Trim:
    """The vehicle's trim at its default condition (one initialization through fmpy)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(vehicle_fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    start = {v.name: v.start for v in md.modelVariables}
    d = extract(str(vehicle_fmu))
    try:
        s = FMU2Slave(
            guid=md.guid, unzipDirectory=d, instanceName="trim", modelIdentifier=md.coSimulation.modelIdentifier
        )
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        alpha, velocity = s.getReal([vr["trim_alpha"], vr["trim_velocity"]])
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)
    return {"alpha": alpha, "velocity": velocity, "altitude": float(start["trim_altitude"])}


def parameters(trim: Trim) -> dict[tuple[str, str], Setting]:
    """(component, variable) -> value of the closed loop's settings."""
    return {
        ("vehicle", "sas_enabled"): False,
        ("autopilot", "reference_alpha"): trim["alpha"],
        ("autopilot", "reference_altitude"): trim["altitude"],
        ("autopilot", "reference_velocity"): trim["velocity"],
        ("autopilot", "command_delta_altitude"): CLIMB_M,
    }


def connections() -> list[tuple[str, str, str, str]]:
    """(start component, start variable, end component, end variable)."""
    return [("vehicle", n, "autopilot", n) for n in MEASURED] + [("autopilot", n, "vehicle", n) for n in CONTROLS]


#: The XML namespace of OMSimulator's vendor annotations (the one its own SSP export declares).
OMS_NAMESPACE = "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"
#: OMSimulator's fixed-step master of a weakly coupled (co-simulation) system.
OMS_MASTER = "oms-ma"
#: The relative tolerance OMSimulator writes beside its master (unused by a fixed-step master).
OMS_TOLERANCE = 1e-4


#: The result settings OMSimulator writes beside a model's default experiment, at its own defaults
#: (the result file named after the model, every step logged, a buffer of 10 steps).
OMS_RESULT = 'resultFile="HypersonicClosedLoop_res.mat" loggingInterval="0.0" bufferSize="10"'


def omsimulator_annotation(information: list[str], indent: str) -> str:
    """`ssd:Annotations` holding OMSimulator's vendor annotation (`ssc:Annotation
    type="org.openmodelica"`) with `information` as the content of its
    `oms:SimulationInformation`, each line after `indent`. OMSimulator takes a system's type
    (weakly coupled, so an FMI co-simulation master) and its step only from it and refuses a
    system without it; beside the default experiment it reads its result settings there, and
    warns of "wrong/deprecated content" when that one is missing. SSP 1.0 carries a tool's own
    information this way (Modelica Association, "System Structure and Parameterization",
    version 1.0, 2019); other tools skip it."""
    lines = [
        "<ssd:Annotations>",
        '  <ssc:Annotation type="org.openmodelica">',
        "    <oms:Annotations>",
        *(f"      {line}" for line in information),
        "    </oms:Annotations>",
        "  </ssc:Annotation>",
        "</ssd:Annotations>",
    ]
    return "".join(f"{indent}{line}\n" for line in lines)


def system_annotation() -> str:
    """The system's annotation: the fixed-step master at the FMUs' step."""
    master = (
        f'<oms:FixedStepMaster description="{OMS_MASTER}" stepSize="{STEP_S!r}" relativeTolerance="{OMS_TOLERANCE!r}"/>'
    )
    return omsimulator_annotation(
        ["<oms:SimulationInformation>", f"  {master}", "</oms:SimulationInformation>"], " " * 4
    )


def default_experiment() -> str:
    """The model's `ssd:DefaultExperiment`, with OMSimulator's result settings."""
    annotation = omsimulator_annotation([f"<oms:SimulationInformation {OMS_RESULT}/>"], " " * 4)
    return f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{STOP_S}">\n{annotation}  </ssd:DefaultExperiment>\n'


def _value(v: Setting) -> str:
    return ("true" if v else "false") if isinstance(v, bool) else repr(float(v))


def ssd(trim: Trim) -> str:
    """SystemStructure.ssd (SSP 1.0)."""
    params = parameters(trim)
    kinds = {("vehicle", n): "output" for n in MEASURED}
    kinds.update({("autopilot", n): "input" for n in MEASURED})
    kinds.update({("autopilot", n): "output" for n in CONTROLS})
    kinds.update({("vehicle", n): "input" for n in CONTROLS})
    sources = {"vehicle": "HypersonicVehicle.fmu", "autopilot": "HypersonicAutopilot.fmu"}
    elements = []
    for comp, fmu in sources.items():
        connectors = "".join(
            f'          <ssd:Connector name="{n}" kind="{k}"><ssc:Real/></ssd:Connector>\n'
            for (c, n), k in kinds.items()
            if c == comp
        )
        values = "".join(
            f'                  <ssv:Parameter name="{n}">'
            f'<ssv:{"Boolean" if isinstance(v, bool) else "Real"} value="{_value(v)}"/>'
            f"</ssv:Parameter>\n"
            for (c, n), v in params.items()
            if c == comp
        )
        elements.append(f"""      <ssd:Component name="{comp}" type="application/x-fmu-sharedlibrary" source="resources/{fmu}">
        <ssd:Connectors>
{connectors}        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="{PARAMETER_SET}">
                <ssv:Parameters>
{values}                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
""")
    conns = "".join(
        f'      <ssd:Connection startElement="{a}" startConnector="{x}" endElement="{b}" endConnector="{y}"/>\n'
        for a, x, b, y in connections()
    )
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:oms="{OMS_NAMESPACE}" version="1.0" name="HypersonicClosedLoop">
  <ssd:System name="ClosedLoop" description={quoteattr("HypersonicVehicle (sas_enabled = false) under HypersonicAutopilot: a 100 ft climb command at Mach 8, 85 000 ft")}>
    <ssd:Elements>
{"".join(elements)}    </ssd:Elements>
    <ssd:Connections>
{conns}    </ssd:Connections>
{system_annotation()}  </ssd:System>
{default_experiment()}</ssd:SystemStructureDescription>
"""


def osp(trim: Trim) -> str:
    """OspSystemStructure.xml (OSP 0.1, as libcosim reads it), FMUs in the same directory."""
    params = parameters(trim)
    sims = []
    for comp, fmu in (("vehicle", "HypersonicVehicle.fmu"), ("autopilot", "HypersonicAutopilot.fmu")):
        values = "".join(
            f'        <InitialValue variable="{n}"><{"Boolean" if isinstance(v, bool) else "Real"} '
            f'value="{_value(v)}"/></InitialValue>\n'
            for (c, n), v in params.items()
            if c == comp
        )
        sims.append(f"""    <Simulator name="{comp}" source="{fmu}" stepSize="{STEP_S}">
      <InitialValues>
{values}      </InitialValues>
    </Simulator>
""")
    conns = "".join(
        f"""    <VariableConnection>
      <Variable simulator="{a}" name="{x}"/>
      <Variable simulator="{b}" name="{y}"/>
    </VariableConnection>
"""
        for a, x, b, y in connections()
    )
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>{STEP_S}</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
{"".join(sims)}  </Simulators>
  <Connections>
{conns}  </Connections>
</OspSystemStructure>
"""


def write_all(vehicle_fmu: pathlib.Path, autopilot_fmu: pathlib.Path) -> list[pathlib.Path]:
    """Writes the SSP archive and the OSP structure beside the FMUs; returns their paths."""
    dist = autopilot_fmu.parent
    trim = vehicle_trim(vehicle_fmu)
    ssp = dist / "HypersonicClosedLoop.ssp"
    with zipfile.ZipFile(ssp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd(trim))
        for f in (vehicle_fmu, autopilot_fmu):
            z.write(f, f"resources/{f.name}")
    structure = dist / "OspSystemStructure.xml"
    if vehicle_fmu.parent != dist:
        shutil.copy(vehicle_fmu, dist / vehicle_fmu.name)
    structure.write_text(osp(trim))
    return [ssp, structure]


def container_csv(trim: Trim) -> str:
    """The description fmucontainer (fmu-manipulation-toolbox) reads: the two FMUs, the links,
    the start values, and the vehicle's altitude and Mach number as the container's outputs."""
    fmus = {"vehicle": "HypersonicVehicle.fmu", "autopilot": "HypersonicAutopilot.fmu"}
    rows = ["rule;from_fmu;from_port;to_fmu;to_port"]
    rows += [f"FMU;{f};;;" for f in fmus.values()]
    rows += [f"LINK;{fmus[a]};{x};{fmus[b]};{y}" for a, x, b, y in connections()]
    rows += [f"START;{fmus[c]};{n};{_value(v)};" for (c, n), v in parameters(trim).items()]
    rows += [f"OUTPUT;{fmus['vehicle']};{n};;{n}" for n in ("altitude", "mach")]
    return "\n".join(rows) + "\n"
