# Shared by the study scripts (studies_test.sh, mechanism_test.sh), sourced after their
# arguments TWOFACETS SPEC_DIR REPRODUCE_DIR DATA_DIR: the paths, a scratch folder as the
# working directory, and the checks they report with.
BIN=$(realpath "$1")
SPEC=$(realpath "$2")
REPRO=$(realpath "$3")
DATA=$(realpath "$4")
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 1
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
ok() { echo "ok: $*"; }

# expect_error PATTERN WHAT command...: exit status 2 and one line on stderr matching PATTERN.
expect_error() {
  local pattern=$1 what=$2
  shift 2
  "$@" >/dev/null 2>err.txt
  local rc=$?
  if [ "$rc" -ne 2 ]; then fail "$what: exit $rc, expected 2"; return; fi
  if [ "$(wc -l <err.txt)" -ne 1 ]; then fail "$what: not one line: $(cat err.txt)"; return; fi
  if ! grep -Eq "$pattern" err.txt; then fail "$what: '$(cat err.txt)' does not match $pattern"; return; fi
  ok "$what"
}

# The data rows of a sealed table: no header, no seal line (spec/algorithms.md O5).
rows() { tail -n +2 "$1" | grep -v '^# twofacets-seal '; }
