# 60 exercises and the grader: the solutions pass, the untouched exercises score 0
# exercises/ is what tools/make-exercises writes, committed; every stage's
# solution passes; its untouched exercise builds, runs, fails and scores 0.
. tests/grading.sh
exercises_up_to_date() {
    rm -rf "$out/exercises"
    tools/make-exercises "$out/exercises" && diff -r exercises "$out/exercises" >"$out/exercises.diff" || return 1
    # the build regenerates exercises/; in a git checkout it must also be committed as generated
    if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
        git status --porcelain -- exercises >"$out/exercises.status" || return 1
        [ ! -s "$out/exercises.status" ] || { head -n 5 "$out/exercises.status"; return 1; }
    fi
}
check "exercises/ is what tools/make-exercises writes, committed (run it and commit)" exercises_up_to_date
solution_passes() { # NN STAGE
    GRADE_OUT="$out/grade/sol-$1" tools/grade "$1" "stages/$2" >"$out/grade-sol-$1.txt" 2>&1
}
untouched_fails() { # NN STAGE
    GRADE_OUT="$out/grade/ex-$1" tools/grade "$1" >"$out/grade-ex-$1.txt" 2>&1
    local rc=$? r="$out/grade/ex-$1/results.json" name refs
    # it must build, run and write an image per scene, fail, and earn nothing
    refs=$(ls "$out/grade/ex-$1"/*-ref.png 2>/dev/null | wc -l)
    [ $rc = 1 ] && grade_ran "$r" && [ "$refs" -gt 0 ] || { echo "  did not run through (exit $rc; see $out/grade-ex-$1.txt)"; return 1; }
    [ "$(score_of "$r")" = 0 ] || { echo "  the untouched exercise scores $(score_of "$r"), not 0"; return 1; }
    # the tests it fails are those make refs listed (tests/ref/grade/NAME.txt): only they earn points
    for name in $(awk -F';' -v s="$2" '$1 == s && $8 == "unit" {print $2}' tests/grade.txt); do
        [ -s "tests/ref/grade/$name.txt" ] || { echo "  $name: no tests the stubs fail (tests/ref/grade/$name.txt)"; return 1; }
        sed -n 's/^\[FAIL\] \(.*\): .*/\1/p' "$out/grade/ex-$1/$name.unit.txt" | sort >"$out/grade/ex-$1/$name.failed" &&
            diff "$out/grade/ex-$1/$name.failed" "tests/ref/grade/$name.txt" >/dev/null ||
            { echo "  $name: the exercise fails other tests than tests/ref/grade/$name.txt lists (make refs)"; return 1; }
    done
}
for st in $graded_stages; do
    n=${st%%_*}
    par_check "grade $n: the solution passes" solution_passes "$n" "$st"
    par_check "grade $n: the untouched exercise builds, renders, fails and scores 0" untouched_fails "$n" "$st"
done
# A noisy stage's solution passes at seeds other than its files' hash: 5 of
# them here (all 50 of tools/grade-seeds: tests/grade.txt has the numbers)
seeds_pass() { # NN
    GRADE_SEEDS_JOBS=1 GRADE_SEEDS_OUT="$out/grade-seeds/$1" BUILD="$build" tools/grade-seeds "$1" 5 >"$out/grade-seeds-$1.txt" 2>&1 ||
        { cat "$out/grade-seeds-$1.txt"; return 1; }
}
for st in $(awk -F';' '$8 == "noisy" {print $1}' tests/grade.txt | sort -u); do
    par_check "grade ${st%%_*}: the solution passes every noisy scene at seeds 1-5 (tools/grade-seeds)" seeds_pass "${st%%_*}"
done
par_wait
