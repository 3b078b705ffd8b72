#!/usr/bin/env bash
# The README's main-job command: install, build, start landslided on loopback with its
# embedded defaults (data directory ./data), run the main job against it, stop the daemon.
#
# What the main job is today: the solver does not run scenes yet (issue 3), so the job
# validates every bundled scene on the server (particles, time step, cost) and asks for the
# Heller & Hager screening estimate of the bundled fast subaerial slide. When the solver and
# the job service land, this script submits the slide scene, watches it with a progress bar,
# and ends with the gauge results and a plot.
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install-deps.sh
cmake --preset release > /dev/null
cmake --build --preset release

bin=build/release
data=${LANDSLIDE_DATA_DIR:-$PWD/data}
mkdir -p "$data"
listen=${LANDSLIDE_LISTEN:-127.0.0.1:50051}

# Start the daemon and wait for its "listening on" line (no polling).
coproc DAEMON { exec "$bin/server/landslided" --listen "$listen" --data-dir "$data" 2>>"$data/landslided.log"; }
daemon_pid=$DAEMON_PID
stop_daemon() { kill -TERM "$daemon_pid" 2>/dev/null && wait "$daemon_pid" || true; }
trap stop_daemon EXIT
if ! read -r line <&"${DAEMON[0]}"; then
  echo "main-job: landslided did not start; see $data/landslided.log" >&2
  exit 1
fi
server=${line##* }
echo "main-job: landslided is listening on $server (log: $data/landslided.log)" >&2

export LANDSLIDE_SERVER=$server
for scene in scenes/*.yaml; do
  "$bin/client/cli/landslide" validate "$scene"
  echo
done

echo "Heller & Hager (2010) screening of scenes/fast_slide_subaerial.yaml" \
     "(V_s = 5 m/s, s = 0.15 m, 0.12 m^3 per metre, h = 0.3 m, 45°):"
"$bin/client/cli/landslide" screen --speed 5 --thickness 0.15 --volume 0.06 --width 0.5 --density 1620 \
    --porosity 0.39 --depth 0.3 --angle 45 --distance 1 --distance 2 --distance 3 --distance 4
