# 80 Gradescope's zip and a student release
# tests/autograder-test runs the zip in a folder laid out as /autograder,
# tests/release-test builds and grades a student release; each prints
# "ok: ..." or "FAIL: ..." a check, and each of those lines counts here.
sub_test "tests/autograder-test" tests/autograder-test "$build"
sub_test "tests/release-test" tests/release-test "$build"
