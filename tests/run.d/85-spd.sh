# 85 every SPD scene (SPD_DIR, default ../shared/spd)
# Each loads and renders in stages 02 and 03 without NaN, and every later
# stage reproduces the SPD procedure's counters of tests/spd-counts.txt
# exactly, with the same image bit for bit; skipped when absent.
spd=${SPD_DIR:-../shared/spd}
if ! [ -d "$spd" ] || ! ls "$spd"/*.nff.xz >/dev/null 2>&1; then
    skip "SPD scenes: 2 renders a file and the $(grep -c '^[a-z]' tests/spd-counts.txt) lines of tests/spd-counts.txt (no $spd; set SPD_DIR)"
    return 0
fi
spd_renders() { # STAGE FILE
    "$bin/$1" --quiet -W 24 -H 24 -o "$out/spd.png" --stats "$out/spd.json" "$2" &&
        grep -q '"nonfinite_samples": 0,' "$out/spd.json"
}
for f in "$spd"/*.nff.xz; do
    check "SPD $(basename "$f") in 02_intersections, no NaN" spd_renders 02_intersections "$f"
    check "SPD $(basename "$f") in 03_phong, no NaN" spd_renders 03_phong "$f"
done
spd_counts_match() { # NAME "STAGE [OPTIONS]" WANT
    local name=$1 want=$3 prog got k
    # shellcheck disable=SC2086  # "stage [options]" split into words on purpose
    set -- $2
    prog=$1; shift
    "$bin/$prog" "$@" --quiet --spd "$spd/$name.nff.xz" -o "$out/spd-$name.png" --stats "$out/spd-$name.json" || return 1
    got=$(for k in eye_rays eye_hits reflect_rays refract_rays shadow_rays shadow_hits rays_by_depth; do
        sed -n "s/^  \"$k\": \(.*[^,]\),\{0,1\}$/\1/p" "$out/spd-$name.json"
    done | paste -sd';')
    [ "$got" = "$want" ] || { echo "  $name: got $got"; echo "  $name: want $want"; return 1; }
    if [ -e "$out/spd-first-$name.png" ]; then
        cmp -s "$out/spd-$name.png" "$out/spd-first-$name.png" ||
            { echo "  $name: the image differs from the first stage's ($("$bin/imgdiff" "$out/spd-$name.png" "$out/spd-first-$name.png" --tol 0 | head -c 200))"; return 1; }
    else
        cp "$out/spd-$name.png" "$out/spd-first-$name.png"
    fi
}
rm -f "$out"/spd-first-*.png
while IFS=';' read -r name stage want; do
    case "$name" in '' | '#'*) continue ;; esac
    [ -e "$spd/$name.nff.xz" ] || { skip "SPD $name (not in $spd)"; continue; }
    check "SPD counters and image of $name --spd in $stage" spd_counts_match "$name" "$stage" "$want"
done <tests/spd-counts.txt
