#!/usr/bin/env bash
# Installs pkmfe's build and test dependencies from Debian 12 packages (run as root).
# openmpi-bin, libopenmpi-dev: optional (`mpirun -np N pkmfe optimize`, CMake PKMFE_WITH_MPI).
# libopenblas0-pthread: OpenBLAS, which Debian's BLAS/LAPACK alternatives then select for
# libblas.so.3 / liblapack.so.3 (CHOLMOD's supernodal kernels); threads: solver/blas_threads.hpp.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake ninja-build pkg-config git ca-certificates \
  libeigen3-dev libsuitesparse-dev libspectra-dev libsundials-dev \
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libpng-dev libssl-dev libmuparser-dev \
  libpagmo-dev libgtest-dev libgmock-dev libbenchmark-dev \
  libopenblas0-pthread \
  openmpi-bin libopenmpi-dev \
  clang libclang-rt-14-dev clang-format calculix-ccx python3 >/dev/null
