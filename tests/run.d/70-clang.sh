# 70 the clang -O0 build passes every stage
# A correct solution built another way passes, unit tests included: the
# tolerance is not the compiler's.
. tests/grading.sh
if command -v clang >/dev/null 2>&1; then
    # the clang build once, on both cores, before the stages are graded one by one
    # (the unit tests' objects too: graders running side by side share them)
    clang_builds() {
        make -s --no-print-directory -j"${TEST_JOBS:-2}" BUILD="$build/clang" CC=clang OPT=-O0 all unit >"$out/clang-build.log" 2>&1 ||
            { echo "  see $out/clang-build.log:"; grep -m 5 -e error -e Error "$out/clang-build.log"; return 1; }
    }
    check "the project builds with clang -O0" clang_builds
    clang_solution_passes() { # NN STAGE
        CC=clang OPT=-O0 BUILD="$build/clang" GRADE_THREADS=1 GRADE_OUT="$out/grade/clang-$1" \
            tools/grade "$1" "stages/$2" >"$out/grade-clang-$1.txt" 2>&1
    }
    for st in $graded_stages; do
        par_check "grade ${st%%_*}: the solution built with clang -O0 passes (unit tests included)" clang_solution_passes "${st%%_*}" "$st"
    done
    par_wait
else
    skip "the clang -O0 build and its $(wc -w <<<"$graded_stages") gradings (no clang)"
fi
