"""The FMU passes fmpy's validation (modelDescription schema, names,
ModelStructure, start values, causality/variability, units), as a library
call and through the `fmpy validate` command line."""

import subprocess
import sys

from fmpy.validation import validate_fmu


def test_validate_fmu_finds_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_fmpy_validate_cli_prints_no_problem(fmu_path):
    p = subprocess.run(
        [sys.executable, "-m", "fmpy", "validate", fmu_path], capture_output=True, text=True, timeout=120
    )
    print(p.stdout, p.stderr)
    assert p.returncode == 0, p.stdout + p.stderr
    assert p.stdout.strip() == "No problems found."


def test_model_description_offers_the_contract_variables(model_description):
    names = {v.name: v for v in model_description.modelVariables}
    inputs = ["thrust"] + [f"rcs.force[{i}]" for i in (1, 2, 3)] + [f"control.torque[{i}]" for i in (1, 2, 3)]
    inputs += [f"winch[{k}].reeled" for k in range(1, 9)]
    outputs = ["tether.tension", "tether.tension_max", "net.tension_max", "rel.distance", "contact.count"]
    outputs += [f"rel.r_lvlh[{i}]" for i in (1, 2, 3)] + [f"rel.v_lvlh[{i}]" for i in (1, 2, 3)]
    outputs += [f"chaser.q.{c}" for c in "xyzw"] + [f"target.q.{c}" for c in "xyzw"]
    outputs += [f"bullet[{k}].r_lvlh[{i}]" for k in range(1, 9) for i in (1, 2, 3)]
    outputs += ["contact.impact", "work.rhs_evals"]
    outputs += [f"energy.{e}" for e in ("kinetic", "elastic", "potential", "dissipated", "external_work")]
    for n in inputs:
        assert names[n].causality == "input", n
    for n in outputs:
        assert names[n].causality == "output", n
    assert names["contact.count"].type == "Integer"
    assert names["contact.impact"].type == "Boolean"
    assert names["scene"].type == "String" and names["scene"].causality == "parameter"
    assert names["scene"].start == "iod"
    assert names["solver.method"].type == "Enumeration"


def elf_section_names(data: bytes) -> list[str]:
    """Section names of an ELF64 little-endian image (the section header table and its string table)."""
    import struct

    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, "ELF64 LE"
    shoff = struct.unpack_from("<Q", data, 0x28)[0]
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    def header(k):
        name, _type, _flags, _addr, offset, size = struct.unpack_from("<IIQQQQ", data, shoff + k * shentsize)
        return name, offset, size
    _, str_off, str_size = header(shstrndx)
    table = data[str_off : str_off + str_size]
    names = []
    for k in range(shnum):
        n = header(k)[0]
        names.append(table[n : table.index(b"\0", n)].decode())
    return names


def test_the_shipped_library_carries_no_debug_information(fmu_path):
    import zipfile

    with zipfile.ZipFile(fmu_path) as z:
        lib = z.read("binaries/linux64/tethernet.so")
    names = elf_section_names(lib)
    assert ".text" in names and ".dynsym" in names, names
    debug = [n for n in names if n.startswith(".debug")]
    print(f"shipped library: {len(lib) / 1e6:.1f} MB, sections {len(names)}, debug {debug}")
    assert debug == [], debug


def test_the_packaged_description_says_when_it_was_generated(fmu_path, model_description):
    # the committed XML is date-free (checked against the table); the FMU's copy
    # carries the last commit's date (or $SOURCE_DATE_EPOCH) in UTC
    import datetime

    stamp = model_description.generationDateAndTime
    assert stamp and stamp.endswith("Z"), stamp
    when = datetime.datetime.strptime(stamp, "%Y-%m-%dT%H:%M:%SZ")
    assert datetime.datetime(2020, 1, 1) < when < datetime.datetime(2100, 1, 1), when


def test_the_shipped_libraries_run_on_glibc_2_17(fmu_path):
    # the highest GLIBC symbol version the libraries need (their .dynstr
    # names each): built with cargo zigbuild against 2.17, not the build
    # machine's glibc
    import re
    import zipfile

    from conftest import ROOT

    for fmu, lib in ((fmu_path, "binaries/linux64/tethernet.so"), (str(ROOT / "target" / "fmu" / "tethernet_gnc.fmu"), "binaries/linux64/tethernet_gnc.so")):
        with zipfile.ZipFile(fmu) as z:
            data = z.read(lib)
        versions = {tuple(int(x) for x in m.groups()) for m in re.finditer(rb"GLIBC_(\d+)\.(\d+)", data)}
        print(f"{lib}: needs GLIBC up to {max(versions)}")
        assert versions and max(versions) <= (2, 17), sorted(versions)
