#!/usr/bin/env bash
# The folders are layers: scene model and engine → exporters → the harness's folders in the order
# data flows through them → the command line. A file may include its own folder and the folders
# listed for it below, never one further up the chain. Prints each include that breaks the rule.
set -euo pipefail
root=${1:?usage: layers_test.sh SOURCE_DIR}
cd "$root"

declare -A allowed=(
    [engine]=""
    [exporters]="engine"
    [harness/process]="engine"
    [harness/store]="engine"
    [harness/common]="engine harness/process"
    [harness/compare]="engine harness/store"
    [harness/references]="engine exporters harness/process harness/store harness/common harness/compare"
    [harness/attribution]="engine"
    [harness/stability]="engine harness/process harness/common harness/compare"
    [harness/bench]="engine exporters harness/process harness/store harness/common harness/compare harness/references"
    [harness/report]="engine exporters harness/process harness/store harness/common harness/compare harness/references harness/attribution harness/stability harness/bench"
)

status=0
for folder in "${!allowed[@]}"; do
    [[ -d $folder ]] || { echo "missing folder $folder"; status=1; continue; }
    while IFS= read -r line; do
        file=${line%%:*}
        # exporters/povray/x.h → its own folder is exporters (one layer for both exporters).
        [[ $line =~ \#include\ \"([^\"]+)\" ]] || continue
        included=${BASH_REMATCH[1]}
        target=.
        [[ $included == */* ]] && target=${included%/*}
        case $target in harness/*) ;; *) target=${target%%/*} ;; esac
        [[ $target == "$folder" || $target == . ]] && continue
        ok=0
        for a in ${allowed[$folder]}; do
            [[ $target == "$a" ]] && ok=1
        done
        if ((ok == 0)); then
            echo "$file includes $included: $folder may include only: ${allowed[$folder]:-nothing}"
            status=1
        fi
    done < <(grep -rHE '^#include "' --include='*.h' --include='*.cpp' "$folder" || true)
done
# Every harness folder has a row above.
for d in harness/*/; do
    d=${d%/}
    [[ -v allowed[$d] ]] || { echo "harness folder $d has no layer in $0"; status=1; }
done
((status == 0)) && echo "layers: every include runs down the chain"
exit $status
