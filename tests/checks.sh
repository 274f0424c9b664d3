# The check functions of tests/run, sourced by it; tests/driver-test proves
# that each of them fails what it should.  Every check counts once in the
# last line, "N passed, N failed, N skipped".
#
#   check TITLE CMD...     CMD (a function or a program) succeeds
#   run_cases TABLE        one check a line of a tests/cases/*.txt table
#   par_check TITLE CMD... check in the background, TEST_JOBS (2) at a time;
#   par_wait               wait for them and count them in order
#   skip WHAT              a check that cannot run here: said, counted, and
#                          listed again above the last line
#   unit_test_program T    a Criterion program: each of its tests counts
#   sub_test TITLE CMD...  a script that prints "ok: ..." / "FAIL: ..." lines
# and, to use inside a check:
#   lacks GREP-ARGS FILE.. no line matches (and every FILE can be read)
#   at_least FILE KEY MIN  the JSON's "KEY": N is a number >= MIN
#   json_number FILE KEY   prints that number
#   exits_130_on_sigint DIR CMD...  Ctrl-C ends CMD by the signal, DIR left empty
#   ere_quote TEXT         TEXT as a regex that matches it literally
#
# What a check prints goes to the terminal; the verdicts go to $results, one
# line a check (PASS, FAIL or SKIP, a count, the title), so that a section,
# which runs in a subshell, still counts, and so that the summary can list
# every failure and skip at the end.  The caller sets bin (the programs),
# out (a scratch folder) and results (that file).

# A pipe fails when any program in it fails, not only the last one: without
# this, `prog --help | grep usage` passes when prog crashes after printing.
# (Do not end a pipe in `grep -q`: it stops reading at the first match, and
# the writer's SIGPIPE then fails the pipe.  Write to a file and grep that.)
set -o pipefail

# ---------------------------------------------------------------- counting
# record STATUS COUNT TITLE
record() {
    local title=${3//$'\n'/ }
    printf '%s\t%s\t%s\n' "$1" "$2" "${title//$'\t'/ }" >>"$results"
}
ok()   { record PASS "${2:-1}" "$1"; }
fail() { record FAIL "${2:-1}" "$1"; echo "FAIL: $1"; }
skip() { record SKIP 1 "$1"; echo "skipped: $1"; }

# check TITLE CMD...: CMD runs in a subshell, so that a check that changes
# folder, sets a variable or calls exit cannot change the checks after it,
# with stdin from /dev/null (not the table a loop around it reads); returns 1
# when it fails
check() {
    local title=$1; shift
    if ( "$@" ) </dev/null; then ok "$title"; else fail "$title"; return 1; fi
}

# par_check TITLE CMD...: check in the background, at most TEST_JOBS (2) at
# a time; par_wait waits for them and counts them in the order given, with
# what each failing one printed.  For the grader's runs, which are
# independent and each mostly one process.
par_n=0
par_check() {
    local title=$1; shift
    par_n=$((par_n + 1))
    mkdir -p "$out/par"
    printf '%s\n' "$title" >"$out/par/$par_n.title"
    ( if "$@" >"$out/par/$par_n.out" 2>&1 </dev/null; then echo 0; else echo 1; fi >"$out/par/$par_n.rc" ) &
    while [ "$(jobs -rp | wc -l)" -ge "${TEST_JOBS:-2}" ]; do wait -n; done
}
par_wait() {
    wait
    local k
    for ((k = 1; k <= par_n; k++)); do
        if [ "$(cat "$out/par/$k.rc" 2>/dev/null)" = 0 ]; then ok "$(cat "$out/par/$k.title")"; else
            cat "$out/par/$k.out" 2>/dev/null; fail "$(cat "$out/par/$k.title")"
        fi
    done
    par_n=0
    rm -rf "$out/par"
}

# ---------------------------------------------------------------- unit tests
# unit_test_program PROGRAM: runs a Criterion test program and counts its
# tests from its summary line ("Synthesis: Tested: 3 | Passing: 3 |
# Failing: 0 | Crashing: 0").  It fails as a whole when it prints no summary
# (it crashed or hung), runs no test, or exits non-zero though its summary
# counts no failure (it crashed after the summary, or a fixture failed).
unit_test_program() {
    local t=$1 name log rc line p f c
    name=$(basename "$t"); log="$out/$name.log"
    "$t" --jobs 2 >"$log" 2>&1 </dev/null; rc=$?
    line=$(grep -a 'Synthesis:' "$log" | tail -n 1)
    p=$(sed -n 's/.*Passing: \([0-9]*\).*/\1/p' <<<"$line")
    f=$(sed -n 's/.*Failing: \([0-9]*\).*/\1/p' <<<"$line")
    c=$(sed -n 's/.*Crashing: \([0-9]*\).*/\1/p' <<<"$line")
    if [ -z "$p" ] || [ -z "$f" ] || [ -z "$c" ]; then
        fail "unit tests $name did not finish (exit $rc), see $log"; return
    fi
    [ "$p" -gt 0 ] && ok "unit tests $name" "$p"
    if [ $((p + f + c)) = 0 ]; then
        fail "unit tests $name: the program ran no test (exit $rc), see $log"
    elif [ $((f + c)) -gt 0 ]; then
        fail "unit tests $name: $((f + c)) failing (exit $rc), see $log" $((f + c))
        grep -a -E '\[(FAIL|----)\]' "$log" | head -n 20
    elif [ "$rc" != 0 ]; then
        fail "unit tests $name: exit $rc though its summary counts no failure, see $log"
        tail -n 5 "$log"
    fi
}

# ---------------------------------------------------------------- command-line cases
# A table (tests/cases/*.txt) holds one case a line, in columns split by '|'
# and trimmed of spaces (write [ ] for a space that ends a regex):
#
#   command                                 | exit | check | check ...
#   06_ray_tree --quiet --tree 1,2,3        | 2    | stderr has --tree
#
# The command is read as the shell reads it (quotes group words; $out, $bin,
# $s and the section's other variables expand; no pipes, no redirections); a
# first word without '/' is a program of $bin; words NAME=VALUE before it are
# its environment.  It runs with stdin from /dev/null, and must end with the
# exit column's status.  The checks ($variables expand in them too; quotes
# are kept as written; \$ is a dollar):
#
#   stdout has TEXT        stdout contains TEXT (a fixed string, not a regex)
#   stdout empty           stdout is empty
#   stderr has TEXT        stderr contains TEXT
#   stderr lacks TEXT      stderr does not contain TEXT
#   stderr line1 has TEXT  the first line of stderr contains TEXT
#   stderr line TEXT       a whole line of stderr is TEXT
#   stderr is TEXT         all of stderr is the one line TEXT
#   stderr matches ERE     a line of stderr matches the extended regex ERE
#   no PATH                PATH does not exist afterwards (removed before)
#   written PATH           PATH is a file, not empty, afterwards (removed before)
#   empty DIR              DIR is an empty folder before, and still empty after
#   readonly DIR           DIR is an empty read-only folder before (mode 555),
#                          and still empty after
#   file PATH              PATH is made an empty file before (to write under it)
#
# PATH and DIR must lie under $out.  The case runner's own variables start
# with _, so a table may use any other variable of its section.

# expand VAR TEXT: sets VAR to TEXT with its $variables expanded, quotes and
# all else kept (as in a here-document; no subshell: a table has hundreds of cases)
expand() {
    eval "IFS= read -r -d '' $1 <<__CASE_TEXT__
$2
__CASE_TEXT__"
    printf -v "$1" '%s' "${!1%$'\n'}"
}

# split_case LINE: the columns of a case line, trimmed, into the array _cols
split_case() {
    local _c
    IFS='|' read -r -a _cols <<<"$1"
    for _c in "${!_cols[@]}"; do
        _cols[_c]=${_cols[_c]#"${_cols[_c]%%[![:space:]]*}"}
        _cols[_c]=${_cols[_c]%"${_cols[_c]##*[![:space:]]}"}
    done
}

# run_case LINE: runs one case line; prints what differs and fails if anything does
# (it runs in check's subshell: what it changes here is gone afterwards)
run_case() {
    local -a _cols _words _envs=() _checks=() _left
    local _want _k _chk _arg _rc _bad=0 _o="$out/case.out" _e="$out/case.err" _ifs=$IFS _stdout _stderr _line1
    split_case "$1"
    _want=${_cols[1]:-}
    case "$_want" in '' | *[!0-9]*) echo "  the exit column must be a number, not '$_want'"; return 1 ;; esac
    # the command's words as the shell splits the table's text, without
    # splitting or globbing what its variables expand to
    IFS=$'\n'; set -f
    eval "_words=(${_cols[0]})" || { IFS=$_ifs; set +f; echo "  cannot read the command: ${_cols[0]}"; return 1; }
    IFS=$_ifs; set +f
    while [ ${#_words[@]} -gt 0 ] && [[ ${_words[0]} =~ ^[A-Za-z_][A-Za-z0-9_]*= ]]; do
        _envs+=("${_words[0]}"); _words=("${_words[@]:1}")
    done
    [ ${#_words[@]} -gt 0 ] || { echo "  no command in: $1"; return 1; }
    case "${_words[0]}" in */*) ;; *) _words[0]="$bin/${_words[0]}" ;; esac
    # the checks, expanded; what they need done before the command runs
    for ((_k = 2; _k < ${#_cols[@]}; _k++)); do
        expand _chk "${_cols[_k]}"
        _checks+=("$_chk")
        case "$_chk" in
        'no '* | 'written '* | 'empty '* | 'readonly '* | 'file '*) _arg=${_chk#* }
            case "$_arg" in "$out"/?*) ;; *) echo "  $_chk: the path must lie under \$out ($out)"; return 1 ;; esac ;;
        esac
        # (rm only what is there: a fork less a case)
        case "$_chk" in
        'no '* | 'written '*) [ -e "$_arg" ] || [ -L "$_arg" ] && rm -rf -- "$_arg" ;;
        'empty '*) [ -e "$_arg" ] || [ -L "$_arg" ] && rm -rf -- "$_arg"; mkdir -p -- "$_arg" ;;
        'readonly '*) rm -rf -- "$_arg" && mkdir -p -- "$_arg" && chmod 555 "$_arg" ;;
        'file '*) rm -rf -- "$_arg" && : >"$_arg" ;;
        esac
    done
    if [ ${#_envs[@]} = 0 ]; then
        "${_words[@]}" >"$_o" 2>"$_e" </dev/null; _rc=$?
    else
        env "${_envs[@]}" "${_words[@]}" >"$_o" 2>"$_e" </dev/null; _rc=$?
    fi
    [ "$_rc" = "$_want" ] || { echo "  exit $_rc, expected $_want"; _bad=1; }
    IFS= read -r -d '' _stdout <"$_o"
    IFS= read -r -d '' _stderr <"$_e"
    IFS= read -r _line1 <<<"$_stderr"
    shopt -s nullglob dotglob
    for _chk in ${_checks[@]+"${_checks[@]}"}; do
        case "$_chk" in
        'stdout has '*) _arg=${_chk#stdout has }
            [[ $_stdout == *"$_arg"* ]] || { echo "  stdout lacks: $_arg"; _bad=1; } ;;
        'stdout empty') [ -z "$_stdout" ] || { echo "  stdout is not empty: ${_stdout:0:200}"; _bad=1; } ;;
        'stderr has '*) _arg=${_chk#stderr has }
            [[ $_stderr == *"$_arg"* ]] || { echo "  stderr lacks: $_arg"; _bad=1; } ;;
        'stderr lacks '*) _arg=${_chk#stderr lacks }
            [[ $_stderr != *"$_arg"* ]] || { echo "  stderr has: $_arg"; _bad=1; } ;;
        'stderr line1 has '*) _arg=${_chk#stderr line1 has }
            [[ $_line1 == *"$_arg"* ]] || { echo "  the first line of stderr lacks: $_arg"; _bad=1; } ;;
        'stderr line '*) _arg=${_chk#stderr line }
            [[ $'\n'$_stderr$'\n' == *$'\n'"$_arg"$'\n'* ]] || { echo "  no line of stderr is: $_arg"; _bad=1; } ;;
        'stderr is '*) _arg=${_chk#stderr is }
            [ "${_stderr%$'\n'}" = "$_arg" ] || { echo "  stderr is not only: $_arg"; _bad=1; } ;;
        'stderr matches '*) _arg=${_chk#stderr matches }
            grep -q -E -- "$_arg" "$_e" || { echo "  no line of stderr matches: $_arg"; _bad=1; } ;;
        'no '*) _arg=${_chk#no }
            [ ! -e "$_arg" ] && [ ! -L "$_arg" ] || { echo "  left behind: $_arg"; _bad=1; } ;;
        'written '*) _arg=${_chk#written }
            [ -f "$_arg" ] && [ -s "$_arg" ] || { echo "  not written: $_arg"; _bad=1; } ;;
        'empty '* | 'readonly '*) _arg=${_chk#* }
            _left=("$_arg"/*)
            [ -d "$_arg" ] && [ ${#_left[@]} = 0 ] || { echo "  not an empty folder afterwards: $_arg"; _bad=1; }
            [ "${_chk%% *}" = readonly ] && chmod 755 "$_arg" ;;
        'file '*) ;;
        *) echo "  unknown check: $_chk"; _bad=1 ;;
        esac
    done
    [ $_bad = 0 ] || { echo "  stderr: ${_stderr:0:300}"; return 1; }
}

# run_cases TABLE: one check a case line of TABLE (blank lines and lines
# starting with # are skipped), titled by the table's line and the command
run_cases() {
    local _table=$1 _line _n=0 _title
    local -a _cols
    while IFS= read -r _line || [ -n "$_line" ]; do
        _n=$((_n + 1))
        [[ $_line =~ ^[[:space:]]*(#|$) ]] && continue
        split_case "$_line"
        expand _title "${_cols[0]}"
        check "$_table:$_n: $_title" run_case "$_line"
    done <"$_table"
}

# ere_quote TEXT: TEXT as an extended regex that matches it literally
ere_quote() { sed 's/[][\.*^$+?(){}|]/\\&/g' <<<"$1"; }

# ---------------------------------------------------------------- other checks
# lacks GREP-ARGS... FILE...: no line of the FILEs matches; unlike
# `! grep -q`, a missing or unreadable FILE fails
lacks() {
    local rc
    grep -q "$@"; rc=$?
    [ $rc = 1 ] && return 0
    [ $rc = 0 ] && echo "  found: $(grep -h -m 3 "$@" 2>/dev/null | head -c 300)"
    [ $rc -gt 1 ] && echo "  cannot read: ${*: -1}"
    return 1
}

# json_number FILE KEY: the value of the first "KEY": NUMBER in FILE
json_number() { sed -n "s/.*\"$2\": \([0-9][0-9.e+-]*\).*/\1/p" "$1" | head -n 1; }

# at_least FILE KEY MIN: FILE has "KEY": N with N an integer >= MIN
# (compared as a number: a pattern such as 9[0-9]{2,} lets other numbers by)
at_least() {
    local v; v=$(json_number "$1" "$2")
    [[ $v =~ ^[0-9]+$ ]] && [ "$v" -ge "$3" ] || { echo "  $1: $2 is ${v:-missing}, expected at least $3"; return 1; }
}

# exits_130_on_sigint DIR CMD...: CMD, writing into the folder DIR (made
# empty), gets SIGINT half a second after it starts; it must end by that
# signal (status 130 = 128 + SIGINT: not 1, nor a usage error's 2, nor 0
# from a render that finished first) within 10 s and leave DIR empty
exits_130_on_sigint() {
    local dir=$1 pid rc k; shift
    rm -rf "$dir" && mkdir -p "$dir" || return 1
    "$@" >/dev/null 2>"$dir.err" </dev/null & pid=$!
    sleep 0.5; kill -INT $pid 2>/dev/null
    for ((k = 0; k < 100; k++)); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
    kill -0 $pid 2>/dev/null && { kill -KILL $pid; echo "  still running 10 s after SIGINT"; }
    wait $pid; rc=$?
    [ $rc = 130 ] || { echo "  exit $rc, expected 130; said: $(head -c 300 "$dir.err")"; return 1; }
    [ -z "$(ls -A "$dir")" ] || { echo "  left behind in $dir: $(ls -A "$dir" | head -n 5)"; return 1; }
}

# sub_test TITLE CMD...: CMD is a test script that prints "ok: ...",
# "FAIL: ..." or "skip: ..." a check (tests/driver-test, tests/autograder-test,
# tests/release-test); each line counts, and so does its
# ending: it must have said something, and exit 0 unless a check failed
sub_test() {
    local title=$1 log line rc; shift
    log="$out/$(basename "$1").txt"
    "$@" >"$log" 2>&1 </dev/null; rc=$?
    while IFS= read -r line; do
        case "$line" in
        ok:*) ok "$title: ${line#ok: }" ;;
        FAIL:*) fail "$title: ${line#FAIL: }" ;;
        skip:*) skip "$title: ${line#skip: }" ;;
        esac
    done <"$log"
    if grep -q -E '^(ok|skip):' "$log" && { [ $rc = 0 ] || grep -q '^FAIL:' "$log"; }; then
        ok "$title ran to its end (exit $rc)"
    else
        fail "$title ran no check or failed without saying which (exit $rc): $(tail -n 3 "$log")"
    fi
}
