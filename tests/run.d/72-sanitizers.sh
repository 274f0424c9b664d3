# 72 stages 10 and 11 under AddressSanitizer and UndefinedBehaviorSanitizer
# Every project scene through every acceleration structure (stage 11's own
# scenes through stage 11, at 2 samples a pixel, the others through stage
# 10), small: a memory error or undefined behaviour anywhere in the lessons
# those stages link (01-11) stops the program with its report.
san_flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
# (the probe must also run: LeakSanitizer cannot work under ptrace or in some containers)
if printf '#include <stdlib.h>\nint main(void){free(malloc(8));return 0;}\n' | cc $san_flags -x c - -o "$out/san-probe" 2>/dev/null &&
    ASAN_OPTIONS=detect_leaks=1 "$out/san-probe" >/dev/null 2>&1; then
    san_builds() {
        make -s --no-print-directory -j"${TEST_JOBS:-2}" BUILD="$build/san" EXTRA_WARN="$san_flags" \
            "$build/san/bin/10_kdtree" "$build/san/bin/11_distributed" >"$out/san-build.log" 2>&1 ||
            { echo "  see $out/san-build.log"; return 1; }
    }
    check "stages 10 and 11 build with AddressSanitizer and UBSan" san_builds
    san_clean() { # SCENE
        local sc=$1 p=10_kdtree o=() acc
        case "$(basename "$sc")" in 11_*) p=11_distributed; o=(--spp 2) ;; esac
        for acc in none grid hgrid octree bvh kdtree; do
            ASAN_OPTIONS=detect_leaks=1 "$build/san/bin/$p" -W 24 -H 18 "${o[@]}" --accel $acc --quiet \
                -o "$out/san.png" "$sc" >"$out/san.out" 2>&1
            local rc=$?
            if [ $rc -gt 1 ] || grep -q -e 'runtime error' -e 'ERROR: AddressSanitizer' -e 'ERROR: LeakSanitizer' "$out/san.out"; then
                echo "  $p --accel $acc (exit $rc): $(grep -m 2 -e 'runtime error' -e ERROR "$out/san.out")"
                return 1
            fi
        done
    }
    for sc in scenes/*.nff scenes/*.nff.xz scenes/test/*.nff scenes/grade/*.nff tests/nff/ok_distributed.nff; do
        check "no sanitizer report: $sc through every structure" san_clean "$sc"
    done
else
    skip "the sanitizer builds (the compiler cannot link or run -fsanitize=address,undefined here)"
fi
