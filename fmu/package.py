#!/usr/bin/env python3
"""Package the FMI 2.0 Co-Simulation FMU: target/fmu/tethernet.fmu.

Run after `cargo build --release`. The archive holds
  modelDescription.xml            (modelDescription/modelDescription.xml)
  binaries/linux64/tethernet.so   (target/release/libtethernet.so)
  resources/scenes/*.toml         (src/scene/presets/)
  documentation/index.html, variables.html (fmu/documentation/)
Before zipping, the committed XML and variables.html are checked against a
fresh generation from the variable table (`cargo run --release --example
gen_model_description -- --check`); `--no-check` skips that.
Exits non-zero with a message when an input is missing or stale.
"""

import argparse
import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def fail(msg: str) -> None:
    print(f"package.py: {msg}", file=sys.stderr)
    sys.exit(1)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-check", action="store_true", help="skip the staleness check of the generated files")
    ap.add_argument("--out", type=Path, default=ROOT / "target" / "fmu" / "tethernet.fmu", help="output path")
    args = ap.parse_args()

    so = ROOT / "target" / "release" / "libtethernet.so"
    xml = ROOT / "modelDescription" / "modelDescription.xml"
    doc_dir = ROOT / "fmu" / "documentation"
    docs = [doc_dir / "index.html", doc_dir / "variables.html"]
    scenes = sorted((ROOT / "src" / "scene" / "presets").glob("*.toml"))

    if not so.is_file():
        fail(f"{so} is missing: run `cargo build --release` first")
    if not xml.is_file():
        fail(f"{xml} is missing: run `cargo run --release --example gen_model_description`")
    for d in docs:
        if not d.is_file():
            fail(f"{d} is missing: run `cargo run --release --example gen_model_description`")
    if not scenes:
        fail("no scene presets in src/scene/presets/")
    if not args.no_check:
        cmd = ["cargo", "run", "--quiet", "--release", "--example", "gen_model_description", "--", "--check"]
        r = subprocess.run(cmd, cwd=ROOT)
        if r.returncode != 0:
            fail(f"{xml.relative_to(ROOT)} or the documentation is stale (or `{' '.join(cmd)}` failed): regenerate them")

    args.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.out.with_suffix(".fmu.tmp")
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as z:
        z.write(xml, "modelDescription.xml")
        z.write(so, "binaries/linux64/tethernet.so")
        for s in scenes:
            z.write(s, f"resources/scenes/{s.name}")
        for d in docs:
            z.write(d, f"documentation/{d.name}")
    tmp.replace(args.out)
    print(f"wrote {args.out.relative_to(ROOT) if args.out.is_relative_to(ROOT) else args.out}")


if __name__ == "__main__":
    main()
