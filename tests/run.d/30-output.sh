# 30 output is atomic
# An unwritable output, an unknown format or Ctrl-C leaves no file, and -o
# and --stats are checked before the render, so a bad path costs no render.
run_cases tests/cases/output.txt
if [ "$(id -u)" != 0 ]; then
    run_cases tests/cases/output-readonly.txt
else
    skip "-o into a read-only folder (root writes anywhere): tests/cases/output-readonly.txt"
fi
check "SIGINT leaves no image and exits 130" \
    exits_130_on_sigint "$out/int" "$bin/03_phong" --quiet -W 4096 -H 4096 --spp 16 -o "$out/int/x.png"
