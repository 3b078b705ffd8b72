#!/usr/bin/env bash
# The README's main-job command: install, build, start landslided on loopback with its
# embedded defaults (data directory ./data), run the main job against it, stop the daemon.
#
# What the main job is today: the daemon validates every bundled scene (particles, time step,
# cost) and screens the bundled fast subaerial slide with Heller & Hager (2010); then the
# Martin & Moyce dam break is submitted to the daemon and watched with the progress bar, its
# result downloaded (checksum verified), and the job ends with its probe summary and a plot
# against the experiment. Once soil-water coupling lands the job is the subaerial slide.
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

echo
out="$data/main_job"
mkdir -p "$out"
echo "Submitting scenes/dam_break_martin_moyce.yaml to landslided and watching it:" >&2
cli="$bin/client/cli/landslide"
job=$("$cli" submit scenes/dam_break_martin_moyce.yaml --label source=main-job)
"$cli" watch "$job"
"$cli" status "$job"
"$cli" result "$job" -o "$out/dam_break_martin_moyce.h5"
PYTHONPATH=client/python /usr/bin/python3 -m landslide_client "$out/dam_break_martin_moyce.h5" \
    -o "$out/dam_break_martin_moyce.png" --martin-moyce front \
    --reference-csv tests/data/martin_moyce_1952_surge_front.csv
