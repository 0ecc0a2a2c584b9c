#!/usr/bin/env bash
# The project's full test: Rust formatting, lints and tests, the FMU build, and the fmpy
# test suite against the built FMU. Needs Rust (cargo, rustfmt, clippy) and Python 3.11 + pip.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

step() { printf '\n==> %s\n' "$*"; }

step "Python environment"
bash scripts/venv.sh

# rustfmt and clippy are rustup components that a minimal toolchain may lack.
ensure_component() { # $1: cargo subcommand, $2: rustup component
    if ! cargo "$1" --version >/dev/null 2>&1 && command -v rustup >/dev/null 2>&1; then
        step "rustup component add $2"
        rustup component add "$2"
    fi
}
ensure_component fmt rustfmt
ensure_component clippy clippy

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy"
cargo clippy --workspace --all-targets -- -D warnings

step "cargo test"
cargo test --workspace --release

step "build the FMU"
cargo run --release -p fmu-build

step "second importer (the built FMUs through dlopen, against the models run directly)"
HHT_FMU="${HHT_FMU:-$root/target/fmu/HeavyHaulTrain.fmu}" HHT_REQUIRE_FMU=1 \
    cargo test --release --test second_importer -- --ignored

step "pytest (fmpy against target/fmu/HeavyHaulTrain.fmu)"
HHT_FMU="${HHT_FMU:-$root/target/fmu/HeavyHaulTrain.fmu}" .venv/bin/python -m pytest -q tests/python
