#!/usr/bin/env bash
# cmake --install into a temporary prefix, then configure, build and run a consumer project
# that finds photogonio with find_package (the CMake package configuration).
set -euo pipefail
build_dir=$1
src_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
test -x "$work/prefix/bin/photogonio"
"$work/prefix/bin/photogonio" --version
# The installed CLI loads its image-codec plugin from the installed tree (core/plugin.h): the
# dynamic loader's record (LD_DEBUG=libs) names the file it initialised.
printf '{"model":"lambert","params":{"kd":[0.5,0.5,0.5]}}' > "$work/lambert.json"
LD_DEBUG=libs "$work/prefix/bin/photogonio" render "$work/lambert.json" --light uniform --width 8 --height 8 \
  --spp 1 --seed 1 --quiet --out "$work/a.png" >/dev/null 2>"$work/loader.log"
test -s "$work/a.png"
if ! grep -q "calling init: .*/prefix/lib[^ ]*/photogonio/libphotogonio_codecs.so" "$work/loader.log"; then
  echo "the installed CLI did not load its codec plugin from $work/prefix:" >&2
  grep "libphotogonio_codecs" "$work/loader.log" >&2 || echo "(not loaded at all)" >&2
  exit 1
fi
cmake -S "$src_dir/tests/install/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" -j 2 >/dev/null
"$work/build/consumer"
