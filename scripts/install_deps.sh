#!/usr/bin/env bash
# Installs the Debian packages gaitkit needs, and only those that are missing: quick and
# idempotent once they are there. Uses sudo when not root; without either it prints the exact
# apt command and fails. Sourced by run_sample.sh and run_tests.sh.
set -euo pipefail

GAITKIT_PACKAGES=(
  g++ cmake ninja-build pkg-config   # toolchain
  libeigen3-dev                      # linear algebra, fixed-size kinematics
  libceres-dev                       # leg-model fit; its Jets differentiate the Lagrangian in tests
  libopencv-dev libopencv-contrib-dev  # video, calibration, ChArUco (contrib aruco)
  libapriltag-dev                    # AprilTag detection and tag images
  libyaml-cpp-dev                    # subject, scene and board files
  nlohmann-json3-dev                 # summary.json, truth.json, paper --json
  libcli11-dev                       # command line
  libgtest-dev libgmock-dev          # tests
  libbenchmark-dev                   # bench/
  libavformat-dev libavcodec-dev libswscale-dev libavutil-dev  # decoding (video/video_decoder.h)
  ffmpeg                             # overlay.mp4 is encoded by an ffmpeg process (x264 ultrafast); bench/speed.sh
  opencv-doc                         # OpenCV's sample chessboard photos (left*.jpg) + their calibration, for tests
  clang libclang-rt-14-dev llvm      # libFuzzer targets of every text reader (scripts/fuzz.sh); llvm-symbolizer
  python3 snakemake                  # gaitkit study: pipelines/Snakefile (and its tests)
  slurm-wlm munge                    # the SLURM test's one-node cluster on localhost
  gnuplot                            # the report's figures (report.html, figures/*.svg)
  chromium python3                   # the report's browser test (headless Chromium over DevTools)
)

missing=()
for package in "${GAITKIT_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "gaitkit: installing ${missing[*]}"
apt_command=(apt-get install -y --no-install-recommends "${missing[@]}")
if [ "$(id -u)" -eq 0 ]; then
  apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${apt_command[@]}"
elif command -v sudo >/dev/null 2>&1; then
  sudo apt-get update -q
  sudo DEBIAN_FRONTEND=noninteractive "${apt_command[@]}"
else
  echo "gaitkit: missing packages and no sudo; as root, run:" >&2
  echo "  apt-get update && ${apt_command[*]}" >&2
  exit 1
fi
