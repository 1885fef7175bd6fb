#!/usr/bin/env bash
# Regenerates the README's gallery: one headless frame of every example, 640 x 480.
#   bash docs/gallery.sh
set -euo pipefail
cd "$(dirname "$0")/.."
for example in colors basic_lighting normal_matrix gouraud_vs_phong materials light_colors waves; do
  cargo run --release --quiet --example "$example" -- \
    --screenshot "docs/gallery/$example.png" --size 640x480 --time 1.0
done
