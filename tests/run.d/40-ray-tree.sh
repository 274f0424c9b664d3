# 40 06_ray_tree: the tree of a pixel is the pixel
tree_root_is_pixel() {
    "$bin/06_ray_tree" --quiet --threads 3 -o "$out/06.pfm" --tree 128,128 --tree-out "$out/06tree" \
        >"$out/06tree.stdout" 2>"$out/06tree.err" || return 1
    [ -s "$out/06tree.txt" ] && [ -s "$out/06tree.dot" ] && cmp -s "$out/06tree.txt" "$out/06tree.stdout" || return 1
    if command -v dot >/dev/null; then grep -q '<svg' "$out/06tree.svg" || return 1; fi
    local root hdr off pix
    root=$(sed -n 's/^  "value": \[\(.*\)\],$/\1/p' "$out/06tree.json" | tr -d ',')
    hdr=$(head -n 3 "$out/06.pfm" | wc -c)
    off=$((hdr + 12 * ((256 - 1 - 128) * 256 + 128)))
    pix=$(od -A n -t f4 -j "$off" -N 12 --endian=little "$out/06.pfm")
    awk -v a="$root" -v b="$pix" 'BEGIN { if (split(a, r, " ") != 3 || split(b, p, " ") != 3) exit 1
        for (i = 1; i <= 3; i++) { d = r[i] - p[i]; if (d < 0) d = -d; if (d > 1e-6 * (1 + r[i])) exit 1 } }'
}
check "06 --tree: the JSON root value is the rendered pixel (PFM)" tree_root_is_pixel
run_cases tests/cases/ray-tree.txt
tree_stats_same_for_threads() {
    "$bin/06_ray_tree" --quiet -W 96 --threads 1 -o "$out/ts1.png" --tree-stats >"$out/ts1.txt" &&
        "$bin/06_ray_tree" --quiet -W 96 --threads 5 -o "$out/ts5.png" --tree-stats >"$out/ts5.txt" &&
        grep -q '^rays by depth' "$out/ts1.txt" && grep -q '^tree sizes' "$out/ts1.txt" && cmp -s "$out/ts1.txt" "$out/ts5.txt"
}
check "06 --tree-stats: the same table for --threads 1 and 5" tree_stats_same_for_threads
