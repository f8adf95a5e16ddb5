"""Every SSP file of the repository reads in every tool: each .ssd and .ssv (in the repository and
inside the packaged fmus/Landing.ssp) is well-formed XML, valid against the SSP 1.0 schemas that FMPy
ships (fmpy/ssp/schema/*.xsd, checked with lxml), and read by FMPy's own readers (read_ssd, read_ssv,
which validate too)."""
import io
import pathlib
import posixpath
import zipfile

import fmpy.ssp.ssd as fmpy_ssd
import pytest
from lxml import etree

from conftest import ROOT

SCHEMA_DIR = pathlib.Path(fmpy_ssd.__file__).parent / "schema"
SCHEMAS = {".ssd": "SystemStructureDescription.xsd", ".ssv": "SystemStructureParameterValues.xsd"}
SKIP_DIRS = {".git", ".venv", "target", "out"}
SSP = ROOT / "fmus" / "Landing.ssp"
SSD_NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}


def repo_files():
    """Every .ssd and .ssv below the repository root (build output and the venv left out)."""
    found = []
    for p in sorted(ROOT.rglob("*")):
        rel = p.relative_to(ROOT)
        if rel.parts[0] in SKIP_DIRS or p.suffix not in SCHEMAS or not p.is_file():
            continue
        found.append(rel.as_posix())
    return found


REPO_FILES = repo_files()


def packaged():
    if not SSP.exists():
        pytest.fail(f"{SSP} is missing: run scripts/package first (scripts/test does)")
    return zipfile.ZipFile(SSP)


def schema(suffix):
    return etree.XMLSchema(file=str(SCHEMA_DIR / SCHEMAS[suffix]))


def assert_valid(data, suffix, label):
    try:
        tree = etree.parse(io.BytesIO(data))
    except etree.XMLSyntaxError as e:
        pytest.fail(f"{label} is not well-formed XML: {e}")
    s = schema(suffix)
    errors = [f"line {e.line}: {e.message}" for e in s.error_log] if not s.validate(tree) else []
    assert errors == [], f"{label} is not valid against {SCHEMAS[suffix]}:\n" + "\n".join(errors)
    return tree


def test_the_file_list_holds_the_landing_system():
    # Not vacuous: the landing system and its parameter sets are among the files checked.
    for f in ["fmus/landing/SystemStructure.ssd", "fmus/landing/fig9.ssv", "fmus/landing/fig11.ssv",
              "fmus/landing/robust.ssv"]:
        assert f in REPO_FILES, REPO_FILES


@pytest.mark.parametrize("rel", REPO_FILES)
def test_repository_file_is_schema_valid(rel):
    p = ROOT / rel
    assert_valid(p.read_bytes(), p.suffix, rel)


@pytest.mark.parametrize("rel", [f for f in REPO_FILES if f.endswith(".ssv")])
def test_fmpy_reads_repository_ssv(rel):
    ps = fmpy_ssd.read_ssv(str(ROOT / rel))
    assert ps.parameters, f"{rel}: FMPy read no parameter"


def zipped_ssd(ssd_path, tmp_path):
    """An .ssp holding `ssd_path` as SystemStructure.ssd and the parameter sets it names (FMPy's
    read_ssd reads only from a zip). A source is relative to the SSD; the master's test data are kept
    flat next to their SSD (the tests copy them under resources/), so the file name is tried there."""
    text = ssd_path.read_bytes()
    out = tmp_path / "system.ssp"
    with zipfile.ZipFile(out, "w") as z:
        z.writestr("SystemStructure.ssd", text)
        for b in etree.fromstring(text).iterfind(".//ssd:ParameterBinding[@source]", SSD_NS):
            src = b.get("source")
            candidates = [ssd_path.parent / src, ssd_path.parent / posixpath.basename(src)]
            found = [c for c in candidates if c.is_file()]
            assert found, f"{ssd_path}: the parameter set source={src!r} is not in the repository"
            z.write(found[0], src)
    return out


@pytest.mark.parametrize("rel", [f for f in REPO_FILES if f.endswith(".ssd")])
def test_fmpy_reads_repository_ssd(rel, tmp_path):
    ssd = fmpy_ssd.read_ssd(str(zipped_ssd(ROOT / rel, tmp_path)))
    names = [e.name for e in ssd.system.elements]
    assert names, f"{rel}: FMPy read no component"
    # FMPy read the whole system: as many connections as the file has.
    n = len(etree.parse(str(ROOT / rel)).findall(".//ssd:Connection", SSD_NS))
    assert len(ssd.system.connections) == n


def test_packaged_files_are_schema_valid_and_read_by_fmpy():
    with packaged() as z:
        members = [m for m in z.namelist() if posixpath.splitext(m)[1] in SCHEMAS]
        assert "SystemStructure.ssd" in members, members
        ssvs = [m for m in members if m.endswith(".ssv")]
        # Every parameter set of fmus/landing is packaged (scripts/package puts them under resources/).
        want = sorted(f"resources/{posixpath.basename(f)}" for f in REPO_FILES
                      if f.startswith("fmus/landing/") and f.endswith(".ssv"))
        assert sorted(ssvs) == want
        for m in members:
            assert_valid(z.read(m), posixpath.splitext(m)[1], f"{SSP.name}:{m}")
    ssd = fmpy_ssd.read_ssd(str(SSP))
    assert {e.name for e in ssd.system.elements} == {"aircraft", "ugv", "link_ag", "link_ga", "tdpa_a", "tdpa_g"}
    for m in ssvs:
        assert fmpy_ssd.read_ssv(str(SSP), resource=m).parameters, m
