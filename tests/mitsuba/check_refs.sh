#!/usr/bin/env bash
# Every `pass` case of cases.txt has refs/NAME.exr and refs/NAME_var.exr, every control names
# a pass case, and every file in refs/ (but refs.json) belongs to a pass case.
set -u
here=$(dirname "$(realpath "$0")")
fail=0
declare -A pass
while read -r name scene width height expect rest; do
    [[ -z ${name:-} || $name == \#* ]] && continue
    [[ $expect == pass ]] && pass[$name]=1
done <"$here/cases.txt"
while read -r name scene width height expect rest; do
    [[ -z ${name:-} || $name == \#* ]] && continue
    ref=$name
    [[ $expect == fail:* ]] && ref=${expect#fail:}
    if [[ -z ${pass[$ref]:-} ]]; then
        echo "FAIL $name: $expect names no pass case"
        fail=1
    fi
    for f in "$ref.exr" "${ref}_var.exr"; do
        [[ -f $here/refs/$f ]] || { echo "FAIL $name: refs/$f is missing"; fail=1; }
    done
done <"$here/cases.txt"
for f in "$here"/refs/*; do
    b=$(basename "$f")
    [[ $b == refs.json ]] && continue
    n=${b%.exr}
    n=${n%_var}
    [[ -n ${pass[$n]:-} ]] || { echo "FAIL refs/$b belongs to no pass case"; fail=1; }
done
[[ $fail == 0 ]] && echo "ok   ${#pass[@]} cases, each with its reference"
exit $fail
