#!/usr/bin/env bash
# Redraws the pictures README shows, from the program of this checkout:
#   docs/img/make.sh            (about a minute on two cores: the Brillouin-Villat map is most of it)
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
"$bin" sweep fig2a-rigid --quiet --out-dir "$tmp/maps" > /dev/null
"$bin" sweep fig2a-elastic --quiet --out-dir "$tmp/maps" > /dev/null
"$bin" sweep fig2a-rigid-bv --quiet --out-dir "$tmp/maps" > /dev/null
# compare exits 1 when classes differ, as they do here.
"$bin" compare "$tmp/maps/fig2a-elastic.json" "$tmp/maps/fig2a-rigid.json" --labels \
  --svg "$tmp/elastic-vs-rigid.svg" --format png --png-width 1600 > /dev/null || test $? -eq 1
cp "$tmp/elastic-vs-rigid.png" docs/img/elastic-vs-rigid.png
"$bin" compare "$tmp/maps/fig2a-rigid.json" "$tmp/maps/fig2a-rigid-bv.json" --labels \
  --svg "$tmp/te-vs-bv.svg" --format png --png-width 1600 > /dev/null || test $? -eq 1
cp "$tmp/te-vs-bv.png" docs/img/te-vs-bv.png
echo "docs/img: $(ls docs/img/*.svg docs/img/*.png | wc -l) pictures redrawn"
