# 20 a stage refuses what a later stage introduces, naming the stage that does
run_cases tests/cases/stage-limits.txt
# stage 11's keywords (emit, gloss, translucency, aperture, focus, move)
run_cases tests/cases/stage-features.txt
for g in tests/gltf/bad_*.gltf; do
    gre=$(ere_quote "$g")
    run_cases tests/cases/bad-gltf.txt
done
