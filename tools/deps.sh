# Sourced by tools/demo and tools/test: installs the Debian packages nidplan builds with, if any
# is missing (a fresh machine has none of them), then configures and builds in build/.

NIDPLAN_PACKAGES=(
  cmake g++ make pkg-config
  libeigen3-dev libompl-dev libfcl-dev libbullet-dev liburdfdom-dev libsuitesparse-dev
  libassimp-dev              # robot link meshes: STL, COLLADA (docs/robots.md)
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libjs-three                # three.js, inlined into the viewer pages (docs/viewer.md)
  chromium zlib1g-dev        # the viewer's browser tests: headless Chromium, its PNGs read
  libopenmpi-dev openmpi-bin # mpirun: trials spread over processes and machines (docs/cluster.md)
)

nidplan_install_deps() {
  local missing=()
  for p in "${NIDPLAN_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "nidplan: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

nidplan_build() {
  local jobs
  jobs=$(nproc 2>/dev/null || echo 2)
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DNIDPLAN_WERROR=ON "$@" >/dev/null
  cmake --build build -j"$jobs"
}
