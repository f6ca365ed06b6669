# Shared by the command-line test scripts (cli_test.sh, textbook_cli_test.sh and
# tests/claims/textbook_claims_test.sh), sourced first with their arguments TWOFACETS SPEC_DIR:
# the binary and the spec folder, a scratch folder removed on exit, and the checks' reporting.
script=$(basename "$0")
bin=${1:?usage: $script PATH_TO_TWOFACETS SPEC_DIR}
spec=${2:?usage: $script PATH_TO_TWOFACETS SPEC_DIR}
export TWOFACETS_SPEC_DIR=$spec
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# finish: the script's last call; exit 1 with the count if any check failed.
finish() {
  if [ "$failures" -ne 0 ]; then
    echo "$script: $failures failure(s)" >&2
    exit 1
  fi
  echo "$script: all checks passed"
}
