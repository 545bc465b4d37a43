#!/usr/bin/env bash
# The project cites itself: no tracked file refers to documents a clone does not have (a folder
# beside the repository, or fact sheets by their file names or their section marks). What the
# code relies on about POV-Ray and Cycles is stated in docs/povray-facts.md and
# docs/cycles-facts.md, and comments cite those pages' sections. Prints each offending line.
set -euo pipefail
root=${1:?usage: self_citation_test.sh SOURCE_DIR}
cd "$root"

pattern='\.\./shared|shared/(docs|verification)|(sheet|conventions) §|environment-gi|fact sheet'
pattern+='|transparency sheet|the sheet|povray-3\.7-(conventions|transparency)|blender-3\.4-cycles'
pattern+='|harness-anchors|lighting-models\.md|lighting-lecture'
self=tests/architecture/self_citation_test.sh

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    hits=$(git grep -n -I -i -E "$pattern" -- . ":(exclude)$self" || true)
else
    hits=$(grep -rn -I -i -E "$pattern" --exclude-dir=.git --exclude-dir=build \
        --exclude-dir=node_modules . | grep -v "^\./$self:" || true)
fi
if [[ -n $hits ]]; then
    echo "$hits"
    echo "self-citation: $(wc -l <<<"$hits") lines cite documents outside the repository"
    exit 1
fi
echo "self-citation: no file cites a document outside the repository"
