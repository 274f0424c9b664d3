# 35 the image and the counters do not depend on --threads
same_for_threads() { # STAGE
    local s=$1
    "$bin/$s" --quiet -W 96 --spp 2 --threads 1 -o "$out/$s-t1.pfm" --stats "$out/$s-t1.json" &&
        "$bin/$s" --quiet -W 96 --spp 2 --threads 2 -o "$out/$s-t2.pfm" --stats "$out/$s-t2.json" &&
        "$bin/$s" --quiet -W 96 --spp 2 --threads 7 -o "$out/$s-t7.pfm" &&
        cmp -s "$out/$s-t1.pfm" "$out/$s-t2.pfm" && cmp -s "$out/$s-t1.pfm" "$out/$s-t7.pfm" &&
        # the counters without the clock: time, threads, and the accel line's build and trace times
        tools/stats-untimed "$out/$s-t1.json" >"$out/$s-t1.untimed" && [ -s "$out/$s-t1.untimed" ] &&
        tools/stats-untimed "$out/$s-t2.json" >"$out/$s-t2.untimed" &&
        cmp -s "$out/$s-t1.untimed" "$out/$s-t2.untimed"
}
for s in $stages; do
    check "$s same image and counters for --threads 1, 2, 7" same_for_threads "$s"
done
spd_counts_same_for_threads() {
    "$bin/05_recursive" --quiet --spd -W 64 --threads 1 -o "$out/spd-t1.pfm" --stats "$out/spd-t1.json" &&
        "$bin/05_recursive" --quiet --spd -W 64 --threads 2 -o "$out/spd-t2.pfm" --stats "$out/spd-t2.json" &&
        cmp -s "$out/spd-t1.pfm" "$out/spd-t2.pfm" &&
        grep -v -E '"(time_s|threads)"' "$out/spd-t1.json" >"$out/spd-t1.untimed" &&
        grep -v -E '"(time_s|threads)"' "$out/spd-t2.json" >"$out/spd-t2.untimed" &&
        cmp -s "$out/spd-t1.untimed" "$out/spd-t2.untimed"
}
check "05_recursive --spd: same image and counters for --threads 1, 2" spd_counts_same_for_threads
run_cases tests/cases/threads.txt
