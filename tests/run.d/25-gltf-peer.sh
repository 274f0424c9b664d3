# 25 glTF files of other projects (GLTF_PEER_DIR, default ../shared/gltf-peer)
# Good ones render without NaN, broken ones are refused; skipped when absent.
peer=${GLTF_PEER_DIR:-../shared/gltf-peer}
if [ -d "$peer" ]; then
    renders_finite() { # FILE
        "$bin/07_surfaces" --quiet -W 32 -o "$out/peer.png" --stats "$out/peer.json" "$1" &&
            grep -q '"nonfinite_samples": 0,' "$out/peer.json"
    }
    for g in "$peer"/Cube/Cube.gltf "$peer"/box01.glb; do
        check "07 renders $g, no NaN" renders_finite "$g"
    done
    for g in "$peer"/BoundsChecking/*.gltf "$peer"/issue-416.gltf; do
        gre=$(ere_quote "$g")
        run_cases tests/cases/gltf-peer-refused.txt
    done
else
    skip "glTF files of other projects: 2 renders, 5 refusals (no $peer; set GLTF_PEER_DIR)"
fi
