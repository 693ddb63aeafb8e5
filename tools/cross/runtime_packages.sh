#!/usr/bin/env bash
# Prints the Debian packages the target needs to run the cross-built
# binaries: what `apt-get install` on the vehicle computer must get.
#
#   tools/cross/runtime_packages.sh INSTALL_PREFIX/bin
#
# Reads each binary's NEEDED shared libraries (aarch64-linux-gnu-readelf)
# and names the package that ships each library. The lookup runs in the
# host's package database: Debian names a library's package the same on
# every architecture, and the host has every one of them installed as a
# dependency of the -dev packages tools/setup.sh installs. uvms's own
# libraries are static and Ceres links statically, so only system
# libraries appear.
set -euo pipefail

bin_dir="${1:?usage: $0 INSTALL_PREFIX/bin}"
triplet="$(gcc -print-multiarch)"

# dpkg records some libraries under /lib (libc6, libgcc-s1), others under
# /usr/lib, although merged /usr makes both paths one folder; BLAS and LAPACK
# are update-alternatives links, owned by no package: their target is.
host_package() {
  local path
  for path in "/usr/lib/${triplet}/$1" "/lib/${triplet}/$1" \
    "$(realpath -q "/usr/lib/${triplet}/$1" || true)"; do
    if dpkg -S "${path}" 2>/dev/null | head -n 1 | cut -d: -f1 | grep .; then
      return 0
    fi
  done
  return 1
}
mapfile -t libraries < <(
  for binary in "${bin_dir}"/*; do
    aarch64-linux-gnu-readelf -d "${binary}" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'
  done | sort -u
)
for library in "${libraries[@]}"; do
  case "${library}" in
    ld-linux-*) echo libc6 ;;  # the dynamic loader's host name differs
    *)
      if ! host_package "${library}"; then
        echo "runtime_packages: no host package ships ${library}" >&2
        exit 1
      fi
      ;;
  esac
done | sort -u
