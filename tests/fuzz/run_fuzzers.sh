#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz for a set time and fails on any finding (a crash,
# undefined behaviour, a leak, an allocation over the malloc limit, an input slower than the
# timeout). Usage:
#   tests/fuzz/run_fuzzers.sh FUZZ_BUILD SECONDS [JOBS] [MAIN_BUILD]
# FUZZ_BUILD holds the targets (make fuzz builds them); each runs SECONDS, JOBS at a time.
# SECONDS written as "total:N" bounds the whole run instead: N seconds of wall time shared by
# every target (at least 10 s each), which is how CI keeps fuzzing to a fixed budget whatever
# its core count.
# The seed corpus of each target is built here, at run time, in FUZZ_BUILD/seeds/<target>, from
# ../shared/data (when present) and the repository's own inputs (examples/, tests/golden/), plus
# files written by MAIN_BUILD/candela (an EXR, a radiosity solution) when that program exists:
# none of it is copied into the repository. New inputs the fuzzers find accumulate in
# FUZZ_BUILD/corpus/<target>; findings are written to FUZZ_BUILD/findings/<target>-* (replay one
# with `FUZZ_BUILD/fuzz/fuzz_<target> FILE`, or `build/tests/fuzz/fuzz_replay <target> FILE`).
set -uo pipefail
cd "$(dirname "$0")/../.."
fuzz_build=${1:?usage: run_fuzzers.sh FUZZ_BUILD SECONDS [JOBS] [MAIN_BUILD]}
seconds=${2:?usage: run_fuzzers.sh FUZZ_BUILD SECONDS [JOBS] [MAIN_BUILD]}
jobs=${3:-2}
main_build=${4:-build}
data=../shared/data
targets=(scene_json obj gltf glb svg views radiosity hdr exr texture)
if [[ $seconds == total:* ]]; then
  total=${seconds#total:}
  rounds=$(((${#targets[@]} + jobs - 1) / jobs))
  seconds=$((total / rounds))
  [ "$seconds" -ge 10 ] || seconds=10
fi
bin="$fuzz_build/fuzz"
seeds="$fuzz_build/seeds"
corpus="$fuzz_build/corpus"
findings="$fuzz_build/findings"
logs="$fuzz_build/logs"
rm -rf "$seeds" "$logs"
mkdir -p "$seeds" "$corpus" "$findings" "$logs"

# Small files only: libFuzzer mutates best from small seeds (the inputs are cut at -max_len).
add() {  # add TARGET FILE...
  local t=$1
  shift
  mkdir -p "$seeds/$t"
  for f in "$@"; do
    [ -f "$f" ] || continue
    [ "$(stat -c %s "$f")" -le 262144 ] || continue
    cp "$f" "$seeds/$t/$(echo "$f" | tr '/ ' '__')"
  done
}
text() {  # text TARGET NAME CONTENT
  mkdir -p "$seeds/$1"
  printf '%b' "$3" > "$seeds/$1/$2"
}

for t in "${targets[@]}"; do mkdir -p "$seeds/$t" "$corpus/$t"; done
# Every input a fuzzer once found is read again first (tests/fuzz/regressions/<target>/).
for t in "${targets[@]}"; do add "$t" tests/fuzz/regressions/"$t"/*; done
add scene_json examples/*.json
add views examples/*.json
text views look_at '{"views": [{"eye": [0, 2, 8], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 40}, {"type": "orthographic", "ortho_height": 3, "near": 0.5, "far": 50}]}'
text views opencv '{"views": [{"opencv": {"fx": 500, "fy": 500, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480, "R": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "t": [0, 0, 5]}}]}'
text views list '[{"eye": [1, 1, 1]}, {"eye": [2, 0, 0], "near": 0.01, "far": 1e6}]'
add svg tests/golden/svg/*.svg
add hdr examples/*.hdr
text hdr flat '#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n\x80\x80\x80\x81\x80\x40\x20\x82\x01\x02\x03\x80\xff\xff\xff\x7f\x80\x80\x80\x81\x80\x40\x20\x82\x01\x02\x03\x80\xff\xff\xff\x7f'
text radiosity tri 'candela-radiosity 1\nsurfaces 2\nsurface 3 1\n0 0 0 0 0 1 0.5 0.5 0.5\n1 0 0 0 0 1 1 0 0\n0 1 0 0 0 1 0 1 0\n0 1 2\nsurface 4 2\n0 0 1 0 1 0 1 1 1\n1 0 1 0 1 0 1 1 1\n1 1 1 0 1 0 2 2 2\n0 1 1 0 1 0 0 0 0\n0 1 2\n0 2 3\n'
add texture tests/golden/svg/*.png
if [ -d "$data" ]; then
  add obj "$data"/meshes/*.obj "$data"/obj-quirks/*.obj
  # OBJ with its MTL, as the target reads them: the OBJ, a "#MTL" line, the MTL.
  for obj in "$data"/obj-quirks/*.obj; do
    mtl="${obj%.obj}.mtl"
    [ -f "$mtl" ] || continue
    { sed 's/^mtllib .*/mtllib m.mtl/' "$obj"; printf '\n#MTL\n'; cat "$mtl"; } \
      > "$seeds/obj/with_mtl_$(basename "$obj")"
  done
  while IFS= read -r -d '' f; do add gltf "$f"; done < <(find "$data/gltf" -name '*.gltf' -print0)
  while IFS= read -r -d '' f; do add glb "$f"; done < <(find "$data/gltf" -name '*.glb' -print0)
  while IFS= read -r -d '' f; do add texture "$f"; done \
    < <(find "$data" \( -iname '*.png' -o -iname '*.jpg' -o -iname '*.jpeg' \) -print0)
else
  echo "run_fuzzers: no $data: OBJ, glTF and texture seeds are the hand-written ones only"
fi
text obj tri 'mtllib m.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\nf 1 2 3 1\nl 1 2\n\n#MTL\nnewmtl red\nKd 1 0 0\nNs 10\nmap_Kd t.png\n'
text gltf tri '{"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "children": [1]}, {"camera": 0, "translation": [0, 0, 3]}], "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "aspectRatio": 1.5}}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}], "accessors": [{"componentType": 5126, "count": 3, "type": "VEC3", "bufferView": 0}, {"componentType": 5121, "count": 3, "type": "SCALAR", "bufferView": 1}], "buffers": [{"byteLength": 39, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAEC"}], "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 3}]}'
# Files only candela writes: an EXR of every AOV, the path tracer's HDR, a radiosity solution.
candela="$main_build/candela"
if [ -x "$candela" ]; then
  gen="$fuzz_build/generated"
  mkdir -p "$gen"
  "$candela" render -o "$gen/a.png" --width 24 --height 16 --aov depth,normal --aov-out "$gen/aov.exr" \
    > /dev/null 2>&1 && add exr "$gen/aov.exr"
  "$candela" render examples/cornell_diffuse.json --renderer path --spp 1 --width 16 --height 12 \
    -o "$gen/hdr.png" --hdr "$gen/path.exr" > /dev/null 2>&1 && add exr "$gen/path.exr"
  "$candela" render examples/cornell_diffuse.json --renderer radiosity --patch-area 0.05 \
    --width 8 --height 8 -o "$gen/r.png" --save-radiosity "$gen/cornell.rad" > /dev/null 2>&1 &&
    add radiosity "$gen/cornell.rad"
  add texture "$gen/a.png"
else
  echo "run_fuzzers: no $candela: the EXR corpus starts from the dictionary alone"
fi

max_len() {
  case $1 in
    obj | gltf | glb | texture | exr) echo 262144 ;;
    *) echo 65536 ;;
  esac
}

run_one() {  # run_one TARGET: fuzz for $seconds; prints a summary line, fails on a finding
  local t=$1 log="$logs/$1.log"
  "$bin/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len="$(max_len "$t")" -dict="tests/fuzz/dict/$t.dict" -print_final_stats=1 \
    -artifact_prefix="$findings/$t-" "$corpus/$t" "$seeds/$t" > "$log" 2>&1
  local rc=$?
  local runs
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  printf '%-11s %10s executions, %4d seeds, exit %d\n' "$t" "${runs:-?}" \
    "$(find "$seeds/$t" -type f | wc -l)" "$rc"
  if [ $rc -ne 0 ]; then
    echo "--- $t: finding (log $log) ---"
    grep -E 'ERROR|SUMMARY|runtime error|Test unit written' "$log" | head -20
    # The first stack's frames outside the C++ library and the sanitizer, so a CI log alone
    # says where the problem is.
    awk '/^ *#[0-9]+ / { if (done) next; seen = 1; if ($0 !~ /c\+\+\/12|__asan|__ubsan|libFuzzer|compiler-rt|fuzzer::/ && n++ < 12) print; next }
         seen { done = 1 }' "$log"
    return 1
  fi
}

for t in "${targets[@]}"; do
  [ -x "$bin/fuzz_$t" ] || { echo "run_fuzzers: $bin/fuzz_$t is missing (make fuzz builds it)"; exit 2; }
done
echo "fuzzing ${#targets[@]} targets for ${seconds}s each, $jobs at a time"
failed=0
pids=()
names=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  names+=("$t")
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || failed=$((failed + 1))
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=$((failed + 1)); done
if [ $failed -ne 0 ]; then
  echo "run_fuzzers: $failed target(s) found a problem; inputs in $findings"
  exit 1
fi
echo "run_fuzzers: no findings"
