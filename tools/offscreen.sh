#!/bin/sh
# Run a command (pvpython ...) under a private virtual X server, for machines without a
# display: Debian's ParaView renders through X even off screen. Xvfb picks a free display
# itself (-displayfd: no race with servers starting or stopping beside it) and reports it
# once it accepts connections. -noreset: otherwise the server resets when its first client
# leaves, and ParaView, which opens and closes a probe connection first, then fails to
# connect ("bad X server connection") about one time in three. The server is stopped, and
# waited for, when the command ends. Exit status: the command's, or 1 if Xvfb did not start.
set -u
dir=$(mktemp -d "${TMPDIR:-/tmp}/rdem_xvfb.XXXXXX") || exit 1
Xvfb -displayfd 3 -screen 0 1600x1200x24 -nolisten tcp -noreset 3>"$dir/display" 2>"$dir/log" &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null; wait "$xvfb" 2>/dev/null; rm -rf "$dir"' EXIT
tries=0
while [ ! -s "$dir/display" ]; do
  if ! kill -0 "$xvfb" 2>/dev/null || [ "$tries" -ge 300 ]; then
    echo "offscreen.sh: Xvfb did not start:" >&2
    cat "$dir/log" >&2
    exit 1
  fi
  tries=$((tries + 1))
  sleep 0.1
done
status=0
DISPLAY=":$(head -n 1 "$dir/display")" "$@" || status=$?
exit "$status"
