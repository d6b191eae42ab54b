"""SSP packages written by hand, the way the standard's examples are, around FMUs this project builds."""

from __future__ import annotations

import zipfile
from pathlib import Path

from fmus.build import ensure_builtin, ensure_fmu

NS = (
    'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
    'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" '
    'xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" '
    'xmlns:ssm="http://ssp-standard.org/SSP1/SystemStructureParameterMapping"'
)

LINK_CONNECTORS = """
          <ssd:Connector name="tau" kind="input"><ssc:Real unit="N.m"/></ssd:Connector>
          <ssd:Connector name="tau_cmd" kind="output"><ssc:Real unit="N.m"/></ssd:Connector>
          <ssd:Connector name="theta_t" kind="output"><ssc:Real unit="rad"/></ssd:Connector>
          <ssd:Connector name="J_t" kind="parameter"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="tau_max" kind="parameter"><ssc:Real/></ssd:Connector>"""
RIG_CONNECTORS = """
          <ssd:Connector name="tau_d" kind="input"><ssc:Real unit="N.m"/></ssd:Connector>
          <ssd:Connector name="theta_t" kind="output"><ssc:Real unit="rad"/></ssd:Connector>
          <ssd:Connector name="K_s" kind="parameter"><ssc:Real/></ssd:Connector>"""
UNITS = """
  <ssd:Units>
    <ssc:Unit name="N.m"><ssc:BaseUnit kg="1" m="2" s="-2"/></ssc:Unit>
    <ssc:Unit name="mN.m"><ssc:BaseUnit kg="1" m="2" s="-2" factor="0.001"/></ssc:Unit>
    <ssc:Unit name="rad"><ssc:BaseUnit rad="1"/></ssc:Unit>
  </ssd:Units>"""


def parameter_set(name: str, values: dict[str, object]) -> str:
    rows = []
    for key, value in values.items():
        kind = "Boolean" if isinstance(value, bool) else "Integer" if isinstance(value, int) else "Real"
        text = str(value).lower() if isinstance(value, bool) else repr(value)
        rows.append(f'    <ssv:Parameter name="{key}"><ssv:{kind} value="{text}"/></ssv:Parameter>')
    body = "\n".join(rows)
    return (
        f'<?xml version="1.0" encoding="UTF-8"?>\n<ssv:ParameterSet {NS} version="1.0" name="{name}">\n'
        f"  <ssv:Parameters>\n{body}\n  </ssv:Parameters>\n</ssv:ParameterSet>\n"
    )


def hand_ssd(stop: float = 2.0) -> str:
    """Two FMUs (the flexible link, and the Quanser rig driven only through its disturbance input),
    a nested system whose connector is in mN.m (unit conversions on the way in and out of it), a
    linear transformation, parameter sets and a parameter mapping with a transformation."""
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription {NS} version="1.0" name="hand">
  <ssd:System name="bench">
    <ssd:Elements>
      <ssd:Component name="link" type="application/x-fmu-sharedlibrary" source="resources/link.fmu">
        <ssd:Connectors>{LINK_CONNECTORS}
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="resources/link.ssv">
            <ssd:ParameterMapping source="resources/link.ssm"/>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:System name="drive">
        <ssd:Connectors>
          <ssd:Connector name="torque" kind="input"><ssc:Real unit="mN.m"/></ssd:Connector>
        </ssd:Connectors>
        <ssd:Elements>
          <ssd:Component name="rig" type="application/x-fmu-sharedlibrary" source="resources/rig.fmu">
            <ssd:Connectors>{RIG_CONNECTORS}
            </ssd:Connectors>
            <ssd:ParameterBindings>
              <ssd:ParameterBinding source="resources/rig.ssv"/>
            </ssd:ParameterBindings>
          </ssd:Component>
        </ssd:Elements>
        <ssd:Connections>
          <ssd:Connection startConnector="torque" endElement="rig" endConnector="tau_d"/>
        </ssd:Connections>
      </ssd:System>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="link" startConnector="tau_cmd" endElement="drive" endConnector="torque">
        <ssc:LinearTransformation factor="0.5"/>
      </ssd:Connection>
    </ssd:Connections>
  </ssd:System>{UNITS}
  <ssd:DefaultExperiment startTime="0.0" stopTime="{stop!r}">
    <ssd:Annotations>
      <ssc:Annotation type="org.slfm-cosim">
        <slfm:Experiment xmlns:slfm="urn:slfm-cosim" stepSize="0.001"/>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"""


MAPPING = f"""<?xml version="1.0" encoding="UTF-8"?>
<ssm:ParameterMapping {NS} version="1.0">
  <ssm:MappingEntry source="inertia_g_m2" target="J_t"><ssc:LinearTransformation factor="0.001"/></ssm:MappingEntry>
  <ssm:MappingEntry source="limit" target="tau_max"/>
</ssm:ParameterMapping>
"""
LINK_VALUES = {"inertia_g_m2": 150.0, "limit": 0.05, "tau": 0.03}
RIG_VALUES = {"K_s": 1.1}


def lowered_ssd(stop: float = 2.0) -> str:
    """The same system as hand_ssd, flat and written out: what a tool without nested systems, unit
    conversions and parameter mappings (Ecos) can run."""
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription {NS} version="1.0" name="lowered">
  <ssd:System name="bench">
    <ssd:Elements>
      <ssd:Component name="link" type="application/x-fmu-sharedlibrary" source="resources/link.fmu">
        <ssd:Connectors>{LINK_CONNECTORS}
        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding source="resources/link_flat.ssv"/></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="drive_rig" type="application/x-fmu-sharedlibrary" source="resources/rig.fmu">
        <ssd:Connectors>{RIG_CONNECTORS}
        </ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding source="resources/rig.ssv"/></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="link" startConnector="tau_cmd" endElement="drive_rig" endConnector="tau_d">
        <ssc:LinearTransformation factor="0.5"/>
      </ssd:Connection>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0.0" stopTime="{stop!r}"/>
</ssd:SystemStructureDescription>
"""


def write_package(out: Path, ssd: str, extra: dict[str, str] | None = None) -> Path:
    """An .ssp with the given SystemStructure.ssd, both FMUs and the parameter files."""
    files = {
        "resources/link.ssv": parameter_set("hand", LINK_VALUES),
        "resources/link.ssm": MAPPING,
        "resources/rig.ssv": parameter_set("hand", RIG_VALUES),
        "resources/link_flat.ssv": parameter_set("hand", {"J_t": 0.15, "tau_max": 0.05, "tau": 0.03}),
        **(extra or {}),
    }
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("SystemStructure.ssd", ssd)
        zf.write(ensure_fmu(2), "resources/link.fmu")
        zf.write(ensure_builtin("QuanserRFL"), "resources/rig.fmu")
        for name, text in files.items():
            zf.writestr(name, text)
    return out
