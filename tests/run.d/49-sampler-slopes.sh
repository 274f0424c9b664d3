# 49 stage 11's samplers: how fast the error falls on the edge scene
# tools/charts (make charts) at a small size: scenes/11_edges.nff at 32 x 32,
# pure antialiasing, each sampler at 4, 16, 64 and 256 spp over two seeds,
# against a reference of 2 x 2048 Sobol' spp (its own error, which the tool
# takes out in quadrature, is 15 % of the smallest error here); no adaptive
# renders, no charts; about 2 s.  The log-log slope of the RMSE against spp
# must be near -1/2 for independent samples and near -3/4 for stratified and
# Sobol' ones (Mitchell 1996).  Over 30 pairs of seeds the slopes were random
# -0.499 (sd 0.005, -0.509 .. -0.489), stratified -0.740 (sd 0.005), Sobol'
# -0.740 (sd 0.006): the bounds below are 25 standard deviations away, and a
# stratified or Sobol' sampler that spreads its samples no better than
# random (-0.5) fails.
sampler_slopes() {
    local dir="$out/slopes"
    BUILD="$build" CHARTS_OUT="$dir" CHARTS_SCENES="edges:scenes/11_edges.nff:32x32" CHARTS_SPPS="4 16 64 256" \
        CHARTS_SEEDS="1 2" CHARTS_REF_SPP=2048 CHARTS_TOLS= CHARTS_PLOTS=0 tools/charts >"$dir.md" 2>"$dir.err" ||
        { cat "$dir.err"; return 1; }
    awk -F, '
        NR > 1 && $4 != "" { n++; has[$2] = 1; s[$2] = $4 + 0; printf "  %s: slope %s\n", $2, $4 }
        END {
            ok = n == 3 && ("random" in has) && ("stratified" in has) && ("sobol" in has)
            if (ok && !(s["random"] >= -0.65 && s["random"] <= -0.35)) { print "  random: not in [-0.65, -0.35]"; ok = 0 }
            if (ok && !(s["stratified"] <= -0.6)) { print "  stratified: not <= -0.6"; ok = 0 }
            if (ok && !(s["sobol"] <= -0.6)) { print "  sobol: not <= -0.6"; ok = 0 }
            if (n != 3) print "  " n + 0 " slopes in slopes.csv, not 3"
            exit !ok
        }' "$dir/slopes.csv"
}
check "11_distributed's samplers on the edge scene: RMSE slope against spp, random in [-0.65, -0.35], stratified and Sobol' <= -0.6" \
    sampler_slopes
