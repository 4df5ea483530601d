#!/usr/bin/env bash
# update-golden.sh [BUILD_DIR]: regenerates every golden file (tests/golden/parse,
# tests/golden/check, tests/golden/ir, tests/golden/textmate; see below)
# from the current zebc (default build/tools/zebc). Run from anywhere; paths
# in the output are relative to the repository root. Review the diff (git
# diff tests/golden) before committing: a golden is a claim about where each
# error is.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
zebc="$build/tools/zebc"
[[ -x "$zebc" ]] || { echo "update-golden.sh: no zebc at $zebc (build first)" >&2; exit 2; }
cd "$root"
count=0
for input in tests/golden/parse/*.zbd; do
  expected="${input%.zbd}.expected"
  set +e
  "$zebc" parse "$input" >/dev/null 2>"$expected.tmp"
  status=$?
  set -e
  if [[ $status -ne 1 ]]; then
    echo "update-golden.sh: $input: expected exit 1 (errors in the input), got $status" >&2
    rm -f "$expected.tmp"
    exit 1
  fi
  mv "$expected.tmp" "$expected"
  count=$((count + 1))
done
echo "updated $count goldens"

# Semantic-analysis goldens (tests/golden/sema/*.expected): the ir test suite
# lowers each input in-process and rewrites its golden when asked to.
ZEBC_UPDATE_GOLDEN=1 "$build/tests/zebc_ir_tests" --gtest_filter='Inputs/GoldenSema.*' >/dev/null
echo "updated $(ls tests/golden/sema/*.expected | wc -l) sema goldens"

# tests/golden/check/*.zbd: invalid inputs for the IR passes' codes;
# NAME.expected is the stderr of `zebc check --no-solve --no-time --werror` (every one
# exits 1). tests/golden/ir/NAME.json: the stdout of `zebc ir` on each
# examples/NAME.zbd (exit 0). The stdlib is named `stdlib` (relative) so that
# paths in the output do not depend on the machine.
count=0
for input in tests/golden/check/*.zbd; do
  expected="${input%.zbd}.expected"
  set +e
  "$zebc" check --no-solve --no-time --werror --stdlib stdlib "$input" >/dev/null 2>"$expected.tmp"
  status=$?
  set -e
  if [[ $status -ne 1 ]]; then
    echo "update-golden.sh: $input: expected exit 1 from zebc check, got $status" >&2
    rm -f "$expected.tmp"
    exit 1
  fi
  mv "$expected.tmp" "$expected"
  count=$((count + 1))
done
echo "updated $count check goldens"

# tests/golden/solve/*.zbd: inputs for the solving diagnostics (Z06xx);
# NAME.expected, NAME.json and NAME.sarif.json are the text, JSON and SARIF
# results of `zebc check --no-time --seed 1 --jobs 1`, rewritten by the cli
# test suite itself.
ZEBC_UPDATE_GOLDEN=1 "$build/tests/zebc_cli_tests" --gtest_filter='Inputs/GoldenSolve.*' >/dev/null
echo "updated $(ls tests/golden/solve/*.zbd | wc -l) solve goldens"

mkdir -p tests/golden/ir
count=0
for input in examples/*.zbd; do
  name="$(basename "${input%.zbd}")"
  expected="tests/golden/ir/$name.json"
  if ! "$zebc" ir --stdlib stdlib "$input" >"$expected.tmp"; then
    echo "update-golden.sh: zebc ir $input failed" >&2
    rm -f "$expected.tmp"
    exit 1
  fi
  mv "$expected.tmp" "$expected"
  count=$((count + 1))
done
echo "updated $count IR goldens"

# The TextMate grammar's tokens (tests/golden/textmate), through the
# vscode-textmate client of tests/cli/textmate_grammar_test.cpp.
ZEBC_UPDATE_GOLDEN=1 "$build/tests/zebc_cli_tests" --gtest_filter='*TextMate*' >/dev/null
echo "updated the TextMate goldens"
