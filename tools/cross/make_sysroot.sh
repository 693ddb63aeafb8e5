#!/usr/bin/env bash
# Builds an aarch64 (Debian 12 arm64) sysroot for cross-compiling uvms,
# WITHOUT touching the host's package database:
#
#   tools/cross/make_sysroot.sh [SYSROOT_DIR]
#
# Default: ~/.cache/uvms/sysroot-arm64 ($XDG_CACHE_HOME/uvms/...), outside
# the checkout, the default of tools/cross/aarch64-linux-gnu.cmake too. Not in
# the source tree: CMake refuses to export targets (find_package(uvms)) whose
# include paths -- the sysroot's, for urdfdom and the others -- lie inside it;
# and clones of the repository (CI's fresh clone) share one sysroot.
#
# Why not `dpkg --add-architecture arm64 && apt-get install ...:arm64`? In
# Debian 12 the arm64 -dev packages of Ceres, LCM, yaml-cpp, urdfdom,
# GoogleTest and AprilTag are not co-installable with the amd64 ones:
# installing them silently removes the host's and the native build breaks.
# Instead a private apt configuration (its own sources, lists, cache and an
# empty dpkg status) resolves the arm64 dependency closure, downloads the
# .debs, and `dpkg -x` unpacks them into the folder. Absolute symlinks are
# rewritten relative so they resolve inside the sysroot.
#
# Idempotent: a stamp records the package list; an up-to-date sysroot is kept.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
SYSROOT="$(realpath -m "${1:-${XDG_CACHE_HOME:-${HOME}/.cache}/uvms/sysroot-arm64}")"
WORK="${SYSROOT}.apt"
if [[ "${SYSROOT}/" == "${ROOT}/"* ]]; then
  echo "[sysroot] ${SYSROOT} is inside the source tree ${ROOT}: CMake cannot export" \
    "targets with include paths there; choose a folder outside it" >&2
  exit 2
fi

# The target's runtime and -dev packages (the same set tools/setup.sh installs
# for the host build, minus host-only tools).
PACKAGES=(
  libc6-dev libstdc++-12-dev
  libeigen3-dev liburdfdom-dev liburdfdom-headers-dev libconsole-bridge-dev
  libopencv-dev libapriltag-dev libceres-dev libyaml-cpp-dev
  liblcm-dev libglib2.0-dev libgtest-dev libgmock-dev libbenchmark-dev
  libaravis-dev libusb-1.0-0-dev
)

# dpkg -x runs no maintainer scripts, so the update-alternatives links that
# make libblas.so / liblapack.so resolve (Ceres needs them through
# SuiteSparse) do not exist: create them, preferring ATLAS as the host does.
provide_alternatives() {
  local libdir="$1/usr/lib/aarch64-linux-gnu"
  for lib in libblas.so libblas.so.3 liblapack.so liblapack.so.3; do
    [[ -e "${libdir}/${lib}" ]] && continue
    for provider in atlas openblas-pthread blas lapack; do
      if [[ -e "${libdir}/${provider}/${lib}" ]]; then
        ln -sfn "${provider}/${lib}" "${libdir}/${lib}"
        break
      fi
    done
  done
}
stamp="${SYSROOT}/.uvms-sysroot"
want="$(printf '%s\n' "${PACKAGES[@]}" | sha256sum | cut -d' ' -f1)"
if [[ -f "${stamp}" && "$(cat "${stamp}")" == "${want}" ]]; then
  echo "[sysroot] up to date: ${SYSROOT}"
  exit 0
fi

echo "[sysroot] resolving arm64 packages into ${SYSROOT}"
rm -rf "${SYSROOT}" "${WORK}"
mkdir -p "${WORK}/etc/apt/preferences.d" "${WORK}/etc/apt/sources.list.d" \
  "${WORK}/lists/partial" "${WORK}/cache/archives/partial" "${SYSROOT}"
touch "${WORK}/status"
keyring=/usr/share/keyrings/debian-archive-keyring.gpg
{
  echo "deb [arch=arm64 signed-by=${keyring}] http://deb.debian.org/debian bookworm main"
  echo "deb [arch=arm64 signed-by=${keyring}] http://deb.debian.org/debian bookworm-updates main"
  echo "deb [arch=arm64 signed-by=${keyring}] http://deb.debian.org/debian-security bookworm-security main"
} >"${WORK}/etc/apt/sources.list"

apt_private=(
  -o "Dir::Etc=${WORK}/etc/apt"
  -o "Dir::State=${WORK}"
  -o "Dir::State::Lists=${WORK}/lists"
  -o "Dir::State::status=${WORK}/status"
  -o "Dir::Cache=${WORK}/cache"
  -o "APT::Architecture=arm64"
  -o "APT::Architectures=arm64"
  -o "Debug::NoLocking=1"
  # The private folders belong to the caller (root's home is closed to the
  # _apt user, which would make apt warn and download unsandboxed anyway).
  -o "APT::Sandbox::User=$(id -un)"
)
apt-get "${apt_private[@]}" -qq update
apt-get "${apt_private[@]}" -qq -y --download-only --no-install-recommends install "${PACKAGES[@]}"

echo "[sysroot] unpacking $(ls "${WORK}"/cache/archives/*.deb | wc -l) packages"
for deb in "${WORK}"/cache/archives/*.deb; do
  dpkg-deb -x "${deb}" "${SYSROOT}"
done

# Debian 12 is merged-/usr: make /lib and /bin point into /usr as on the target.
for dir in lib bin sbin; do
  if [[ -d "${SYSROOT}/${dir}" && ! -L "${SYSROOT}/${dir}" ]]; then
    cp -a "${SYSROOT}/${dir}/." "${SYSROOT}/usr/${dir}/"
    rm -rf "${SYSROOT:?}/${dir}"
  fi
  [[ -e "${SYSROOT}/${dir}" ]] || ln -s "usr/${dir}" "${SYSROOT}/${dir}"
done

# Absolute symlinks (libfoo.so -> /usr/lib/aarch64-linux-gnu/libfoo.so.1)
# would point at the host's files: make them relative to their own folder.
while IFS= read -r -d '' link; do
  target="$(readlink "${link}")"
  if [[ "${target}" == /* ]]; then
    ln -sfn "$(realpath -m --relative-to="$(dirname "${link}")" "${SYSROOT}${target}")" "${link}"
  fi
done < <(find "${SYSROOT}" -type l -print0)

provide_alternatives "${SYSROOT}"

# Some packages' CMake exports (Ceres's BLAS/LAPACK, for one) hard-code the
# target's absolute library paths, which CMAKE_SYSROOT does not re-root:
# prefix them with ${CMAKE_SYSROOT}, evaluated when the file is included.
find "${SYSROOT}/usr/lib" "${SYSROOT}/usr/share" -name '*.cmake' -path '*cmake*' -print0 |
  xargs -0 sed -i -E 's#(["; ])/usr/lib/aarch64-linux-gnu/#\1${CMAKE_SYSROOT}/usr/lib/aarch64-linux-gnu/#g'
rm -rf "${WORK}"
echo "${want}" >"${stamp}"
echo "[sysroot] ready: ${SYSROOT} ($(du -sh "${SYSROOT}" | cut -f1))"
