# Host-side entry points: `make demo` and `make test` on a fresh machine.
# Needs cargo (Rust 1.95) and python3 (3.11) with venv; PyPI reachable.

PYTHON ?= python3
VENV := .venv
VPY := $(VENV)/bin/python
REQS := tests/python/requirements.txt
STAMP := $(VENV)/.installed
FMU := target/fmu/tethernet.fmu
# towing time of the demo [s]: the paper's 400 s (the capture and tow about half a minute wall on one
# core, the tow under the implicit scheme; the animation about 45 s more)
DEMO_TOW_S ?= 400

.PHONY: venv fmu demo demo-deorbit campaign fuzz test rust-test python-test examples clean-out bench bench-contact

venv: $(STAMP)

# re-installs only when the pinned requirements change
$(STAMP): $(REQS)
	test -x $(VPY) || $(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install --disable-pip-version-check -q -r $(REQS)
	touch $@

# the FMUs' libraries are linked by zig (pinned ziglang in the venv, pinned
# cargo-zigbuild in .tools) against glibc 2.17, so they load on older Linux
TOOLS := .tools
ZIGBUILD := $(TOOLS)/bin/cargo-zigbuild
ZIG_TARGET := x86_64-unknown-linux-gnu.2.17
ZIG_LIBS := target/x86_64-unknown-linux-gnu/release

$(ZIGBUILD):
	cargo install cargo-zigbuild --locked --version 0.25.0 --root $(TOOLS)

fmu: venv $(ZIGBUILD)
	cargo build --release --workspace
	PATH="$(abspath $(TOOLS)/bin):$(abspath $(VENV)/bin):$$PATH" cargo zigbuild --release --target $(ZIG_TARGET) -p tethernet -p tethernet-gnc --lib
	$(PYTHON) fmu/package.py --lib-dir $(ZIG_LIBS)
	$(PYTHON) fmu/package.py --model tethernet_gnc --lib-dir $(ZIG_LIBS)

# the paper's IOD capture + 400 s tow and the fixed-point comparison: plots,
# the ParaView series out/iod_series/ and the animation out/iod_capture.gif
demo: fmu venv
	$(VPY) examples/iod_capture.py $(DEMO_TOW_S)

# the paper's section 4.1 through libcosim: 1300 s burn under the GNC FMU,
# coast to 120 km, the same burn without recovery; then fixed point against
# the net link in a 300 s burn (about 75 s wall); figures and plots in out/
demo-deorbit: fmu venv
	$(VPY) examples/deorbit_figures.py
	$(VPY) examples/deorbit_link.py

# the IOD capture envelope on a Dask LocalCluster of 2 workers (36 runs,
# about 1.5 min): Parquet results and heat maps in out/
campaign: fmu venv
	$(VPY) examples/campaign.py examples/campaigns/iod_envelope.toml

rust-test:
	cargo fmt --all --check
	cargo clippy --workspace --all-targets -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --document-private-items --quiet
	cargo test --release --workspace

python-test: fmu venv
	$(VPY) -m pytest tests/python -q

examples: fmu venv
	$(VPY) examples/closed_loop.py

# each stage timed, so a slow one shows in CI's log
test:
	@set -e; for t in rust-test python-test examples; do \
	  s=$$(date +%s); $(MAKE) --no-print-directory $$t; \
	  echo "make test: stage $$t took $$(( $$(date +%s) - s )) s"; done

# the property tests at length: 20,000 scene mutations and random scene documents, 2,000 FMI call sequences
fuzz:
	TETHERNET_FUZZ_ROUNDS=20000 cargo test --release --test scene_errors random_
	TETHERNET_FUZZ_SEEDS=2000 cargo test --release --test fmi_abi random_call_sequences

clean-out:
	rm -rf out

# work-precision figure of the deploy preset (prints the table, writes out/work_precision.{csv,png})
bench: venv
	cargo run --release --example bench_deploy -- --csv out/work_precision.csv
	$(VPY) examples/plot_work_precision.py out/work_precision.csv

# work-precision of the IOD capture by ensembles (6 runs per setting, a 10 s
# tow; about 3.5 minutes on both cores): out/iod_precision.{csv,png}
bench-contact: venv
	cargo run --release --example bench_iod_precision -- --runs 6 --tow 10 --csv out/iod_precision.csv
	$(VPY) examples/plot_iod_precision.py out/iod_precision.csv
