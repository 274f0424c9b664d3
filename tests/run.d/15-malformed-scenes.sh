# 15 malformed scenes: exit 1, "path:line: message", no image
# Every stage, on every tests/nff/bad_*.nff, with the message its first line
# expects ("# expect: ..."); the case is tests/cases/malformed-scene.txt.
for f in tests/nff/bad_*.nff; do
    [ -e "$f" ] || continue
    expect=$(sed -n '1s/^# expect: //p' "$f")
    fre=$(ere_quote "$f")
    [ -n "$expect" ] || { fail "$f: no '# expect: MESSAGE' first line"; continue; }
    for s in $stages; do
        run_cases tests/cases/malformed-scene.txt
    done
done
