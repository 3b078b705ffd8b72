#!/usr/bin/env bash
# Installs every Debian 12 package the build, the tests and the Python client need.
# Idempotent: packages already present are skipped without touching the network.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config ccache clang libclang-rt-14-dev
  # gRPC + protobuf (the gRPC CMake config needs protobuf-compiler-grpc's plugins to exist)
  libgrpc++-dev libgrpc-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler grpc-proto
  # solver and server libraries
  libeigen3-dev libhdf5-dev hdf5-tools libsqlite3-dev sqlite3
  libyaml-cpp-dev libcli11-dev libspdlog-dev libssl-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # Python client and its tests (run with /usr/bin/python3, never a pyenv shim)
  python3 python3-grpcio python3-protobuf python3-numpy python3-h5py python3-matplotlib
  python3-pytest python3-yaml
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
