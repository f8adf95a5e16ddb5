"""Portable binaries: no packaged Linux library needs a glibc newer than 2.17, and libraries of other
platforms built elsewhere merge into the same .fmu.

scripts/package links the libraries with cargo-zigbuild against the glibc 2.17 symbol versions; this
checks the result in every packaged .fmu, with objdump (binutils, installed by scripts/setup).
"""
import os
import pathlib
import re
import subprocess
import zipfile

import fmpy
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import ROOT, fmu_ids, fmu_path

GLIBC_MAX = (2, 17)
# Where scripts/package builds the libraries and the package tools (cargo-zigbuild's target folder).
ZIG_RELEASE = pathlib.Path(os.environ.get("CARGO_TARGET_DIR") or ROOT / "target") / "x86_64-unknown-linux-gnu" / "release"
# A dynamic-symbol line of `objdump -T`: "... (GLIBC_2.2.5) exp" for an import, "GLIBC_2.2.5 exp" otherwise.
SYMBOL_VERSION = re.compile(r"\(?GLIBC_(\d+(?:\.\d+)*)\)?\s+(\S+)\s*$")


def glibc_versions(so_path):
    """(symbol, version tuple) of every dynamic symbol of the library bound to a GLIBC_x.y version."""
    out = subprocess.run(["objdump", "-T", str(so_path)], check=True, capture_output=True, text=True).stdout
    found = []
    for line in out.splitlines():
        m = SYMBOL_VERSION.search(line)
        if m:
            found.append((m.group(2), tuple(int(x) for x in m.group(1).split("."))))
    return found


def test_the_parser_reads_objdump_lines():
    assert SYMBOL_VERSION.search("0000000000000000      DF *UND*\t0000000000000000 (GLIBC_2.2.5) exp").groups() == (
        "2.2.5", "exp")
    assert SYMBOL_VERSION.search("0000000000000000      DF *UND*\t0000000000000000 (GLIBC_2.35)  hypot").groups() == (
        "2.35", "hypot")
    assert SYMBOL_VERSION.search("0000000000000000      DF *UND*\t0000000000000000  Base        fmi2DoStep") is None


def test_no_packaged_library_needs_glibc_above_2_17(tmp_path):
    offending, checked = [], []
    for fmu_id in fmu_ids():
        fmu = fmu_path(fmu_id)
        with zipfile.ZipFile(fmu) as z:
            libs = [n for n in z.namelist() if re.fullmatch(r"binaries/[^/]+/[^/]+\.so", n)]
            assert f"binaries/linux64/{fmu_id}.so" in libs, f"{fmu.name} has no binaries/linux64/{fmu_id}.so"
            for name in libs:
                so = tmp_path / fmu_id / name
                so.parent.mkdir(parents=True, exist_ok=True)
                so.write_bytes(z.read(name))
                versions = glibc_versions(so)
                # Every Rust library imports from libc (memcpy, malloc, ...): none found means a bad parse.
                assert versions, f"{fmu.name}:{name}: objdump -T shows no GLIBC-versioned symbol"
                checked.append(name)
                offending += [f"{fmu.name}:{name}: {sym} needs GLIBC_{'.'.join(map(str, v))}"
                              for sym, v in versions if v > GLIBC_MAX]
    assert checked
    assert not offending, "symbols newer than glibc 2.17:\n" + "\n".join(offending)


def test_package_merges_a_win64_library_built_elsewhere(tmp_path):
    """The package tool (what scripts/package --binaries DIR runs) adds DIR/binaries/win64/Channel.dll."""
    tool = ZIG_RELEASE / "channel-fmu"
    if not tool.exists():
        pytest.fail(f"{tool} is missing: run scripts/package first (scripts/test does)")
    with zipfile.ZipFile(fmu_path("Channel")) as z:
        so = z.read("binaries/linux64/Channel.so")
    lib = tmp_path / "Channel.so"
    lib.write_bytes(so)
    dll = tmp_path / "other" / "binaries" / "win64" / "Channel.dll"
    dll.parent.mkdir(parents=True)
    dll.write_bytes(b"MZ not a real library")
    out = tmp_path / "Channel.fmu"
    subprocess.run([str(tool), "package", "--lib", str(lib), "--out", str(out), "--binaries", str(tmp_path / "other")],
                   check=True, capture_output=True)
    with zipfile.ZipFile(out) as z:
        names = z.namelist()
        assert names == ["modelDescription.xml", "binaries/linux64/Channel.so", "binaries/win64/Channel.dll",
                         "documentation/index.html", "documentation/LICENSE-MIT.txt",
                         "documentation/LICENSE-APACHE.txt"]
        assert z.read("binaries/linux64/Channel.so") == so
        assert z.read("binaries/win64/Channel.dll") == dll.read_bytes()
    assert sorted(fmpy.supported_platforms(str(out))) == ["linux64", "win64"]
    md = read_model_description(str(out))
    assert md.coSimulation.modelIdentifier == "Channel"
    # The linux64 library of the merged .fmu still runs here.
    res = simulate_fmu(str(out), start_values={"delay": 0.5}, stop_time=1.0)
    assert res["time"][-1] == 1.0
