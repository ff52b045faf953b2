#!/usr/bin/env bash
# GUI tests under Xvfb (real GLFW window, Mesa llvmpipe). Usage:
#   gui_test.sh BUILD_DIR SOURCE_DIR screenshot PRESET   every preset renders, right size, not blank
#   gui_test.sh BUILD_DIR SOURCE_DIR set-changes-views   --set (the sliders' path) changes plot and 3D
#   gui_test.sh BUILD_DIR SOURCE_DIR export-matches-cli  GUI export == `gaittrust trust`, byte for byte
#   gui_test.sh BUILD_DIR SOURCE_DIR timing-export-matches-cli  timing export == `gaittrust timing`
#   gui_test.sh BUILD_DIR SOURCE_DIR timing-panel        the Gait timing tab renders its plots
#   gui_test.sh BUILD_DIR SOURCE_DIR replay              the replay panel on fr1/xyz with a phase log
#   gui_test.sh BUILD_DIR SOURCE_DIR replay-optimized    a g2o graph optimised in the panel: before/after
#   gui_test.sh BUILD_DIR SOURCE_DIR view-overlays       the 3D views' ground grid, axis gizmo and legend
#   gui_test.sh BUILD_DIR SOURCE_DIR render              `gaittrust render` works with no display
#   gui_test.sh BUILD_DIR SOURCE_DIR plot                `gaittrust plot`: size, series colours, errors
#   gui_test.sh BUILD_DIR SOURCE_DIR outputs-checked-first  a bad output path fails before any file is written
#   gui_test.sh BUILD_DIR SOURCE_DIR recorded-overlay    a recorded curve's band and the speed artefacts' marks
#   gui_test.sh BUILD_DIR SOURCE_DIR joint-log-overlay   the lab snake's measured curve and band over the
#                                                        model's, the readout above the plot
#   gui_test.sh BUILD_DIR SOURCE_DIR play-physics        the Locomotion readout and its travel arrow, and
#                                                        Play physics' simulated body over its path
#   gui_test.sh BUILD_DIR SOURCE_DIR optimize-panel      the Optimise tab with docs/optimise.md's example
#                                                        front, the start and the current gait marked
#   gui_test.sh BUILD_DIR SOURCE_DIR hostile-arguments   NaN and out-of-range numbers, a FIFO nobody writes
#                                                        to, two outputs in one file: exit 2, no hang, the
#                                                        session untouched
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
    # The 3D view and the deviation plot areas of the default 1280x800 layout (below the menu bar).
    "$check" differ "$out/before.png" "$out/after.png" 380 60 910 390 0.01
    "$check" differ "$out/before.png" "$out/after.png" 445 470 845 715 0.01
    # The gait panel must not be what changed alone: the same --set through the slider path
    # shows the new amplitude in its slider.
    "$check" differ "$out/before.png" "$out/after.png" 8 518 210 540 0.005
    ;;
  recorded-overlay)
    # Sidewind with a lateral slope of 0.2 rad/joint (two speed artefacts a cycle, marked at the
    # plot's top edge) and a recorded curve over it. The recorded curve is made up here from the
    # model's own curve at 100 bins (the mean shifted up 3 deg, a band 1.5 + 4 % either side), so
    # band and mean are visibly apart from the model's line.
    g=$src/assets/gaits/sidewind.gait.json
    "$cli" curve --gait "$src/tests/data/sidewind_lateral_slope_0.2.gait.json" --samples 100 |
      awk -F, 'NR == 1 { print "# gaittrust.curve/1 source=recording cycles_per_s=1 sensor_axis=+z reference=+x recorded_cycles=10 poses=3000";
                         print "phase,deviation_deg,angular_speed_deg_s,deviation_min_deg,deviation_max_deg,cycles"; next }
                       { d = $2 + 3; w = 1.5 + 0.04 * d; lo = d - w; if (lo < 0) lo = 0;
                         printf "%s,%.6f,%s,%.6f,%.6f,10\n", $1, d, $3, lo, d + w }' > "$out/recorded.curve.csv"
    xvfb "$gui" "$g" --set lateral.amplitude_slope_rad=0.2 --screenshot "$out/spikes.png" --frames 3
    xvfb "$gui" "$g" --set lateral.amplitude_slope_rad=0.2 --recorded-curve "$out/recorded.curve.csv" \
      --screenshot "$out/recorded-overlay.png" --frames 3
    "$check" size "$out/recorded-overlay.png" 1280 800
    # The two artefacts' triangles (magenta) along the plot's top edge (57 pixels; none without
    # the slope: 0 there in sidewind's own plot), the legend's off-scale entry below them, the
    # recorded mean and band (orange) in the plot, and the plot's area changed by the overlay.
    "$check" count "$out/spikes.png" 440 476 850 487 255 80 200 30
    "$check" count "$out/spikes.png" 440 476 850 545 255 80 200 80
    "$check" count "$out/recorded-overlay.png" 440 495 850 720 255 150 60 500
    "$check" differ "$out/spikes.png" "$out/recorded-overlay.png" 445 470 845 715 0.01
    # A file that is not a curve: exit 2, the file and line named.
    printf 'phase,deviation_deg,angular_speed_deg_s\n0,1,2\n' > "$out/short.curve.csv"
    set +e
    xvfb "$gui" "$g" --recorded-curve "$out/short.curve.csv" --frames 1 2> "$out/recorded-bad.err"
    rc=$?
    set -e
    cat "$out/recorded-bad.err"
    [ "$rc" -eq 2 ] || { echo "exit $rc, expected 2"; exit 1; }
    grep -q "short.curve.csv: line" "$out/recorded-bad.err"
    ;;
  joint-log-overlay)
    # The lab snake told the gait fitted to its command log, with its measured log over it: the
    # servo's smaller swing (amplitude ratio 0.71) shows as a measured curve apart from the model's.
    d=$src/tests/data/robots
    "$cli" gait fit --joint-log "$d/lab_snake_commands_sidewinding.csv" --robot "$d/lab_snake.urdf" \
      --out "$out/lab-command.gait.json" > /dev/null 2>&1
    xvfb "$gui" "$out/lab-command.gait.json" --robot "$d/lab_snake.urdf" \
      --screenshot "$out/joint-log-model.png" --frames 3
    xvfb "$gui" "$out/lab-command.gait.json" --robot "$d/lab_snake.urdf" \
      --joint-log "$d/lab_snake_states_sidewinding.csv" --screenshot "$out/joint-log-overlay.png" --frames 3
    "$check" size "$out/joint-log-overlay.png" 1280 800
    # The measured mean and band (orange) in the plot, none without the log; the plot changed.
    "$check" count "$out/joint-log-overlay.png" 440 495 850 720 255 150 60 500
    if "$check" count "$out/joint-log-model.png" 440 495 850 720 255 150 60 50 2>/dev/null; then
      echo "orange in the plot without a joint log"; exit 1
    fi
    "$check" differ "$out/joint-log-model.png" "$out/joint-log-overlay.png" 445 470 845 715 0.01
    # A log that does not fit the robot (a trajectory): exit 2 naming the file.
    set +e
    xvfb "$gui" "$out/lab-command.gait.json" --robot "$d/lab_snake.urdf" \
      --joint-log "$src/tests/data/freiburg1_xyz-phase.csv" --frames 1 2> "$out/joint-log-bad.err"
    rc=$?
    set -e
    cat "$out/joint-log-bad.err"
    [ "$rc" -eq 2 ] || { echo "exit $rc, expected 2"; exit 1; }
    grep -q "freiburg1_xyz-phase.csv" "$out/joint-log-bad.err"
    ;;
  play-physics)
    # The Locomotion readout over the 3D view (its line and the white travel arrow) and Play
    # physics: the simulated body 2.5 s into the run, over its path (grey), in the same view.
    if grep -q -e '^GAITTRUST_BUILD_PHYSICS:BOOL=OFF' -e '^mujoco_DIR:PATH=.*NOTFOUND' "$build/CMakeCache.txt"; then
      echo "built without physics"; exit 77
    fi
    g=$src/assets/gaits/sidewind.gait.json
    xvfb "$gui" "$g" --screenshot "$out/locomotion-readout.png" --frames 3
    xvfb "$gui" "$g" --play-physics 2.5 --screenshot "$out/play-physics.png" --frames 3
    "$check" size "$out/locomotion-readout.png" 1280 800
    "$check" size "$out/play-physics.png" 1280 800
    # The view below the readout's lines, right of the grid's label: the white travel arrow and
    # its label (measured 123 and 91 pixels; 0 without the readout), the path's grey (measured
    # 915 with Play physics, 216 of the grid's without), and the body moved.
    "$check" count "$out/locomotion-readout.png" 450 170 910 395 240 240 245 40
    "$check" count "$out/play-physics.png" 450 170 910 395 240 240 245 40
    "$check" count "$out/play-physics.png" 450 170 910 395 130 130 140 500
    "$check" differ "$out/locomotion-readout.png" "$out/play-physics.png" 450 170 910 395 0.01
    set +e
    xvfb "$gui" "$g" --play-physics nan --screenshot "$out/bad.png" --frames 1 2> "$out/play-physics-bad.err"
    rc=$?
    set -e
    [ "$rc" -eq 2 ] || { echo "exit $rc, expected 2"; exit 1; }
    grep -q -- "--play-physics" "$out/play-physics-bad.err"
    ;;
  optimize-panel)
    # docs/optimise.md's example search (sidewind's two amplitudes, trust against blur, seed 1),
    # run by the panel at start and waited for before the last frame.
    g=$src/assets/gaits/sidewind.gait.json
    xvfb "$gui" "$g" --optimize-vary lateral.amplitude_rad=0.3:0.9 \
      --optimize-vary dorsal.amplitude_rad=0.3:0.9 --optimize-constraint 'trusted-share>=0.02' \
      --screenshot "$out/optimize-panel.png" --frames 5
    "$check" size "$out/optimize-panel.png" 1280 800
    # The front's 15 dots (plot_main, blue; about 40 pixels each) in the Optimise tab's plot, right
    # of the 3D view (its area: x 995-1250, y 445-690 above the tick labels). The current gait's
    # ring (white at alpha 200 over the plot: 202 206 212) around the start's dot at the left
    # (sidewind trusts 0.02 of its cycle at 115 px), and nowhere else.
    "$check" count "$out/optimize-panel.png" 995 445 1250 690 90 170 255 400
    # (The ring sits lower as objectives add rows of checkboxes above the plot: with feasible-rate
    # its centre is at about 1013, 531.)
    "$check" count "$out/optimize-panel.png" 998 516 1028 546 202 206 212 30
    if "$check" count "$out/optimize-panel.png" 1035 445 1250 690 202 206 212 5 2>/dev/null; then
      echo "the current gait's ring away from the start"; exit 1
    fi
    # A bad range (sidewind's 0.6 outside it): exit 2 naming the option, no screenshot.
    rm -f "$out/optimize-bad.png"
    set +e
    xvfb "$gui" "$g" --optimize-vary lateral.amplitude_rad=0.8:0.9 \
      --screenshot "$out/optimize-bad.png" --frames 3 2> "$out/optimize-bad.err"
    rc=$?
    set -e
    cat "$out/optimize-bad.err"
    [ "$rc" -eq 2 ] || { echo "exit $rc, expected 2"; exit 1; }
    grep -q -- "--vary lateral.amplitude_rad" "$out/optimize-bad.err"
    [ ! -e "$out/optimize-bad.png" ] || { echo "a screenshot was written"; exit 1; }
    ;;
  hostile-arguments)
    g=$src/assets/gaits/slither.gait.json
    home=$out/hostile-home
    rm -rf "$home" && mkdir -p "$home/.config/gaittrust"
    session=$home/.config/gaittrust/last.session.json
    "$cli" preset slither > "$out/hostile.gait.json"
    # A session to keep: what the workbench saved before (a scale of 1.5).
    printf '{"format": "gaittrust.session/1", "gait": %s, "rule": {"kind": "window"}, "ui": {"ui_scale": 1.5}}\n' \
      "$(cat "$out/hostile.gait.json")" > "$session"
    cp "$session" "$out/hostile.session.orig"
    mkfifo "$out/hostile.fifo" 2>/dev/null || true
    fails() {  # ARGS...: exit 2 within 30 s naming $want, the session as it was
      set +e
      HOME=$home timeout 30 xvfb-run -a -s "-screen 0 1280x800x24" "$gui" "$@" 2> "$out/hostile.err"
      rc=$?
      set -e
      [ "$rc" -eq 2 ] || { echo "$*: exit $rc, expected 2: $(cat "$out/hostile.err")"; exit 1; }
      grep -q -- "$want" "$out/hostile.err" || { echo "$*: no '$want' in: $(cat "$out/hostile.err")"; exit 1; }
      cmp -s "$session" "$out/hostile.session.orig" || { echo "$*: the session was rewritten"; exit 1; }
    }
    for v in nan inf -inf -1 0.49 4.01 1e400; do
      want=--ui-scale fails "$g" --ui-scale "$v"
    done
    for v in nan inf 1e13; do
      want=--replay-t0 fails "$g" --replay "$src/tests/data/freiburg1_xyz-rgbdslam.txt" --replay-t0 "$v"
    done
    for v in nan -0.5 1.5; do want=--replay-timeline fails "$g" --replay-timeline "$v"; done
    for v in 0 -3 1e3x; do want=--frames fails "$g" --frames "$v" --screenshot "$out/h.png"; done
    want=--set fails "$g" --set lateral.amplitude_rad=nan --screenshot "$out/h.png"
    want=--drag fails "$g" --drag lateral.amplitude_rad=0:inf --screenshot "$out/h.png"
    want=--size fails "$g" --size nanxnan
    # A FIFO nobody writes to, as the file argument and as every replay input: an error, no hang.
    want="no program wrote to" fails "$out/hostile.fifo"
    # (--no-session: a start with a gait file records it in the session before the replay loads)
    want="no program wrote to" fails "$g" --no-session --replay "$out/hostile.fifo" --replay-t0 0
    want="no program wrote to" fails "$g" --no-session \
      --replay "$src/tests/data/freiburg1_xyz-rgbdslam.txt" --replay-phase-log "$out/hostile.fifo"
    want="no program wrote to" fails "$g" --no-session --recorded-curve "$out/hostile.fifo"
    # Two outputs in one file, by another name: refused before any frame.
    echo keep > "$out/h2.png"
    want="--frame-stats: expected a file other than --screenshot" \
      fails "$g" --screenshot "$out/h2.png" --frame-stats "$out/./h2.png"
    ln -sf h2.png "$out/h2.link"
    want="--probe: expected a file other than --screenshot" \
      fails "$g" --screenshot "$out/h2.png" --probe "$out/h2.link"
    [ "$(cat "$out/h2.png")" = keep ] || { echo "the screenshot was replaced"; exit 1; }
    echo "every hostile argument: exit 2, no hang, the session untouched"
    ;;
  outputs-checked-first)
    # --export-trust into a missing folder must fail (exit 2) before --screenshot replaces its file.
    g=$src/assets/gaits/slither.gait.json
    echo "old screenshot" > "$out/keep.png"
    cp "$out/keep.png" "$out/keep.orig"
    set +e
    xvfb "$gui" "$g" --screenshot "$out/keep.png" --export-trust "$out/nodir/t.json" --frames 2 \
      2> "$out/outputs-checked-first.err"
    rc=$?
    set -e
    cat "$out/outputs-checked-first.err"
    [ "$rc" -eq 2 ] || { echo "exit $rc, expected 2"; exit 1; }
    grep -q "nodir" "$out/outputs-checked-first.err"
    cmp -s "$out/keep.png" "$out/keep.orig" || { echo "the screenshot was replaced"; exit 1; }
    echo "exit 2, screenshot untouched"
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
  timing-export-matches-cli)
    # The Gait timing panel's export, byte for byte what `gaittrust timing` writes for the same
    # gait, trust and settings: every format, the blur and the speed limit, base and average rate,
    # and a trust table with a speed limit passed to the command line as a file.
    g=$src/assets/gaits/slither.gait.json
    run() {  # NAME "GUI --set ..." "CLI options ..."
      local name=$1 sets=$2 opts=$3
      for fmt in json csv hpp; do
        # shellcheck disable=SC2086
        xvfb "$gui" "$g" $sets --export-timing "$out/gui-$name.timing.$fmt" \
          --export-trust "$out/gui-$name.trust.json" --frames 2
        f=$fmt; [ "$fmt" = hpp ] && f=cpp
        # shellcheck disable=SC2086
        "$cli" timing --gait "$g" $opts --format "$f" --out "$out/cli-$name.timing.$fmt" 2>/dev/null
        cmp "$out/gui-$name.timing.$fmt" "$out/cli-$name.timing.$fmt"
        echo "$name $fmt: identical ($(wc -c < "$out/cli-$name.timing.$fmt") bytes)"
      done
    }
    run blur "--set rule.threshold_deg=3.5 --set timing.blur_px=1.5 --set timing.cycles_per_s=0.8" \
      "--threshold-deg 3.5 --blur-px 1.5 --cycles-per-s 0.8"
    run camera "--set rule.threshold_deg=4 --set timing.blur_px=2.5 --set timing.exposure_s=0.01 --set timing.focal_px=525 --set timing.rate=1 --set timing.average_cycles_per_s=0.4" \
      "--threshold-deg 4 --blur-px 2.5 --exposure-s 0.01 --focal-px 525 --average-cycles-per-s 0.4"
    run joint "--set rule.threshold_deg=10 --set robot.max_joint_speed_rad_s=3 --set timing.rate=1 --set timing.average_cycles_per_s=0.18" \
      "--threshold-deg 10 --blur-px 2 --max-joint-speed 3 --average-cycles-per-s 0.18"
    run speed "--set rule.kind=1 --set rule.window=0.02 --set timing.limit=1 --set timing.max_speed_deg_s=40 --set timing.cycles_per_s=1.25" \
      "--window 0.02 --max-speed-deg-s 40 --cycles-per-s 1.25"
    xvfb "$gui" "$g" --set rule.threshold_deg=5 --set rule.max_speed_deg_s=300 --set timing.blur_px=3 \
      --export-trust "$out/gui-file.trust.json" --export-timing "$out/gui-file.timing.json" --frames 2
    "$cli" timing --gait "$g" --trust "$out/gui-file.trust.json" --blur-px 3 --cycles-per-s 0.5 \
      --out "$out/cli-file.timing.json" 2>/dev/null
    cmp "$out/gui-file.timing.json" "$out/cli-file.timing.json"
    echo "trust file json: identical"
    # A timing that does not exist (an average rate out of reach) is exit 2, and no file.
    set +e
    msg=$(xvfb "$gui" "$g" --set timing.rate=1 --set timing.average_cycles_per_s=100 \
      --export-timing "$out/never.timing.json" --frames 2 2>&1)
    rc=$?
    set -e
    echo "$msg"
    [ "$rc" = 2 ] && grep -q "average rate below" <<<"$msg" && [ ! -e "$out/never.timing.json" ]
    ;;
  timing-panel)
    # The Gait timing tab in front: its plots drawn (the limit line red, the timed speed blue) and
    # a slider's value moving them.
    g=$src/assets/gaits/sidewind.gait.json
    xvfb "$gui" "$g" --show-timing --screenshot "$out/timing.png" --frames 5
    "$check" size "$out/timing.png" 1280 800
    "$check" count "$out/timing.png" 925 300 1275 770 240 90 90 300
    "$check" count "$out/timing.png" 925 300 1275 770 90 170 255 800
    xvfb "$gui" "$g" --show-timing --set timing.blur_px=6 --screenshot "$out/timing_6px.png" --frames 5
    "$check" differ "$out/timing.png" "$out/timing_6px.png" 925 300 1275 770 0.01
    # The robot's joint speed limit: a third plot, the joints' speed with the limit line (red) and
    # the bands where the warp is at it; the tab's lower part changes against no limit, and
    # against a limit the warp never reaches (the same plot without bands).
    s=$src/assets/gaits/slither.gait.json
    xvfb "$gui" "$s" --show-timing --set robot.max_joint_speed_rad_s=3 \
      --screenshot "$out/timing_joint.png" --frames 5
    xvfb "$gui" "$s" --show-timing --screenshot "$out/timing_nojoint.png" --frames 5
    xvfb "$gui" "$s" --show-timing --set robot.max_joint_speed_rad_s=30 \
      --screenshot "$out/timing_joint30.png" --frames 5
    "$check" count "$out/timing_joint.png" 990 650 1260 712 240 90 90 300
    "$check" differ "$out/timing_joint.png" "$out/timing_nojoint.png" 925 640 1275 770 0.05
    "$check" differ "$out/timing_joint.png" "$out/timing_joint30.png" 990 650 1260 712 0.05
    ;;
  replay)
    # A real trajectory (TUM fr1/xyz, RGBDSLAM) with a phase log and ground truth, gated live by
    # the workbench's rule; then the same with a looser threshold, side by side.
    g=$src/assets/gaits/sidewind.gait.json d=$src/tests/data
    replay=(--replay "$d/freiburg1_xyz-rgbdslam.txt" --replay-phase-log "$d/freiburg1_xyz-phase.csv"
            --replay-groundtruth "$d/freiburg1_xyz-groundtruth.txt")
    xvfb "$gui" "$g" "${replay[@]}" --replay-color trust --screenshot "$out/replay.png" --frames 5
    "$check" size "$out/replay.png" 1280 800
    # The pose-graph view: each pose's red and blue axes are drawn (coloured by trust, grey to
    # green, no marker is red or blue; green would not tell axes from markers).
    # (Above the axis gizmo in the view's bottom-right corner, which has red and blue too.)
    for rgb in "235 60 60" "70 120 245"; do
      # shellcheck disable=SC2086
      "$check" count "$out/replay.png" 730 55 1270 680 $rgb 40
    done
    # ... and they are what the axes switch turns off (the marked current pose keeps its own).
    xvfb "$gui" "$g" "${replay[@]}" --replay-color trust --replay-no-axes \
      --screenshot "$out/replay_no_axes.png" --frames 5
    "$check" differ "$out/replay.png" "$out/replay_no_axes.png" 730 55 1270 760 0.002
    xvfb "$gui" "$g" "${replay[@]}" --set rule.threshold_deg=20 --replay-layout side-by-side \
      --replay-color error --screenshot "$out/replay_side.png" --frames 5
    "$check" size "$out/replay_side.png" 1280 800
    # The live rule changed the gating: the statistics table and the views differ.
    "$check" differ "$out/replay.png" "$out/replay_side.png" 690 375 820 555 0.02  # filtered column
    "$check" differ "$out/replay.png" "$out/replay_side.png" 730 55 1270 760 0.01
    # A bad phase log is exit 2 with the file and line, no window left behind.
    printf 'timestamp_s,phase\n1,0.5\n0,0.6\n' > "$out/bad_phase.csv"
    set +e
    msg=$(xvfb "$gui" "$g" --replay "$d/freiburg1_xyz-rgbdslam.txt" --replay-phase-log \
      "$out/bad_phase.csv" --screenshot "$out/never.png" --frames 2 2>&1)
    rc=$?
    set -e
    echo "$msg"
    [ "$rc" = 2 ] && grep -q "bad_phase.csv: line 3" <<<"$msg" && [ ! -e "$out/never.png" ]
    ;;
  replay-optimized)
    # intel.g2o, vertex i at (i + 0.5) / 50 s, phase from the sidewind gait's rate (1 cycle/s),
    # gated by the workbench's rule: optimised in the background, the last frame waits for the
    # result. Drawn after optimisation (the default) and before (--replay-unoptimized): the views
    # differ (the optimised one lists chi2, iterations and time in the table).
    g=$src/assets/gaits/sidewind.gait.json d=$src/tests/data
    awk 'BEGIN { for (i = 0; i < 1728; ++i) printf "%d %.3f\n", i, (i + 0.5) / 50 }' \
      > "$out/intel.stamps"
    replay=(--replay "$d/intel.g2o" --replay-stamps "$out/intel.stamps" --replay-t0 0
            --replay-layout side-by-side)
    xvfb "$gui" "$g" "${replay[@]}" --screenshot "$out/replay_optimized.png" --frames 5
    xvfb "$gui" "$g" "${replay[@]}" --replay-unoptimized --screenshot "$out/replay_unoptimized.png" \
      --frames 5
    "$check" size "$out/replay_optimized.png" 1280 800
    "$check" differ "$out/replay_optimized.png" "$out/replay_unoptimized.png" 730 55 1270 760 0.02
    ;;
  view-overlays)
    # The snake view (default camera, 30 deg above the ground) and the replay's pose-graph view
    # (from the top, and in 3D coloured by error): the ground grid's lines where nothing else is
    # drawn, its label bottom-left, the gizmo's red x and blue z bottom-right, the legend's bar.
    g=$src/assets/gaits/sidewind.gait.json d=$src/tests/data
    xvfb "$gui" "$g" --screenshot "$out/overlays_snake.png" --frames 5
    grid="62 68 80" label="200 200 205"
    # shellcheck disable=SC2086
    {
      "$check" count "$out/overlays_snake.png" 385 290 520 365 $grid 300
      "$check" count "$out/overlays_snake.png" 385 365 470 392 $label 40
      "$check" count "$out/overlays_snake.png" 850 320 910 400 230 60 60 20
      "$check" count "$out/overlays_snake.png" 850 320 910 400 80 130 240 15
    }
    replay=(--replay "$d/freiburg1_xyz-rgbdslam.txt" --replay-phase-log "$d/freiburg1_xyz-phase.csv"
            --replay-groundtruth "$d/freiburg1_xyz-groundtruth.txt")
    xvfb "$gui" "$g" "${replay[@]}" --replay-color trust --screenshot "$out/overlays_top.png" --frames 5
    xvfb "$gui" "$g" "${replay[@]}" --replay-color error --replay-view 3d \
      --screenshot "$out/overlays_3d.png" --frames 5
    for f in overlays_top overlays_3d; do
      # shellcheck disable=SC2086
      {
        "$check" count "$out/$f.png" 790 600 900 720 $grid 200
        "$check" count "$out/$f.png" 785 725 880 755 $label 40
        "$check" count "$out/$f.png" 1200 660 1275 760 230 60 60 15
      }
    done
    # The legend: trust's green top (G = 1) and viridis' yellow top (the largest error).
    "$check" count "$out/overlays_top.png" 1235 105 1270 135 51 217 77 40
    "$check" count "$out/overlays_3d.png" 1235 105 1270 135 253 231 37 40
    ;;
  render)
    g=$src/assets/gaits/sidewind.gait.json
    env -u DISPLAY "$cli" render --gait "$g" --out "$out/render_both.png" --phase 0.345 --size 1200x800
    "$check" size "$out/render_both.png" 1200 800
    env -u DISPLAY "$cli" render --gait "$g" --out "$out/render_curve.png" --view curve --size 800x400 --threshold-deg 20
    "$check" size "$out/render_curve.png" 800 400
    ;;
  plot)
    # Two panels, three series (one of them only in the first panel), two rows at one point.
    printf '%s\n' gait,variant,speed,ate slither,a,0.025,0.010 slither,a,0.025,0.014 \
      slither,a,0.05,0.03 slither,b,0.025,0.008 slither,b,0.05,0.012 slither,c,0.05,0.007 \
      sidewind,a,0.025,0.02 sidewind,b,0.025,0.04 sidewind,c,0.025, > "$out/plot.csv"
    env -u DISPLAY "$cli" plot --csv "$out/plot.csv" --x speed --y ate --series variant \
      --panel gait --dodge 0.03 --size 900x450 --out "$out/plot.png"
    "$check" size "$out/plot.png" 900 450
    # The first three palette colours (render::xy_series_colour) are drawn, the fourth is not.
    "$check" count "$out/plot.png" 0 0 900 450 230 159 0 200
    "$check" count "$out/plot.png" 0 0 900 450 86 180 233 200
    "$check" count "$out/plot.png" 0 0 900 450 0 200 140 100
    if "$check" count "$out/plot.png" 0 0 900 450 240 228 66 1; then exit 1; fi
    # Only series a: the second colour is gone.
    env -u DISPLAY "$cli" plot --csv "$out/plot.csv" --x speed --y ate --series variant \
      --where variant=a --size 900x450 --out "$out/plot_a.png"
    "$check" count "$out/plot_a.png" 0 0 900 450 230 159 0 200
    if "$check" count "$out/plot_a.png" 0 0 900 450 86 180 233 1; then exit 1; fi
    # Bad input: exit 2 naming what was wrong, no file written.
    for bad in "--x speed --y nope:'nope'" "--x gait --y ate:line 2" \
      "--x speed --y ate --where variant=z:--where"; do
      set +e
      # shellcheck disable=SC2086
      "$cli" plot --csv "$out/plot.csv" ${bad%%:*} --out "$out/bad.png" 2> "$out/plot.err"
      rc=$?
      set -e
      cat "$out/plot.err"
      [ "$rc" -eq 2 ] || { echo "exit $rc for ${bad%%:*}, expected 2"; exit 1; }
      grep -q -- "${bad#*:}" "$out/plot.err"
      [ ! -e "$out/bad.png" ] || { echo "bad.png written"; exit 1; }
    done
    ;;
  *) echo "unknown test $what"; exit 2 ;;
esac
