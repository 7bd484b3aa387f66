#!/usr/bin/env bash
# Installs the Debian dependencies if missing, builds (Release) in build/ and remeshes the
# Stanford bunny of CGAL's data (Debian libcgal-demo; the build extracts it), printing the
# quality report and where the output went. Extra arguments are passed to remesh
# (e.g. scripts/demo.sh --rho 1.0).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

"$root/scripts/install_deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j2 --target remesh

input="build/data/meshes/bunny00.off"
output="build/bunny_remeshed.off"
if [ ! -f "$input" ]; then # configured with -DBUILD_TESTING=OFF: the data was not extracted
  tar -xzf /usr/share/doc/libcgal-demo/data.tar.gz -C build data/meshes/bunny00.off
fi
echo
echo "== remesh $input $output $*"
build/examples/Advancing_front_meshing/remesh "$input" "$output" "$@"
echo
echo "Report: faces/vertices of the output, time_s = meshing time, samples = guidance-field"
echo "samples before/after trimming, min angle and q = 2 inradius/circumradius (1 = equilateral),"
echo "error_bound_pct = a-priori Hausdorff bound in % of the input's bounding-box diagonal."
echo "Output written to $root/$output"
