# 47 imgztest on PFM files made here: sample variances, and variances of the mean with --of-mean
# One pixel (3 channels), n = 64 against N = 1024, means 1.25 and 1, unit
# sample variances: t = 0.25 / sqrt(1/64 + 1/1024) = 1.94, a pass.  The same
# variances as a stage's --variance writes them (of the mean: 1/64 and
# 1/1024) must give the same report with --of-mean, and fail (t = 16)
# without it (tests/cases/imgztest.txt).
pfm() { # FILE BYTES: a 1 x 1 PFM whose three channels hold the float BYTES (\x escapes, little-endian)
    { printf 'PF\n1 1\n-1.0\n' && printf '%b%b%b' "$2" "$2" "$2"; } >"$1"
}
pfm "$out/zt-test.pfm" '\x00\x00\xa0\x3f'     # 1.25
pfm "$out/zt-ref.pfm" '\x00\x00\x80\x3f'      # 1
pfm "$out/zt-var.pfm" '\x00\x00\x80\x3f'      # 1: a sample variance, test's and reference's
pfm "$out/zt-test-vm.pfm" '\x00\x00\x80\x3c'  # 2^-6 = 1/64: the test's variance of the mean
pfm "$out/zt-ref-vm.pfm" '\x00\x00\x80\x3a'   # 2^-10 = 1/1024: the reference's
run_cases tests/cases/imgztest.txt
same_report() { # NAME ARGS-OF-THE-FIRST -- ARGS-OF-THE-SECOND: both runs print the same line
    local name=$1 a=() b=(); shift
    while [ $# -gt 0 ] && [ "$1" != -- ]; do a+=("$1"); shift; done
    shift; b=("$@")
    "$bin/imgztest" "${a[@]}" >"$out/$name-a.txt" || return 1
    "$bin/imgztest" "${b[@]}" >"$out/$name-b.txt" || return 1
    diff "$out/$name-a.txt" "$out/$name-b.txt"
}
check "imgztest --of-mean with both variances reports what their sample variances report" same_report zt-both \
    "$out/zt-test.pfm" "$out/zt-ref.pfm" "$out/zt-var.pfm" --n 64 --ref-n 1024 --test-var "$out/zt-var.pfm" -- \
    "$out/zt-test.pfm" "$out/zt-ref.pfm" "$out/zt-ref-vm.pfm" --n 64 --ref-n 1024 --test-var "$out/zt-test-vm.pfm" --of-mean
check "imgztest --of-mean with the reference's variance alone reports what its sample variance reports" same_report zt-ref \
    "$out/zt-test.pfm" "$out/zt-ref.pfm" "$out/zt-var.pfm" --n 64 --ref-n 1024 -- \
    "$out/zt-test.pfm" "$out/zt-ref.pfm" "$out/zt-ref-vm.pfm" --n 64 --ref-n 1024 --of-mean
