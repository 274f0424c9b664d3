# 05 the Criterion unit tests
# The programs make passes to tests/run.  Every test counts; a program that
# does not finish, runs no test, or exits non-zero though its summary counts
# no failure fails as a whole (unit_test_program).
for t in ${unit_tests[@]+"${unit_tests[@]}"}; do
    unit_test_program "$t"
done
