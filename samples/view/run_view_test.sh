#!/usr/bin/env bash
# CTest driver for glint-view (samples/view/CMakeLists.txt). Runs it under a virtual X
# server (xvfb-run -a picks a free display) on lavapipe with validation + synchronization
# validation, and checks what it printed and wrote. Exit 0: pass; anything else: fail,
# with the reason on stderr.
#   run_view_test.sh screenshot GLINT_VIEW GLINT_DEFERRED GLINT_IMGDIFF WORK_DIR
#   run_view_test.sh interactive GLINT_VIEW WORK_DIR
#   run_view_test.sh no-display GLINT_VIEW WORK_DIR
set -uo pipefail

fail() { echo "run_view_test: FAIL: $*" >&2; exit 1; }

mode=$1
view=$2

run_in_xvfb() { # log file, then glint-view's arguments
  local log=$1; shift
  command -v xvfb-run > /dev/null || fail "xvfb-run not found (Debian package xvfb; scripts/install-deps.sh)"
  # A 24-bit screen: lavapipe then offers B8G8R8A8_SRGB for the X surface.
  xvfb-run -a -s "-screen 0 640x480x24 -nolisten tcp" "$view" "$@" > "$log" 2>&1
  local rc=$?
  cat "$log"
  return $rc
}

expect_line() { # log file, fixed string
  grep -qF -- "$2" "$1" || fail "glint-view did not print '$2'"
}

case "$mode" in
screenshot)
  deferred=$3 imgdiff=$4 work=$5
  mkdir -p "$work" && rm -f "$work"/view.png "$work"/deferred.png "$work"/diff.png
  # Orbit for 29 frames (the graph, ImGui and frames in flight all run), then the last
  # frame with the scene's own camera and the panel hidden: the screenshot.
  run_in_xvfb "$work/view.log" --frames 30 --orbit --camera-fixed --size 320x180 \
    --screenshot "$work/view.png" --dot "$work/view.dot"
  rc=$?
  [ $rc -eq 0 ] || fail "glint-view exited with $rc (3: the validation layer reported problems)"
  expect_line "$work/view.log" "presented 30 frame(s) at 320x180"
  expect_line "$work/view.log" "validation: 0 error(s), 0 warning(s)"
  grep -q '"swapchain' "$work/view.dot" || fail "the graph DOT has no swapchain import"
  grep -q 'label="imgui' "$work/view.dot" && fail "the screenshot frame's graph has an imgui pass (panel not hidden)"
  "$deferred" --size 320x180 --out "$work/deferred.png" > "$work/deferred.log" 2>&1 ||
    fail "glint-deferred failed: $(cat "$work/deferred.log")"
  "$imgdiff" "$work/view.png" "$work/deferred.png" --diff "$work/diff.png" ||
    fail "glint-view's screenshot differs from glint-deferred's image (see $work/diff.png)"
  ;;
interactive)
  work=$3
  mkdir -p "$work" && rm -f "$work"/saved.png "$work"/last.png
  # Pipelines, tracers, debug views and aliasing switch every 4 frames, the panel is drawn
  # every frame, the window is resized halfway (swapchain recreation), the panel's "save
  # PNG" is pressed once (copy before the ImGui pass) and the last frame is shot with the
  # panel (copy after it).
  run_in_xvfb "$work/interactive.log" --frames 34 --cycle --resize 256x144 --size 320x180 \
    --present-mode mailbox --png-path "$work/saved.png" --screenshot "$work/last.png" --screenshot-panel
  rc=$?
  [ $rc -eq 0 ] || fail "glint-view exited with $rc (3: the validation layer reported problems)"
  expect_line "$work/interactive.log" "presented 34 frame(s) at 256x144"
  expect_line "$work/interactive.log" "validation: 0 error(s), 0 warning(s)"
  grep -qE "swapchain recreated [1-9][0-9]* time" "$work/interactive.log" || fail "the swapchain was not recreated"
  [ -s "$work/saved.png" ] || fail "the panel's save PNG wrote nothing"
  [ -s "$work/last.png" ] || fail "--screenshot with --screenshot-panel wrote nothing"
  ;;
no-display)
  work=$3
  mkdir -p "$work"
  env -u DISPLAY -u WAYLAND_DISPLAY "$view" --frames 1 > "$work/no-display.log" 2>&1
  rc=$?
  cat "$work/no-display.log"
  [ $rc -eq 1 ] || fail "without a display glint-view exited with $rc, expected 1"
  grep -q "no display" "$work/no-display.log" || fail "no 'no display' message"
  grep -q "glint-deferred or glint-forward" "$work/no-display.log" || fail "no pointer to the headless samples"
  # Usage errors exit 2 before any window (there is no display here to open one on anyway).
  env -u DISPLAY -u WAYLAND_DISPLAY "$view" --size 0x10 > /dev/null 2>&1
  rc=$?
  [ $rc -eq 2 ] || fail "a bad --size exited with $rc, expected 2"
  env -u DISPLAY -u WAYLAND_DISPLAY "$view" --screenshot x.png > /dev/null 2>&1
  rc=$?
  [ $rc -eq 2 ] || fail "--screenshot without --frames exited with $rc, expected 2"
  ;;
*)
  fail "unknown mode '$mode'"
  ;;
esac
echo "run_view_test: $mode passed"
