# 20 a stage refuses what a later stage introduces, naming the stage that does
run_cases tests/cases/stage-limits.txt
for g in tests/gltf/bad_*.gltf; do
    gre=$(ere_quote "$g")
    run_cases tests/cases/bad-gltf.txt
done
