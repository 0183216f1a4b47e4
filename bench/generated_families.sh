# shellcheck shell=bash
# The generated families defaults are chosen and judged on, one place for their sizes: sourced by
# bench/campaign.sh and bench/families.sh. `generate_family KPMP CODE SEED DIR` writes one scene,
# named CODE-SEED, and its ontology into DIR.
#
# The codes (bench/results.py names them in its tables):
#   cord, corc    corridor of 20 boxes, disc or car      gapd, gapc    a doorway a turned box nearly
#   mixd, mixc    corridor of 20 mixed convex shapes                    fills, among 10 boxes
#   ringd, ringc  goal ring of 20 boxes                   reld, relc    a crate onto its place, 10 boxes
#   sortd, sortc  3 crates onto 3 places, 10 boxes        armc          the arm among 4 small boxes
ALL_FAMILIES="cord corc gapd gapc mixd mixc ringd ringc reld relc sortd sortc armc"

generate_family() {
  local kpmp=$1 code=$2 seed=$3 dir=$4 robot=disc
  case "$code" in *c) robot=car ;; esac
  local args
  case "$code" in
    cord | corc) args=(corridor --objects 20) ;;
    gapd | gapc) args=(gap --objects 10) ;;
    mixd | mixc) args=(corridor --objects 20 --shapes mixed) ;;
    ringd | ringc) args=(goal-ring --objects 20) ;;
    reld | relc) args=(relocate --objects 10) ;;
    sortd | sortc) args=(sort) ;;
    armc) "$kpmp" generate arm-clutter --objects 4 --seed "$seed" --name "$code-$seed" --out "$dir" >/dev/null
      return ;;
    *) echo "generate_family: no family '$code' (known: $ALL_FAMILIES)" >&2
      return 2 ;;
  esac
  "$kpmp" generate "${args[@]}" --robot "$robot" --seed "$seed" --name "$code-$seed" --out "$dir" >/dev/null
}
