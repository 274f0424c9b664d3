# 75 the grader's reports
# What a student sees for a file that is not a lesson, a compile error, a
# crash, a time-out, no image, a missing lesson file and a failed scene;
# Gradescope mode; make grade; grade-all.
. tests/grading.sh
not_a_lesson_scores_0() {
    GRADE_OUT="$out/grade/notlesson" tools/grade 01 README.md >/dev/null 2>&1
    [ $? = 1 ] && grep -q 'not a lesson file' "$out/grade/notlesson/results.json"
}
check "grade: a file that is not a lesson scores 0" not_a_lesson_scores_0
broken_submission_scores_0() {
    mkdir -p "$out/broken" && solution_copy 01 "$out/broken" && printf 'this is not C\n' >"$out/broken/sphere.c" &&
        GRADE_OUT="$out/grade/broken" tools/grade 01 "$out/broken" >"$out/broken.txt" 2>&1
    [ $? = 1 ] && [ "$(score_of "$out/grade/broken/results.json")" = 0 ] && grep -q 'does not compile' "$out/grade/broken/results.json" || return 1
    # the compiler's message, under the table, names the student's own file
    grep -q "^  $out/broken/sphere.c:1:[0-9]*: error" "$out/broken.txt" && lacks -F -e 'src/sphere.c' "$out/broken.txt" ||
        { echo "  the compiler's message does not name $out/broken/sphere.c:"; grep -m3 error "$out/broken.txt"; return 1; }
}
check "grade: a submission that does not compile scores 0 and shows the compiler's errors on its own file" broken_submission_scores_0
crashing_submission_scores_0() {
    mkdir -p "$out/crash" && sed 's|vec3 oc = v3_sub(r.o, center);|vec3 oc = v3_sub(r.o, center); if (t_min < 1) *(volatile int *)0 = 1;|' \
        stages/01_ray_casting/sphere.c >"$out/crash/sphere.c" && cp stages/01_ray_casting/camera.c "$out/crash/" &&
        GRADE_OUT="$out/grade/crash" tools/grade 01 "$out/crash" >"$out/crash.txt" 2>&1
    [ $? = 1 ] && grep -q 'crashed with SIGSEGV' "$out/grade/crash/results.json" &&
        grep -q 'gdb -batch -ex run -ex bt --args ' "$out/crash.txt" && grep -q 'GRADE_SANITIZE=1' "$out/crash.txt"
}
check "grade: a crashing submission scores 0, names the signal and how to debug it" crashing_submission_scores_0
slow_submission_scores_0() {
    mkdir -p "$out/slow" && sed 's|vec3 oc = v3_sub(r.o, center);|vec3 oc = v3_sub(r.o, center); for (;;) sleep(1);|; s|#include "sphere.h"|#include "sphere.h"\n#include <unistd.h>|' \
        stages/01_ray_casting/sphere.c >"$out/slow/sphere.c" &&
        GRADE_TIMEOUT=2 GRADE_OUT="$out/grade/slow" tools/grade 01 "$out/slow/sphere.c" >/dev/null 2>&1
    [ $? = 1 ] && grep -q 'time limit' "$out/grade/slow/results.json"
}
check "grade: a submission past the time limit scores 0" slow_submission_scores_0
silent_submission_scores_0() {
    mkdir -p "$out/silent" && sed 's|vec3 oc = v3_sub(r.o, center);|vec3 oc = v3_sub(r.o, center); exit(0);|; s|#include "sphere.h"|#include "sphere.h"\n#include <stdlib.h>|' \
        stages/01_ray_casting/sphere.c >"$out/silent/sphere.c" &&
        GRADE_OUT="$out/grade/silent" tools/grade 01 "$out/silent/sphere.c" >/dev/null 2>&1
    [ $? = 1 ] && grep -q 'wrote no image' "$out/grade/silent/results.json"
}
check "grade: a submission that writes no image scores 0" silent_submission_scores_0
missing_lesson_scores_what_it_has() {
    # stage 05 with recursive.c alone: optics.c is the exercise's stub, so the optics tests and the pictures fail
    mkdir -p "$out/only-recursive" && cp stages/05_recursive/recursive.c "$out/only-recursive/" &&
        GRADE_OUT="$out/grade/only-recursive" tools/grade 05 "$out/only-recursive" >"$out/only-recursive.txt" 2>&1
    local rc=$? r="$out/grade/only-recursive/results.json"
    [ $rc = 1 ] && grade_ran "$r" && below_max "$r" &&
        grep -q 'optics.c was not submitted' "$out/only-recursive.txt" && grep -q 'optics.c was not submitted' "$r" &&
        grep '"name": "05_unit_optics"' "$r" >"$r.optics" && grep -q '"status": "failed"' "$r.optics"
}
check "grade: a missing lesson file is graded as the exercise's stub, and the report says so" missing_lesson_scores_what_it_has
feedback_for_a_failed_scene() {
    # stage 04's acne inside the tube: the far-off rule fails it; the report names the worst pixel, both
    # colours, the files, the command, and lists the solution's shadow rays there (files under the grade's folder)
    # (tests/bugs.txt's planted bug, so that the substitution follows shadow.c)
    local dir="$out/acne" g="$out/grade/acne" before expr
    expr=$(grep '^04;shadow.c;far;the shadow ray leaves along the unflipped normal' tests/bugs.txt | cut -d';' -f5-)
    [ -n "$expr" ] || { echo "  tests/bugs.txt has no stage-04 bug 'the shadow ray leaves along the unflipped normal'"; return 1; }
    solution_copy 04 "$dir" && sed "$expr" stages/04_shadow_rays/shadow.c >"$dir/shadow.c" || return 1
    cmp -s "$dir/shadow.c" stages/04_shadow_rays/shadow.c && { echo "  the substitution no longer changes stages/04_shadow_rays/shadow.c"; return 1; }
    before=$(ls -A)
    GRADE_OUT="$g" tools/grade 04 "$dir" >"$out/acne.txt" 2>&1
    [ "$(ls -A)" = "$before" ] || { echo "  files written into the current folder: $(diff <(echo "$before") <(ls -A))"; return 1; }
    grep -q '^04_default: .* 79 are far off' "$out/acne.txt" &&
        grep -q '^  worst pixel ([0-9]*,[0-9]*): yours ([0-9, ]*), the reference ([0-9, ]*)' "$out/acne.txt" &&
        grep -q "^  see $g/04_default.png (yours) against $g/04_default-ref.png and $g/04_default-heat.png" "$out/acne.txt" &&
        grep -q "^  run it again: $g/bin/04_shadow_rays -W 128 -o mine.png scenes/04_shadow_rays.nff" "$out/acne.txt" &&
        grep -q '^ *shadow ray to light 0 from .*: lit$' "$out/acne.txt" && [ -s "$g/04_default-tree.txt" ] && [ -s "$g/04_default-heat.png" ]
}
check "grade: a failed scene's report (worst pixel, colours, files, command, the solution's shadow rays)" feedback_for_a_failed_scene
gradescope_mode_names_no_path() {
    # (uses the acne submission of the check before)
    GRADE_MODE=gradescope GRADE_OUT="$out/grade/gs" tools/grade 04 "$out/acne" >"$out/gs.txt" 2>&1
    [ $? = 1 ] || return 1
    # lacks, not `! grep`: a results.json that was never written must fail, not pass
    lacks -F -e "$out" -e "$PWD" -e 'build/grade/04/' "$out/grade/gs/results.json" "$out/gs.txt" ||
        { echo "  a local path (or no results.json) in $out/grade/gs/results.json or $out/gs.txt"; return 1; }
    grep -q 'make grade EX=04' "$out/grade/gs/results.json"
}
check "grade: GRADE_MODE=gradescope names no path of this machine" gradescope_mode_names_no_path
make_grade_quietly() {
    # EX=4 is EX=04; a failing grade is no make error, and make's own noise stays out
    env -u MAKEFLAGS -u MAKELEVEL make --no-print-directory -j2 grade EX=4 SRC="$out/acne" BUILD="$build" >"$out/make-grade.txt" 2>&1 ||
        { echo "  make grade failed"; return 1; }
    grep -q '^score ' "$out/make-grade.txt" && lacks -e 'Error [0-9]' -e jobserver -e 'forced in submake' -e 'Entering directory' "$out/make-grade.txt"
}
check "make grade EX=4: graded as 04, exit 0 for a failing grade, no make noise" make_grade_quietly
grade_all_writes_csv() {
    local class="$out/class" csv="$build/grade-all/scores.csv" max rows
    rm -rf "$class" && mkdir -p "$class/Doe, Jane_123" "$class/ben" "$class/O'Neil \"Al\"" "$class/new
line" "$class/misnamed" "$class/nested" &&
        solution_copy 01 "$class/Doe, Jane_123" && cp exercises/01_ray_casting/*.c "$class/ben/" && rm -f "$class/ben/"*_test.c &&
        cp stages/01_ray_casting/sphere.c "$class/O'Neil \"Al\"/" && solution_copy 01 "$class/new
line" && cp stages/01_ray_casting/sphere.c "$class/misnamed/Sphere (1).c" && mkdir -p "$class/nested/hw/src" &&
        solution_copy 04 "$class/nested/hw/src" || return 1
    BUILD="$build" tools/grade-all "$class" >"$out/grade-all.txt" 2>&1 || { echo "  exit $?"; cat "$out/grade-all.txt"; return 1; }
    max=$(awk -F';' '$1 ~ /^01_/ {p += $5} END {print p}' tests/grade.txt)
    grep -q "^\"Doe, Jane_123\",01,$max,$max," "$csv" && grep -q "^\"ben\",01,0,$max," "$csv" &&
        grep -q "^\"O'Neil \"\"Al\"\"\",01,[0-9.]*,$max," "$csv" && grep -q "^line\",01,$max,$max," "$csv" &&
        grep -q '^"misnamed",,0,,"no lesson file of any stage (found: Sphere (1).c)",' "$csv" &&
        grep -q '^"nested",04,' "$csv" || { echo "  scores.csv:"; cat "$csv"; return 1; }
    # one row a submission (and stage), no stray folders, and every grader's output kept
    rows=$(find "$build/grade-all" -mindepth 1 -maxdepth 1 -name '[0-9][0-9][0-9]-*' | wc -l)
    [ "$rows" = 5 ] || { echo "  $rows grading folders in $build/grade-all, expected 5"; return 1; }
    ls "$build/grade-all"/000-*/01.stdout.txt >/dev/null
}
check "grade-all: any folder name, a row for every submission, the grader's output kept" grade_all_writes_csv
grade_all_fails_when_it_cannot_grade() {
    printf '#!/bin/sh\necho "cannot grade" >&2\nexit 2\n' >"$out/broken-grader" && chmod +x "$out/broken-grader" &&
        mkdir -p "$out/class2/ann" && cp stages/01_ray_casting/sphere.c "$out/class2/ann/" || return 1
    GRADER="$out/broken-grader" BUILD="$build" tools/grade-all "$out/class2" >/dev/null 2>&1
    [ $? = 1 ] && grep -q '^"ann",01,0,,"not graded (grader exit 2): cannot grade' "$build/grade-all/scores.csv"
}
check "grade-all: exits 1 and says why when the grader could not grade a submission" grade_all_fails_when_it_cannot_grade
feedback_for_a_failed_noisy_scene() {
    # stage 11's gloss lobe not normalised (tests/bugs.txt): the statistical test's report names
    # how many channels fail and where, which way the worst pixel is off, that noise alone fails
    # nothing, the seed and how to grade at it again, the files, and the commands
    local dir="$out/lobe" g="$out/grade/lobe" expr seed
    expr=$(grep '^11;gloss.c;render;the gloss lobe not normalised' tests/bugs.txt | cut -d';' -f5-)
    [ -n "$expr" ] || { echo "  tests/bugs.txt has no stage-11 bug 'the gloss lobe not normalised'"; return 1; }
    solution_copy 11 "$dir" && sed "$expr" stages/11_distributed/gloss.c >"$dir/gloss.c" || return 1
    BUILD="$build" GRADE_SKIP_UNIT=1 GRADE_OUT="$g" tools/grade 11 "$dir" >"$out/lobe.txt" 2>&1
    [ $? = 1 ] || { echo "  exit status not 1"; return 1; }
    seed=$(sed -n 's/^  note: the noisy scenes are rendered at seed \([0-9]*\) (a hash of your files; GRADE_SEED=\1 repeats this grade.*/\1/p' "$out/lobe.txt")
    [ -n "$seed" ] || { echo "  no seed note:"; head -n 4 "$out/lobe.txt"; return 1; }
    grep -q '^11_gloss: [0-9.]*% of the channels are off by more than the noise of 64 samples a pixel explains, over [a-z ]*picture ([0-9]* of 6912 channels, pixels x red, green, blue; at most 0.25% may be)$' "$out/lobe.txt" &&
        grep -q "^  scene: scenes/grade/11_gloss.nff --spp 64 --seed $seed (64 samples a pixel at seed $seed; the reference: 16384 samples)$" "$out/lobe.txt" &&
        grep -q '^  worst pixel ([0-9]*,[0-9]*) from the top left, [a-z]*: yours is darker than the reference by [0-9.]* standard errors of the noise$' "$out/lobe.txt" &&
        grep -q '^  a noisy image passes when it is right on average: noise alone does not fail it' "$out/lobe.txt" &&
        grep -q "^  see $g/11_gloss.png (yours) against $g/11_gloss-ref.png and $g/11_gloss-heat.png" "$out/lobe.txt" &&
        grep -q "^  run it again: $g/bin/11_distributed --spp 64 --seed $seed -o mine.pfm scenes/grade/11_gloss.nff" "$out/lobe.txt" &&
        grep -q "^  test it: $build/bin/imgztest mine.pfm tests/ref/grade/11_gloss.pfm tests/ref/grade/11_gloss.var.pfm --n 64 --ref-n 16384 --of-mean --zmap z.png$" "$out/lobe.txt" &&
        [ -s "$g/11_gloss.png" ] && [ -s "$g/11_gloss-heat.png" ] && [ -s "$g/11_gloss-ref.png" ] ||
        { echo "  the report lacks a line it should have:"; sed -n '/^What went wrong/,$p' "$out/lobe.txt" | head -n 12; return 1; }
    # the same files, the same seed; GRADE_SEED chooses another, and is checked
    BUILD="$build" GRADE_SKIP_UNIT=1 GRADE_SEED=7 GRADE_OUT="$g-7" tools/grade 11 "$dir" >"$out/lobe-7.txt" 2>&1
    [ $? = 1 ] && grep -q '^  scene: scenes/grade/11_gloss.nff --spp 64 --seed 7 ' "$out/lobe-7.txt" || { echo "  GRADE_SEED=7 not used"; return 1; }
    BUILD="$build" GRADE_SEED=0 tools/grade 11 "$dir" >/dev/null 2>&1
    [ $? = 2 ] || { echo "  GRADE_SEED=0 (the references' seed) is not refused"; return 1; }
}
check "grade: a failed noisy scene's report (channels, worst pixel, the seed, files, commands)" feedback_for_a_failed_noisy_scene
