#!/usr/bin/env bash
# GUI tests under Xvfb (real GLFW window, Mesa llvmpipe). Usage:
#   gui_test.sh BUILD_DIR SOURCE_DIR screenshot PRESET   every preset renders, right size, not blank
#   gui_test.sh BUILD_DIR SOURCE_DIR set-changes-views   --set (the sliders' path) changes plot and 3D
#   gui_test.sh BUILD_DIR SOURCE_DIR export-matches-cli  GUI export == `gaittrust trust`, byte for byte
#   gui_test.sh BUILD_DIR SOURCE_DIR render              `gaittrust render` works with no display
set -euo pipefail
build=$1 src=$2 what=$3
gui=$build/app/gaittrust-gui cli=$build/app/gaittrust check=$build/tests/gui/png_check
out=$build/tests/gui/out
mkdir -p "$out"
export HOME=$out/home  # never touch the user's session or layout
# Under the sanitizer build, LeakSanitizer reports allocations of Mesa's driver, which it loads
# with dlopen and unloads before exit ("<unknown module>", outside our code). Leak checking stays on
# for every other test, including the headless workbench tests; ASan's memory errors stay on here.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
xvfb() {
  if ! command -v xvfb-run >/dev/null; then echo "xvfb-run not installed"; exit 77; fi
  xvfb-run -a -s "-screen 0 1280x800x24" "$@"
}
case "$what" in
  screenshot)
    preset=$4
    xvfb "$gui" "$src/assets/gaits/$preset.gait.json" --screenshot "$out/$preset.png" --frames 5 --size 1280x800
    "$check" size "$out/$preset.png" 1280 800
    ;;
  set-changes-views)
    g=$src/assets/gaits/sidewind.gait.json
    xvfb "$gui" "$g" --screenshot "$out/before.png" --frames 3
    xvfb "$gui" "$g" --set lateral.amplitude_rad=1.0 --set dorsal.spatial_freq_cycles=0.08 \
      --screenshot "$out/after.png" --frames 3
    # The 3D view and the deviation plot areas of the default 1280x800 layout.
    "$check" differ "$out/before.png" "$out/after.png" 380 60 910 390 0.01
    "$check" differ "$out/before.png" "$out/after.png" 445 470 845 715 0.01
    # The gait panel must not be what changed alone: the same --set through the slider path
    # shows the new amplitude in its slider.
    "$check" differ "$out/before.png" "$out/after.png" 8 335 210 365 0.005
    ;;
  export-matches-cli)
    g=$src/assets/gaits/slither.gait.json
    for fmt in json csv yaml hpp; do
      xvfb "$gui" "$g" --set rule.threshold_deg=3.5 --set rule.max_speed_deg_s=300 \
        --export-trust "$out/gui.$fmt" --frames 2
      f=$fmt; [ "$fmt" = hpp ] && f=cpp
      "$cli" trust --gait "$g" --threshold-deg 3.5 --max-speed-deg-s 300 --format "$f" --out "$out/cli.$fmt"
      cmp "$out/gui.$fmt" "$out/cli.$fmt"
      echo "$fmt: identical ($(wc -c < "$out/cli.$fmt") bytes)"
    done
    ;;
  render)
    g=$src/assets/gaits/sidewind.gait.json
    env -u DISPLAY "$cli" render --gait "$g" --out "$out/render_both.png" --phase 0.345 --size 1200x800
    "$check" size "$out/render_both.png" 1200 800
    env -u DISPLAY "$cli" render --gait "$g" --out "$out/render_curve.png" --view curve --size 800x400 --threshold-deg 20
    "$check" size "$out/render_curve.png" 800 400
    ;;
  *) echo "unknown test $what"; exit 2 ;;
esac
