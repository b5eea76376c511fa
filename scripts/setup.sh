# Shared by scripts/demo and scripts/test: installs the Debian packages the build needs
# (only those missing, so a second run costs nothing), then configures and builds a preset.
# Sourced, not executed.

BREPSCOPE_PACKAGES=(cmake g++ ninja-build ccache pkg-config libeigen3-dev libcgal-dev
                    libgmp-dev libmpfr-dev catch2 libbenchmark-dev nlohmann-json3-dev
                    clang-14 libclang-rt-14-dev   # clang: the libFuzzer CTest
                    # the Python module, its tests and the Dask driver
                    pybind11-dev python3-dev python3-numpy python3-pytest python3-distributed
                    # the report's three.js, and the headless browser its tests drive
                    libjs-three chromium chromium-driver python3-selenium)

brepscope_install_packages() {
  local missing=()
  local pkg
  for pkg in "${BREPSCOPE_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "brepscope: installing Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    sudo="sudo"
  fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
}

# brepscope_build <preset>: configure once, then build incrementally.
brepscope_build() {
  local preset=$1
  if [ ! -f "build/$preset/build.ninja" ]; then
    cmake --preset "$preset"
  fi
  cmake --build --preset "$preset"
}
