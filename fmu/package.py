#!/usr/bin/env python3
"""Package an FMI 2.0 Co-Simulation FMU of this repository.

`--model tethernet` (the plant, default): target/fmu/tethernet.fmu with
  modelDescription.xml            (modelDescription/modelDescription.xml)
  binaries/linux64/tethernet.so   (target/release/libtethernet.so, debug info stripped)
  resources/scenes/*.toml         (src/scene/presets/)
  documentation/index.html, variables.html (fmu/documentation/)
`--model tethernet_gnc` (the GNC controller): target/fmu/tethernet_gnc.fmu with
  modelDescription.xml, binaries/linux64/tethernet_gnc.so, documentation/
  from examples/gnc/ and target/release/libtethernet_gnc.so.
Run after `cargo build --release --workspace`. Before zipping, the
committed XML and variable list are checked against a fresh generation from
the model's variable table; `--no-check` skips that.
Exits non-zero with a message when an input is missing or stale.
"""

import argparse
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def fail(msg: str) -> None:
    print(f"package.py: {msg}", file=sys.stderr)
    sys.exit(1)


# what each FMU is made of: library, XML, documentation, resources, and the
# command that regenerates (with --check: checks) the generated files
MODELS = {
    "tethernet": {
        "so": ROOT / "target" / "release" / "libtethernet.so",
        "xml": ROOT / "modelDescription" / "modelDescription.xml",
        "docs": ROOT / "fmu" / "documentation",
        "resources": {"scenes": sorted((ROOT / "src" / "scene" / "presets").glob("*.toml"))},
        "gen": ["cargo", "run", "--quiet", "--release", "--example", "gen_model_description"],
    },
    "tethernet_gnc": {
        "so": ROOT / "target" / "release" / "libtethernet_gnc.so",
        "xml": ROOT / "examples" / "gnc" / "modelDescription.xml",
        "docs": ROOT / "examples" / "gnc" / "documentation",
        "resources": {},
        "gen": ["cargo", "run", "--quiet", "--release", "-p", "tethernet-gnc", "--example", "gen_description"],
    },
}


def generation_date() -> str:
    """When the FMU was generated, as xs:dateTime in UTC: $SOURCE_DATE_EPOCH
    when set (reproducible builds), else the last commit's date, else now."""
    import datetime
    import os

    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch is None:
        r = subprocess.run(["git", "log", "-1", "--format=%ct"], cwd=ROOT, capture_output=True, text=True)
        epoch = r.stdout.strip() if r.returncode == 0 and r.stdout.strip() else None
    t = datetime.datetime.fromtimestamp(int(epoch), datetime.timezone.utc) if epoch else datetime.datetime.now(datetime.timezone.utc)
    return t.strftime("%Y-%m-%dT%H:%M:%SZ")


def dated(xml: Path) -> bytes:
    """The committed XML (date-free, so it can be checked against the table)
    with generationDateAndTime after generationTool."""
    text = xml.read_text(encoding="utf-8")
    key = 'generationTool="'
    at = text.index(key)
    end = text.index('"', at + len(key)) + 1
    return (text[:end] + f' generationDateAndTime="{generation_date()}"' + text[end:]).encode("utf-8")


def shipped(so: Path, work: Path) -> Path:
    """The library without its debug information (target/release keeps it
    for profilers): `strip --strip-debug`, or the library as built when no
    strip is on the PATH."""
    strip = shutil.which("strip")
    if strip is None:
        print(f"package.py: no `strip` on the PATH: {so.name} ships with its debug information", file=sys.stderr)
        return so
    out = work / so.name
    r = subprocess.run([strip, "--strip-debug", "-o", str(out), str(so)])
    if r.returncode != 0:
        fail(f"`strip --strip-debug {so}` failed")
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", choices=sorted(MODELS), default="tethernet", help="which FMU")
    ap.add_argument("--no-check", action="store_true", help="skip the staleness check of the generated files")
    ap.add_argument("--out", type=Path, help="output path (default target/fmu/MODEL.fmu)")
    ap.add_argument("--lib-dir", type=Path, help="where the built library is (default target/release; make fmu passes the GLIBC 2.17 build)")
    args = ap.parse_args()
    m = MODELS[args.model]
    out = args.out or ROOT / "target" / "fmu" / f"{args.model}.fmu"
    so, xml = m["so"], m["xml"]
    if args.lib_dir is not None:
        so = args.lib_dir / so.name
    docs = [m["docs"] / "index.html", m["docs"] / "variables.html"]
    gen = " ".join(m["gen"])

    if not so.is_file():
        fail(f"{so} is missing: run `cargo build --release --workspace` first")
    if not xml.is_file():
        fail(f"{xml} is missing: run `{gen}`")
    for d in docs:
        if not d.is_file():
            fail(f"{d} is missing: run `{gen}`")
    if args.model == "tethernet" and not m["resources"]["scenes"]:
        fail("no scene presets in src/scene/presets/")
    if not args.no_check:
        r = subprocess.run(m["gen"] + ["--", "--check"], cwd=ROOT)
        if r.returncode != 0:
            fail(f"{xml.relative_to(ROOT)} or the documentation is stale (or `{gen} -- --check` failed): run `{gen}`")

    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".fmu.tmp")
    with tempfile.TemporaryDirectory() as work, zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml", dated(xml))
        z.write(shipped(so, Path(work)), f"binaries/linux64/{args.model}.so")
        for folder, files in m["resources"].items():
            for f in files:
                z.write(f, f"resources/{folder}/{f.name}")
        for d in docs:
            z.write(d, f"documentation/{d.name}")
    tmp.replace(out)
    print(f"wrote {out.relative_to(ROOT) if out.is_relative_to(ROOT) else out}")


if __name__ == "__main__":
    main()
