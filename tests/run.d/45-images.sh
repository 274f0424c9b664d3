# 45 reference images (tests/images.txt)
# Each line rendered has no NaN or Inf sample and matches tests/ref/NAME.png
# within its tolerance (imgdiff); a failure leaves the render, the reference
# and the heat map in $out.
image_matches() { # NAME STAGE SCENE OPTIONS TOL MAX_FRAC
    local name=$1 stage=$2 scene=$3 opts=$4 tol=$5 frac=$6 ref="tests/ref/$1.png" res see
    # shellcheck disable=SC2086  # options split into words on purpose
    "$bin/$stage" --quiet $opts -o "$out/$name.png" --stats "$out/$name.json" "$scene" 2>"$out/$name.err" ||
        { echo "  $stage failed: $(head -c 300 "$out/$name.err")"; return 1; }
    grep -q '"nonfinite_samples": 0,' "$out/$name.json" || { echo "  NaN or Inf samples (see $out/$name.json)"; return 1; }
    [ -e "$ref" ] || { echo "  no reference $ref (make refs)"; return 1; }
    res=$("$bin/imgdiff" "$out/$name.png" "$ref" --tol "$tol" --max-frac "$frac" --heatmap "$out/$name-heat.png") && return 0
    cp "$ref" "$out/$name-ref.png"
    see="$out/$name.png, $out/$name-ref.png"
    [ -e "$out/$name-heat.png" ] && see="$see, $out/$name-heat.png"
    echo "  $res; see $see"
    return 1
}
while IFS=';' read -r name stage scene opts tol frac; do
    case "$name" in '' | '#'*) continue ;; esac
    check "image $name: $stage $opts $scene within $tol steps on $frac of the pixels, no NaN" \
        image_matches "$name" "$stage" "$scene" "$opts" "$tol" "$frac"
done <tests/images.txt
