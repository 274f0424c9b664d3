# 10 every program answers --help and refuses bad usage
# Exit 2 and a message naming the option, the value and what was expected
# (tests/cases/usage-every-stage.txt, tests/cases/usage.txt).
for s in $stages; do
    run_cases tests/cases/usage-every-stage.txt
done
run_cases tests/cases/usage.txt
readme_table_in_sync() {
    tools/stage-table >"$out/table.md" &&
        awk '/<!-- stages:begin -->/ {f = 1; next} /<!-- stages:end -->/ {f = 0} f' README.md | diff - "$out/table.md"
}
check "README's stage table matches stages/stages.txt (tools/stage-table)" readme_table_in_sync
