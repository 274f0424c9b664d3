# 65 planted bugs (tests/bugs.txt)
# Every planted bug fails the stage it belongs to, in a submission otherwise
# the solution.  It counts only when the grade ran to the end and scored
# below the maximum (a compile error or a crash proves nothing), and where
# the catalogue asks, by a picture (render: a part other than the unit tests
# fails) or by the far-off rule (far: an image part fails though no more of
# its pixels differ than max_frac allows), or by the unit tests and a gate
# both (gate: a 0-point picture that the exercise's stub passes too).
. tests/grading.sh
planted_bug_fails() { # I NN FILE CATCH SED_EXPRESSION
    local i=$1 n=$2 file=$3 catch=$4 expr=$5 st dir="$out/bugs/$1" r="$out/grade/bug-$1/results.json" skip_unit=0
    st=$(ls -d stages/"$n"_*) && solution_copy "$n" "$dir" && sed "$expr" "$st/$file" >"$dir/$file" || return 1
    cmp -s "$dir/$file" "$st/$file" && { echo "  the substitution no longer changes $st/$file"; return 1; }
    # render and far are about pictures: the unit tests are left out (they take a third of the time)
    [ "$catch" = any ] || [ "$catch" = gate ] || skip_unit=1
    GRADE_SKIP_UNIT=$skip_unit GRADE_OUT="$out/grade/bug-$i" tools/grade "$n" "$dir" >"$out/grade-bug-$i.txt" 2>&1
    [ $? = 1 ] && grade_ran "$r" || { echo "  the grade did not run through (see $out/grade-bug-$i.txt)"; return 1; }
    below_max "$r" || { echo "  full score"; return 1; }
    # the parts that failed, without the unit tests'
    grep '"status": "failed"' "$r" >"$r.failed"
    grep -v '_unit_' "$r.failed" >"$r.failed-pictures"
    case "$catch" in
    any) ;;
    render) [ -s "$r.failed-pictures" ] || { echo "  no picture, text or stats part catches it"; return 1; } ;;
    far)
        sed -n 's/.*"output": "\([0-9.]*\)% of the pixels differ by more than [0-9]* steps (\([0-9.]*\)% allowed), \([0-9]*\) are far off (more than [0-9]* steps; \([0-9]*\) allowed).*/\1 \2 \3 \4/p' "$r.failed-pictures" |
            awk '$1 <= $2 && $3 > $4 { f = 1 } END { exit !f }' || { echo "  no image part fails by the far-off rule alone"; return 1; } ;;
    gate)
        grep -q '"name": "[^"]*_unit_' "$r.failed" && [ -s "$r.failed-pictures" ] ||
            { echo "  not both a unit-test part and a picture fail"; return 1; } ;;
    *) echo "  tests/bugs.txt: unknown catch '$catch'"; return 1 ;;
    esac
}
i=0
while IFS=';' read -r n file catch bug expr; do
    case "$n" in '' | '#'*) continue ;; esac
    i=$((i + 1))
    par_check "planted bug fails stage $n ($catch): $bug" planted_bug_fails "$i" "$n" "$file" "$catch" "$expr"
done <tests/bugs.txt
par_wait
