#!/usr/bin/env bash
# The workbench driven as a user drives it: a real window under Xvfb and real X input events
# (xdotool, through the XTEST extension), checked through the workbench's --probe file (its state
# and where its widgets are) and the files it writes. Usage:
#   gui_input_test.sh BUILD_DIR SOURCE_DIR slider-undo   drag a gait slider: the plot changes,
#                                                       Ctrl+Z restores both
#   gui_input_test.sh BUILD_DIR SOURCE_DIR ctrl-s        an edit, Ctrl+S: the file on disk has it
#   gui_input_test.sh BUILD_DIR SOURCE_DIR drop          files through the drop callback: gait,
#                                                       trust overlay, trajectory + phase log
#   gui_input_test.sh BUILD_DIR SOURCE_DIR menu-export   File > Export figure..., Enter on the
#                                                       typed path
#   gui_input_test.sh BUILD_DIR SOURCE_DIR plot-zoom     wheel zoom, middle-drag pan, hover
#                                                       (screenshot), right-click Export CSV...,
#                                                       double click back to the whole cycle,
#                                                       legend click hides and shows the speed
#   gui_input_test.sh BUILD_DIR SOURCE_DIR tooltip-light light theme: the pointer on the Trust
#                                                       panel's Export button shows its tooltip
#   gui_input_test.sh BUILD_DIR SOURCE_DIR replay-front  View > Replay panel, a run dropped,
#                                                       View > UI scale 150 %, View > Reset layout:
#                                                       the replay panel is in front (probe's
#                                                       window order, screenshot)
#   gui_input_test.sh BUILD_DIR SOURCE_DIR replay-wheel  a run dropped on the replay panel: the
#                                                       wheel over its view zooms about the
#                                                       pointer (the pose under it stays), Fit
#                                                       goes back to zoom 1, no pan
#   gui_input_test.sh BUILD_DIR SOURCE_DIR layout        at UI scales 100, 150 and 200 % in the
#                                                       1280x800 window, after View > Reset
#                                                       layout: every panel (each tab, the replay
#                                                       panel) inside the window, nothing past a
#                                                       panel's edge, no title or cell cut (the
#                                                       probe's `clipped` lines), the plot large
# Every wait polls (the window, the probe, the control file) with a generous limit, never a fixed
# sleep: CI machines are loaded (load 10-18 on 2 cores made fixed sleeps miss frames).
# Keys go to the focused window: `xdotool key --window W` sends XSendEvent events, which GLFW and
# so ImGui ignore (the typed-path dialog missed them); the window is given the input focus
# (windowfocus --sync: there is no window manager for windowactivate) and keys are pressed with
# plain keydown/keyup, which go through XTEST like a real keyboard.
set -euo pipefail
build=$1 src=$2 what=$3
if [ -z "${GAITTRUST_IN_XVFB:-}" ]; then
  command -v xvfb-run >/dev/null || { echo "xvfb-run not installed"; exit 77; }
  command -v xdotool >/dev/null || { echo "xdotool not installed"; exit 77; }
  GAITTRUST_IN_XVFB=1 exec xvfb-run -a -s "-screen 0 1280x800x24" bash "$0" "$@"
fi
gui=$build/app/gaittrust-gui check=$build/tests/gui/png_check
out=$build/tests/gui/out/input-$what
rm -rf "$out"
mkdir -p "$out/home"
export HOME=$out/home GAITTRUST_FILE_CHOOSER=typed  # never the user's session; no desktop chooser
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"  # Mesa's, see gui_test.sh
probe=$out/probe.txt control=$out/control.txt
limit_s=${GAITTRUST_INPUT_TIMEOUT_S:-90}
pid=""
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null || true; }
trap cleanup EXIT

fail() {
  echo "FAIL: $*"
  [ -f "$probe" ] && grep -v '^item ' "$probe"
  if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
    # What the window showed, for whoever reads the log.
    printf 'screenshot %s\n' "$out/failure.png" > "$control.tmp" && mv "$control.tmp" "$control"
    for _ in $(seq 100); do [ -s "$out/failure.png" ] && break; sleep 0.1; done
    echo "window at the failure: $out/failure.png"
  fi
  exit 1
}
value() { awk -v k="$1" '$1 == k { $1 = ""; sub(/^ /, ""); print; exit }' "$probe" 2>/dev/null; }
gait_value() { awk -v k="$1" '$1 == "value" && $2 == k { print $3; exit }' "$probe" 2>/dev/null; }
# Polls until the command succeeds, for at most limit_s seconds.
wait_until() {
  local what=$1
  shift
  local end=$((SECONDS + limit_s))
  until "$@"; do
    [ "$SECONDS" -lt "$end" ] || fail "timed out waiting for $what"
    sleep 0.05
  done
}
has_item() { grep -q "^item $1 " "$probe" 2>/dev/null; }
# Conditions for wait_until: evaluated on every poll.
is() { [ "$(value "$1")" = "$2" ]; }
plot_current() { [ "$(value plot_revision)" = "$(value revision)" ]; }
has_message() { [ -n "$(value message)" ]; }
isnt() { [ "$(value "$1")" != "$2" ]; }
# The centre of a named widget, in window pixels.
centre() {
  awk -v n="$1" '$1 == "item" { name = $2; for (i = 3; i <= NF - 4; ++i) name = name " " $i
    if (name == n) { printf "%d %d\n", ($(NF-3) + $(NF-1)) / 2, ($(NF-2) + $NF) / 2; exit } }' "$probe"
}
# Waits until the workbench has drawn a whole frame that read the input sent before this call.
# The control file is removed between frames, before that frame's probe is written: the first
# removal may end a frame that read its input before ours, the second ends the next frame (which
# read ours), and after the third that frame's probe is written.
frame_sync() {
  for _ in 1 2 3; do
    send_control sync  # not a command: the file is only read and removed
    wait_until "a frame" test ! -e "$control"
  done
}
# A widget that just appeared may move once more (auto-sized windows settle in their second
# frame), and the probe keeps the last place of widgets no longer drawn: its place is taken when
# two probes at least a frame apart agree.
settled() {
  local a b
  a=$(centre "$1")
  frame_sync
  b=$(centre "$1")
  [ -n "$a" ] && [ "$a" = "$b" ]
}
click() {
  wait_until "item '$1'" has_item "$1"
  wait_until "item '$1' to settle" settled "$1"
  # shellcheck disable=SC2046
  xdotool mousemove --window "$wid" $(centre "$1")
  frame_sync  # hovered in a frame before the press, as a hand would
  xdotool click 1
}

# The session: none, unless a test sets session_opt="" (then $HOME's, the test's own); the
# control file: polled every frame, so the window never sleeps (close-request clears it).
session_opt=--no-session
control_opt=(--control "$control")
start() {
  rm -f "$probe"  # a probe left by an earlier start is not this one's
  # shellcheck disable=SC2086
  "$gui" $session_opt --probe "$probe" "${control_opt[@]}" "$@" &
  pid=$!
  wid=$(timeout "$limit_s" xdotool search --sync --name '^gaittrust workbench$' | head -1)
  [ -n "$wid" ] || fail "no window"
  wait_until "the probe file" test -s "$probe"
  wait_until "the menu bar" has_item File
  xdotool windowfocus --sync "$wid"
  # Without a window manager the focus may also follow the pointer: keep it over the window.
  xdotool mousemove --window "$wid" 640 400
}
# ImGui 1.86 reads a key's state once a frame: a press and release between two frames is never
# seen (1.87 added an input queue). So a key is held down until what it does has happened.
hold() {
  local keys=$1
  shift
  xdotool keydown "$keys"
  wait_until "$keys to take effect" "$@"
  xdotool keyup "$keys"
}
running() { kill -0 "$pid" 2>/dev/null; }
stopped() { ! running; }
quit() {
  hold ctrl+q stopped
  wait "$pid"
  pid=""
}
send_control() {
  # One command file at a time: the workbench reads and removes it between frames.
  wait_until "the last control file to be read" test ! -e "$control"
  printf '%s\n' "$@" > "$control.tmp"
  mv "$control.tmp" "$control"  # whole, never half a command
}
drag_slider() {
  local key=$1 dx=$2
  wait_until "slider $key" has_item "$key"
  read -r x y < <(centre "$key")
  xdotool mousemove --window "$wid" "$x" "$y"
  frame_sync  # hovered before the press
  xdotool mousedown 1
  frame_sync
  for step in 1 2 3 4 5 6; do
    xdotool mousemove --window "$wid" $((x + dx * step / 6)) "$y"
    frame_sync  # a drag is movement over frames; each step is drawn before the next
  done
  xdotool mouseup 1
}
json_amplitude() {
  python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["lateral"]["amplitude_rad"])' "$1"
}

gait=$out/sidewind.gait.json
cp "$src/assets/gaits/sidewind.gait.json" "$gait"
session_file=$HOME/.config/gaittrust/last.session.json
# A key of the session file (python expression on `s`, the parsed JSON), printed.
session_get() { python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' \
  "$session_file" "$1" 2>/dev/null; }
near() { python3 -c 'import sys; sys.exit(abs(float(sys.argv[1]) - float(sys.argv[2])) > 1e-8)' "$1" "$2"; }
session_is() { [ "$(session_get "$1")" = "$2" ]; }
session_amplitude_is() { near "$(session_get 's["gait"]["lateral"]["amplitude_rad"]')" "$1"; }
has_popup() { value popups | tr '|' '\n' | grep -qx "$1"; }
no_popup() { [ -z "$(value popups)" ]; }
# A drag of the lateral amplitude's slider, from a0 (set here).
edit_amplitude() {
  wait_until "the first plot" isnt plot_revision -1
  a0=$(gait_value lateral.amplitude_rad)
  drag_slider lateral.amplitude_rad 60
  moved() { [ "$(gait_value lateral.amplitude_rad)" != "$a0" ]; }
  wait_until "the slider to move" moved
}
no_window() { ! xdotool search --name '^gaittrust workbench$' >/dev/null; }
# kill -9, and the window gone (a new start must not find the dead one's).
crash() {
  kill -9 "$pid"
  wait "$pid" 2>/dev/null || true
  pid=""
  wait_until "the killed window to go" no_window
}
# An edit of sidewind (light theme, so the rest of the session can be told), saved by the
# autosave, then the workbench killed: a crash with unsaved changes.
edit_and_crash() {
  session_opt=""
  start --theme light "$gait"
  edit_amplitude
  frame_sync
  edited=$(gait_value lateral.amplitude_rad)
  wait_until "the session to hold the edit" session_amplitude_is "$edited"
  [ "$(session_get 's["gait_unsaved"]')" = True ] || fail "the session does not say unsaved"
  crash
  cp "$session_file" "$out/crashed.session.json"
  echo "edited lateral.amplitude_rad $a0 -> $edited rad, then kill -9"
}
# Ctrl+Q with unsaved changes, answered Discard changes.
quit_discarding() {
  hold ctrl+q is asking_unsaved 1
  click "unsaved Discard"
  wait_until "the workbench to end" stopped
  pid=""
}
# The crash, then a start with another file (slither) on the command line.
crash_then_start_with_slither() {
  edit_and_crash
  slither=$out/slither.gait.json
  cp "$src/assets/gaits/slither.gait.json" "$slither"
  start "$slither"
  expect_recovery_question
}
# The question about the crashed session's changes, asked before FILE opens; the session file
# untouched while it waits (3 s of frames: the autosave writes within 1 s of a change).
expect_recovery_question() {
  wait_until "the question about the last session's changes" is pending recovered_edit
  wait_until "the question on screen" has_popup "Unsaved changes"
  is path "$gait" || fail "shown: $(value path), not the crashed session's gait"
  is dirty 1 || fail "the crashed session's changes are not shown as unsaved"
  near "$(gait_value lateral.amplitude_rad)" "$edited" || fail "not the edit"
  is theme light || fail "the session's theme was not restored"
  local end=$((SECONDS + 3))
  while [ "$SECONDS" -lt "$end" ]; do frame_sync; done
  cmp -s "$session_file" "$out/crashed.session.json" ||
    fail "the session file was written before the question was answered"
  echo "asked about the crashed session's changes; the session file unchanged for 3 s"
}
case "$what" in
  slider-undo|ctrl-s)
    start "$gait"
    wait_until "the first plot" isnt plot_revision -1
    a0=$(gait_value lateral.amplitude_rad) d0=$(value plot_max_deviation_deg)
    drag_slider lateral.amplitude_rad 60
    moved() { [ "$(gait_value lateral.amplitude_rad)" != "$a0" ]; }
    wait_until "the slider to move" moved
    wait_until "the plot to show the edit" plot_current
    a1=$(gait_value lateral.amplitude_rad) d1=$(value plot_max_deviation_deg)
    echo "amplitude $a0 -> $a1 rad, plot max $d0 -> $d1 deg"
    [ "$d1" != "$d0" ] || fail "the plot did not change"
    is dirty 1 || fail "not marked unsaved"
    if [ "$what" = slider-undo ]; then
      undone() { [ "$(gait_value lateral.amplitude_rad)" = "$a0" ]; }
      hold ctrl+z undone
      wait_until "the plot after undo" plot_current
      [ "$(value plot_max_deviation_deg)" = "$d0" ] || fail "undo did not restore the plot"
      is dirty 0 || fail "still unsaved after undo"
      echo "undo: amplitude $a0 rad, plot max $(value plot_max_deviation_deg) deg"
    else
      hold ctrl+s is dirty 0
      a1=$(gait_value lateral.amplitude_rad)  # the value saved (the drag's last step included)
      saved=$(json_amplitude "$gait")
      echo "on disk: lateral.amplitude_rad = $saved"
      python3 -c 'import sys; sys.exit(abs(float(sys.argv[1]) - float(sys.argv[2])) > 1e-12)' \
        "$saved" "$a1" || fail "the file has $saved, the workbench $a1"
    fi
    quit
    ;;
  drop)
    d=$src/tests/data
    "$build/app/gaittrust" trust --gait "$src/assets/gaits/slither.gait.json" --threshold-deg 5 \
      --format csv --out "$out/slither.trust.csv"
    start --ui-scale 1
    send_control drop "+ $src/assets/gaits/rolling.gait.json" "+ $out/slither.trust.csv" \
      "+ $d/freiburg1_xyz-rgbdslam.txt" "+ $d/freiburg1_xyz-phase.csv"
    wait_until "the gait" is path "$src/assets/gaits/rolling.gait.json"
    wait_until "the overlay" is overlay "$out/slither.trust.csv"
    wait_until "the replay" is replay_loaded 1
    is replay_input "$d/freiburg1_xyz-rgbdslam.txt" || fail "replay input $(value replay_input)"
    echo "dropped: gait $(value gait), overlay $(value overlay), replay $(value replay_input)"
    # Something the workbench cannot open: the message names the file and line.
    printf 'hello\n' > "$out/junk.txt"
    send_control drop "+ $out/junk.txt"
    wait_until "the message" has_message
    value message | grep -q "junk.txt: line 1" || fail "message: $(value message)"
    click "message OK"
    wait_until "the message to close" is message ""
    quit
    ;;
  menu-export)
    # The typed path starts as FOLDER/GAIT.png, the folder the workbench was started in.
    cd "$out"
    start "$gait"
    click File
    click "Export figure..."
    wait_until "the file dialog" is dialog 1
    hold Return test -s "$out/sidewind.png"
    "$check" size "$out/sidewind.png" 1200 800
    wait_until "the status" is status "exported the figure $out/sidewind.png"
    quit
    ;;
  tooltip-light)
    start --theme light "$gait"
    wait_until "the Export button" has_item "trust Export"
    wait_until "the Export button to settle" settled "trust Export"
    # shellcheck disable=SC2046
    xdotool mousemove --window "$wid" $(centre "trust Export")
    wait_until "the tooltip" is tooltip \
      'Write the trust table as `gaittrust trust` writes it for this gait and rule (atomically; Ctrl+E)'
    send_control "screenshot $out/tooltip-light.png"
    wait_until "the screenshot" test -s "$out/tooltip-light.png"
    "$check" size "$out/tooltip-light.png" 1280 800
    # Off the button, the tooltip goes.
    xdotool mousemove --window "$wid" 640 400
    wait_until "the tooltip to close" is tooltip ""
    echo "tooltip shown and gone; screenshot $out/tooltip-light.png"
    quit
    ;;
  plot-zoom)
    # The deviation plot as PlotJuggler's: the wheel zooms about the cursor, a middle drag pans,
    # hovering shows the crosshair and readout beside the legend (the screenshot), the right-click
    # menu's Export CSV... writes the visible rows, a double click shows the whole cycle again.
    cd "$out"
    start "$gait"
    wait_until "the plot" has_item "deviation plot"
    wait_until "the plot to settle" settled "deviation plot"
    read -r x y < <(centre "deviation plot")
    xdotool mousemove --window "$wid" $((x - 120)) "$y"
    frame_sync  # the plot hovered before the wheel turns
    for _ in 1 2 3 4 5; do
      xdotool click 4  # wheel up
      frame_sync
    done
    zoomed() { [ "$(value plot_view | cut -d' ' -f1-2)" != "0 1" ]; }
    wait_until "the zoom" zoomed
    v1=$(value plot_view)
    xdotool mousedown 2
    frame_sync  # pressed in a frame before the pointer moves
    for step in 1 2 3 4 5 6; do
      xdotool mousemove --window "$wid" $((x - 120 + 15 * step)) "$y"
      frame_sync
    done
    xdotool mouseup 2
    wait_until "the pan" isnt plot_view "$v1"
    echo "view (x_lo x_hi y_lo y_hi): zoomed $v1, panned $(value plot_view)"
    xdotool mousemove --window "$wid" $((x - 50)) $((y + 10))
    frame_sync  # the crosshair drawn where the pointer is
    send_control "screenshot $out/plot-zoomed.png"
    wait_until "the screenshot" test -s "$out/plot-zoomed.png"
    read -r lo hi _ < <(value plot_view)
    xdotool click 3
    click "Export CSV..."
    wait_until "the file dialog" is dialog 1
    hold Return test -s "$out/sidewind.plot.csv"
    "$build/app/gaittrust" curve --gait "$gait" --out "$out/whole.csv"
    python3 - "$out/sidewind.plot.csv" "$out/whole.csv" "$lo" "$hi" <<'PY' || fail "the CSV rows"
import sys
got = open(sys.argv[1]).read().splitlines()
whole = open(sys.argv[2]).read().splitlines()
lo, hi = float(sys.argv[3]), float(sys.argv[4])
want = [whole[0]] + [r for r in whole[1:] if lo - 1e-12 <= float(r.split(",")[0]) <= hi + 1e-12]
assert got == want, (len(got), len(want))
assert 1 < len(got) < len(whole), len(got)
print(f"exported {len(got) - 1} of {len(whole) - 1} rows, phases {lo:.4f} to {hi:.4f}")
PY
    is dirty 0 || fail "the zoom marked the gait unsaved"
    # A double click is two presses that ImGui 1.86 sees in frames 0.3 s apart at most, with a
    # frame between them that sees the button up: two frame intervals within 0.3 s. Under load
    # the presses can fall in one frame or too many frames apart, so the double click is tried
    # again (a single click does not change the view) until the view is the whole cycle. When
    # frames take longer than 0.15 s no double click can be seen at all (measured: 0.22-0.45 s
    # at load 19 on 2 cores): the failure says how long the frames took.
    xdotool mousemove --window "$wid" "$x" "$y"
    frame_sync
    end=$((SECONDS + limit_s))
    until is plot_view "0 1 0 1"; do
      if [ "$SECONDS" -ge "$end" ]; then
        t0=$(date +%s%N)
        frame_sync
        fail "timed out waiting for the whole cycle (double click); frames took at most" \
          "$((($(date +%s%N) - t0) / 3000000)) ms each (ImGui needs two within 300 ms)"
      fi
      xdotool click --repeat 2 --delay 120 1
      frame_sync
    done
    # A click on the legend's speed entry hides the speed (bit 1), a second shows it again; the
    # view's, not the gait's.
    click "plot legend speed"
    wait_until "the speed hidden" is plot_hidden 2
    frame_sync
    click "plot legend speed"
    wait_until "the speed shown" is plot_hidden 0
    is dirty 0 || fail "hiding a series marked the gait unsaved"
    quit
    ;;
  replay-front)
    # A review saw the replay panel drawn under the 3D view, Deviation and Trust after a new UI
    # scale and View > Reset layout. The probe's `windows` line lists the panels drawn, back to
    # front; the panels the replay panel covers are not drawn at all while it is in front.
    d=$src/tests/data
    start --ui-scale 1 "$gait"
    replay_in_front() {
      # Replay drawn, and none of the panels it covers drawn after it.
      value windows | tr '|' '\n' | awk '$0 == "Replay" { r = 1; next }
        r && ($0 == "3D view" || $0 == "Deviation" || $0 == "Trust") { bad = 1 }
        END { exit !(r && !bad) }'
    }
    # The order must hold, not only show once: read on 10 probes, each at least 3 frames later
    # (the panels under the replay panel come back a frame after the layout moved).
    stays_in_front() {
      for _ in $(seq 10); do
        replay_in_front || fail "$1: the replay panel is not in front: windows $(value windows)"
        frame_sync
      done
      echo "$1: windows back to front: $(value windows)"
    }
    shot() {
      xdotool mousemove --window "$wid" 1000 700  # over the replay view: no tooltip
      frame_sync
      send_control "screenshot $out/$1.png"
      wait_until "the screenshot" test -s "$out/$1.png"
      "$check" size "$out/$1.png" 1280 800
    }
    click View
    click "Replay panel"
    wait_until "the replay panel" is replay_open 1
    send_control drop "+ $d/freiburg1_xyz-rgbdslam.txt" "+ $d/freiburg1_xyz-phase.csv"
    wait_until "the replay" is replay_loaded 1
    wait_until "the replay panel in front after the drop" replay_in_front
    stays_in_front "the run dropped"
    click View
    click "UI scale"
    click "150 %"
    wait_until "the new scale" is layout_scale 1.5
    stays_in_front "UI scale 150 %"
    shot replay-front-scaled
    click View
    click "Reset layout"
    frame_sync  # the reset is applied in the frame after the click
    stays_in_front "View > Reset layout"
    shot replay-front-reset
    quit
    ;;
  discard-quit)
    # Ctrl+Q, then Discard changes: the session saved on exit has the file's gait, not the edit,
    # and the next start shows no unsaved changes.
    session_opt=""
    start "$gait"
    edit_amplitude
    hold ctrl+q is asking_unsaved 1
    click "unsaved Discard"
    wait_until "the workbench to end" stopped
    wait "$pid" || fail "exit $?"
    pid=""
    [ "$(session_get 's["gait_unsaved"]')" = False ] || fail "the session still says unsaved"
    session_amplitude_is "$a0" || fail "the session holds the discarded edit"
    start
    wait_until "the first plot" isnt plot_revision -1
    is dirty 0 || fail "the next start restored the discarded edit"
    near "$(gait_value lateral.amplitude_rad)" "$a0" || fail "amplitude $(gait_value lateral.amplitude_rad)"
    echo "discarded: the session and the next start have amplitude $a0 rad, nothing unsaved"
    quit
    ;;
  close-request)
    # A window manager's close request (WM_DELETE_WINDOW) with unsaved changes: the question is
    # on screen at once, with no input after it. No control file here: it keeps frames coming
    # (it is polled every frame), and the window must be allowed to sleep.
    edit_and_crash
    control_opt=()
    start
    wait_until "the unsaved edit" is dirty 1
    sleep 1  # the window settles and sleeps (no input from here on)
    "$build/tests/gui/x_close_request" "$wid"
    limit_s=20 wait_until "the question on screen after the close request" has_popup "Unsaved changes"
    is pending quit || fail "pending $(value pending)"
    running || fail "quit without asking"
    echo "close request: the question is on screen with no further input"
    ;;
  escape)
    # Escape answers the unsaved-changes question as Cancel, and closes an open menu.
    start "$gait"
    edit_amplitude
    hold ctrl+q has_popup "Unsaved changes"
    hold Escape is asking_unsaved 0
    wait_until "the question to close" no_popup
    running || fail "Escape quit"
    is dirty 1 || fail "Escape discarded the changes"
    click File
    wait_until "the File menu" has_popup "Menu_00"
    hold Escape no_popup
    echo "Escape closed the question (still running, still unsaved) and the File menu"
    xdotool mousemove --window "$wid" 640 400
    frame_sync
    quit_discarding
    ;;
  key-taps)
    # Ten quick taps of Right (press and release sent together, as `xdotool key` does): each
    # steps the phase by 0.01, none is lost.
    start "$gait"
    wait_until "the first plot" isnt plot_revision -1
    is phase 0 || fail "phase $(value phase)"
    for _ in $(seq 10); do
      xdotool key --delay 0 Right
      frame_sync
    done
    # The X server may hand a tap over after the frames above (a loaded machine): wait for it
    # (a lost tap never gets there; an extra one would pass 0.1 and is checked below).
    phase_is_a_tenth() { near "$(value phase)" 0.1; }
    wait_until "10 taps of Right to move the phase to 0.1 (it is $(value phase))" phase_is_a_tenth
    frame_sync
    near "$(value phase)" 0.1 || fail "10 taps of Right moved the phase to $(value phase), not 0.1"
    # Typed text too: a tap of ctrl+z after an edit undoes it.
    edit_amplitude
    # The drag's release seen first (under load it can arrive after the value moved): a Ctrl+Z
    # while the slider is still held is not the lost tap this checks for.
    wait_until "the slider to be released" is item_active 0
    frame_sync
    a1=$(gait_value lateral.amplitude_rad)
    # The probe's key_event lines (printed on failure) say which frame took each key and whether
    # ImGui had Ctrl down.
    xdotool key --delay 0 ctrl+z
    undone() { near "$(gait_value lateral.amplitude_rad)" "$a0"; }
    wait_until "the tap of Ctrl+Z to undo the drag (it was lost)" undone
    # The lost tap under load: Ctrl's press taken in one frame, then Z's press and Ctrl's release
    # in one poll (xdotool releases Ctrl first). Made so on purpose here, with Ctrl+Y (redo).
    xdotool keydown ctrl
    frame_sync
    xdotool keydown y keyup ctrl keyup y
    redone() { near "$(gait_value lateral.amplitude_rad)" "$a1"; }
    wait_until "Ctrl+Y pressed a poll after Ctrl and Ctrl released with Y to redo the drag" redone
    echo "10 taps of Right: phase $(value phase); a tap of Ctrl+Z undid the drag, Ctrl+Y redid it"
    quit_discarding  # the redone drag is unsaved
    ;;
  recover-restore)
    crash_then_start_with_slither
    # Killed again while it asks: the next start asks again.
    crash
    start "$slither"
    expect_recovery_question
    send_control "screenshot $out/recovery-question.png"
    wait_until "the screenshot" test -s "$out/recovery-question.png"
    click "unsaved Restore"
    wait_until "the answer" is pending none
    is path "$gait" || fail "path $(value path)"
    is dirty 1 || fail "the restored changes are not unsaved"
    near "$(gait_value lateral.amplitude_rad)" "$edited" || fail "not the edit"
    wait_until "the session written again" session_amplitude_is "$edited"
    echo "restored: $(value status)"
    quit_discarding
    ;;
  recover-keep)
    crash_then_start_with_slither
    click "unsaved Keep"
    wait_until "the new file" is path "$slither"
    is dirty 0 || fail "slither shown as unsaved"
    recovery=$(value recent | cut -d'|' -f2)
    case "$recovery" in "$HOME"/.config/gaittrust/recovered/*.session.json) ;;
      *) fail "the recovery file is not second in the recent files: $(value recent)" ;; esac
    test -s "$recovery" || fail "no recovery file $recovery"
    is theme light || fail "the theme was lost"
    wait_until "the session to name slither" session_is 's["gait_path"]' "$slither"
    [ "$(session_get 's["ui"]["theme"]')" = light ] || fail "the saved session lost the theme"
    echo "kept in $recovery; $(value status)"
    # Reopened (as File > Open recent or a drop opens it): the changes are back, unsaved.
    send_control drop "+ $recovery"
    wait_until "the recovery file" is path "$gait"
    is dirty 1 || fail "the recovered changes are not unsaved"
    near "$(gait_value lateral.amplitude_rad)" "$edited" || fail "not the edit"
    echo "reopened: amplitude $(gait_value lateral.amplitude_rad) rad, unsaved"
    quit_discarding
    ;;
  recover-discard)
    crash_then_start_with_slither
    click "unsaved Discard"
    wait_until "the new file" is path "$slither"
    is dirty 0 || fail "slither shown as unsaved"
    is theme light || fail "the theme was lost"
    value recent | tr '|' '\n' | grep -qx "$gait" || fail "sidewind left the recent files"
    quit
    [ "$(session_get 's["gait_unsaved"]')" = False ] || fail "the session still says unsaved"
    [ "$(session_get 's["ui"]["theme"]')" = light ] || fail "the saved session lost the theme"
    start
    wait_until "the restored session" is path "$slither"
    is dirty 0 || fail "unsaved after the discard"
    echo "discarded; the next start opens slither, theme $(value theme)"
    quit
    ;;
  recover-no-file)
    # Without a file argument the crashed session comes back as it was, unsaved.
    edit_and_crash
    start
    wait_until "the restored session" is path "$gait"
    is dirty 1 || fail "the restored changes are not unsaved"
    near "$(gait_value lateral.amplitude_rad)" "$edited" || fail "not the edit"
    is pending none || fail "asked $(value pending)"
    quit_discarding
    ;;
  layout)
    # The probe lists what does not fit where it is drawn ("clipped WINDOW: what"), from ImGui's
    # records of the frame: windows outside the display or their parent, widgets past a window's
    # right edge, titles longer than their bar, table cells wider than their column. A layout is
    # read once it has settled (windows auto-size over a frame or two): no `clipped` line on
    # two probes in a row, each three frames after the last.
    d=$src/tests/data
    fits() {
      frame_sync
      grep -q '^clipped' "$probe" && return 1
      frame_sync
      ! grep -q '^clipped' "$probe"
    }
    check() {
      local end=$((SECONDS + 20))
      until fits; do
        if [ "$SECONDS" -ge "$end" ]; then
          grep '^clipped' "$probe"
          send_control "screenshot $out/clipped-$1.png"
          wait_until "the screenshot" test -s "$out/clipped-$1.png"
          fail "$1: clipped (window at $out/clipped-$1.png)"
        fi
      done
      xdotool mousemove --window "$wid" 1279 799  # no tooltip in the picture
      frame_sync
      send_control "screenshot $out/$1.png"
      wait_until "the screenshot" test -s "$out/$1.png"
      echo "$1: fits; panels: $(grep '^panel ' "$probe" | cut -d' ' -f2- | tr '\n' ';')"
    }
    item_size() {  # width and height of a named item
      awk -v n="$1" '$1 == "item" { name = $2; for (i = 3; i <= NF - 4; ++i) name = name " " $i
        if (name == n) { print $(NF-1) - $(NF-3), $NF - $(NF-2); exit } }' "$probe"
    }
    start --ui-scale 1 "$gait"
    for scale in 100 150 200; do
      click View
      click "UI scale"
      click "$scale %"
      wait_until "the scale" is layout_scale "$(python3 -c "print(f'{$scale / 100:g}')")"
      click View
      click "Reset layout"
      frame_sync
      if has_item "tab Deviation"; then click "tab Deviation"; fi
      check "workbench-$scale"
      read -r pw ph < <(item_size "deviation plot")
      echo "scale $scale %: deviation plot area ${pw}x${ph} px (at least 240x160: about 100 px before)"
      [ "$pw" -ge 240 ] && [ "$ph" -ge 160 ] || fail "scale $scale %: the plot is ${pw}x${ph} px"
      if has_item "tab 3D view"; then
        click "tab 3D view"
        check "view3d-$scale"
      fi
      click "tab Gait timing"
      check "timing-$scale"
      # The Optimise tab where it is in view (at 200 % the tabbed row scrolls: its arrows reach
      # it). Its row scrolled is not clipped; its contents are checked as every panel's.
      read -r ox _ < <(centre "tab Optimise")
      if [ "$ox" -lt 1270 ]; then
        click "tab Optimise"
        check "optimise-$scale"
      fi
      click "tab Trust"
      # The replay panel with a run (its controls, statistics and view header).
      click View
      click "Replay panel"
      wait_until "the replay panel" is replay_open 1
      if [ "$(value replay_loaded)" != 1 ]; then
        send_control drop "+ $d/freiburg1_xyz-rgbdslam.txt" "+ $d/freiburg1_xyz-phase.csv" \
          "+ $d/freiburg1_xyz-groundtruth.txt"
        wait_until "the replay" is replay_loaded 1
      fi
      check "replay-$scale"
      click View
      click "Replay panel"
      wait_until "the replay panel to close" is replay_open 0
    done
    quit
    ;;
  replay-wheel)
    # The replay view zoomed about its centre: what was under the pointer slid away. The camera
    # (zoom, pan in px) is read from the probe; zoom about the pointer means
    # pan = (pointer - centre) (1 - f) + f pan_before for the zoom's factor f.
    d=$src/tests/data
    start --ui-scale 1 "$gait"
    click View
    click "Replay panel"
    wait_until "the replay panel" is replay_open 1
    send_control drop "+ $d/freiburg1_xyz-rgbdslam.txt" "+ $d/freiburg1_xyz-phase.csv"
    wait_until "the replay" is replay_loaded 1
    wait_until "the replay view" has_item "replay view"
    wait_until "the replay view to settle" settled "replay view"
    read -r cx cy < <(centre "replay view")
    px=$((cx - 140)) py=$((cy + 70))
    xdotool mousemove --window "$wid" "$px" "$py"
    frame_sync  # hovered before the wheel turns
    read -r z0 x0 y0 < <(value replay_camera)
    for _ in 1 2 3; do
      xdotool click 4  # wheel up
      frame_sync
    done
    zoomed_in() { [ "$(value replay_camera | cut -d' ' -f1)" != "$z0" ]; }
    wait_until "the zoom" zoomed_in
    frame_sync
    read -r z1 x1 y1 < <(value replay_camera)
    echo "replay camera (zoom pan_x pan_y): before $z0 $x0 $y0, after $z1 $x1 $y1;" \
      "pointer $px $py, view centre $cx $cy"
    python3 - "$z0" "$x0" "$y0" "$z1" "$x1" "$y1" "$px" "$py" "$cx" "$cy" <<'PY' ||
import sys
z0, x0, y0, z1, x1, y1, px, py, cx, cy = map(float, sys.argv[1:])
f = z1 / z0
assert f > 1.4, f"zoomed by {f}"
# The view's centre is the item's centre rounded to a pixel by the probe: within 1 px times f.
want_x = (px - cx) * (1 - f) + f * x0
want_y = (py - cy) * (1 - f) + f * y0
assert abs(x1 - want_x) <= 1.5 * f and abs(y1 - want_y) <= 1.5 * f, (x1, want_x, y1, want_y)
print(f"zoom x{f:.3f} about the pointer: pan {x1:.1f} {y1:.1f}, expected {want_x:.1f} {want_y:.1f}")
PY
      fail "the wheel did not zoom about the pointer"
    click "replay Fit"
    wait_until "Fit" is replay_camera "1 0 0"
    quit
    ;;
  *) echo "unknown test $what"; exit 2 ;;
esac
echo "ok: $what"
