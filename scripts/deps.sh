# Sourced by scripts/run and scripts/test: installs the Debian 12 packages the
# build, the tests and the sample data need, and only those that are missing.
STAMPFORGE_PACKAGES=(
  cmake ninja-build g++ pkg-config
  qt6-base-dev libqt6opengl6-dev
  qt6-declarative-dev # QJSEngine: trajectory scripts (core/script)
  libvtk9-dev libeigen3-dev libassimp-dev libopenmesh-dev
  libsuitesparse-dev   # CHOLMOD: the accurate model's sparse Cholesky factor
  libopenblas0-pthread # its BLAS (Debian switches libblas.so.3 to it): 2-3x faster factors
  xvfb xauth libgl1-mesa-dri
  assimp-testmodels   # real-world meshes for the import tests
  slurm-wlm munge     # a one-node cluster for the sharded-training test (tests/slurm)
)

stampforge_install_deps() {
  local missing=()
  for p in "${STAMPFORGE_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "Installing: ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Configures (once) and builds BUILD_DIR with the given extra CMake options.
stampforge_build() {
  local dir="$1"; shift
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S "$STAMPFORGE_ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
  fi
  cmake --build "$dir" --parallel "$(nproc)"
}
