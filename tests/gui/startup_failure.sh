#!/usr/bin/env bash
# Issue 13: `follicle` started on a mesh or style it cannot open, answered as a person would
# (xdotool: the pointer over the message, a click, Return). Passes when the message comes
# alone (no progress dialog left on screen), stderr names NAMED, and once answered the app
# exits with status 1 (it exited 0, silently, under a progress dialog that did not answer).
#   startup_failure.sh NAMED FOLLICLE ARGS...
# Needs an X server ($DISPLAY) with no other client's windows over the message: ctest runs it on
# one of its own (tests/support/run-with-xvfb.sh).
set -u
named=$1
shift
home=$(mktemp -d)
pid=
cleanup() {
  [ -n "$pid" ] && kill "$pid" 2>/dev/null
  rm -rf "$home"
}
trap cleanup EXIT
fail() {
  echo "startup_failure: $*" >&2
  echo "--- follicle's stderr:" >&2
  cat "$home/stderr" >&2
  exit 1
}
mkdir -m 700 "$home/runtime"
HOME=$home XDG_RUNTIME_DIR=$home/runtime XDG_CONFIG_HOME=$home/config \
  XDG_DATA_HOME=$home/data XDG_CACHE_HOME=$home/cache "$@" 2>"$home/stderr" &
pid=$!

# The app's visible windows, one "id title" per line.
windows() {
  xdotool search --onlyvisible --classname follicle 2>/dev/null | while read -r id; do
    echo "$id $(xdotool getwindowname "$id" 2>/dev/null)"
  done
}

box=
for _ in $(seq 1 1200); do
  box=$(windows | awk '$2 == "Cannot" && $3 == "open" { print $1; exit }')
  [ -n "$box" ] && break
  kill -0 "$pid" 2>/dev/null || fail "follicle ended before it showed a message"
  sleep 0.1
done
[ -n "$box" ] || fail "no 'Cannot open' message within 120 s"
# Longer than the progress dialog's minimum duration: a dialog left alive would show by now.
sleep 1
others=$(windows | grep -v -e "^$box " -e " — Follicle$")
[ -z "$others" ] || fail "other windows are up with the message: $others"
grep -qF -- "$named" "$home/stderr" || fail "stderr does not name $named"

eval "$(xdotool getwindowgeometry --shell "$box")"
xdotool mousemove $((X + WIDTH / 2)) $((Y + 20)) click 1 sleep 0.3 key Return
for _ in $(seq 1 100); do
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
kill -0 "$pid" 2>/dev/null && fail "follicle still runs 10 s after its message was answered"
wait "$pid"
status=$?
pid=
[ "$status" -eq 1 ] || fail "exit status $status, expected 1"
echo "startup_failure: message alone, stderr names $named, exit status 1"
