#!/usr/bin/env bash
# run-with-xvfb.sh COMMAND [ARG...]: runs COMMAND on an X server of its own and exits with its
# status. Every test that renders goes through it (Debian's VTK renders only through X, even
# off-screen), so ctest needs no X server around it and tests share none.
#
# Why not one Xvfb for the whole run (xvfb-run around ctest): a shared server is a shared
# state. Started without -noreset it resets whenever its last client leaves, and a test that
# connects during the reset gets "bad X server connection"; one server dying or wedging fails
# every test after it; -a picks its display number by looking for lock files, racing with the
# other servers started on the machine at the same moment. Here:
#   - Xvfb picks a free display itself (-displayfd: it binds first, then reports the number),
#   - it writes the number only once it accepts connections, and COMMAND starts only then,
#   - -noreset: it never resets, however often COMMAND's clients come and go,
#   - it is stopped when COMMAND ends (and with it when ctest kills the test on a timeout).
set -uo pipefail

if [ $# -eq 0 ]; then
  echo "usage: run-with-xvfb.sh COMMAND [ARG...]" >&2
  exit 2
fi
if ! command -v Xvfb >/dev/null; then
  echo "run-with-xvfb.sh: Xvfb not found (package xvfb; scripts/install-deps.sh)" >&2
  exit 2
fi

dir=$(mktemp -d "${TMPDIR:-/tmp}/follicle-xvfb.XXXXXX") || exit 2
server=
cleanup() {
  if [ -n "$server" ]; then
    kill "$server" 2>/dev/null
    wait "$server" 2>/dev/null
  fi
  rm -rf "$dir"
}
trap cleanup EXIT
trap 'exit 143' TERM
trap 'exit 130' INT

mkfifo "$dir/displayfd"
# No -auth: the server listens only on its local socket (Debian's Xvfb has TCP off), for the
# processes of this test; the display number is known to nobody else.
Xvfb -displayfd 3 -screen 0 1280x1024x24 -noreset -nolisten tcp 3>"$dir/displayfd" \
  2>"$dir/xvfb.log" &
server=$!
# The server writes "<number>\n" when ready; EOF (it died) or 120 s (a very loaded machine)
# without it is a failure of the test's set-up, reported as such.
display=
if ! read -r -t 120 display <"$dir/displayfd" || [ -z "$display" ]; then
  echo "run-with-xvfb.sh: Xvfb did not start: $(tr '\n' ' ' <"$dir/xvfb.log")" >&2
  exit 2
fi
export DISPLAY=":$display"
unset XAUTHORITY

"$@"
