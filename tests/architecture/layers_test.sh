#!/usr/bin/env bash
# The folders are layers: core → the scene model and images → the engine and the exporters → the
# harness's folders in the order data flows through them → the command line. A file may include
# its own folder and the folders listed for it below, never one further up the chain. Prints each
# include that breaks the rule.
set -euo pipefail
root=${1:?usage: layers_test.sh SOURCE_DIR}
cd "$root"

base="core scene image engine"
declare -A allowed=(
    [core]=""
    [scene]="core image"
    [image]="core"
    [engine]="core scene image"
    [exporters]="core scene"
    [harness/process]="$base"
    [harness/store]="$base"
    [harness/common]="$base harness/process"
    [harness/compare]="$base harness/store"
    [harness/references]="$base exporters harness/process harness/store harness/common harness/compare"
    [harness/attribution]="$base harness/store harness/compare"
    [harness/stability]="$base harness/process harness/common harness/compare"
    [harness/bench]="$base exporters harness/process harness/store harness/common harness/compare harness/references"
    [harness/report]="$base exporters harness/process harness/store harness/common harness/compare harness/references harness/attribution harness/stability harness/bench"
    [harness/coverage]="$base exporters harness/process harness/store harness/references"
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
# Inside engine/, the integrators are the top: engine/integrator.h dispatches to
# engine/transparency.h and engine/path_tracer.h, and each includes only what lies below it (the
# lights, the direct-lighting module, the Embree scene, shading). No other engine file includes
# an integrator header, except the integrator's own NAME_*.cpp parts: RenderOptions and
# FaultInjection have headers of their own.
integrators="engine/integrator.h engine/transparency.h engine/path_tracer.h"
while IFS= read -r line; do
    file=${line%%:*}
    [[ $line =~ \#include\ \"([^\"]+)\" ]] || continue
    included=${BASH_REMATCH[1]}
    case " $integrators " in *" $included "*) ;; *) continue ;; esac
    [[ $file == engine/integrator.cpp || $file == "${included%.h}.cpp" || $file == "${included%.h}"_*.cpp ]] && continue
    echo "$file includes $included: inside engine/ only engine/integrator.cpp and the integrator's own .cpp files (NAME.cpp, NAME_*.cpp) include an integrator header"
    status=1
done < <(grep -rHE '^#include "' --include='*.h' --include='*.cpp' engine || true)
# Every harness folder has a row above.
for d in harness/*/; do
    d=${d%/}
    [[ -v allowed[$d] ]] || { echo "harness folder $d has no layer in $0"; status=1; }
done
((status == 0)) && echo "layers: every include runs down the chain"
exit $status
