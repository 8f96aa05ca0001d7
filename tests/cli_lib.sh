# Sourced by the tests/cli_*.sh scripts after `set -u`, with the tide executable as $1:
# $tide (an absolute path), a temporary directory $tmp removed on exit, fail=0, and the checks
# below. Each check prints "ok   ..." or "FAIL ..." and sets fail=1 on failure; a script ends
# with `exit $fail`.
tide=$(realpath "$1")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

check() {  # description, expected exit code, then the command; its output in $tmp/out, err
    local what=$1 want=$2
    shift 2
    "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    if [[ $rc -ne $want ]]; then
        echo "FAIL $what: exit code $rc (want $want)"
        cat "$tmp/out" "$tmp/err"
        fail=1
    else
        echo "ok   $what"
    fi
}

same() {  # description, two EXRs that must hold identical film sums
    check "$1" 0 "$tide" compare --exact "$2" "$3"
}

# A clean failure: exit code 1..127 (not a signal), exactly one line on stderr, matching the
# extended regular expression `pattern` (empty: any).
expect_error() {  # description, pattern, then tide's arguments
    local what=$1 pattern=$2
    shift 2
    "$tide" "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    local lines
    lines=$(wc -l <"$tmp/err")
    if [[ $rc -eq 0 || $rc -ge 128 ]]; then
        echo "FAIL $what: exit code $rc (want 1..127)"
        cat "$tmp/err"
        fail=1
    elif [[ $lines -ne 1 ]]; then
        echo "FAIL $what: $lines lines on stderr (want 1):"
        cat "$tmp/err"
        fail=1
    elif [[ -n $pattern ]] && ! grep -Eq -e "$pattern" "$tmp/err"; then
        echo "FAIL $what: stderr does not match '$pattern':"
        cat "$tmp/err"
        fail=1
    else
        echo "ok   $what: $(cat "$tmp/err")"
    fi
}
