"""The packaged Linux libraries are portable: no symbol needs a glibc newer than 2.17.

scripts/package links them with cargo-zigbuild against the glibc 2.17 symbol versions; this checks the
result in every packaged .fmu, with objdump (binutils, installed by scripts/setup).
"""
import re
import subprocess
import zipfile

from conftest import fmu_ids, fmu_path

GLIBC_MAX = (2, 17)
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
