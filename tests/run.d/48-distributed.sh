# 48 stage 11 (distributed ray tracing) as a whole program
# The lessons' physics is in their unit tests (stages/11_distributed/*_test.c),
# the statistical grading in section 60; here the program around them.
run_cases tests/cases/distributed.txt

# Stage 11 is stage 10 plus what it adds: on a scene with none of its
# keywords, at one sample a pixel (the pixel centre, a pinhole), it renders
# the same image bit for bit and counts the same rays (stage 10's ray trees
# aside, which stage 11 does not record).
same_as_stage_10() { # SCENE NAME
    "$bin/10_kdtree" --quiet -W 64 "$1" -o "$out/$2-10.pfm" --stats "$out/$2-10.json" &&
        "$bin/11_distributed" --quiet -W 64 --spp 1 "$1" -o "$out/$2-11.pfm" --stats "$out/$2-11.json" &&
        cmp -s "$out/$2-10.pfm" "$out/$2-11.pfm" &&
        tools/stats-untimed "$out/$2-10.json" | grep -v '"tree_sizes"' >"$out/$2-10.untimed" &&
        tools/stats-untimed "$out/$2-11.json" | grep -v '"tree_sizes"' >"$out/$2-11.untimed" &&
        [ -s "$out/$2-10.untimed" ] && diff "$out/$2-10.untimed" "$out/$2-11.untimed"
}
for sc in 05_recursive 07_surfaces 10_kdtree; do
    check "11_distributed --spp 1 on scenes/$sc.nff: stage 10's image and counters, bit for bit" \
        same_as_stage_10 "scenes/$sc.nff" "$sc"
done

# Every sampler, adaptive or not, gives the same image, variance, sample
# counts and counters for any --threads: a sample's numbers depend only on
# (seed, pixel, sample number).
same_for_threads_11() { # NAME OPTIONS...
    local name=$1 t; shift
    for t in 1 3; do
        "$bin/11_distributed" --quiet -W 48 "$@" --threads $t -o "$out/$name-t$t.pfm" \
            --variance "$out/$name-t$t.var.pfm" --stats "$out/$name-t$t.json" || return 1
        tools/stats-untimed "$out/$name-t$t.json" >"$out/$name-t$t.untimed" || return 1
    done
    cmp -s "$out/$name-t1.pfm" "$out/$name-t3.pfm" && cmp -s "$out/$name-t1.var.pfm" "$out/$name-t3.var.pfm" &&
        [ -s "$out/$name-t1.untimed" ] && cmp -s "$out/$name-t1.untimed" "$out/$name-t3.untimed"
}
for sampler in random stratified sobol; do
    check "11_distributed --sampler $sampler: the same image, variance and counters for --threads 1 and 3" \
        same_for_threads_11 "thr-$sampler" --spp 8 --sampler $sampler
    check "11_distributed --sampler $sampler --adaptive: the same for --threads 1 and 3" \
        same_for_threads_11 "thr-ad-$sampler" --spp 64 --min-spp 8 --adaptive 0.05 --sampler $sampler
done

# Adaptive sampling spends fewer samples than the cap, and writes its map.
adaptive_saves() {
    "$bin/11_distributed" --quiet -W 48 --spp 256 --min-spp 16 --adaptive 0.05 -o "$out/ad.pfm" \
        --spp-map "$out/ad-map.png" --stats "$out/ad.json" || return 1
    [ -s "$out/ad-map.png" ] || { echo "  no spp map"; return 1; }
    local spp
    spp=$(json_number "$out/ad.json" samples_per_pixel)
    [ -n "$spp" ] || { echo "  no samples_per_pixel in --stats"; return 1; }
    awk -v s="$spp" 'BEGIN { exit !(s >= 16 && s < 256) }' || { echo "  $spp samples a pixel: not between 16 and the cap"; return 1; }
}
check "11_distributed --adaptive: between --min-spp and the cap samples a pixel, and an spp map" adaptive_saves
