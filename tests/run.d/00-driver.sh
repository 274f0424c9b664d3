# 00 the driver itself fails what it should (tests/driver-test)
# tests/driver-test runs this driver on checks that must fail (a unit-test
# program that exits 1 while its summary says "Failing: 0", a usage error
# where SIGINT's 130 is expected, "nodot" where the message is expected, 95
# references where 901 are required, a missing results.json, a failing
# program piped into grep, a section that ends early) and on their twins
# that must pass, and checks that each is counted as it should be.
sub_test "tests/driver-test" tests/driver-test "$build"
