#!/usr/bin/env bash
# Regenerates the README's gallery: one headless frame of every example (640 x 480, t = 1 s), a
# real window with its panel (under Xvfb, 800 x 600), and three seconds of the three animated
# scenes as GIFs (320 x 240).
#   bash docs/gallery.sh
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${GALLERY_PROFILE:-release}" = release ]; then
  cargo build --release --quiet -p candela-render --examples
fi
bin="${CARGO_TARGET_DIR:-target}/${GALLERY_PROFILE:-release}/examples"
for example in colors basic_lighting normal_matrix gouraud_vs_phong materials light_colors waves \
  light_casters many_lights pbr; do
  "$bin/$example" --screenshot "docs/gallery/$example.png" --size 640x480 --time 1.0
done
xvfb-run -a -s "-screen 0 1280x1024x24" "$bin/materials" \
  --frames 3 --size 800x600 --time 1.0 --capture docs/gallery/window-materials.png
for example in waves light_colors many_lights; do
  "$bin/$example" --gif "docs/gallery/$example.gif" --size 320x240 --time 1.0 --seconds 3
done
