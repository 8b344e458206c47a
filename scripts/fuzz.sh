#!/usr/bin/env bash
# Fuzzes every reader with libFuzzer for a bounded time: builds the targets of tests/fuzz in
# build-fuzz/ with Debian's clang (AddressSanitizer and UndefinedBehaviorSanitizer on), then
# runs each for SECONDS (default 60) from its seed corpus, one input at most 10 s.
#   bash scripts/fuzz.sh [SECONDS]
# A crash, a hang or a refusal that does not name its file stops the run; libFuzzer leaves the
# input as crash-*/timeout-* in build-fuzz/findings/.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
command -v clang++ > /dev/null || { echo "fuzz: clang++ is missing (apt install clang)"; exit 2; }
cd "$here"
if [ ! -f build-fuzz/build.ninja ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGAZELAB_BUILD_FUZZERS=ON \
    -DGAZELAB_BUILD_UI=OFF -DGAZELAB_BUILD_TESTS=OFF -DGAZELAB_WITH_DLIB=OFF
fi
cmake --build build-fuzz -j"$(nproc)" --target fuzz_lab_file fuzz_protocol fuzz_calibration_file fuzz_session_csv fuzz_image_file
mkdir -p build-fuzz/findings
# Seed corpora: the project's own good files.
seed() { rm -rf "build-fuzz/corpus/$1"; mkdir -p "build-fuzz/corpus/$1"; shift_dir="build-fuzz/corpus/$1"; shift; for f in "$@"; do cp "$f" "$shift_dir/"; done; }
seed lab resources/labs/*.lab tests/app/bad.lab
seed protocol experiments/*.protocol tests/app/bad.protocol
seed calibration /usr/share/doc/opencv-doc/examples/data/*.yml
seed csv tests/app/*.lab
seed image /usr/share/doc/opencv-doc/examples/data/left0[1-3].jpg resources/tracking/*.png
status=0
for pair in lab_file:lab protocol:protocol calibration_file:calibration session_csv:csv image_file:image; do
  target="fuzz_${pair%%:*}"; corpus="build-fuzz/corpus/${pair##*:}"
  echo "fuzz: $target for $seconds s"
  (cd build-fuzz/findings && "../tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 "../../$corpus") || status=1
done
exit $status
