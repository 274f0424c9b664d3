# Helpers of the grader's sections (tests/run.d/6*-8*.sh), sourced by each.
export GRADE_PREBUILT=1 # make test has built the project (section 70 builds clang's before using it)
export GRADE_THREADS=1  # the grades run two at a time
graded_stages=$(awk -F';' '/^[0-9]/ {print $1}' tests/grade.txt | sort -u)
# results.json: the total score and the maximum
score_of() { sed -n 's/^  "score": \(.*\),$/\1/p' "$1"; }
max_of() { sed -n 's/^  "max_score": \(.*\),$/\1/p' "$1"; }
below_max() { awk -v s="$(score_of "$1")" -v m="$(max_of "$1")" 'BEGIN { exit !(s != "" && m != "" && s + 0 < m + 0) }'; }
# grade_ran RESULTS_JSON: the grade ran to the end: it compiled, nothing crashed or ran out of time
grade_ran() { [ -s "$1" ] && lacks -e 'does not compile' -e 'crashed with' -e 'time limit' -e 'wrote no image' -e 'did not finish' "$1"; }
# solution_copy NN DIR: a folder with every lesson file of stage NN's solution (a submission that is whole)
solution_copy() {
    local st f
    st=$(ls -d stages/"$1"_*) && mkdir -p "$2" || return 1
    for f in "$st"/*.c; do case "$f" in *_test.c | */main.c) ;; *) cp "$f" "$2/" ;; esac; done
}
