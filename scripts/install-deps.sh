#!/usr/bin/env bash
# Installs the Debian packages that building, testing and the demo need, skipping those
# already present. Uses sudo when not root. `install-deps.sh fuzz` adds clang and libFuzzer
# (make fuzz); `install-deps.sh doc` installs only Doxygen (make doc).
set -euo pipefail
packages=(cmake make g++ libcgal-dev libglpk-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev
          libgtest-dev libgmock-dev libbenchmark-dev libexodusii-dev libdxflib-dev python3 python3-ezdxf python3-gmsh python3-meshio python3-netcdf4)
if [ "${1:-}" = fuzz ]; then packages+=(clang-14 libfuzzer-14-dev libclang-rt-14-dev); fi
if [ "${1:-}" = doc ]; then packages=(doxygen); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
