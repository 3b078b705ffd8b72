#!/usr/bin/env bash
# The README's main-job command: install, build, start landslided on loopback with its
# embedded defaults (data directory ./data), run the main job against it, stop the daemon.
#
# The main job: the daemon validates every bundled scene (particles, time step, cost) and
# screens the bundled fast subaerial slide with Heller & Hager (2010); then that slide is
# submitted to the daemon in the configuration the V7 sweep validates at dx = 1 cm (its
# granulate permeable: the seepage coupling with Fritz's porosity 0.39 and 4 mm grains; to
# t = 1.6 s, when the crest has passed the last gauge) and watched with the progress bar, its
# result downloaded (checksum verified), and the job ends with the gauge summaries and a plot of
# the gauges against the screening's a_M and its +-30 % scatter. About 10 minutes on 2 cores.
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
     "(V_s = 4.83 m/s, the centroid's speed at the still-water level; s = 0.15 m, 0.12 m^3 per metre, h = 0.3 m, 45°):"
screening=$("$bin/client/cli/landslide" screen --speed 4.83 --thickness 0.15 --volume 0.06 --width 0.5 \
    --density 1620 --porosity 0.39 --depth 0.3 --angle 45 --distance 1 --distance 2 --distance 3 --distance 4)
echo "$screening"
a_m=$(sed -n 's/.*a_M = \([0-9.]*\) m.*/\1/p' <<<"$screening")

echo
out="$data/main_job"
mkdir -p "$out"
echo "Submitting scenes/fast_slide_subaerial.yaml (seepage coupling, to t = 1.6 s) to landslided and watching it:" >&2
cli="$bin/client/cli/landslide"
job=$("$cli" submit scenes/fast_slide_subaerial.yaml --label source=main-job \
    --set numerics.coupling=COUPLING_SEEPAGE --set 'slides[0].drucker_prager.porosity=0.39' \
    --set 'slides[0].drucker_prager.grain_diameter=0.004' --set run.end_time=1.6)
"$cli" watch "$job"
"$cli" status "$job"
"$cli" result "$job" -o "$out/fast_slide_subaerial.h5"
PYTHONPATH=client/python /usr/bin/python3 -m landslide_client "$out/fast_slide_subaerial.h5" \
    -o "$out/fast_slide_subaerial_gauges.png" --gauges-only \
    --expected-crest "$a_m" --expected-label "Heller & Hager a_M"
