#!/usr/bin/env bash
# CTest driver for glint-host (samples/host/CMakeLists.txt), on lavapipe.
#   run_host_test.sh matches-forward HOST FORWARD IMGDIFF WORK TOLERANCE MAX_FAILING [options...]
#     glint-host renders 5 frames (2 in flight) with --validation (Khronos layer +
#     synchronization validation; the loader must report inserting the layer), must exit 0
#     with no validation message, and its PNG must match glint-forward's (same options
#     less the host's --depth and --reversed-z, same frame count) by glint-imgdiff at the given tolerance.
#   run_host_test.sh validation-exit HOST WORK
#     with best-practices warnings forced on through the layer's VK_LAYER_ENABLES, the
#     host must exit 3: its validation guard counts every warning.
# Exit 0: pass; anything else: fail, with the reason on stderr.
set -uo pipefail

fail() { echo "run_host_test: FAIL: $*" >&2; exit 1; }

mode=$1
host=$2

case "$mode" in
matches-forward)
  forward=$3 imgdiff=$4 work=$5 tolerance=$6 maxFailing=$7
  shift 7
  mkdir -p "$work" && rm -f "$work"/host.png "$work"/forward.png "$work"/diff.png
  VK_LOADER_DEBUG=info "$host" --validation --frames 5 --size 320x180 --out "$work/host.png" "$@" \
    > "$work/host.log" 2>&1
  rc=$?
  grep -v "^\(INFO\|DEBUG\|LAYER\|DRIVER\|WARNING\|ERROR\)" "$work/host.log" # the host's own lines
  [ $rc -eq 0 ] || fail "glint-host exited with $rc (3: validation messages; see $work/host.log)"
  grep -q "Insert instance layer \"\?VK_LAYER_KHRONOS_validation" "$work/host.log" ||
    fail "the loader did not insert VK_LAYER_KHRONOS_validation (see $work/host.log)"
  grep -qF "rendered 5 frame(s) at 320x180, 2 in flight" "$work/host.log" || fail "glint-host did not render 5 frames"
  grep -qF "validation: on, 0 message(s)" "$work/host.log" || fail "glint-host reported validation messages"
  forwardArgs=()
  while [ $# -gt 0 ]; do
    case "$1" in
    --depth) shift 2 ;; # the host's depth format; glint-forward's depth is D32
    --reversed-z) shift ;; # the host's depth convention; glint-forward's is standard
    *) forwardArgs+=("$1"); shift ;;
    esac
  done
  "$forward" --frames 5 --size 320x180 --out "$work/forward.png" "${forwardArgs[@]}" > "$work/forward.log" 2>&1 ||
    fail "glint-forward failed: $(cat "$work/forward.log")"
  "$imgdiff" "$work/host.png" "$work/forward.png" --tolerance "$tolerance" --max-failing "$maxFailing" \
    --diff "$work/diff.png" ||
    fail "glint-host's image differs from glint-forward's beyond $tolerance/255 on $maxFailing of the pixels (see $work/diff.png)"
  ;;
validation-exit)
  work=$3
  mkdir -p "$work"
  VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT "$host" --validation --frames 2 --size 64x36 \
    --out "$work/best-practices.png" > "$work/best-practices.log" 2>&1
  rc=$?
  tail -n 3 "$work/best-practices.log"
  [ $rc -eq 3 ] || fail "glint-host exited with $rc under best-practices warnings, expected 3"
  grep -q "glint-host: validation: .*BestPractices" "$work/best-practices.log" ||
    fail "glint-host did not print the layer's messages"
  ;;
*)
  fail "unknown mode '$mode'"
  ;;
esac
