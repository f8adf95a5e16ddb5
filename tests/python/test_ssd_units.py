"""Units across the landing system: every SSD connection joins two variables of the same unit.

The unit of a connection end is the unit of its FMU variable in the checked-in model description
(modelDescription/<id>.xml, <id> the FMU named by the component's source), or the unit the SSD
connector declares (`ssc:Real unit`, defined in the SSD's `ssd:Units`; it must then agree with the
variable's). Two units are the same when their SI base-unit exponents, factor and offset agree (the
UnitDefinitions / `ssc:BaseUnit`), so `N/(m/s)` and `N.s/m` would match; the master converts no
units, so `km` and `m` do not. Besides, every unit has one spelling project-wide: no two names with
one definition, and a name means the same in every model description.
"""
import pathlib
import zipfile

import pytest
from lxml import etree

from conftest import ROOT

MD_DIR = ROOT / "modelDescription"
SSD = ROOT / "fmus" / "landing" / "SystemStructure.ssd"
SSP = ROOT / "fmus" / "Landing.ssp"
NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
      "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon"}
BASE = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")


def definition(base_unit):
    """(exponents, factor, offset) of a <BaseUnit> (FMI) or <ssc:BaseUnit> (SSP) element, or None."""
    if base_unit is None:
        return None
    return (tuple(int(base_unit.get(k, "0")) for k in BASE), float(base_unit.get("factor", "1")),
            float(base_unit.get("offset", "0")))


def model_description(fmu_id):
    """Unit definitions (name -> definition) and Real variables (name -> unit name) of one FMU."""
    root = etree.parse(str(MD_DIR / f"{fmu_id}.xml")).getroot()
    units = {u.get("name"): definition(u.find("BaseUnit")) for u in root.iterfind("UnitDefinitions/Unit")}
    types = {t.get("name"): t.find("Real").get("unit") for t in root.iterfind("TypeDefinitions/SimpleType")
             if t.find("Real") is not None}
    reals = {}
    for sv in root.iterfind("ModelVariables/ScalarVariable"):
        r = sv.find("Real")
        if r is not None:
            reals[sv.get("name")] = r.get("unit") or types.get(r.get("declaredType"))
    return units, reals


def same_unit(a, b):
    """Same unit: both defined and equal definitions (exponents, factor, offset)."""
    return a is not None and b is not None and a == b


def ssd_roots():
    """The repository's SSD and the one packaged in fmus/Landing.ssp."""
    if not SSP.exists():
        pytest.fail(f"{SSP} is missing: run scripts/package first (scripts/test does)")
    with zipfile.ZipFile(SSP) as z:
        packaged = etree.fromstring(z.read("SystemStructure.ssd"))
    return {"fmus/landing/SystemStructure.ssd": etree.parse(str(SSD)).getroot(),
            "fmus/Landing.ssp:SystemStructure.ssd": packaged}


def connection_units(root):
    """For each Real connection: (label, (start unit name, definition), (end unit name, definition)),
    and the problems of connector units declared in the SSD."""
    ssd_units = {u.get("name"): definition(u.find("ssc:BaseUnit", NS))
                 for u in root.iterfind("ssd:Units/ssc:Unit", NS)}
    comps = {}
    problems = []
    for c in root.iterfind("ssd:System/ssd:Elements/ssd:Component", NS):
        fmu_id = pathlib.PurePosixPath(c.get("source")).stem
        units, reals = model_description(fmu_id)
        ends = {}
        for name, unit in reals.items():
            ends[name] = (unit, units.get(unit))
        for k in c.iterfind("ssd:Connectors/ssd:Connector", NS):
            r = k.find("ssc:Real", NS)
            if r is None or r.get("unit") is None:
                continue
            label = f"{c.get('name')}.{k.get('name')}"
            declared = r.get("unit")
            if declared not in ssd_units:
                problems.append(f"{label}: unit {declared!r} is not defined in the SSD's ssd:Units")
                continue
            var = ends.get(k.get("name"))
            if var is not None and var[0] is not None and not same_unit(var[1], ssd_units[declared]):
                problems.append(f"{label}: the SSD says {declared!r}, the FMU variable {var[0]!r}")
            ends[k.get("name")] = (declared, ssd_units[declared])
        comps[c.get("name")] = ends
    out = []
    for con in root.iterfind("ssd:System/ssd:Connections/ssd:Connection", NS):
        a = comps[con.get("startElement")].get(con.get("startConnector"))
        b = comps[con.get("endElement")].get(con.get("endConnector"))
        if a is None and b is None:
            continue  # not Real: Boolean and Integer variables have no unit
        label = (f"{con.get('startElement')}.{con.get('startConnector')} -> "
                 f"{con.get('endElement')}.{con.get('endConnector')}")
        out.append((label, a, b))
    return out, problems


@pytest.mark.parametrize("which", ["fmus/landing/SystemStructure.ssd", "fmus/Landing.ssp:SystemStructure.ssd"])
def test_every_connection_joins_one_unit(which):
    root = ssd_roots()[which]
    conns, problems = connection_units(root)
    # Not vacuous: every connection the SSD declares Real is looked up in the model descriptions.
    real = {(c.getparent().getparent().get("name"), c.get("name"))
            for c in root.iterfind(".//ssd:Component/ssd:Connectors/ssd:Connector[ssc:Real]", NS)}
    n_real = sum((con.get("startElement"), con.get("startConnector")) in real
                 for con in root.iterfind(".//ssd:Connection", NS))
    assert n_real > 0 and len(conns) == n_real, (len(conns), n_real)
    bad = []
    for label, a, b in conns:
        if a is None or b is None:
            bad.append(f"{label}: one end is Real, the other is not")
        elif a[1] is None or b[1] is None:
            bad.append(f"{label}: unit {a[0]!r} or {b[0]!r} has no SI base-unit definition")
        elif not same_unit(a[1], b[1]):
            bad.append(f"{label}: {a[0]!r} to {b[0]!r}")
    assert problems + bad == [], f"{which}: units differ on {len(bad)} connections:\n" + "\n".join(problems + bad)


def test_one_spelling_per_unit_project_wide():
    defs = {}
    for md in sorted(MD_DIR.glob("*.xml")):
        units, _ = model_description(md.stem)
        for name, d in units.items():
            assert d is not None, f"{md.name}: unit {name!r} has no BaseUnit"
            assert defs.setdefault(name, d) == d, f"unit {name!r} is defined two ways ({md.name})"
    assert len(defs) > 10, defs
    by_def = {}
    for name, d in defs.items():
        by_def.setdefault(d, []).append(name)
    twice = [names for names in by_def.values() if len(names) > 1]
    assert twice == [], f"one unit, several names: {twice}"


def test_units_compare_by_definition_not_by_name():
    ns_per_m = definition(etree.fromstring('<BaseUnit kg="1" s="-1"/>'))
    assert same_unit(ns_per_m, definition(etree.fromstring('<BaseUnit s="-1" kg="1" factor="1"/>')))
    assert not same_unit(definition(etree.fromstring('<BaseUnit m="1"/>')),
                         definition(etree.fromstring('<BaseUnit m="1" factor="1000"/>')))
    assert not same_unit(ns_per_m, definition(etree.fromstring('<BaseUnit kg="1" m="1" s="-2"/>')))
    assert not same_unit(definition(etree.fromstring("<BaseUnit/>")), None)
