#!/usr/bin/env bash
# Seeds the fuzz targets' corpora with the repository's own inputs: fuzz/corpus/<target>/
# gets one file per sentence, BC file, goal, lexicon file, home, configuration and
# message. A target whose input starts with a byte that chooses its reader gets that
# byte first. The corpora are not committed (.gitignore); libFuzzer adds to them.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
corpus="$root/fuzz/corpus"
mkdir -p "$corpus"/{sentence,bc,lexicon,home,config,wire}

# seed TARGET NAME [PREFIX-BYTE] < text
seed() {
    local file="$corpus/$1/$2"
    if [ $# -ge 3 ]; then printf "\\x$3" >"$file"; else : >"$file"; fi
    cat >>"$file"
}

n=0
while IFS= read -r line; do
    n=$((n + 1))
    printf '%s' "${line#> }" | seed sentence "corpus-$n" "0$((n % 5))"
done < <(grep -h '^> ' "$root"/tests/corpus/*.txt)

for f in "$root"/reasoner/domains/*.bc "$root"/reasoner/tests/data/*.bc "$root"/reasoner/tests/data/*/*.bc; do
    seed bc "$(basename "$(dirname "$f")")-$(basename "$f")" 00 <"$f"
done
n=0
while IFS= read -r line; do
    n=$((n + 1))
    printf '%s\n:- not goal(1).\n' "$line" | seed bc "goal-$n" 01
done < <(grep -h '^goal(' "$root"/tests/corpus/*.txt | sort -u)
grep -h '^believeobjloc(\|^-believeobjloc(\|^needsearch(' "$root"/tests/corpus/*.txt | sort -u | seed bc facts 02

k=0
for f in "$root"/lexicon/*.lex; do
    seed lexicon "$(basename "$f")" "0$k" <"$f"
    k=$((k + 1))
done

for f in "$root"/reasoner/domains/home.json "$root"/scenarios/paper/home.json \
    "$root"/scenarios/experiment_home.json "$root"/tests/corpus/arena.json "$root"/tests/data/homes/*.json \
    "$root"/scenarios/arenas/*.json; do
    seed home "$(basename "$(dirname "$f")")-$(basename "$f")" <"$f"
done

# The JSON examples of docs/protocol.md: messages for the wire, files for the config.
k=0
awk '/^```json$/ {on = 1; text = ""; next} /^```$/ && on {on = 0; print text "\x1e"; next} on {text = text $0 "\n"}' \
    "$root"/docs/protocol.md | while IFS= read -r -d $'\x1e' block; do
    k=$((k + 1))
    block="${block#$'\n'}"
    printf '%s' "$block" | seed wire "protocol-$k"
    case "$block" in
    *'"prefix"'*) printf '%s' "$block" | seed config "protocol-$k" 00 ;;
    *'"vision"'*) printf '%s' "$block" | seed config "protocol-$k" 01 ;;
    *'"rules"'*) printf '%s' "$block" | seed config "protocol-$k" 02 ;;
    esac
done
seed config faults_paper.json 01 <"$root"/bridge/data/faults_paper.json
for f in "$root"/bridge/data/schedule_example.json "$root"/scenarios/paper/schedule.json "$root"/tests/data/scenarios/*.json; do
    seed config "$(basename "$(dirname "$f")")-$(basename "$f")" 02 <"$f"
done

for t in sentence bc lexicon home config wire; do
    echo "$t: $(find "$corpus/$t" -type f | wc -l) seeds"
done
