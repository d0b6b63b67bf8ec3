#!/usr/bin/env bash
# The real binary under a fresh X server: starts on the default track, File > Quit by the
# keyboard shortcut Ctrl+Q, exit code 0.
set -u
BIN="$1"
export XDG_CONFIG_HOME="$(mktemp -d)" XDG_DATA_HOME="$(mktemp -d)" XDG_RUNTIME_DIR="$(mktemp -d)"
"$BIN" > "$XDG_RUNTIME_DIR/out.txt" 2>&1 &
pid=$!
for i in $(seq 1 100); do
  wid=$(xdotool search --onlyvisible --name "^Scaffold" 2>/dev/null | head -1)
  [ -n "$wid" ] && break
  sleep 0.1
done
if [ -z "${wid:-}" ]; then echo "no Scaffold window appeared"; cat "$XDG_RUNTIME_DIR/out.txt"; kill $pid; exit 1; fi
sleep 1
# No window manager: give the window the X input focus (Qt then activates it), put the
# pointer over it, and type with XTEST (real key events; Qt ignores synthetic XSendEvent ones).
xdotool windowfocus "$wid" 2>/dev/null
sleep 0.5
xdotool mousemove --window "$wid" 300 300
sleep 0.3
xdotool key ctrl+q
for i in $(seq 1 100); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
if kill -0 $pid 2>/dev/null; then echo "still running after Ctrl+Q"; kill $pid; exit 1; fi
wait $pid
rc=$?
echo "exit code $rc"
exit $rc
