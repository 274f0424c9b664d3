# 55 rtbench and mkmesh
# Every structure's hits against the linear search on coherent and
# incoherent rays, ray files read back, Embree when built in.
rtb="$bin/rtbench"
for kind in primary diffuse random; do
    for acc in grid hgrid octree bvh kdtree; do
        run_cases tests/cases/rtbench-check.txt
    done
done
ray_file_round_trip() {
    "$rtb" scenes/08_grid.nff -W 40 --rays diffuse --save-rays "$out/d.rays" --accel bvh >"$out/rtb1.json" || return 1
    local n; n=$(json_number "$out/rtb1.json" rays)
    [ -n "$n" ] && [ "$(wc -c <"$out/d.rays")" = $((n * 24)) ] || { echo "  $(wc -c <"$out/d.rays") bytes for ${n:-no} rays"; return 1; }
    "$rtb" scenes/08_grid.nff --rays "$out/d.rays" --accel kdtree >"$out/rtb2.json" || return 1
    [ -n "$(grep -E '"(hits|checksum)"' "$out/rtb1.json")" ] &&
        [ "$(grep -E '"(hits|checksum)"' "$out/rtb1.json")" = "$(grep -E '"(hits|checksum)"' "$out/rtb2.json")" ]
}
check "rtbench: rays saved with --save-rays read back give the same hits and checksum" ray_file_round_trip
head -c 100 "$out/d.rays" >"$out/bad.rays" 2>/dev/null # a torn ray file, for tests/cases/rtbench.txt
run_cases tests/cases/rtbench.txt
if "$rtb" --list >"$out/rtb-list.txt"; then
    if grep -q -x embree "$out/rtb-list.txt"; then
        run_cases tests/cases/rtbench-embree.txt
    else
        skip "rtbench against Embree (built without libembree-dev)"
    fi
else
    fail "rtbench --list"
fi
mesh_sizes() {
    "$bin/mkmesh" 5000 "$out/m.glb" >/dev/null || return 1
    "$rtb" "$out/m.glb" -W 32 --accel bvh >"$out/m.json" || return 1
    local items; items=$(json_number "$out/m.json" items)
    [ -n "$items" ] && [ "$items" -ge 4500 ] && [ "$items" -le 5500 ] || { echo "  mkmesh 5000 made ${items:-no} triangles"; return 1; }
    "$bin/mkmesh" 5000 "$out/m2.glb" >/dev/null && cmp -s "$out/m.glb" "$out/m2.glb"
}
check "mkmesh 5000: about 5000 triangles that rtbench loads, the same file every time" mesh_sizes
