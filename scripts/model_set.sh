#!/usr/bin/env bash
# The model-set test: installs Debian's libcgal-demo (CGAL's data set) when it is missing,
# extracts the models of scripts/models.list into MODEL_DIR and runs the test binary on them.
# Exit 77 (ctest: skipped), with the reason, where the package cannot be installed.
# usage: scripts/model_set.sh TEST_BINARY MODEL_DIR [gtest options]
set -euo pipefail
bin=$1
dir=$2
shift 2
data=/usr/share/doc/libcgal-dev/data.tar.gz
if [ ! -f "$data" ]; then
  echo "model_set: installing libcgal-demo (CGAL's data set)" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  if ! "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends libcgal-demo >&2; then
    "${sudo_cmd[@]}" apt-get update -q >&2 || true
    if ! "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends libcgal-demo >&2; then
      echo "model_set: SKIPPED: Debian's libcgal-demo cannot be installed here, so the model tests did not run" >&2
      exit 77
    fi
  fi
fi
mapfile -t models < <(grep -v '^#' "$(dirname "$0")/models.list" | grep .)
if [ ${#models[@]} -eq 0 ]; then
  echo "model_set: scripts/models.list names no model" >&2
  exit 1
fi
mkdir -p "$dir"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
tar xzf "$data" -C "$tmp" "${models[@]/#/data/meshes/}"
for m in "${models[@]}"; do cp "$tmp/data/meshes/$m" "$dir/$m.part" && mv "$dir/$m.part" "$dir/$m"; done
RAYCERT_MODELS=$dir "$bin" "$@"
