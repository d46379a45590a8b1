#!/usr/bin/env bash
# Redraws the pictures README shows, from the program of this checkout:
#   docs/img/make.sh            (about 10 s on two cores)
# Run it after a change to the figures or the numerics, and commit the result.
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release --quiet
bin=target/release/plate-impact
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" run --compare-rigid --plot "$tmp/run" > /dev/null
cp "$tmp/run/force.svg" docs/img/force.svg
"$bin" run --modes 2 --separation brillouin-villat --compare-separation --plot "$tmp/bv" > /dev/null
cp "$tmp/bv/force.svg" docs/img/bv-force.svg
"$bin" sweep aluminium-panel --quiet --out-dir "$tmp/maps" > /dev/null
cp "$tmp/maps/aluminium-panel.svg" docs/img/aluminium-panel.svg
"$bin" sweep thickness-steel --quiet --out-dir "$tmp/maps" > /dev/null
cp "$tmp/maps/thickness-steel.stress_to_yield.svg" docs/img/thickness-steel.stress_to_yield.svg
echo "docs/img: $(ls docs/img/*.svg | wc -l) pictures redrawn"
