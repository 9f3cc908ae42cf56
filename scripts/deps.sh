#!/usr/bin/env bash
# Installs the Debian 12 packages ftaudit needs, only those that are missing.
# Idempotent: with everything present it only runs dpkg-query and exits.
#   scripts/deps.sh            build, test and report dependencies, including Debian's
#                              chromium and poppler-utils: the report's browser test
#                              (tests/report/test_html_chromium.py) and its PDF
#                              (headless --print-to-pdf, checked with pdftotext) need them
#   scripts/deps.sh --chromium accepted for compatibility (chromium is always installed)
#   scripts/deps.sh --cluster  also slurm-wlm and munge (the single-node Slurm test, label cluster)
#                              and clang-14 (its libclang counts class members: scripts/class_size.py)
#   scripts/deps.sh --fuzz     also libclang-rt-14-dev (libFuzzer; make fuzz, scripts/fuzz.sh)
set -euo pipefail
pkgs=(
  g++ make cmake pkg-config git python3
  libeigen3-dev libboost-dev libsundials-dev libmpfr-dev libgmp-dev
  libgtest-dev libgmock-dev librapidcheck-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libtomlplusplus-dev libnlopt-dev libnlopt-cxx-dev
  gnuplot-nox chromium poppler-utils clang-format clang-14
)
for arg in "$@"; do
  case "$arg" in
    --chromium) ;;
    --cluster) pkgs+=(slurm-wlm munge) ;;
    --fuzz) pkgs+=(libclang-rt-14-dev) ;;
    *) echo "deps: error: unknown argument '$arg' (allowed: --chromium, --cluster, --fuzz)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${pkgs[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "deps: all ${#pkgs[@]} packages present"
  exit 0
fi
echo "deps: missing: ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then SUDO=sudo; else
    echo "deps: error: not root and no password-less sudo; install as root:" >&2
    echo "  apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "deps: installed ${missing[*]}"
