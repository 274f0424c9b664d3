# 50 acceleration changes how fast, never what
# Every structure answers exactly as the linear search does (common/accel.h),
# so every project scene gives stage 07's image bit for bit and the same ray
# counts (only the tests, queries and steps differ).
counters_but_accel() { # JSON: its counters without those of the structure and the clock
    grep -v -E '"(program|time_s|threads|intersection_tests|queries|traversal_steps|accel)"' "$1" | sed 's/,$//'
}
same_as_07() { # SCENE NAME PROGRAM ACCEL
    local scene=$1 name=$2 prog=$3 acc=$4 a="$out/acc-$2-$4"
    "$bin/$prog" --quiet --accel "$acc" -W 40 -H 30 -o "$a.pfm" --stats "$a.json" "$scene" 2>"$out/acc.err" ||
        { head -c 300 "$out/acc.err"; return 1; }
    cmp -s "$out/acc-$name-07.pfm" "$a.pfm" ||
        { echo "  $("$bin/imgdiff" "$a.pfm" "$out/acc-$name-07.pfm" --tol 0)"; return 1; }
    counters_but_accel "$out/acc-$name-07.json" >"$out/acc-$name-07.counters" && [ -s "$out/acc-$name-07.counters" ] &&
        counters_but_accel "$a.json" >"$a.counters" &&
        diff "$out/acc-$name-07.counters" "$a.counters" >/dev/null &&
        grep -q "\"accel\": {\"method\": \"$acc\"" "$a.json"
}
renders_in_07() { # SCENE NAME
    "$bin/07_surfaces" --quiet -W 40 -H 30 -o "$out/acc-$2-07.pfm" --stats "$out/acc-$2-07.json" "$1" 2>"$out/acc.err" ||
        { head -c 300 "$out/acc.err"; return 1; }
}
for scene in scenes/*.nff scenes/*.nff.xz scenes/test/*.nff tests/gltf/include.nff; do
    name=$(basename "$scene" | sed 's/\.nff.*//')
    case "$name" in 11_*) continue ;; esac # stage 11's keywords: below
    check "07 renders $scene (what the structures are compared with)" renders_in_07 "$scene" "$name" || continue
    for acc in none grid hgrid octree bvh kdtree; do
        check "10_kdtree --accel $acc: $scene as stage 07 (image bit for bit, counters)" same_as_07 "$scene" "$name" 10_kdtree "$acc"
    done
done
for scene in scenes/08_grid.nff scenes/08_stadium.nff.xz scenes/09_bvh.nff.xz; do
    name=$(basename "$scene" | sed 's/\.nff.*//')
    check "08_grid --accel grid: $scene as stage 07" same_as_07 "$scene" "$name" 08_grid grid
    check "08_grid --accel hgrid: $scene as stage 07" same_as_07 "$scene" "$name" 08_grid hgrid
    check "09_bvh --accel bvh: $scene as stage 07" same_as_07 "$scene" "$name" 09_bvh bvh
done
# Stage 11's scenes (area lights, gloss, a lens, moving primitives, whose
# boxes the structures must sweep) at a fixed seed: every structure gives the
# linear search's image and counters bit for bit.
same_as_none_11() { # SCENE NAME ACCEL [OPTIONS...]
    local a="$out/acc11-$2-$3" n="$out/acc11-$2-none"
    if [ ! -e "$n.pfm" ]; then
        "$bin/11_distributed" --quiet --accel none -W 40 -H 30 --spp 4 -o "$n.pfm" --stats "$n.json" "$1" || return 1
    fi
    "$bin/11_distributed" --quiet --accel "$3" "${@:4}" -W 40 -H 30 --spp 4 -o "$a.pfm" --stats "$a.json" "$1" ||
        return 1
    cmp -s "$n.pfm" "$a.pfm" || { echo "  $("$bin/imgdiff" "$a.pfm" "$n.pfm" --tol 0)"; return 1; }
    counters_but_accel "$n.json" >"$n.counters" && [ -s "$n.counters" ] && counters_but_accel "$a.json" >"$a.counters" &&
        diff "$n.counters" "$a.counters" >/dev/null
}
for scene in scenes/11_*.nff; do
    name=$(basename "$scene" .nff)
    for acc in grid hgrid octree bvh kdtree; do
        check "11_distributed --accel $acc: $scene as --accel none (image bit for bit, counters)" \
            same_as_none_11 "$scene" "$name" "$acc"
    done
done
check "11_distributed --accel bvh --bvh binary: scenes/11_motion.nff as --accel none" \
    same_as_none_11 scenes/11_motion.nff 11_motion-binary bvh --bvh binary
run_cases tests/cases/accel.txt
havran_figures() {
    "$bin/10_kdtree" --quiet --accel kdtree -W 32 -o "$out/x.png" --stats "$out/kd.json" scenes/10_kdtree.nff || return 1
    local k
    for k in build_s trace_s nodes leaves empty_leaves refs depth tests_per_ray steps_per_ray; do
        grep -q -E "\"$k\": [0-9.e+-]+" "$out/kd.json" || { echo "  no $k"; return 1; }
    done
    # a kd-tree over the 901 items of this scene is a tree (at least 10 nodes)
    # and references every item at least once
    at_least "$out/kd.json" nodes 10 && at_least "$out/kd.json" refs 901
}
check "--stats: Havran's figures (nodes, empty leaves, refs, tests and steps per ray, build and trace time)" havran_figures
# stage 09's two trees, the lesson's binary BVH and the 4-wide one made
# fast, give the same images and counters (project and SPD scenes) and the
# same rtbench hits (tests/bvh-layouts)
sub_test "stage 09's binary and wide BVH agree" env BUILD="$build" tests/bvh-layouts
