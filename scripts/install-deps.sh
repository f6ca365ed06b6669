#!/usr/bin/env bash
# Installs the Debian packages twofacets needs, only those missing; safe to run repeatedly.
# Usage: scripts/install-deps.sh [build|report|fuzz|slurm]        install what the profile needs
#        scripts/install-deps.sh --list [build|report|fuzz|slurm] print the profile's packages, one a line
#   build  (default) compiler, CMake and the C++ libraries; enough for the tests but the report's
#   report build plus gnuplot (cairolatex terminal), pdflatex with the packages report.tex
#          loads, and pdftotext/pdftoppm for the report's tests
#   fuzz   build plus clang-14 and its libFuzzer/sanitizer runtimes (make -f Makefile.paper fuzz);
#          the sanitizer build (make ... sanitize) needs only build (g++ brings libasan, libubsan)
#   slurm  build plus a one-node Slurm cluster's daemons and clients (slurmctld, slurmd, sbatch)
#          and munge, for the cluster test (tests/slurm/slurm_test.sh, ctest label slurm)
set -euo pipefail
list=0
if [ "${1:-}" = "--list" ]; then list=1; shift; fi
profile=${1:-build}
# libarmadillo-dev: the statistics tests' independent oracle (tests/stats/armadillo_oracle_test.cpp);
# strace: its fault injection kills a command at each rename (tests/cli/commit_kill_test.sh);
# python3: the example agents of examples/agents, which the agent protocol's tests run (tests/agent).
pkgs=(build-essential cmake pkg-config git strace
      libeigen3-dev libboost-dev libarmadillo-dev
      libgtest-dev libgmock-dev librapidcheck-dev libbenchmark-dev
      libcli11-dev libtoml11-dev nlohmann-json3-dev libpcg-cpp-dev libssl-dev python3)
case $profile in
  build) ;;
  # texlive-latex-extra: longtable's companions (booktabs is in -recommended); lmodern and
  # texlive-fonts-recommended: the scalable fonts pdflatex embeds.
  report) pkgs+=(gnuplot-nox texlive-latex-base texlive-latex-recommended
                 texlive-latex-extra texlive-fonts-recommended lmodern poppler-utils) ;;
  # llvm-14: llvm-symbolizer, so that a finding's stack names files and lines.
  fuzz) pkgs+=(clang-14 libclang-rt-14-dev llvm-14) ;;
  # slurm-wlm: slurmctld, slurmd and the clients (Debian 12: Slurm 22.05).
  slurm) pkgs+=(slurm-wlm munge) ;;
  *) echo "install-deps.sh: unknown profile '$profile' (build|report|fuzz|slurm)" >&2; exit 2 ;;
esac
if [ $list -eq 1 ]; then printf '%s\n' "${pkgs[@]}"; exit 0; fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps.sh: missing packages: ${missing[*]}; run as root or install them" >&2
  exit 1
fi
echo "install-deps.sh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
