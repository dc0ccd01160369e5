# Sourced by cost_vs_n.sh and wet_slot_cost.sh: the settled dry hopper beds they share (and that
# bench_cost_vs_n loads), and the rates of a bench_hopper RESULT line.

# settledBed BENCH N DIR CALLER: prints DIR/settled_E2.7e6_N.chk, settling N particles with the
# bench_hopper BENCH (E 2.7e6, to an rms speed of 2e-3 m/s) first if the file is not there yet.
settledBed() {
  local bench=$1 n=$2 dir=$3 caller=$4
  local chk="$dir/settled_E2.7e6_$n.chk"
  if [ ! -s "$chk" ]; then
    echo "settling $n particles (E 2.7e6, to an rms speed of 2e-3 m/s) into $chk" >&2
    "$bench" -n "$n" -E 2.7e6 -settle 0.3 -settleSpeed 2e-3 -static 10 -discharge 0 -save "$chk.tmp" > "$chk.log" 2>&1 ||
      { echo "$caller: settling $n particles failed; see $chk.log" >&2; return 1; }
    mv "$chk.tmp" "$chk"
  fi
  echo "$chk"
}

# resultRate LINE KEY: the value of KEY= (static_cpu, discharge_cpu, ...) in a RESULT line
resultRate() { sed -E "s/.*$2=([0-9.e+-]+).*/\\1/" <<< "$1"; }
