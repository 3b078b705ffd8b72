#!/usr/bin/env bash
# Benchmarks, one command: builds the release preset (and, for the throughput table, the
# release-native one), then runs the benchmark named. Results land in bench/results/ as JSON,
# Markdown and PNG, next to the previous figures.
#   bash bench/run.sh            # throughput (bench/throughput.py): the reference dam break on 2 and 1
#                                # threads with the ratio to DualSPHysics, the fast slide under both
#                                # couplings, the README main job's simulation, cost from 10 k to 1 M
#                                # particles and bytes per particle, portable and native builds side
#                                # by side (about 25 minutes on 2 cores); --quick for a smoke check;
#                                # --baseline OLD/landslide-solve runs a previous build in turn with this
#                                # one (4 minutes more), for a speed-up read in the same hour
#   bash bench/run.sh water      # the water benchmarks (speed vs error on V1, V2 and V3's wall
#                                # pressure at 3 resolutions each, throughput and memory; about 27 minutes)
#   bash bench/run.sh v6         # V6, the solitary wave's crest loss and celerity at h/dx = 13 and 25
#                                # (bench/v6_solitary.py; about 10 minutes)
#   bash bench/run.sh v11        # V11, the Lobovský et al. (2014) dam break: front speed and the wall
#                                # pressure at 3, 15, 30, 80 mm against the measurements, H/dx = 30, 60,
#                                # 120 (bench/v11_lobovsky.py; about 12 minutes)
#   bash bench/run.sh soil       # the soil benchmarks (bench/soil_bench.py: V4 run-out and deposit
#                                # edge at 4 resolutions, the V5 aspect-ratio sweep; about 20 minutes)
#   bash bench/run.sh v2-long    # V2's surge front to T = 9.6 against both column sizes of Martin &
#                                # Moyce's figure 3 (bench/v2_long_record.py; about a minute)
#   bash bench/run.sh peers      # the Buchner dam break against two peer simulations (bench/water_peers.py:
#                                # the pressure at 0.16 m against De Courcy et al. 2024, the surge front
#                                # against TrixiParticles.jl; H/dx = 30, 60, 120, about 8 minutes)
#   bash bench/run.sh coupled    # the soil-water benchmarks (bench/coupled_bench.py: the fast slide
#                                # against Heller & Hager at 3 resolutions, the submerged heap, coupled
#                                # throughput beside the water-only case; about 15 minutes)
#   bash bench/run.sh report     # the validation report (bench/validation_report.py: the V7 Heller &
#                                # Hager sweep and the V10 dilatancy study under both couplings, V8/V9
#                                # snapshots and gauges, the slide models, H1/H5, speed against error)
#                                # into docs/validation/; about 70 minutes;
#                                # --reuse keeps unchanged runs from build/validation_runs/;
#                                # --keep-seepage keeps the committed seepage rows (22 min instead of about 70)
#                                # --keep v7,v7_seepage,v10_seepage,hard_cases keeps those sections' committed rows
#   bash bench/run.sh spread     # the chance in one V7 run's a_M (bench/v7_spread.py: the base slide
#                                # with its launch nudged by micrometres per second, 5 runs; --seepage
#                                # for the seepage coupling; about 5 minutes); the report quotes it
#   bash bench/run.sh daemon     # only the job-service benchmarks (bench/daemon_bench.py: overhead
#                                # against landslide-solve, a 200-job submit burst, 100 watchers;
#                                # about 2 minutes); --quick works here too
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh > /dev/null
cmake --preset release > /dev/null
cmake --build --preset release
if [[ "${1:-}" == daemon ]]; then
  shift
  /usr/bin/python3 bench/daemon_bench.py --build-dir build/release "$@"
elif [[ "${1:-}" == report ]]; then
  shift
  /usr/bin/python3 bench/validation_report.py --solver build/release/solver/landslide-solve "$@"
elif [[ "${1:-}" == spread ]]; then
  shift
  /usr/bin/python3 bench/v7_spread.py --solver build/release/solver/landslide-solve "$@"
elif [[ "${1:-}" == coupled ]]; then
  shift
  /usr/bin/python3 bench/coupled_bench.py --solver build/release/solver/landslide-solve "$@"
elif [[ "${1:-}" == peers ]]; then
  shift
  /usr/bin/python3 bench/water_peers.py --solver build/release/solver/landslide-solve "$@"
elif [[ "${1:-}" == v2-long ]]; then
  shift
  /usr/bin/python3 bench/v2_long_record.py --solver build/release/solver/landslide-solve "$@"
elif [[ "${1:-}" == soil ]]; then
  shift
  /usr/bin/python3 bench/soil_bench.py --solver build/release/solver/landslide-solve "$@"
elif [[ "${1:-}" == v6 ]]; then
  shift
  /usr/bin/python3 bench/v6_solitary.py --solver build/release/solver/landslide-solve "$@"
elif [[ "${1:-}" == v11 ]]; then
  shift
  /usr/bin/python3 bench/v11_lobovsky.py --solver build/release/solver/landslide-solve "$@"
elif [[ "${1:-}" == water ]]; then
  shift
  /usr/bin/python3 bench/water_bench.py --solver build/release/solver/landslide-solve "$@"
else
  cmake --preset release-native > /dev/null
  cmake --build --preset release-native --target landslide-solve
  /usr/bin/python3 bench/throughput.py --solver build/release/solver/landslide-solve \
      --native build/release-native/solver/landslide-solve "$@"
fi
